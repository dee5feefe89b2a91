"""Number formatting: table-driven."""
import math

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from strategies import any_sign_students
from viewcalc import exact

r34 = sp.sqrt(34)
CASES = [
    # value, text, text_with_decimal, latex
    (sp.Integer(2), "2", "2", "2"),
    (sp.Rational(-17, 13), "-17/13", "-17/13 = -1.308", r"- \frac{17}{13}"),
    (sp.Rational(1, 2), "1/2", "1/2 = 0.5", r"\frac{1}{2}"),
    (5 * r34 / 34, "5√34/34", "5√34/34 ≈ 0.8575", r"\frac{5 \sqrt{34}}{34}"),
    (-r34, "-√34", "-√34 ≈ -5.831", r"- \sqrt{34}"),
    (200 * r34 / 21 + 200, "255.5", "255.5", "255.5"),
    (sp.Rational(-1, 5) - 2 * r34 / 65, "-0.3794", "-0.3794", "-0.3794"),
    (255.4737, "255.5", "255.5", "255.5"),
    (0.5, "0.5", "0.5", "0.5"),
]


@pytest.mark.parametrize("value,text,with_decimal,latex", CASES)
def test_formats(value, text, with_decimal, latex):
    assert exact.text(value) == text
    assert exact.text_with_decimal(value) == with_decimal
    assert exact.latex(value) == latex


@pytest.mark.parametrize("value,digits,expected", [
    (255.4737, 4, "255.5"), (-0.0001234, 4, "-0.0001234"), (2.0, 4, "2"), (123456.0, 4, "123456"),
    (0.99996, 4, "1"), (-0.00004, 1, "-0.00004"), (1 / 3, 2, "0.33"),
    (-1e-20, 4, "-0.00000000000000000001"),
    (0.0, 4, "0"), (-0.0, 4, "0"),
])
def test_decimal(value, digits, expected):
    assert exact.decimal(value, digits) == expected


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan, sp.zoo, sp.oo])
def test_non_finite_values_are_refused(bad):
    with pytest.raises(ValueError):
        exact.to_float(bad)
    with pytest.raises((ValueError, TypeError)):
        exact.decimal(bad)


def _solution_values(sol):
    for m in sol.matrices.values():
        yield from m.flat
    for p in sol.points.values():
        for space in (p.vc, p.pc_h, p.pc, p.nc, p.dc):
            if space is not None:
                yield from space


@settings(max_examples=40, deadline=None)
@given(any_sign_students, st.sampled_from(["opengl", "cursus", "kijkrichting"]))
def test_length_at_least_bounds_what_sympy_prints(student, convention):
    """is_short skips the printer when the digits alone are too long: that needs a true
    lower bound of the printed length for every value a solution holds."""
    from sympy.printing.str import sstr

    from viewcalc.solution import solve

    for value in _solution_values(solve(student, convention, exact=True)):
        if exact.is_exact(value):
            assert exact.length_at_least(value) <= len(sstr(value, order="none")), value


@pytest.mark.parametrize("value", [
    sp.Integer(-1), sp.Rational(1, 2), -r34, r34 / 2, -5 * r34 / 34, 3 * sp.sqrt(6),
    sp.Rational(17, 13) - 30 * r34 / 169, 1 / sp.sqrt(2 + sp.sqrt(3)),
    sp.Integer(7) ** sp.Rational(1, 3),
    sp.sqrt(2) * sp.sqrt(5) / 7 - sp.Rational(1, 3)])
def test_length_at_least_table(value):
    from sympy.printing.str import sstr

    assert exact.length_at_least(value) <= len(sstr(value, order="none"))
