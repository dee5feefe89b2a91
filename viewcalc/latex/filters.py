"""Small pure functions that turn values into LaTeX: the jinja2 filters of the sheets.

Every text that comes from the table (a name above all) goes through
:func:`escape`; numbers go through :mod:`viewcalc.exact` (exact where short,
4 significant digits otherwise).  Nothing here reads a file or knows a student.
"""
from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

from pylatexenc.latexencode import (RULE_DICT, UnicodeToLatexConversionRule,
                                    UnicodeToLatexEncoder)

from .. import exact


def _unihex(char: str) -> str:
    """A character TeX cannot set, shown as its code point: ``⟨U+200F⟩`` (a line may break
    after it)."""
    return r"\ensuremath{\langle}\texttt{U+%04X}\ensuremath{\rangle}\allowbreak{}" % ord(char)


#: ASCII that LaTeX would not print as typed: ligatures (-- ``), curly quotes,
#: characters that T1 maps elsewhere, and control characters (invalid in TeX).
_LITERAL_ASCII = {
    ord("'"): r"\textquotesingle{}",
    ord('"'): r"\textquotedbl{}",
    ord("`"): r"\textasciigrave{}",
    ord("-"): "-{}",
    ord("<"): r"\textless{}",
    ord(">"): r"\textgreater{}",
    ord("|"): r"\textbar{}",
    **{c: _unihex(chr(c)) for c in list(range(0x20)) + [0x7F]},
}

_ENCODER = UnicodeToLatexEncoder(
    non_ascii_only=False,
    conversion_rules=[UnicodeToLatexConversionRule(RULE_DICT, _LITERAL_ASCII), "defaults"],
    replacement_latex_protection="braces-all",
    unknown_char_policy=_unihex,
    unknown_char_warning=False,
)

#: A run of this many characters without a space gets break points (very long names).
LONG_RUN = 24


#: Invisible or unassigned characters (bidi marks, private use): shown as their codes.
_HIDDEN = ("Cf", "Co", "Cn", "Zl", "Zp")


def _encode_chunk(chunk: str) -> str:
    parts, start = [], 0
    for i, char in enumerate(chunk):
        if unicodedata.category(char) in _HIDDEN:
            parts.append(_ENCODER.unicode_to_latex(chunk[start:i]) + _unihex(char))
            start = i + 1
    return "".join(parts) + _ENCODER.unicode_to_latex(chunk[start:])


def _encode_run(run: str, every: int) -> str:
    """One space-free run, with a break point every ``every`` characters (very long names)."""
    return r"\allowbreak{}".join(_encode_chunk(run[i:i + every])
                                 for i in range(0, len(run), every))


@lru_cache(maxsize=4096)
def escape(text, every: int = LONG_RUN) -> str:
    """Any text as LaTeX that prints it literally (pylatexenc, plus literal ASCII).

    ``escape(r"\\input{/etc/passwd}") == r"{\\textbackslash}input{\\{}/etc/passwd{\\}}"``;
    whitespace runs (newlines, tabs) become one space; ``D'Hondt`` keeps its
    straight apostrophe; characters no font here has become ``⟨U+XXXX⟩``.  A run
    of more than ``every`` characters without a space may break after each
    ``every`` characters (a narrow column takes a small ``every``).
    """
    words = re.split(r"\s+", unicodedata.normalize("NFC", str(text)).strip())
    return " ".join(_encode_run(w, every) for w in words if w)


@lru_cache(maxsize=8192)
def prose(text: str) -> str:
    """viewcalc's own words (:mod:`.words`): ``$…$`` stays LaTeX maths, the rest is escaped.

    Only for texts written in this code base, never for a text from the table:
    a ``$`` there must print as a dollar (:func:`escape`).
    """
    parts = str(text).split("$")
    if len(parts) % 2 == 0:
        raise ValueError(f"unbalanced $ in {text!r}")
    out = []
    for i, part in enumerate(parts):
        if i % 2:
            out.append(f"${part}$")
        elif part.strip():
            lead = " " if part[0].isspace() else ""
            trail = " " if part[-1].isspace() else ""
            out.append(lead + escape(part) + trail)
        else:
            out.append(" " if part else "")
    return "".join(out)


def number(value) -> str:
    """One value for maths mode: short exact (``\\frac{5 \\sqrt{34}}{34}``) or 4 digits."""
    return exact.latex(value)


def decimal(value) -> str:
    """One value to 4 significant digits (``0.8575``), for maths mode."""
    return exact.decimal(value)


def given(value) -> str:
    """A value from the table put into a formula: as the table writes it, ``(-2)`` if negative."""
    text = exact.decimal(value)
    return f"({text})" if text.startswith("-") else text


@lru_cache(maxsize=8192)
def is_irrational(value) -> bool:
    """An exact value shown exactly that is not a fraction (``√34/17``): worth an ≈."""
    import sympy as sp

    return exact.is_short(value) and not sp.sympify(value).is_Rational


@lru_cache(maxsize=8192)
def approx(value) -> str:
    """A result as a student checks it: exact where short, with its decimal value.

    ``2`` → ``2``; ``1/4`` → ``0.25`` (exact as a decimal); ``2/13`` →
    ``\\frac{2}{13} \\approx 0.1538``; ``√34/17`` → ``\\frac{\\sqrt{34}}{17} \\approx 0.343``;
    a long exact form or a float → 4 significant digits.
    """
    import sympy as sp

    if not exact.is_short(value):
        return decimal(value)
    exact_value = sp.sympify(value)
    if exact_value.is_Integer:
        return number(value)
    if exact_value.is_Rational and sp.Rational(decimal(value)) == exact_value:
        return decimal(value)
    return f"{number(value)} \\approx {decimal(value)}"


def any_irrational(values) -> bool:
    """True when a matrix or vector has an entry that :func:`approx` would expand."""
    return any(is_irrational(v) for v in _flat(values))


def _flat(values) -> list:
    return [v for row in values for v in (row if hasattr(row, "__len__") else [row])]


def bmatrix(m, fmt=number) -> str:
    """A matrix (rows) as ``\\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix}``.

    Fractions are set full size (``\\dfrac``) so that ``3√34/34`` stays readable,
    with some room between the rows.
    """
    rows = [" & ".join(fmt(v).replace("\\frac", "\\dfrac") for v in row) for row in m]
    gap = " \\\\[0.9ex] " if any("\\dfrac" in r for r in rows) else " \\\\ "
    return "\\begin{bmatrix} " + gap.join(rows) + " \\end{bmatrix}"


def bmatrix_decimal(m) -> str:
    """:func:`bmatrix` with every entry to 4 significant digits."""
    return bmatrix(m, decimal)


def smallmatrix(m) -> str:
    """A compact inline matrix (amsmath ``smallmatrix``), entries to 4 significant digits."""
    rows = [" & ".join(decimal(v) for v in row) for row in m]
    return "\\left[\\begin{smallmatrix} " + " \\\\ ".join(rows) + " \\end{smallmatrix}\\right]"


def column(v, fmt=number) -> str:
    """A vector as a column ``bmatrix`` (the syllabus writes points as columns, §3.2)."""
    return bmatrix([[c] for c in v], fmt)


def row(v, fmt=number) -> str:
    """A vector inline, ``(a, b, c, d)``, for maths mode."""
    return "(" + ", ".join(fmt(c) for c in v) + ")"


def row_decimal(v) -> str:
    """:func:`row` with 4 significant digits."""
    return row(v, decimal)


def row_approx(v) -> str:
    """:func:`row` with each entry through :func:`approx`."""
    return row(v, approx)


def cells(v) -> str:
    """A vector's entries as table cells, ``a & b & c``, each through :func:`approx`."""
    return " & ".join(f"${approx(c)}$" for c in v)


def degrees(radians: float) -> str:
    """An angle in degrees to 2 decimals, ``30.96^\\circ``."""
    import math

    return f"{math.degrees(radians):.2f}^\\circ"


FILTERS = {f.__name__: f for f in (escape, prose, number, decimal, given, approx, bmatrix,
                                   bmatrix_decimal, smallmatrix,
                                   column, row, row_decimal, row_approx, cells,
                                   degrees)}
TESTS = {"irrational": is_irrational, "any_irrational": any_irrational}
