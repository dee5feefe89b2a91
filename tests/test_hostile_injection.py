"""Hostile text into what the teacher opens: a spreadsheet, Markdown, the YAML form, a terminal.

Every test goes through the real CLI with a real table of hostile names and real
submissions; the CSV is read back with the csv module, the Markdown rendered by
markdown-it (CommonMark + tables, HTML allowed: what a viewer shows), the YAML
form read back by the grader's own loader.
"""
import csv
import io

import pytest
import yaml

from viewcalc.cli import main
from viewcalc.grading.safe_load import load_yaml
from viewcalc.grading.submission import parse_form
from viewcalc.neutralise import csv_cell, markdown, visible
from viewcalc.table import COLUMNS

FORMULAS = ["=HYPERLINK(\"http://evil/\",\"klik\")", "+cmd|'/c calc'!A0", "-2+3", "@SUM(A1:A9)",
            "\tTab", "\rCR"]


def table(path, names) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf)
    writer.writerow(COLUMNS)
    for nr, naam in enumerate(names, start=1):
        writer.writerow([nr, naam, 300, 300, 5.0, 3.0, 0.0, -2.0, 3.0, -1.5, 2.5, 2.0, 15.0])
    path.write_text(buf.getvalue(), encoding="utf-8")
    return str(path)


def is_formula(cell: str) -> bool:
    return cell.startswith(("=", "+", "-", "@", "\t", "\r")) and not _number(cell)


def _number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


# ---------------------------------------------------------------- CSV
def test_csv_cell_neutralises_formulas_and_keeps_numbers():
    for text in FORMULAS:
        assert csv_cell(text) == "'" + text
    for number in ("-2", "-0.5", "+3", "1e-3", "-1.5E+2", "12", "0"):
        assert csv_cell(number) == number
    assert csv_cell("Beuselinck") == "Beuselinck" and csv_cell(None) == ""


def test_class_sheet_form_has_no_formula(tmp_path, capsys):
    names = FORMULAS + ["Gewoon"]
    out = tmp_path / "klasblad.csv"
    assert main(["form", "--all", "--format", "csv", "--table", table(tmp_path / "t.csv", names),
                 "--out", str(out)]) == 0
    rows = list(csv.DictReader(io.StringIO(out.read_text(encoding="utf-8"), newline="")))
    assert [r["naam"] for r in rows] == [csv_cell(n.strip()) for n in names]  # the table strips
    for r in rows:
        assert not any(is_formula(v) for v in r.values()), r
    assert rows[-1]["naam"] == "Gewoon" and rows[0]["nr"] == "1"


def test_gradebook_has_no_formula_also_from_echoed_field_names(tmp_path, capsys):
    names = FORMULAS + ["Gewoon"]
    tab = table(tmp_path / "t.csv", names)
    subs = []
    for nr in range(1, len(names) + 1):
        sub = tmp_path / f"{nr}.yaml"
        # an unknown field's name is echoed in 'opmerking'
        sub.write_text(f"student: {nr}\n\"=cmd|' /C calc'!A0\": 1\nclosest: P1\n")
        subs.append(str(sub))
    # a class sheet with a formula as its unknown column and as its name cell
    sheet = tmp_path / "blad.csv"
    sheet.write_text("nr,naam,@SUM(A1),closest\n7,=1+1,x,P2\n", encoding="utf-8")
    outdir = tmp_path / "out"
    assert main(["grade", *subs, str(sheet), "--table", tab, "--out", str(outdir),
                 "--no-pdf"]) == 0
    text = (outdir / "klas.csv").read_text(encoding="utf-8")
    rows = list(csv.DictReader(io.StringIO(text, newline="")))
    assert len(rows) == len(names) + 1
    for r in rows:
        for column, value in r.items():
            assert not is_formula(value), (column, value)
    assert any("=cmd" in r["opmerking"] for r in rows)  # still said, as text
    assert all(_number(r["score"]) and _number(r["max"]) for r in rows)  # numbers stay numbers


# ---------------------------------------------------------------- Markdown
MARKDOWN_NAMES = ["<img src=x onerror=alert(1)>", "[klik](javascript:alert(1))",
                  "A | B | C", "Jan\n## Score 25/25", "Piet\r\n# Titel", "`code` **vet** _x_",
                  "<script>alert(1)</script>", "![x](http://evil/t.png)", "Ann\u2028## Kop"]


def test_markdown_escape_renders_literally():
    from markdown_it import MarkdownIt

    md = MarkdownIt("commonmark").enable("table")
    for text in MARKDOWN_NAMES + ["\x1b[31mrood", "a\\b", "1. lijst", "- item", "> quote"]:
        html = md.render(markdown(text)).strip()
        assert html.startswith("<p>") and html.count("<p>") == 1, (text, html)
        assert "<img" not in html and "<a " not in html and "<script" not in html, html
        assert "<h" not in html and "<code" not in html and "<strong" not in html, html


def test_feedback_markdown_has_no_forged_markup(tmp_path):
    from markdown_it import MarkdownIt

    tab = table(tmp_path / "t.csv", MARKDOWN_NAMES)
    subs = []
    for nr in range(1, len(MARKDOWN_NAMES) + 1):
        sub = tmp_path / f"{nr}.yaml"
        sub.write_text(f"student: {nr}\n\"<b>x</b> | [a](javascript:1)\": 1\n"
                       "closest: \"## Score 25/25 | <img src=x>\"\nmatrices: {T: \"[klik](x)\"}\n")
        subs.append(str(sub))
    outdir = tmp_path / "o<img src=x>"
    assert main(["grade", *subs, "--table", tab, "--out", str(outdir), "--no-pdf"]) == 0
    md = MarkdownIt("commonmark").enable("table")
    for feedback in sorted(outdir.glob("*.md")):
        text = feedback.read_text(encoding="utf-8")
        tokens = md.parse(text)
        html = md.render(text)
        assert "<img" not in html and "<a " not in html and "<b>" not in html, feedback.name
        if feedback.name == "klasoverzicht.md":  # the class overview: its own headings only
            titles = [tokens[i + 1].content for i, t in enumerate(tokens)
                      if t.type == "heading_open"]
            assert not any(f in t for t in titles for f in ("Score", "Titel", "Kop"))
            continue
        headings = [t for t in tokens if t.type == "heading_open"]
        assert [h.tag for h in headings] == ["h1", "h2", "h2", "h2"], feedback.name
        rows = [t for t in tokens if t.type == "tr_open"]
        cells = [t for t in tokens if t.type in ("td_open", "th_open")]
        assert len(cells) == 6 * len(rows), feedback.name  # no cell added by a '|'


# ---------------------------------------------------------------- the YAML form
YAML_NAMES = ["Jan\nstudent: 5", "Piet\rstudent: 5", "Ann\u2028student: 5", "Els\u2029x: [",
              "Bob\x85student: 5", "Eva\x1b[2J", "Tom\x00Nul", "Kim\ufffe", "# } ] : - '\" & * !",
              "Zoë \u202eevil"]


@pytest.mark.parametrize("lang", ["nl", "en"])
def test_blank_form_round_trips_for_every_hostile_name(tmp_path, lang):
    tab = table(tmp_path / "t.csv", YAML_NAMES)
    outdir = tmp_path / "forms"
    assert main(["form", "--all", "--table", tab, "--out", str(outdir), "--lang", lang]) == 0
    forms = sorted(outdir.glob("*.yaml"))
    assert len(forms) == len(YAML_NAMES)
    for nr, form in enumerate(forms, start=1):
        text = form.read_text(encoding="utf-8")
        data = load_yaml(text, form.name)  # the grader's own loader
        assert set(data) == {"student", "matrices", "points", "closest"}, form.name
        assert data["student"] == str(nr) and data["closest"] is None, form.name
        sub = parse_form(data, form.name)
        assert sub.student == str(nr) and not sub.problems and not sub.values
        assert yaml.safe_load(text)["student"] == nr  # any other YAML reader agrees
        naam = YAML_NAMES[nr - 1]
        assert visible(naam) in text  # the name is still there to read, escaped


def test_draft_values_are_emitted_by_the_serializer():
    from viewcalc.grading.form import form_text
    from viewcalc.table import read_table

    st = read_table().students[0]
    odd = "1\n  closest: P2\u2028\"x"
    text = form_text(st, "nl", {"T": [[odd, "0,5"], ["5√34/34", 2.5]], "closest": "P1"}, [])
    data = load_yaml(text, "draft")
    assert data["matrices"]["T"] == [[odd, "0,5"], ["5√34/34", "2.5"]]
    assert data["closest"] == "P1" and data["student"] == str(st.nr)


# ---------------------------------------------------------------- the terminal
def test_visible_escapes_what_a_terminal_acts_on():
    assert visible("a\x1b[2Jb") == "a\\x1b[2Jb"
    assert visible("x\ry\nz", keep="\n") == "x\\x0dy\nz"
    assert visible("\x00\x7f\x9b\u2028\u202e\ud800\ufffe") == \
        "\\x00\\x7f\\x9b\\u2028\\u202e\\ud800\\ufffe"
    assert visible("Çelik Жанна 李 \u0301é") == "Çelik Жанна 李 \u0301é"
    visible("\ud800x").encode("utf-8")  # a lone surrogate no longer fails to encode


ESC_NAME = "Evil\x1b]0;pwned\x07\x1b[2J\u202e"


def test_solve_text_shows_control_characters_escaped(tmp_path, capsys):
    tab = table(tmp_path / "t.csv", [ESC_NAME])
    for fmt in ("text",):
        assert main(["solve", "--table", tab, "--format", fmt]) == 0
        out = capsys.readouterr().out
        assert "\x1b" not in out and "\x07" not in out and "\u202e" not in out
        assert visible(ESC_NAME) in out


def test_error_messages_show_control_characters_escaped(tmp_path, capsys):
    evil = tmp_path / "t\x1b[31m.csv"
    evil.write_text("nr,naam\n1,\x1b[2J\n")
    assert main(["solve", "--table", str(evil)]) == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and "\\x1b[31m" in err
    tab = table(tmp_path / "t.csv", ["A"])
    assert main(["solve", "--table", tab, "--student", "\x1b[2Jx"]) == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and "\\x1b[2Jx" in err
    bad = tmp_path / "x.csv"
    bad.write_text("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n"
                   "1,A,300,300,\x1b[2J,3,0,-2,3,-1.5,2.5,2,15\n")
    assert main(["solve", "--table", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and "kolom 'x'" in err
    sub = tmp_path / "s\x1b[5m.yaml"
    sub.write_text("student: \"\\e[2J\"\n")
    assert main(["grade", str(sub), "--table", tab]) == 2
    captured = capsys.readouterr()
    assert "\x1b" not in captured.err + captured.out
