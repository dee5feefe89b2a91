"""The class table: the bundled one, spreadsheet exports, and every kind of bad input."""
import pytest
import sympy as sp

from viewcalc.table import TableError, parse_table, read_table, select_students

HEADER = "nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far"
GOOD = "1,Beuselinck,500,500,5.0,3.0,0.0,-2.0,3.0,-1.5,2.5,2.0,15.0"


def test_bundled_table_is_the_assignment():
    table = read_table()
    assert len(table.students) == 24
    first, last = table.students[0], table.students[-1]
    assert (first.nr, first.naam, first.b, first.h) == (1, "Beuselinck", 500, 500)
    assert first.camera == (5, 3, 0) and first.plane == "xy"
    assert (last.naam, last.camera, last.plane) == ("Wuyts", (3, 0, 5), "xz")
    assert first.ywmin == sp.Rational(-3, 2)
    planes = {s.plane for s in table.students}
    assert planes == {"xy", "yz", "xz"}
    assert {s.nr: s.p2 for s in table.students}[12] == (2, -1, 1, 1)  # Kindt, yz
    assert {s.nr: s.p2 for s in table.students}[4] == (2, 2, -1, 1)   # Colignon, xz


def test_belgian_spreadsheet_export(tmp_path):
    text = ("\ufeffnr;naam;b;h;x;y;z;xwmin;xwmax;ywmin;ywmax;near;far\r\n"
            "7;Dé Smedt-D'Hondt;300;500;0,0;3,0;5,0;-1,0;3,0;-1,5;2,5;2,0;13,0\r\n")
    path = tmp_path / "klas.csv"
    path.write_bytes(text.encode("utf-8"))
    st = read_table(path).students[0]
    assert st.naam == "Dé Smedt-D'Hondt"
    assert st.camera == (0, 3, 5) and st.plane == "yz" and st.ywmin == sp.Rational(-3, 2)


def test_windows_1252_export(tmp_path):
    path = tmp_path / "klas.csv"
    path.write_bytes(f"{HEADER}\n1,Müller,500,500,5,3,0,-2,3,-1.5,2.5,2,15\n".encode("cp1252"))
    assert read_table(path).students[0].naam == "Müller"


def test_points_can_be_overridden_per_row():
    table = parse_table(f"{HEADER},p1,p2\n{GOOD},0;1;2,3;4;5;1\n")
    st = table.students[0]
    assert st.p1 == (0, 1, 2, 1) and st.p2 == (3, 4, 5, 1)
    table = parse_table(f"{HEADER},p1,p2\n{GOOD},,\n")
    assert table.students[0].p2 == (2, 1, -1, 1)


def test_select_students_by_name_or_number():
    table = read_table()
    assert [s.nr for s in select_students(table, ["kindt", "3", "12"])] == [12, 3]
    with pytest.raises(TableError, match="onbekende student.*Nobody"):
        select_students(table, ["Nobody"])


def row_with(**changes):
    values = dict(zip(HEADER.split(","), GOOD.split(",")))
    values.update(changes)
    return ",".join(values.values())


BAD = [
    ("missing column",
     "nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near\n1,A,1,1,1,1,0,-1,1,-1,1,1\n",
     1, None, "ontbrekende kolom.*far"),
    ("misspelt column", HEADER.replace("near", "naer") + "\n" + GOOD + "\n", 1, None,
     "ontbrekende kolom.*near.*onbekend.*naer"),
    ("not a number", f"{HEADER}\n{row_with(y='drie')}\n", 2, "y", "'drie' is geen getal"),
    ("origin", f"{HEADER}\n{row_with(x='0', y='0', z='0')}\n", 2, "x,y,z", "oorsprong"),
    ("axis", f"{HEADER}\n{row_with(x='0', y='3', z='0')}\n", 2, "x,y,z", "op een as"),
    ("general point", f"{HEADER}\n{row_with(z='1')}\n", 2, "x,y,z", "geen enkel coördinaatvlak"),
    ("near zero", f"{HEADER}\n{row_with(near='0')}\n", 2, "near", "near = 0 moet > 0"),
    ("near negative", f"{HEADER}\n{row_with(near='-1')}\n", 2, "near", "moet > 0"),
    ("far not beyond near", f"{HEADER}\n{row_with(far='2.0')}\n", 2, "far", "groter zijn dan near"),
    ("xwmin >= xwmax", f"{HEADER}\n{row_with(xwmin='3')}\n", 2, "xwmin", "kleiner zijn dan xwmax"),
    ("ywmin >= ywmax", f"{HEADER}\n{row_with(ywmax='-2')}\n", 2, "ywmin", "kleiner zijn dan ywmax"),
    ("b not integer", f"{HEADER}\n{row_with(b='500.5')}\n", 2, "b", "positief geheel getal"),
    ("h zero", f"{HEADER}\n{row_with(h='0')}\n", 2, "h", "positief geheel getal"),
    ("b too large", f"{HEADER}\n{row_with(b='20000')}\n", 2, "b", "grootste viewport"),
    ("duplicate nr", f"{HEADER}\n{GOOD}\n{GOOD}\n", 3, "nr", "twee keer.*rij 2"),
    ("empty", "", None, None, "leeg"),
    ("header only", HEADER + "\n", None, None, "geen studenten"),
    ("malformed p2", f"{HEADER},p2\n{GOOD},1;2\n", 2, "p2", "geen punt"),
    ("p1 not a number", f"{HEADER},p1\n{GOOD},1;a;2\n", 2, "p1", "geen getal"),
    ("p1 not homogeneous", f"{HEADER},p1\n{GOOD},1;1;1;2\n", 2, "p1", "homogene"),
    ("short row", f"{HEADER}\n1,A,500\n", 2, None, "aantal velden"),
    ("infinite", f"{HEADER}\n{row_with(far='inf')}\n", 2, "far", "geen getal"),
]


@pytest.mark.parametrize("case,text,row,column,message", BAD, ids=[b[0] for b in BAD])
def test_bad_tables_name_file_row_and_column(case, text, row, column, message):
    with pytest.raises(TableError) as err:
        parse_table(text, "klas.csv")
    e = err.value
    assert (e.source, e.row, e.column) == ("klas.csv", row, column)
    assert str(e).startswith("klas.csv")
    if row:
        assert f"rij {row}" in str(e)
    if column:
        assert f"kolom '{column}'" in str(e)
    import re
    assert re.search(message, str(e)), str(e)


def test_missing_file_is_a_table_error(tmp_path):
    with pytest.raises(TableError, match="kan het bestand niet lezen"):
        read_table(tmp_path / "nope.csv")
