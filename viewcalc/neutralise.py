"""Text from outside (the table, a submission, a file name) made harmless for where it goes.

Each target has one function, pure, text in, text out:

- :func:`visible` — a terminal or a YAML comment: control characters (ESC, NUL, DEL,
  C1), line and paragraph separators (CR, U+2028), bidi overrides, lone surrogates and
  noncharacters (U+FFFE) shown as ``\\x1b``, ``\\u2028``: nothing moves the cursor, starts
  a new line, reorders the text or fails to encode;
- :func:`csv_cell` — a spreadsheet cell: a text starting with ``= + - @`` TAB or CR
  gets a leading ``'`` (OWASP's CSV-injection rule), so no formula runs; numbers stay
  numbers;
- :func:`markdown` — Markdown with HTML: every Markdown and HTML character escaped,
  line breaks folded to spaces: no heading, table cell, link or tag can be forged.
"""
from __future__ import annotations

import re

#: Control characters but TAB, LF, CR; lone surrogates; noncharacters (U+FDD0…U+FDEF and
#: the last two code points of every plane: U+FFFE, U+FFFF, U+1FFFE …).
_ODD = "\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\ud800-\udfff\ufdd0-\ufdef\ufffe\uffff"
_ODD_ASTRAL = "".join(chr(plane << 16 | 0xFFFE) + chr(plane << 16 | 0xFFFF)
                      for plane in range(1, 17))
#: What else a terminal acts on: TAB, LF, CR, the line and paragraph separators, and the
#: bidi marks, embeddings, overrides and isolates (they reorder what follows).
_ACTIVE = "\t\n\r\u2028\u2029\u200e\u200f\u061c\u202a-\u202e\u2066-\u2069"
#: (BMP-only text, nearly all of it, is searched without the astral code points: 12× faster)
_ODD_RE = (re.compile(f"[{_ODD}]"), re.compile(f"[{_ODD}{_ODD_ASTRAL}]"))
_HIDDEN_RE = (re.compile(f"[{_ODD}{_ACTIVE}]"), re.compile(f"[{_ODD}{_ACTIVE}{_ODD_ASTRAL}]"))


_ASTRAL_RE = re.compile("[\U00010000-\U0010ffff]")


def _pick(patterns: tuple, text: str) -> re.Pattern:
    return patterns[_ASTRAL_RE.search(text) is not None]


def _shown(char: str) -> str:
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 \
        else f"\\U{code:08x}"


def odd_character(text: str) -> str | None:
    """The first character no text from outside has a reason to hold: a control character
    (but TAB, LF, CR), a lone surrogate or a noncharacter (U+FFFE); ``None`` if none."""
    match = _pick(_ODD_RE, text).search(text)
    return match[0] if match else None


def visible(text: str, keep: str = "") -> str:
    """``text`` with every character a terminal would act on shown as an escape; the
    characters in ``keep`` (e.g. ``"\\n"`` for a multi-line report) pass unchanged."""
    text = str(text)
    if keep:  # split on what is kept: no callback for each of a report's line ends
        return keep[0].join(visible(part, keep[1:]) for part in text.split(keep[0]))
    return _pick(_HIDDEN_RE, text).sub(lambda m: _shown(m[0]), text)


_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_NUMBER = re.compile(r"[-+]?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?")


def csv_cell(value) -> str:
    """One cell for ``klas.csv``/the class sheet: ``'=HYPERLINK(…)`` instead of a formula.

    A number (``-2``, ``-0.5``, ``1e-3``) is left alone so that the gradebook reads it
    as a number; every other text starting with ``= + - @ \\t \\r`` is prefixed with
    ``'``, which spreadsheets show as text and do not evaluate."""
    text = "" if value is None else str(value)
    if text.startswith(_FORMULA_START) and not _NUMBER.fullmatch(text):
        return "'" + text
    return text


_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]()#+\-.!|~:\"'$])")
_HTML = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}
_LINE_BREAKS = re.compile(r"[\r\n\x0b\x0c\x85\u2028\u2029]+")


def markdown(text) -> str:
    """``text`` as literal Markdown (CommonMark with inline HTML): one line, every
    character that could start markup backslash-escaped, ``& < >`` as entities, other
    control characters as :func:`visible` escapes."""
    one_line = _LINE_BREAKS.sub(" ", str(text))
    escaped = _MARKDOWN_SPECIAL.sub(r"\\\1", visible(one_line))
    return "".join(_HTML.get(c, c) for c in escaped)
