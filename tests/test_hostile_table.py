"""Hostile and careless tables: every one refused with the file, row and column, exit 2,
nothing written, fast — through the real CLI (``solve``, ``sheets``, ``form``)."""
import os
import time

import pytest

from viewcalc.cli import main
from viewcalc.table import (MAX_NR, MAX_NUMBER_CHARS, MAX_VIEWPORT, TableError, parse_table,
                            read_table)

HEADER = "nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far"
GOOD = ["1", "Beuselinck", "500", "500", "5.0", "3.0", "0.0", "-2.0", "3.0", "-1.5", "2.5",
        "2.0", "15.0"]
COLUMN_NAMES = HEADER.split(",")


def row_with(column: str, value: str, **more) -> str:
    cells = list(GOOD)
    for name, text in {column: value, **more}.items():
        cells[COLUMN_NAMES.index(name)] = text
    return ",".join(cells)


def refused(capsys, tmp_path, text: str | bytes, *, column: str | None, row: int | None = 2,
            command=("solve",)) -> str:
    path = tmp_path / "t.csv"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    out = tmp_path / "out"
    argv = [*command, "--table", str(path)]
    if command[0] in ("sheets", "form"):
        argv += ["--out", str(out)]
    start = time.process_time()
    assert main(argv) == 2
    assert time.process_time() - start < 5
    captured = capsys.readouterr()
    err = captured.err
    assert captured.out == "" and not out.exists()
    assert str(path) in err and "Traceback" not in err
    if row is not None:
        assert f"rij {row}" in err, err
    if column is not None:
        assert f"kolom '{column}'" in err, err
    return err


BAD_NUMBERS = {
    "x": ["1e308", "1e-400", "1/0", "0/0", "1_0", "1e99999999", "nan", "inf", "-inf", "0x10",
          "1" * (MAX_NUMBER_CHARS + 1), "١٢", "1e-7", "1e7"],
    "nr": ["1e5000", "1e300", str(MAX_NR + 1), "²", "0"],
    "b": ["1e5000", "99999999999999999999", str(MAX_VIEWPORT + 1), "16384", "1.5", "-3"],
}


@pytest.mark.parametrize("column,value", [(c, v) for c, vs in BAD_NUMBERS.items() for v in vs])
def test_bad_numbers_are_refused_naming_row_and_column(capsys, tmp_path, column, value):
    refused(capsys, tmp_path, f"{HEADER}\n{row_with(column, value)}\n", column=column)


def test_huge_exponent_is_refused_before_sympy_sees_it():
    start = time.process_time()
    for text in ("1e99999999", "1e-99999999", "9" * 10 ** 5):
        with pytest.raises(TableError):
            parse_table(f"{HEADER}\n{row_with('x', text)}\n", "t.csv")
    assert time.process_time() - start < 1


def test_fractions_and_decimal_commas_still_read():
    text = f"{HEADER.replace(',', ';')}\n" + ";".join(row_with("x", "5/2").split(",")) \
        .replace("3.0", "3,0") + "\n"
    st = parse_table(text, "t.csv").students[0]
    assert st.camera[0] == parse_table(f"{HEADER}\n{row_with('x', '2.5')}\n").students[0].camera[0]
    assert st.xwmax == 3


def test_cr_only_line_ends_read_like_any_other(tmp_path):
    text = f"{HEADER}\r{','.join(GOOD)}\r2,Bleyaert,500,400,4.0,3.0,0.0,-2,3,-1.5,3.5,2.5,14\r"
    path = tmp_path / "mac.csv"
    path.write_bytes(text.encode())
    table = read_table(path)
    assert [s.naam for s in table.students] == ["Beuselinck", "Bleyaert"]
    assert [s.row for s in table.students] == [2, 3]


def test_a_200_kB_field_is_refused(capsys, tmp_path):
    err = refused(capsys, tmp_path, f"{HEADER}\n{row_with('naam', 'A' * 200_000)}\n",
                  column=None)  # the csv module stops before the column is known
    assert len(err) < 1000  # the field is not echoed in full
    err = refused(capsys, tmp_path, f"{HEADER}\n{row_with('naam', 'A' * 100_000)}\n",
                  column="naam")
    assert len(err) < 1000


def test_duplicate_column_is_refused(capsys, tmp_path):
    refused(capsys, tmp_path, f"{HEADER},x\n{','.join(GOOD)},7\n", column="x", row=1)


def test_dev_zero_as_table_is_a_bounded_read(capsys, tmp_path):
    start = time.monotonic()
    assert main(["solve", "--table", "/dev/zero"]) == 2
    assert time.monotonic() - start < 5
    err = capsys.readouterr().err
    assert "/dev/zero" in err and "Traceback" not in err


def test_student_selector_superscript_two_is_unknown_not_a_traceback(capsys):
    assert main(["solve", "--student", "²"]) == 2
    assert "onbekende student" in capsys.readouterr().err


def test_largest_viewport_still_typesets(tmp_path):
    """The bound is what the sheets can typeset: b × h at the bound in both directions."""
    from viewcalc.sheets import build

    text = f"{HEADER}\n{row_with('b', str(MAX_VIEWPORT), h='1')}\n"
    students = parse_table(text, "t.csv").students
    assert (students[0].b, students[0].h) == (MAX_VIEWPORT, 1)
    result = build.build(students, tmp_path, key=False)
    assert result.ok, result.failures
    assert os.path.getsize(tmp_path / "01-Beuselinck.pdf") > 1000


def test_bad_table_writes_nothing_for_sheets_and_form(capsys, tmp_path):
    bad = f"{HEADER}\n{row_with('x', '1e308')}\n"
    refused(capsys, tmp_path, bad, column="x", command=("sheets",))
    refused(capsys, tmp_path, bad, column="x", command=("form", "--all"))
