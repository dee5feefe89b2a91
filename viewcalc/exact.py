"""Exact numbers as people write them: short exact forms, else 4 significant digits.

``5*sqrt(34)/34`` is short enough to show exactly (``5√34/34`` in a terminal,
``\\frac{5 \\sqrt{34}}{34}`` in LaTeX); ``200*sqrt(34)/21 + 200`` is not, and
becomes ``255.5``.  Pure functions of one value; table-driven tests pin them.  A table's
number (a ``fractions.Fraction``, :mod:`viewcalc.table`) is exact like sympy's rational of it.
sympy is imported by the functions that print exact forms: :func:`decimal` and
:func:`to_float` serve the grader's JSON without it.
"""
from __future__ import annotations

import math
import re
from fractions import Fraction
from functools import lru_cache

from .pipeline import is_exact

#: Values are hashable and the functions pure: each value is formatted once (a sheet repeats
#: 0, 1 and the same √k forms many times, and sympy's printer is slow).
_cache = lru_cache(maxsize=8192)

#: An exact form is shown when its plain text is at most this long.
SHORT = 16
SIGNIFICANT = 4


@_cache
def decimal(value, digits: int = SIGNIFICANT) -> str:
    """``value`` to ``digits`` significant digits, plain notation, no trailing zeros.

    ``decimal(255.4737) == '255.5'``, ``decimal(-0.0001234) == '-0.0001234'``,
    ``decimal(2.0) == '2'``, ``decimal(123456.0) == '123456'``.
    """
    x = to_float(value)
    if x == 0:
        return "0"
    exponent = math.floor(math.log10(abs(x)))
    places = max(digits - 1 - exponent, 0)
    text = f"{round(x, places):.{places}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _sympy(value):
    """A table's ``Fraction`` as sympy's rational; any other value as it is."""
    if isinstance(value, Fraction):
        import sympy as sp
        return sp.Rational(value.numerator, value.denominator)
    return value


def plain(value) -> str:
    """sympy's own text of an exact value (``5*sqrt(34)/34``)."""
    import sympy as sp
    return str(sp.sympify(value))


@_cache
def is_short(value) -> bool:
    """True when the exact form is worth showing: short and not a long decimal.

    Measured on sympy's text with the terms unordered: the same length as :func:`plain`,
    without the cost of sorting them.  Most long forms are known long from their
    digits alone (:func:`length_at_least`), without printing them.
    """
    from sympy.printing.str import sstr

    value = _sympy(value)
    return (is_exact(value) and length_at_least(value) <= SHORT
            and len(sstr(value, order="none")) <= SHORT)


def _digits(n: int) -> int:
    return 0 if abs(n) == 1 else len(str(abs(n)))  # a coefficient ±1 may not be printed


def length_at_least(value) -> int:
    """A lower bound of ``len(sstr(value))``, from the numbers in it: every digit of a
    base or coefficient is printed (±1 perhaps not), ``/`` with each fraction,
    ``sqrt(…)`` around a square root and `` + `` between terms.  Exponents count nothing."""
    if value.is_Rational:
        return _digits(value.p) + (_digits(value.q) + 1 if value.q != 1 else 0)
    if value.is_Pow:
        root = value.exp.is_Rational and abs(value.exp.p) == 1 and value.exp.q == 2
        return length_at_least(value.base) + (6 if root else 0)
    if value.is_Mul:
        return sum(length_at_least(a) for a in value.args)
    if value.is_Add:
        return sum(length_at_least(a) for a in value.args) + 3 * (len(value.args) - 1)
    return 0


def text(value) -> str:
    """For a terminal: the exact form with √ and · when short, else :func:`decimal`."""
    if is_short(value):
        out = re.sub(r"\*?sqrt\((\d+)\)", "√\\1", plain(value))
        return out.replace("*", "·")
    return decimal(value)


def text_with_decimal(value) -> str:
    """``5√34/34 ≈ 0.8575``: the exact form and its value; a rational or decimal stands alone."""
    import sympy as sp

    shown = text(value)
    if is_short(value) and not sp.sympify(value).is_Rational:
        return f"{shown} ≈ {decimal(value)}"
    if is_short(value) and not sp.sympify(value).is_Integer and decimal(value) != shown:
        return f"{shown} = {decimal(value)}"
    return shown


@_cache
def latex(value) -> str:
    """For LaTeX maths mode: ``\\frac{5 \\sqrt{34}}{34}`` when short, else :func:`decimal`."""
    if is_short(value):
        import sympy as sp
        return sp.latex(sp.sympify(value))
    return decimal(value)


def to_float(value) -> float:
    """A finite float (JSON); raises ValueError for inf, NaN or ``zoo``, never emits them."""
    try:
        x = float(value)
    except TypeError as exc:  # sympy's complex infinity
        raise ValueError(f"not a finite number: {value!r}") from exc
    if not math.isfinite(x):
        raise ValueError(f"not a finite number: {value!r}")
    return x
