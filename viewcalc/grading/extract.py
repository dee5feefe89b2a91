"""A draft form from a typed PDF report: what its text layer states plainly, nothing guessed.

``pdftotext -layout`` (poppler-utils) turns the PDF into lines; a typeset
matrix becomes one line per row, with its label (``T =``, ``M_WC,VC =``) on
one of the row lines or between them.  :func:`find_answers` accepts

- a **matrix** when a label (``T =``) sits in the middle of n lines of n
  numbers each (n = 4, or 3 where a 3×3 form is allowed), brackets ignored;
- a **point** when one line names exactly one point (P1/P2) and one stage
  (VC, PC_h, PC, NC, DC) and holds 2–4 numbers after it, or when such a label
  stands beside a column of 3–4 one-number lines;
- **closest** when one line says "dichtst"/"closest" and names exactly one point.

An item found twice with different values, or in any other shape, is not
found: the teacher fills it in.  Pure apart from :func:`pdf_text`.
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

from . import items as it
from .numbers_text import NumberError, parse_number

PDFTOTEXT_TIMEOUT = 30.0
MAX_PDF_BYTES = 50 * 1024 * 1024
MAX_TEXT_CHARS = 2_000_000

_NUMBER = r"[-+]?(?:\d+(?:[.,]\d+)?|[.,]\d+)(?:[eE][-+]?\d+)?"
_NUMBER_RE = re.compile(rf"(?<![\w.,]){_NUMBER}(?![\w])")

#: normalised label (letters and digits only, upper case) → matrix item
MATRIX_LABELS = {
    "T": "T", "R": "R", "M": "WC_VC", "MWCVC": "WC_VC", "WCVC": "WC_VC",
    "MVCPC": "VC_PC", "VCPC": "VC_PC", "MP": "VC_PC",
    "TN": "T_n", "SN": "S_n", "MPCNC": "PC_NC", "PCNC": "PC_NC",
    "MVCNC": "VC_NC", "VCNC": "VC_NC", "MNCDC": "NC_DC", "NCDC": "NC_DC",
}
_STAGE_RE = re.compile(r"(?<![A-Za-z])(VC|PC_?h|PC|NC|DC|WC)(?![A-Za-z])")
_POINT_RE = re.compile(r"(?<![A-Za-z0-9])P_?\{?([12])\}?(?![0-9])")
_CLOSEST_RE = re.compile(r"dichtst|closest|nearest", re.IGNORECASE)


class ExtractError(RuntimeError):
    """The PDF could not be turned into text (not a PDF, no pdftotext, a timeout)."""


def pdf_text(path: Path) -> str:
    """The text layer of ``path`` with the layout kept (``pdftotext -layout``), bounded."""
    path = Path(path)
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ExtractError(f"{path}: kan het bestand niet lezen (cannot read the file): "
                           f"{exc.strerror or exc}") from exc
    if size > MAX_PDF_BYTES:
        raise ExtractError(f"{path}: groter dan {MAX_PDF_BYTES // 2**20} MB (too large)")
    try:
        done = subprocess.run(["pdftotext", "-layout", "-enc", "UTF-8", "-q", str(path), "-"],
                              capture_output=True, timeout=PDFTOTEXT_TIMEOUT,
                              stdin=subprocess.DEVNULL)
    except FileNotFoundError as exc:
        raise ExtractError("pdftotext niet gevonden: apt-get install poppler-utils "
                           "(pdftotext not found)") from exc
    except subprocess.TimeoutExpired as exc:
        raise ExtractError(f"{path}: pdftotext duurde langer dan {PDFTOTEXT_TIMEOUT:g} s "
                           "(timed out)") from exc
    if done.returncode != 0:
        raise ExtractError(f"{path}: geen leesbare PDF (not a readable PDF): "
                           f"{done.stderr.decode(errors='replace').strip()[:200]}")
    return done.stdout.decode("utf-8", errors="replace")[:MAX_TEXT_CHARS]


def _clean(line: str) -> str:
    """Minus signs made ASCII; brackets, bars and private-use glyphs (big brackets) made spaces.

    A line with decimal points uses commas as separators: ``(1,0.5571)`` is two numbers.
    """
    line = line.replace("\u2212", "-").replace("\u2013", "-")
    if re.search(r"\d\.\d", line):
        line = line.replace(",", " ")
    return "".join(" " if (0xE000 <= ord(c) <= 0xF8FF or c in "[]|⎡⎢⎣⎤⎥⎦()") else c
                   for c in line)


def _numbers_only(line: str) -> list[str] | None:
    """The numbers of a line that holds nothing but numbers (and separators), else ``None``.

    A blank line (after :func:`_clean`: bracket pieces only) gives ``[]``.
    """
    rest = _NUMBER_RE.sub(" ", line)
    if re.sub(r"[\s,;]", "", rest):
        return None
    return _NUMBER_RE.findall(line)


def _label_and_rest(line: str):
    """A line ``<label> = <rest>``: the normalised label (last layout column) and the rest."""
    if "=" not in line:
        return None, None
    before, _, after = line.partition("=")
    column = re.split(r"\s{2,}", before.strip())[-1] if before.strip() else ""
    return re.sub(r"[^0-9A-Za-z]", "", column).upper(), after


def _rows_beside(rows: list, index: int, step: int, count: int) -> list | None:
    """``count`` number rows going up (step −1) or down from ``index``; blank lines skipped.

    The line right after the last one must not hold numbers too: the block would go on.
    """
    out, i = [], index + step
    while len(out) < count and 0 <= i < len(rows) and rows[i] is not None:
        if rows[i]:
            out.append(rows[i])
        i += step
    if len(out) != count or (0 <= i < len(rows) and rows[i]):
        return None
    return out


def _centred_block(rows: list, index: int, own: list, n: int, width: int) -> list | None:
    """The n rows of ``width`` numbers that a label on line ``index`` sits in the middle of.

    pdftotext puts a matrix's label at its vertical centre: on its own line
    between rows n/2 and n/2+1, or on the middle row (then ``own`` holds that
    row's numbers).  Blank lines (tall brackets, spacing) are skipped; a line
    with text ends the search; a number row right beyond the block rejects it.  ``None`` unless
    exactly one reading fits.
    """
    splits = [(k, n - 1 - k) for k in sorted({(n - 1) // 2, n // 2})] if own else \
        ([(n // 2, n // 2)] if n % 2 == 0 else [])
    readings = []
    for up, down in splits:
        above, below = _rows_beside(rows, index, -1, up), _rows_beside(rows, index, 1, down)
        if above is None or below is None:
            continue
        block = above[::-1] + ([own] if own else []) + below
        if all(len(r) == width for r in block) and all(_parsed(r) is not None for r in block):
            readings.append(block)
    return readings[0] if len({str(r) for r in readings}) == 1 else None


def _parsed(texts: list[str]) -> list[float] | None:
    try:
        return [parse_number(t) for t in texts]
    except NumberError:
        return None


def find_answers(text: str) -> tuple[dict, list[str]]:
    """``(values, not_found)``: item → numbers as text (rows for matrices), and the items
    missing."""
    lines = [_clean(line) for line in text.splitlines()]
    rows = [_numbers_only(line) for line in lines]
    found: dict = {}
    conflicts: set = set()

    def put(item, value):
        if item in found and found[item] != value:
            conflicts.add(item)
        found[item] = value

    for index, line in enumerate(lines):
        name, rest = _label_and_rest(line)
        points = set(_POINT_RE.findall(line.partition("=")[0] if "=" in line else line))
        stages = set(_STAGE_RE.findall(line.partition("=")[0] if "=" in line else line))
        if name in MATRIX_LABELS and not points:
            item = MATRIX_LABELS[name]
            own = _numbers_only(rest)
            if own is None:
                continue
            blocks = [b for n in it.MATRIX_SIZES[item]
                      if (b := _centred_block(rows, index, own, n, n)) is not None]
            if len(blocks) == 1:
                put(item, blocks[0])
            continue
        if len(points) == 1 and len(stages) == 1 and "WC" not in stages:
            stage = stages.pop().replace("_", "")
            stage = {"PCh": "PC_h"}.get(stage, stage)
            item = f"P{points.pop()}.{stage}"
            tail = line[max(m.end() for m in _STAGE_RE.finditer(line)):]
            tail = tail.partition("=")[2] if "=" in tail else tail
            numbers = _NUMBER_RE.findall(tail)
            if not numbers and "=" in line:  # a column vector beside the label
                columns = [b for n in it.VECTOR_LENGTHS[stage]
                           if (b := _centred_block(rows, index, [], n, 1)) is not None]
                numbers = [r[0] for r in columns[0]] if len(columns) == 1 else []
            if len(numbers) in it.VECTOR_LENGTHS[stage] and _parsed(numbers) is not None:
                put(item, numbers)
            continue
        if _CLOSEST_RE.search(line):
            named = set(_POINT_RE.findall(line))
            if len(named) == 1:
                put("closest", f"P{named.pop()}")
    for item in conflicts:
        del found[item]
    return found, [i for i in it.ITEMS if i not in found]
