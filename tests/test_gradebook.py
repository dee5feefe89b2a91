"""Toledo's gradebook (Blackboard Learn Ultra): the export read, one column filled, every other
byte kept (checked by comparing bytes), students matched by ID, username or name, never guessed."""
import pytest
import yaml

from grading_support import right_values, student
from viewcalc import gradebook as gb
from viewcalc.cli import main
from viewcalc.grading.submission import to_form

ITEM = "Deel 1 [Total Pts: 25 Score] |1234567"
HEADER = ["Last Name", "First Name", "Username", "Student ID", "Last Access", "Availability",
          ITEM, "Deel 2 [Total Pts: 15 Score] |1234568"]
PEOPLE = [  # last, first, username, id, the Deel 2 cell
    ("Beuselinck", "Anna", "r0700001", "r0700001", "12"),
    ("Kindt", "Jörg", "r0700012", "r0700012", ""),
    ("Huybrechts", "Clara", "r0700019", "r0700019", "7,5"),
    ("Huybrechts", "Jan", "r0700020", "r0700020", ""),
    ('De "Smedt"', "Élise", "r0700007", "r0700007", "14"),
]


def export_text(scores: dict, delimiter: str = ",", newline: str = "\r\n") -> str:
    """An export as Blackboard writes it (every field quoted); ``scores``: username → Deel 1."""
    def q(value):
        return '"' + value.replace('"', '""') + '"'
    lines = [delimiter.join(q(h) for h in HEADER)]
    for last, first, user, sid, deel2 in PEOPLE:
        lines.append(delimiter.join(q(v) for v in (last, first, user, sid,
                                                   "2026-12-01 10:11:12", "Available",
                                                   scores.get(user, ""), deel2)))
    return newline.join(lines) + newline


SHAPES = {  # name → (encode, delimiter, newline)
    "csv-utf8-bom": (lambda t: b"\xef\xbb\xbf" + t.encode("utf-8"), ",", "\r\n"),
    "csv-utf8": (lambda t: t.encode("utf-8"), ",", "\n"),
    "xls-utf16": (lambda t: b"\xff\xfe" + t.encode("utf-16-le"), "\t", "\r\n"),
    "excel-cp1252": (lambda t: t.encode("cp1252"), ";", "\r\n"),
}


@pytest.mark.parametrize("shape", SHAPES)
def test_filled_changes_the_column_cells_only_byte_for_byte(shape):
    encode, delimiter, newline = SHAPES[shape]
    raw = encode(export_text({}, delimiter, newline))
    export = gb.parse_export(raw, "export")
    assert export.delimiter == delimiter
    assert gb.filled(export, gb.find_column(export, "Deel 1"), {}) == raw  # nothing: same bytes
    rows = {p.username: p.row for p in gb.people(export)}
    out = gb.filled(export, gb.find_column(export, "deel 1"),
                    {rows["r0700001"]: "25", rows["r0700007"]: "18.5"})
    assert out == encode(export_text({"r0700001": "25", "r0700007": "18.5"}, delimiter, newline))
    assert out != raw


def test_unquoted_cells_stay_unquoted_and_a_last_empty_field_is_kept():
    raw = b"Last Name,First Name,Username,Deel 1 [Total Pts: 25 Score] |9,Notes\n" \
          b"Kindt,J,r1,,\nBeuselinck,A,r2,3,x\n"
    export = gb.parse_export(raw, "e.csv")
    col = gb.find_column(export, "|9".strip("|"))
    assert gb.filled(export, col, {1: "24"}) == raw.replace(b"Kindt,J,r1,,", b"Kindt,J,r1,24,")


def test_columns_found_by_title_header_or_id_and_bad_names_listed():
    export = gb.parse_export(export_text({}).encode(), "e.csv")
    assert gb.find_column(export, ITEM) == gb.find_column(export, "1234567") == 6
    with pytest.raises(gb.GradebookError, match="Deel 3.*Deel 1 \\[Total Pts: 25"):
        gb.find_column(export, "Deel 3")
    with pytest.raises(gb.GradebookError, match="Last Name"):
        gb.find_column(export, "Last Name")  # a fixed column is never a grade column


@pytest.mark.parametrize("raw, message", [
    (b"", "leeg"), (b"naam,score\nA,1\n", "Toledo"),
    (b'"Last Name","First Name"\n"A","B\n', "aanhalingsteken"),
    (b'"Last Name","First Name"\n"A","B","C"\n', "rij 2"),
    (b"\xff\xfe\x00\xd8", "codering"),
])
def test_bad_exports_are_named(raw, message):
    with pytest.raises(gb.GradebookError, match=message):
        gb.parse_export(raw, "bad.csv")


class St:  # a class-table student as far as matching looks at it
    def __init__(self, nr, naam, student_id="", username=""):
        self.nr, self.naam, self.student_id, self.username = nr, naam, student_id, username


def test_matching_by_name_ignores_accents_and_case_and_never_guesses():
    export = gb.parse_export(export_text({}).encode(), "e.csv")
    rows = {p.username: p.row for p in gb.people(export)}
    found = gb.match([(St(1, "beuselinck"), "25"), (St(12, "KINDT"), "20"),
                      (St(19, "CHuybrechts"), "19"), (St(7, "De Smedt"), "18"),
                      (St(20, "Huybrechts"), "17"), (St(30, "Nobody"), "3")], export)
    assert found.placed == {rows["r0700001"]: (found.placed[rows["r0700001"]][0], "25"),
                            rows["r0700012"]: (found.placed[rows["r0700012"]][0], "20"),
                            rows["r0700019"]: (found.placed[rows["r0700019"]][0], "19"),
                            rows["r0700007"]: (found.placed[rows["r0700007"]][0], "18")}
    assert [s.nr for s in found.unmatched] == [30]
    assert [(s.nr, sorted(p.first for p in c)) for s, c in found.ambiguous] == [
        (20, ["Clara", "Jan"])]


def test_matching_by_student_id_or_username_wins_over_the_name():
    export = gb.parse_export(export_text({}).encode(), "e.csv")
    rows = {p.username: p.row for p in gb.people(export)}
    found = gb.match([(St(1, "Kindt", student_id="r0700001"), "25"),
                      (St(2, "Huybrechts", username="r0700020"), "10"),
                      (St(3, "Beuselinck", student_id="r9999999"), "1")], export)
    assert {r: v for r, (_, v) in found.placed.items()} == {rows["r0700001"]: "25",
                                                             rows["r0700020"]: "10"}
    assert [s.nr for s in found.unmatched] == [3]  # a wrong ID is not rescued by the name


def test_two_students_on_one_row_or_two_grades_for_one_student_are_ambiguous():
    export = gb.parse_export(export_text({}).encode(), "e.csv")
    found = gb.match([(St(1, "Beuselinck"), "25"), (St(2, "Anna Beuselinck"), "20"),
                      (St(12, "Kindt"), "5"), (St(12, "Kindt"), "6")], export)
    assert not found.placed and not found.unmatched
    assert sorted(s.nr for s, _ in found.ambiguous) == [1, 2, 12]


# ---------------------------------------------------------------- through `viewcalc grade`
def _submissions(tmp_path):
    paths = []
    for nr in (1, 12, 19):
        path = tmp_path / f"{nr}.yaml"
        path.write_text(yaml.safe_dump(to_form(right_values(student(nr)), nr)))
        paths.append(str(path))
    return paths


@pytest.mark.parametrize("shape", ["csv-utf8-bom", "xls-utf16"])
def test_grade_fills_the_gradebook_and_lists_who_is_missing(tmp_path, capsys, shape):
    encode, delimiter, newline = SHAPES[shape]
    export = tmp_path / ("export.xls" if "xls" in shape else "export.csv")
    raw = encode(export_text({}, delimiter, newline))
    export.write_bytes(raw)
    upload = tmp_path / "upload.csv"
    code = main(["grade", *_submissions(tmp_path), "--gradebook", str(export),
                 "--column", "Deel 1", "--gradebook-out", str(upload)])
    err = capsys.readouterr().err
    assert code == 0, err
    assert export.read_bytes() == raw  # the export is only read
    assert upload.read_bytes() == encode(export_text(
        {"r0700001": "25", "r0700012": "25", "r0700019": "25"}, delimiter, newline))
    assert "3 score(s)" in err


def test_grade_gradebook_unmatched_student_is_listed_and_exit_1(tmp_path, capsys):
    export = tmp_path / "export.csv"
    export.write_bytes(export_text({}).encode())
    subs = _submissions(tmp_path)
    path = tmp_path / "5.yaml"
    path.write_text(yaml.safe_dump(to_form(right_values(student(5)), 5)))
    upload = tmp_path / "upload.csv"
    code = main(["grade", *subs, str(path), "--gradebook", str(export), "--column", "Deel 1",
                 "--gradebook-out", str(upload), "--lang", "en"])
    err = capsys.readouterr().err
    assert code == 1 and "not found in the gradebook (left out): 5 DeBels" in err
    assert upload.exists()


@pytest.mark.parametrize("extra, message", [
    (["--column", "Deel 9"], "geen kolom 'Deel 9'"),
    (["--column", "Deel 1", "--gradebook-out", "SAME"], "nooit"),
    (["--column", "Deel 1"], "horen samen"),
])
def test_grade_gradebook_bad_options_exit_2_before_grading(tmp_path, capsys, extra, message):
    export = tmp_path / "export.csv"
    export.write_bytes(export_text({}).encode())
    extra = [str(export) if e == "SAME" else e for e in extra]
    if "--gradebook-out" not in extra and "horen" not in message:
        extra += ["--gradebook-out", str(tmp_path / "upload.csv")]
    out = tmp_path / "out"
    code = main(["grade", *_submissions(tmp_path), "--out", str(out), "--no-pdf",
                 "--gradebook", str(export), *extra])
    assert code == 2 and message in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "upload.csv").exists()
    assert export.read_bytes() == export_text({}).encode()
