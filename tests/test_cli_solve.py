"""`viewcalc solve`: the text solution, the JSON contract, and bad input."""
import json
import math
import subprocess
import sys

import pytest

from viewcalc.cli import main

CONTRACT_MATRICES = {"T", "R", "WC_VC", "VC_PC", "PC_NC", "VC_NC", "NC_DC"}
CONTRACT_SPACES = {"WC", "VC", "PC_h", "PC", "NC", "DC", "inside"}


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_text_solution_in_dutch_and_english(capsys):
    code, out, _ = run(capsys, "solve", "--student", "Beuselinck")
    assert code == 0
    assert "Student 1 — Beuselinck" in out and "Viewtransformatie" in out
    assert "5√34/34" in out and "-17/13" in out
    assert "P2 ligt het dichtst bij de camera" in out
    code, out, _ = run(capsys, "solve", "--student", "1", "--lang", "en")
    assert "P2 is closest to the camera" in out and "View transformation" in out


def test_json_contract_for_every_student_and_convention(capsys):
    for conv in ("opengl", "cursus", "kijkrichting"):
        code, out, _ = run(capsys, "solve", "--all", "--format", "json", "--convention", conv)
        assert code == 0
        data = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-finite {c}"))
        assert len(data) == 24
        for obj in data:
            assert {"nr", "naam", "convention", "plane", "camera", "matrices", "points",
                    "closest"} <= obj.keys()
            assert obj["convention"] == conv and obj["closest"] in ("P1", "P2", "equal")
            assert CONTRACT_MATRICES <= obj["matrices"].keys()
            for m in obj["matrices"].values():
                assert len(m) == 4 and all(len(r) == 4 for r in m)
                assert all(isinstance(v, float) and math.isfinite(v) for r in m for v in r)
            for p in ("P1", "P2"):
                point = obj["points"][p]
                assert CONTRACT_SPACES <= point.keys()
                for space in ("WC", "VC", "PC_h", "PC", "NC", "DC"):
                    assert len(point[space]) == 4
                assert point["PC"][3] == point["NC"][3] == point["DC"][3] == 1.0
    first = json.loads(run(capsys, "solve", "--student", "1", "--format", "json")[1])[0]
    assert first["camera"] == [5.0, 3.0, 0.0] and first["plane"] == "xy"
    assert first["points"]["P2"]["DC"][1] == pytest.approx(7375 / 42, rel=1e-15)


def test_json_null_without_projection(tmp_path, capsys):
    table = tmp_path / "t.csv"
    table.write_text("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far,p1\n"
                     "1,X,100,100,3,0,4,-1,1,-1,1,1,10,7;0;1\n")
    code, out, _ = run(capsys, "solve", "--table", str(table), "--format", "json")
    p1 = json.loads(out)[0]["points"]["P1"]
    assert code == 0 and p1["PC"] is None and p1["NC"] is None and p1["DC"] is None
    assert p1["inside"] is False
    code, out, _ = run(capsys, "solve", "--table", str(table))
    assert "geen projectie" in out


@pytest.mark.parametrize("argv,message", [
    (["--table", "/nonexistent/klas.csv"], "/nonexistent/klas.csv: kan het bestand niet lezen"),
    (["--student", "Nobody"], "onbekende student (unknown student) 'Nobody'"),
])
def test_bad_input_exits_2_and_writes_nothing(capsys, argv, message):
    code, out, err = run(capsys, "solve", *argv)
    assert code == 2 and out == "" and message in err


def test_bad_row_exits_2_naming_file_row_column(tmp_path, capsys):
    table = tmp_path / "klas.csv"
    table.write_text("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n"
                     "1,A,500,500,5,3,0,-2,3,-1.5,2.5,2,15\n"
                     "2,B,500,500,5,3,0,-2,3,-1.5,2.5,2,1\n")
    code, out, err = run(capsys, "solve", "--table", str(table), "--format", "json")
    assert code == 2 and out == ""
    assert f"{table}, rij 3, kolom 'far'" in err


def test_python_dash_m_entry_point():
    proc = subprocess.run([sys.executable, "-m", "viewcalc", "solve", "--student", "12",
                           "--convention", "cursus"], capture_output=True, text=True)
    assert proc.returncode == 0
    assert "1.716" in proc.stdout and "buiten het zichtvolume" in proc.stdout
    # the process leaves without the interpreter's teardown: its output and code still arrive
    proc = subprocess.run([sys.executable, "-m", "viewcalc", "solve", "--student", "Niemand"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "Niemand" in proc.stderr


def test_the_parser_offers_the_registered_conventions_without_loading_the_engine(loaded_after):
    """`viewcalc sheets` starts its GL worker right after parsing, so building the parser and
    importing the worker's handle load neither numpy nor sympy; the parser still offers
    exactly the conventions that viewcalc.conventions registers."""
    from viewcalc import i18n
    from viewcalc.conventions import CONVENTIONS

    assert sorted(i18n.CONVENTION_NAMES) == sorted(CONVENTIONS)
    code = ("from viewcalc import cli\n"
            "cli.build_parser()\n"
            "from viewcalc.sheets.pictures import PictureWorker\n")
    assert loaded_after(code, ("numpy", "sympy")) == set()
