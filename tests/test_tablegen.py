"""`viewcalc table new`: next year's class table, every rule of issue 11 checked on what is
written, reproducible from the seed, verified against real OpenGL (OSMesa) before writing."""
import csv
import io
import subprocess
import sys
from pathlib import Path

import pytest

from viewcalc.cli import main
from viewcalc.newtable import rules
from viewcalc.newtable.generate import Entrant, GenerationError, generate, plane_counts
from viewcalc.newtable.names import read_names
from viewcalc.solution import solve
from viewcalc.table import read_table

VIEWCALC = Path(sys.executable).with_name("viewcalc")
BUNDLED = read_table().students
EQUAL = dict.fromkeys(rules.PLANES, 1)


def made_rows(n=300, seed=5, outside=0.0, shares=EQUAL, allow_ties=False):
    avoid = tuple(rules.row_of_student(s) for s in BUNDLED)
    return generate([Entrant(f"S{i}") for i in range(n)], seed, shares, outside, allow_ties,
                    avoid)


def test_the_assignments_table_lies_in_the_ranges_the_generator_draws_from():
    for s in BUNDLED:
        row = rules.row_of_student(s)
        assert {row.b, row.h} <= set(rules.VIEWPORT_SIZES)
        assert {c for c in row.camera if c} <= set(rules.CAMERA_GRID)
        for value, allowed in zip(row.window, (rules.XWMIN, rules.XWMAX, rules.YWMIN,
                                               rules.YWMAX)):
            assert value in allowed
        assert row.near in rules.NEAR and row.far in rules.FAR


def test_the_rules_name_what_is_wrong_with_the_2018_19_rows():
    found = {s.nr: rules.problems(rules.row_of_student(s),
                                  rules.evaluate(rules.row_of_student(s))) for s in BUNDLED}
    assert "tie" in found[13]  # Lerner: P1 and P2 at exactly the same depth
    assert "pixel_edge" in found[4]  # Colignon: P1's x_DC = 125 exactly
    assert found[1] == [] and found[12] == []


def test_rules_catch_faces_depth_and_conditioning():
    base = rules.row_of_student(BUNDLED[0])  # (5, 3, 0): P1 inside
    e = rules.evaluate(base)
    nc_x = e.nc["P1"][0]
    # move the window's right edge onto P1: NC x = 1 exactly
    left, right = base.window[0], base.window[1]
    on_face = rules.Row(**{**base.__dict__, "window": (left, left + (nc_x + 1) * (right - left) / 2,
                                                       *base.window[2:])})
    assert abs(rules.evaluate(on_face).nc["P1"][0] - 1) < 1e-12
    assert "face" in rules.problems(on_face, rules.evaluate(on_face))
    in_plane = rules.Row(**{**base.__dict__, "camera": (1.0, 1.0, 0.0)})  # P1 beside it, h ≈ 0
    assert "depth" in rules.problems(in_plane, rules.evaluate(in_plane))
    wide = rules.Row(**{**base.__dict__, "near": 4.0, "far": 4.5})
    assert "kappa" in rules.problems(wide, rules.evaluate(wide))
    assert "camera_plane" in rules.problems(rules.Row(**{**base.__dict__, "plane": "yz"}), e)


def test_every_generated_row_keeps_every_rule_and_is_unique():
    made = made_rows(300, outside=0.2)
    bundled = {rules.row_of_student(s).key() for s in BUNDLED}
    bundled_answers = {rules.evaluate(rules.row_of_student(s)).answers_key() for s in BUNDLED}
    keys, answers = set(), set()
    for m in made:
        assert rules.problems(m.row, m.evaluation) == []
        assert m.row.kappa <= rules.MAX_KAPPA
        z1, z2 = m.evaluation.nc["P1"][2], m.evaluation.nc["P2"][2]
        assert abs(z1 - z2) >= rules.DECIDABLE
        keys.add(m.row.key())
        answers.add(m.evaluation.answers_key())
    assert len(keys) == len(answers) == 300
    assert not keys & bundled and not answers & bundled_answers


def test_planes_and_outside_points_get_exactly_their_share():
    made = made_rows(240, outside=0.25, shares={"xy": 6, "xz": 9, "yz": 9})
    assert {p: sum(m.row.plane == p for m in made) for p in rules.PLANES} == {
        "xy": 60, "xz": 90, "yz": 90}
    outside = sum(not m.evaluation.inside(p) for m in made for p in ("P1", "P2"))
    assert outside == 120
    assert plane_counts(25, EQUAL) == {"xy": 9, "xz": 8, "yz": 8}
    assert sum(plane_counts(7, {"xy": 1, "xz": 0, "yz": 2}).values()) == 7


def test_the_engine_agrees_with_the_generators_floats(tmp_path):
    from viewcalc.newtable.command import table_csv

    for m in made_rows(30, seed=11, outside=0.3):
        path = tmp_path / f"{m.nr}.csv"
        path.write_text(table_csv([m]))
        st = read_table(path).students[0]
        sol = solve(st, "opengl", exact=False)
        for p in ("P1", "P2"):
            assert sol.points[p].inside == m.evaluation.inside(p)
            assert abs(float(sol.points[p].dc[0]) - m.evaluation.dc[p][0]) < 1e-9


def test_ties_only_when_asked():
    tied = [m for m in made_rows(600, seed=2, allow_ties=True)
            if abs(m.evaluation.nc["P1"][2] - m.evaluation.nc["P2"][2]) < rules.DECIDABLE]
    assert tied  # with --allow-ties the generator does not avoid them


def test_impossible_requests_are_refused(monkeypatch):
    import viewcalc.newtable.generate as g
    monkeypatch.setattr(g, "MAX_DRAWS", 3)
    with pytest.raises(GenerationError, match="geen geldige rij"):
        generate([Entrant("A")], 1, EQUAL, 1.0)


# ---------------------------------------------------------------- the command
def test_table_new_writes_a_verified_reproducible_table(tmp_path, capsys):
    a, b, c = tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "c.csv"
    assert main(["table", "new", "--count", "24", "--seed", "3", "--out", str(a)]) == 0
    summary = capsys.readouterr().out
    assert "24 studenten (seed 3)" in summary and "xy 8, xz 8, yz 8" in summary
    assert "24/24 rijen in overeenstemming" in summary and "llvmpipe" in summary
    assert main(["table", "new", "--count", "24", "--seed", "3", "--out", str(b)]) == 0
    assert main(["table", "new", "--count", "24", "--seed", "4", "--out", str(c)]) == 0
    assert a.read_bytes() == b.read_bytes() != c.read_bytes()
    header = a.read_text().splitlines()[0]
    assert header == Path(read_table().source).read_text().splitlines()[0]
    table = read_table(a)
    assert [s.nr for s in table.students] == list(range(1, 25))
    capsys.readouterr()
    # the table works with the other commands
    assert main(["verify", "--table", str(a), "--student", "5"]) == 0
    assert main(["form", "--table", str(a), "--student", "Student005"]) == 0
    assert "Student005" in capsys.readouterr().out


def test_table_new_avoids_the_tables_named(tmp_path, capsys):
    first = tmp_path / "first.csv"
    assert main(["table", "new", "--count", "30", "--seed", "1", "--out", str(first)]) == 0
    again = tmp_path / "again.csv"
    assert main(["table", "new", "--count", "30", "--seed", "1", "--avoid", str(first),
                 "--out", str(again)]) == 0
    rows = lambda p: {tuple(r[2:]) for r in list(csv.reader(io.StringIO(p.read_text())))[1:]}  # noqa
    assert len(rows(first)) == len(rows(again)) == 30 and not rows(first) & rows(again)
    assert "first.csv" in capsys.readouterr().out


def test_names_from_a_list_a_class_table_and_a_toledo_export(tmp_path):
    plain = tmp_path / "namen.txt"
    plain.write_text("# klas 2026-27\nAnna Peeters\n\n  Jörg Kindt \n")
    assert [e.naam for e in read_names(plain)] == ["Anna Peeters", "Jörg Kindt"]
    assert [e.naam for e in read_names(read_table().source)] == [s.naam for s in BUNDLED]
    export = tmp_path / "export.xls"
    text = ('"Last Name"\t"First Name"\t"Username"\t"Student ID"\t"Deel 1 |1"\r\n'
            '"Huybrechts"\t"Clara"\t"r1"\t"r1"\t""\r\n"Huybrechts"\t"Jan"\t"r2"\t"r2"\t""\r\n'
            '"Peeters"\t"An"\t"r3"\t"r3"\t""\r\n"Peeters"\t"Ann"\t"r4"\t"r4"\t""\r\n'
            '"Kindt"\t"Jörg"\t"r5"\t"r5"\t""\r\n'
            '"Docent"\t"Preview"\t"u0012345_previewuser"\t""\t""\r\n')
    export.write_bytes(b"\xff\xfe" + text.encode("utf-16-le"))
    got = read_names(export)
    assert [e.naam for e in got] == ["CHuybrechts", "JHuybrechts", "An Peeters",
                                     "Ann Peeters", "Kindt"]
    assert [e.student_id for e in got] == ["r1", "r2", "r3", "r4", "r5"]


def test_table_new_from_a_toledo_export_carries_ids_for_the_gradebook(tmp_path, capsys):
    export = tmp_path / "export.csv"
    export.write_bytes('\ufeff"Last Name","First Name","Username","Student ID","Deel 1 |7"\n'
                       '"Lefèvre","Zoë","r0800001","r0800001",""\n'
                       '"Kindt","Jörg","r0800002","r0800002",""\n'.encode("utf-8"))
    out = tmp_path / "nieuw.csv"
    assert main(["table", "new", "--names", str(export), "--seed", "9", "--out", str(out)]) == 0
    students = read_table(out).students
    assert [(s.naam, s.student_id, s.username) for s in students] == [
        ("Lefèvre", "r0800001", "r0800001"), ("Kindt", "r0800002", "r0800002")]
    # a year later: the grades go back into the same export, found by student ID
    import yaml

    from grading_support import right_values
    from viewcalc.grading.submission import to_form
    sub = tmp_path / "1.yaml"
    sub.write_text(yaml.safe_dump(to_form(right_values(students[0]), 1)))
    upload = tmp_path / "upload.csv"
    assert main(["grade", str(sub), "--table", str(out), "--gradebook", str(export),
                 "--column", "Deel 1", "--gradebook-out", str(upload)]) == 0
    assert upload.read_bytes() == export.read_bytes().replace(
        '"r0800001","r0800001",""'.encode(), '"r0800001","r0800001","25"'.encode())


@pytest.mark.parametrize("args, message", [
    (["--count", "0"], "--count 0"),
    (["--count", "5", "--planes", "1:x:1"], "--planes"),
    (["--count", "5", "--planes", "0:0:0"], "--planes"),
    (["--count", "5", "--outside", "1.5"], "--outside"),
    (["--names", "MISSING"], "kan het bestand niet lezen"),
    (["--names", "EMPTY"], "geen namen"),
    (["--names", "OUT"], "invoerbestand"),
    (["--count", "5", "--avoid", "BADTABLE"], "rij 2"),
])
def test_bad_options_exit_2_and_write_nothing(tmp_path, capsys, args, message):
    out = tmp_path / "out.csv"
    (tmp_path / "empty.txt").write_text("\n# nothing\n")
    (tmp_path / "bad.csv").write_text("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n"
                                      "1,A,500,500,0,0,0,-1,1,-1,1,1,10\n")
    swap = {"MISSING": str(tmp_path / "missing.txt"), "EMPTY": str(tmp_path / "empty.txt"),
            "OUT": str(out), "BADTABLE": str(tmp_path / "bad.csv")}
    if "OUT" in args:
        out.write_text("Anna\n")
    before = out.read_bytes() if out.exists() else None
    code = main(["table", "new", *[swap.get(a, a) for a in args], "--out", str(out)])
    assert code == 2 and message in capsys.readouterr().err
    assert (out.read_bytes() if out.exists() else None) == before


def test_no_opengl_exits_3_and_writes_nothing(tmp_path, broken_osmesa_env):
    out = tmp_path / "t.csv"
    done = subprocess.run([str(VIEWCALC), "table", "new", "--count", "3", "--seed", "1",
                           "--out", str(out)], capture_output=True, text=True,
                          env=broken_osmesa_env)
    assert done.returncode == 3 and "libosmesa6" in done.stderr, done.stderr
    assert not out.exists()


def _doubted(verification):
    """``verification`` with one failed check more: OpenGL "disagrees"."""
    from dataclasses import replace
    return replace(verification, checks=verification.checks + (
        replace(verification.checks[0], ok=False),))


def test_a_row_opengl_disagrees_with_is_drawn_again(tmp_path, monkeypatch, capsys):
    import viewcalc.referee as referee
    real, calls = referee.verify_students, []

    def doubting(students, **kw):  # GL "disagrees" with row 2 of the first table
        found = real(students, **kw)
        calls.append([rules.row_of_student(s) for s in students])
        if len(calls) == 1:
            found[2] = _doubted(found[2])
        return found

    monkeypatch.setattr(referee, "verify_students", doubting)
    out = tmp_path / "t.csv"
    assert main(["table", "new", "--count", "4", "--seed", "1", "--out", str(out)]) == 0
    assert len(calls) == 2 and calls[0][1].key() not in {r.key() for r in calls[1]}
    assert [rules.row_of_student(s).key() for s in read_table(out).students] == [
        r.key() for r in calls[1]]
    capsys.readouterr()
    monkeypatch.setattr(referee, "verify_students", lambda students, **kw: {
        nr: _doubted(v) for nr, v in real(students, **kw).items()})
    never = tmp_path / "never.csv"
    assert main(["table", "new", "--count", "4", "--seed", "1", "--out", str(never)]) == 1
    assert "OpenGL is het niet eens met rij 1, 2, 3, 4" in capsys.readouterr().err
    assert not never.exists()
