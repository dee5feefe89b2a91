"""Random valid tables (hypothesis, tests/strategies.py) agree with real OpenGL.

Each example is a whole table checked by one worker process on one context, so a
few examples cover many students.
"""
import dataclasses

from hypothesis import given, settings
from hypothesis import strategies as st

from strategies import any_sign_students, students
from viewcalc.referee import verify_students

SETTINGS = settings(max_examples=6, deadline=None)


def numbered(table):
    return [dataclasses.replace(s, nr=i + 1) for i, s in enumerate(table)]


def assert_all_agree(table):
    verifications = verify_students(table)
    assert sorted(verifications) == [s.nr for s in table]
    for s in table:
        v = verifications[s.nr]
        assert v.ok, (s, [c for c in v.checks if not c.ok])
        assert all(c.max_dev <= c.tolerance for c in v.checks)
    return verifications


@SETTINGS
@given(st.lists(students, min_size=1, max_size=40).map(numbered))
def test_random_tables_agree_with_opengl(table):
    verifications = assert_all_agree(table)
    for s in table:  # positive coordinates: every cursus relation is claimed, and holds
        assert "cursus" in {c.name for c in verifications[s.nr].checks}


@SETTINGS
@given(st.lists(any_sign_students, min_size=1, max_size=40).map(numbered))
def test_random_tables_with_negative_coordinates_agree_with_opengl(table):
    verifications = assert_all_agree(table)
    for s in table:
        v = verifications[s.nr]
        cursus = next(d for d in v.departures if d.convention == "cursus")
        claimed = "cursus" in {c.name for c in v.checks}
        assert claimed != ("cursus_quadrant" in [n.code for n in cursus.notes])
