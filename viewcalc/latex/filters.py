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


def _ranges(*pairs) -> frozenset:
    return frozenset(chr(c) for lo, hi in pairs for c in range(lo, hi + 1)
                     if unicodedata.category(chr(c)).startswith("L"))


#: Letters set in another font encoding (``preamble.tex.j2`` loads them with fontenc): the
#: Cyrillic letters of T2A (those ``t2aenc.dfu`` declares, from texlive-lang-cyrillic,
#: fonts from cm-super) and the Greek of LGR (``lgrenc.dfu``, texlive-lang-greek, cbfonts).
SCRIPTS = {
    "T2A": _ranges((0x0400, 0x045F), (0x0490, 0x0493), (0x0496, 0x049D), (0x04A0, 0x04A5),
                   (0x04AA, 0x04AB), (0x04AE, 0x04B3), (0x04B6, 0x04BB), (0x04C0, 0x04C2),
                   (0x04D0, 0x04DF), (0x04E2, 0x04E9), (0x04EC, 0x04F5), (0x04F8, 0x04F9)),
    "LGR": _ranges((0x0386, 0x038A), (0x038C, 0x038C), (0x038E, 0x03A1), (0x03A3, 0x03CE),
                   (0x1F00, 0x1F15), (0x1F18, 0x1F1D), (0x1F20, 0x1F45), (0x1F48, 0x1F4D),
                   (0x1F50, 0x1F57), (0x1F59, 0x1F59), (0x1F5B, 0x1F5B), (0x1F5D, 0x1F5D),
                   (0x1F5F, 0x1F7D), (0x1F80, 0x1FB4), (0x1FB6, 0x1FBC), (0x1FC2, 0x1FC4),
                   (0x1FC6, 0x1FCC), (0x1FD0, 0x1FD3), (0x1FD6, 0x1FDB), (0x1FE0, 0x1FEC),
                   (0x1FF2, 0x1FF4), (0x1FF6, 0x1FFC)),
}
_ENCODING_OF = {char: enc for enc, chars in SCRIPTS.items() for char in chars}

#: Combining marks left after NFC (no precomposed letter) as T1 accents, stacked.
_ACCENTS = {"\u0300": "`", "\u0301": "'", "\u0302": "^", "\u0303": "~", "\u0304": "=",
            "\u0306": "u", "\u0307": ".", "\u0308": '"', "\u030A": "r", "\u030B": "H",
            "\u030C": "v", "\u0323": "d", "\u0327": "c", "\u0328": "k", "\u0331": "b"}


def _clusters(text: str) -> list[str]:
    """``text`` as base characters each with the combining marks that follow it."""
    out = []
    for char in text:
        if out and unicodedata.category(char).startswith("M"):
            out[-1] += char
        else:
            out.append(char)
    return out


def _latin(cluster: str) -> str:
    """One base character and its marks in T1: pylatexenc, else accents, else ``⟨U+…⟩``."""
    base, marks = cluster[0], cluster[1:]
    if unicodedata.category(base) in _HIDDEN or unicodedata.category(base).startswith("M"):
        return "".join(_unihex(c) for c in cluster)
    if not marks:
        out = _ENCODER.unicode_to_latex(base)
        decomposed = unicodedata.normalize("NFD", base)
        if "U+" not in out or len(decomposed) == 1 or not all(
                unicodedata.category(m).startswith("M") for m in decomposed[1:]):
            return out  # known, or no letter with accents (a Hangul syllable: its code)
        base, marks = decomposed[0], decomposed[1:]  # ễ: e with two accents T1 can stack
    out = _ENCODER.unicode_to_latex(base)
    for mark in marks:
        accent = _ACCENTS.get(mark)
        out = f"\\{accent}{{{out}}}" if accent else out + _unihex(mark)
    return out


def _encode_chunk(chunk: str) -> str:
    """Runs of Cyrillic or Greek letters in their encoding (a lone Greek letter stays the
    maths symbol, as in "tan θ"), the rest in T1."""
    clusters = _clusters(chunk)
    parts = []
    i = 0
    while i < len(clusters):
        enc = _ENCODING_OF.get(clusters[i][0])
        j = i + 1
        while j < len(clusters) and _ENCODING_OF.get(clusters[j][0]) == enc:
            j += 1
        run = clusters[i:j]
        if enc is None or (enc == "LGR" and len(run) == 1):
            parts.extend(_latin(c) for c in run)
        else:
            text = "".join(c[0] + "".join(_unihex(m) for m in c[1:]) for c in run)
            parts.append(f"\\mbox{{\\fontencoding{{{enc}}}\\selectfont {text}}}")
        i = j
    return "".join(parts)


def _encode_run(run: str, every: int) -> str:
    """One space-free run, with a break point every ``every`` characters (very long names)."""
    return r"\allowbreak{}".join(_encode_chunk(run[i:i + every])
                                 for i in range(0, len(run), every))


@lru_cache(maxsize=4096)
def escape(text, every: int = LONG_RUN) -> str:
    """Any text as LaTeX that prints it literally (pylatexenc, plus literal ASCII).

    ``escape(r"\\input{/etc/passwd}") == r"{\\textbackslash}input{\\{}/etc/passwd{\\}}"``;
    whitespace runs (newlines, tabs) become one space; ``D'Hondt`` keeps its
    straight apostrophe; Cyrillic and Greek names are set in T2A and LGR (:data:`SCRIPTS`),
    accents T1 lacks stacked (``ễ``); characters no font here has (Arabic, CJK) become
    ``⟨U+XXXX⟩``.  A run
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
