"""`viewcalc form` and `viewcalc grade` end to end: files, class sheets, PDFs (real pdflatex,
pdftotext)."""
import csv
import hashlib
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from grading_support import pipeline_from, right_values, student
from test_grading_input import BILLION_LAUGHS
from viewcalc.cli import main
from viewcalc.grading.items import ITEMS
from viewcalc.grading.safe_load import load_yaml
from viewcalc.grading.submission import (cell_text, parse_class_sheet, parse_form, read_form,
                                         to_form)
from viewcalc.table import read_table

VIEWCALC = Path(sys.executable).with_name("viewcalc")


def form_yaml(values: dict, who) -> str:
    """A filled-in form as a student's editor would save it (plain YAML lists of numbers)."""
    return yaml.safe_dump(to_form(values, who), allow_unicode=True)


def sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def gradebook(path: Path) -> dict:
    with open(path, newline="", encoding="utf-8") as fh:
        return {row["nr"]: row for row in csv.DictReader(fh)}


# ---------------------------------------------------------------- grade
def test_grade_writes_feedback_json_gradebook_and_pdf(tmp_path, capsys):
    st1, st12 = student(1), student(12)
    good = tmp_path / "01.yaml"
    good.write_text(form_yaml(right_values(st1), 1))
    slip = right_values(st12, "cursus")
    slip["WC_VC"] = slip["T"] @ slip["R"]  # T·R, then carried on
    slip = pipeline_from(slip, st12, "WC_VC")
    slipped = tmp_path / "12.json"
    slipped.write_text(json.dumps(json.loads(json.dumps(yaml.safe_load(form_yaml(slip, "Kindt"))))))
    before = {p: sha(p) for p in (good, slipped)}
    out = tmp_path / "out"
    assert main(["grade", str(good), str(slipped), "--out", str(out)]) == 0
    assert {p: sha(p) for p in (good, slipped)} == before  # submissions never modified
    summary = capsys.readouterr().out
    assert "1 Beuselinck: 25/25 (opengl)" in summary and "12 Kindt: 23/25 (cursus)" in summary
    assert sorted(p.name for p in out.iterdir()) == sorted(
        ["01-Beuselinck.md", "01-Beuselinck.json", "01-Beuselinck.pdf", "12-Kindt.md",
         "12-Kindt.json", "12-Kindt.pdf", "klas.csv"])
    data = json.loads((out / "12-Kindt.json").read_text())
    assert data["student"] == {"nr": 12, "naam": "Kindt"} and data["convention"] == "cursus"
    assert (data["score"], data["max"]) == (23, 25)
    items = {i["item"]: i for i in data["items"]}
    assert list(items) == list(ITEMS)
    assert {i["verdict"] for i in data["items"]} <= {"correct", "follow_through", "wrong",
                                                     "missing"}
    assert items["WC_VC"]["verdict"] == "wrong" and items["WC_VC"]["mistakes"] == ["tr_order"]
    assert np.allclose(items["WC_VC"]["expected"], right_values(st12, "cursus")["WC_VC"])
    assert np.allclose(items["WC_VC"]["given"], slip["WC_VC"])
    assert items["P1.VC"]["verdict"] == "follow_through"
    assert {d["code"] for d in data["diagnoses"]} == {"tr_order", "yz_literal_near"}
    assert all(d["text"] for d in data["diagnoses"])
    book = gradebook(out / "klas.csv")
    assert list(next(iter(book.values())))[:4] == ["nr", "naam", "score", "max"]
    assert book["12"]["score"] == "23" and book["12"]["WC_VC"] == "0" and book["1"]["score"] == "25"
    md = (out / "12-Kindt.md").read_text()
    assert "T·R in plaats van R·T" in md and "| WC_VC | fout | 0/2 |" in md
    pdf_text = subprocess.run(["pdftotext", "-layout", str(out / "12-Kindt.pdf"), "-"],
                              capture_output=True, text=True, check=True).stdout
    assert "Feedback Deel 1" in pdf_text and "Kindt" in pdf_text and "23 / 25" in pdf_text
    assert "T·R in plaats van R·T" in pdf_text or "T R in plaats van R T" in pdf_text
    png = tmp_path / "page"
    subprocess.run(["pdftoppm", "-png", "-r", "40", "-f", "1", "-l", "1",
                    str(out / "12-Kindt.pdf"), str(png)], check=True)
    assert (tmp_path / "page-1.png").stat().st_size > 1000


def test_english_feedback_and_json_on_stdout(tmp_path, capsys):
    st = student(4)
    values = right_values(st)
    values["closest"] = {"P1": "P2", "P2": "P1"}[values["closest"]]
    path = tmp_path / "s.yaml"
    path.write_text(form_yaml(values, 4))
    assert main(["grade", str(path), "--format", "json", "--lang", "en"]) == 0
    (data,) = json.loads(capsys.readouterr().out)
    (d,) = data["diagnoses"]
    assert d["code"] == "closest_inverted" and d["title"] == "Closest-point conclusion inverted"
    assert main(["grade", str(path), "--lang", "en"]) == 0
    assert "| closest | wrong | 0/2 |" in capsys.readouterr().out


def test_one_bad_submission_never_stops_the_batch(tmp_path, capsys):
    good = tmp_path / "good.yaml"
    good.write_text(form_yaml(right_values(student(7)), 7))
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(BILLION_LAUGHS)
    unknown = tmp_path / "unknown.yaml"
    unknown.write_text("student: Nobody\nclosest: P1\n")
    garbage = tmp_path / "garbage.json"
    garbage.write_bytes(b"\xff\xfe{not json")
    missing = tmp_path / "does-not-exist.yaml"
    sheet = tmp_path / "klasblad.csv"
    sheet.write_text("nr,naam,closest,P1.VC\n8,DeSmet,P1,\n99,Niemand,P2,\n9,DeWit,P3,1 2 x\n")
    files = [good, bomb, unknown, garbage, sheet]
    before = {p: sha(p) for p in files}
    out = tmp_path / "out"
    code = main(["grade", *map(str, files), str(missing), "--out", str(out), "--no-pdf"])
    assert code == 2
    assert {p: sha(p) for p in files} == before
    err = capsys.readouterr().err
    assert "bomb.yaml" in err and "aliassen" in err and "Nobody" in err
    with open(out / "klas.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 8
    by_nr = {r["nr"]: r for r in rows if r["nr"]}
    assert by_nr["7"]["score"] == "25"
    assert by_nr["8"]["score"] == "2"  # only closest given, and right
    assert by_nr["99"]["score"] == "" and "onbekende student" in by_nr["99"]["opmerking"]
    assert by_nr["9"]["score"] == "0" and "P3" in by_nr["9"]["opmerking"] \
        and "P1.VC" in by_nr["9"]["opmerking"]
    unnamed = [r["opmerking"] for r in rows if not r["nr"]]
    assert any("bomb.yaml" in m for m in unnamed) and any("garbage.json" in m for m in unnamed)
    assert any("does-not-exist.yaml" in m for m in unnamed)
    assert sorted(p.name for p in out.glob("*.md")) == ["07-DeSmedt.md", "08-DeSmet.md",
                                                         "09-DeWit.md"]
    assert not list(out.glob(".*"))  # no temporary files left behind


def test_class_sheet_round_trip(tmp_path):
    """Right answers typed into a class sheet (both CSV dialects) → full marks for all 24."""
    table = read_table()
    header = ["nr", "naam", *ITEMS]
    for delimiter, decimal_comma in ((",", False), (";", True)):
        buf = io.StringIO()
        writer = csv.writer(buf, delimiter=delimiter)
        writer.writerow(header)
        for st in table.students:
            values = right_values(st, ("opengl", "cursus", "kijkrichting")[st.nr % 3])
            cells = [cell_text(values[i]) for i in ITEMS]
            if decimal_comma:
                cells = [c.replace(".", ",") for c in cells]
            writer.writerow([st.nr, st.naam, *cells])
        sheet = tmp_path / f"klas{delimiter == ';'}.csv"
        sheet.write_text(buf.getvalue(), encoding="utf-8")
        subs = parse_class_sheet(sheet.read_text(), str(sheet))
        assert len(subs) == 24 and all(s.problems == () for s in subs)
        for sub, st in zip(subs, table.students):
            values = right_values(st, ("opengl", "cursus", "kijkrichting")[st.nr % 3])
            assert sub.student == str(st.nr) and sub.naam == st.naam
            for item in ITEMS[:-1]:
                assert np.allclose(sub.values[item], values[item], rtol=1e-15, atol=1e-15)
        out = tmp_path / f"out{delimiter == ';'}"
        assert main(["grade", str(sheet), "--out", str(out), "--no-pdf"]) == 0
        book = gradebook(out / "klas.csv")
        assert len(book) == 24
        for nr, row in book.items():
            assert row["score"] == row["max"] == "25"
            assert sum(float(row[i]) for i in ITEMS) == 25
            graded = json.loads(next(out.glob(f"{int(nr):02d}-*.json")).read_text())
            assert graded["score"] == 25


def test_class_sheet_name_must_match_the_number(tmp_path):
    sheet = tmp_path / "klas.csv"
    sheet.write_text("nr,naam,closest\n12,Kindt,P1\n13,Kindt,P1\n")
    out = tmp_path / "out"
    assert main(["grade", str(sheet), "--out", str(out), "--no-pdf"]) == 0
    book = gradebook(out / "klas.csv")
    assert book["12"]["opmerking"] == ""
    assert "naam 'Kindt' hoort niet bij nr 13 (Lerner)" in book["13"]["opmerking"]


def test_weights_file(tmp_path, capsys):
    path = tmp_path / "s.yaml"
    path.write_text(form_yaml(right_values(student(2)), 2))
    weights = tmp_path / "w.yaml"
    weights.write_text("items: {R: 5, NC: 3}\npartial: {follow_through: 0.5}\n")
    assert main(["grade", str(path), "--weights", str(weights), "--format", "json"]) == 0
    (data,) = json.loads(capsys.readouterr().out)
    assert data["max"] == 25 + 3 + 2 * 2 and data["score"] == data["max"]
    weights.write_text("items: {Q: 1}\n")
    assert main(["grade", str(path), "--weights", str(weights)]) == 2
    assert "w.yaml, items.Q: onbekend item" in capsys.readouterr().err


# ---------------------------------------------------------------- form
def test_form_blank_csv_and_per_student_files(tmp_path, capsys):
    assert main(["form", "--student", "12"]) == 0
    blank = capsys.readouterr().out
    assert parse_form(load_yaml(blank, "f"), "f").student == "12"
    assert main(["form", "--all", "--format", "csv", "--out", str(tmp_path / "klas.csv")]) == 0
    subs = parse_class_sheet((tmp_path / "klas.csv").read_text(), "klas.csv")
    assert [s.student for s in subs] == [str(n) for n in range(1, 25)]
    assert main(["form", "--all", "--out", str(tmp_path / "forms")]) == 0
    assert len(list((tmp_path / "forms").glob("*.yaml"))) == 24
    assert main(["form", "--all"]) == 2


TYPED_REPORT = r"""
\documentclass[a4paper,11pt]{article}
\usepackage[T1]{fontenc}\usepackage{lmodern}\usepackage{amsmath}
\begin{document}
\section*{Verslag Deel 1 -- Kindt (nr 12)}
Camera in $(0, 2, 5)$, kijkt naar de oorsprong.

Translatie:
\[ T = \begin{bmatrix} 1 & 0 & 0 & 0\\ 0 & 1 & 0 & -2\\
   0 & 0 & 1 & -5\\ 0 & 0 & 0 & 1 \end{bmatrix} \]
Viewmatrix:
\[ M_{WC,VC} = \begin{bmatrix} 1 & 0 & 0 & 0\\ 0 & 0.9285 & -0.3714 & 0\\
   0 & 0.3714 & 0.9285 & -5.3852\\ 0 & 0 & 0 & 1 \end{bmatrix} \]
Viewport (3 bij 3):
\[ M_{NC,DC} = \begin{bmatrix} 250 & 0 & 250\\ 0 & 250 & 250\\ 0 & 0 & 1 \end{bmatrix} \]
Twee matrices naast elkaar worden niet gelezen:
\[ R \times T = \begin{bmatrix} 1 & 0\\ 0 & 1 \end{bmatrix}
   \begin{bmatrix} 2 & 0\\ 0 & 2 \end{bmatrix} \]

VC van $P_1$: $(1, 0.5571, -4.0853, 1)$

$P_1$ in NC: $(-0.1276, 0.0682, 0.6478)$

DC $P_2$ $= (239.28, 216.35)$

$P_1$ ligt het dichtst bij de camera.
\end{document}
"""


def test_form_from_a_typed_pdf_finds_what_is_there_and_guesses_nothing(tmp_path, capsys):
    tex = tmp_path / "verslag.tex"
    tex.write_text(TYPED_REPORT)
    subprocess.run(["pdflatex", "-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error",
                    tex.name], cwd=tmp_path, check=True, capture_output=True, timeout=120)
    pdf = tmp_path / "verslag.pdf"
    before = sha(pdf)
    draft = tmp_path / "draft.yaml"
    assert main(["form", "--from", str(pdf), "--student", "12", "--out", str(draft)]) == 0
    assert sha(pdf) == before
    found = {"T", "WC_VC", "NC_DC", "P1.VC", "P1.NC", "P2.DC", "closest"}
    err = capsys.readouterr().err
    not_found = [i for i in ITEMS if i not in found]
    assert err.strip() == "Niet gevonden in het verslag (leeg gelaten): " + ", ".join(not_found)
    assert ", ".join(not_found) in draft.read_text()
    sub = read_form(draft)
    assert set(sub.values) == found and sub.problems == ()
    assert np.allclose(sub.values["T"], [[1, 0, 0, 0], [0, 1, 0, -2], [0, 0, 1, -5], [0, 0, 0, 1]])
    assert np.allclose(sub.values["WC_VC"][2], [0, 0.3714, 0.9285, -5.3852])
    assert sub.values["NC_DC"].shape == (3, 3)
    assert np.allclose(sub.values["P1.VC"], [1, 0.5571, -4.0853, 1])
    assert np.allclose(sub.values["P1.NC"], [-0.1276, 0.0682, 0.6478])
    assert np.allclose(sub.values["P2.DC"], [239.28, 216.35])
    assert sub.values["closest"] == "P1"
    assert "R" not in sub.values  # R × T with 2×2 matrices beside each other: not guessed
    out = tmp_path / "out"
    assert main(["grade", str(draft), "--out", str(out), "--no-pdf"]) == 0
    graded = json.loads((out / "12-Kindt.json").read_text())
    verdicts = {i["item"]: i["verdict"] for i in graded["items"]}
    assert all(verdicts[i] == "correct" for i in found), verdicts
    assert main(["form", "--from", str(tex), "--student", "12"]) == 2  # not a PDF


def test_real_entry_point(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(form_yaml(right_values(student(20)), "JHuybrechts"))
    done = subprocess.run([str(VIEWCALC), "grade", str(path), "--format", "json"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    (data,) = json.loads(done.stdout)
    assert data["student"]["nr"] == 20 and data["score"] == data["max"]
    done = subprocess.run([str(VIEWCALC), "grade", str(tmp_path / "nope.yaml")],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "nope.yaml" in done.stderr
