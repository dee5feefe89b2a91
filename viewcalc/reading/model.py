"""The types every layer of report reading shares (see ``shared/READING.md``).

::

    page source            words            grids + labels         readings            out
    PDF text layer ─┐
                    ├─► Word(page, box) ─► Grid, Label ─► Reading(item, values, ─► draft form, grade,
    scan → OCR ─────┘                                     box, evidence)            annotated PDF

Coordinates are PDF points (1/72 inch) with the origin at the **top left** of
the page and y growing downwards (pdfplumber's ``top``/``bottom``); an OCR'd
page is converted to the same unit from its pixels and dpi, so nothing after
the words knows which source a page had.  Pages are numbered from 0.
Pure: no files, no subprocesses.
"""
from __future__ import annotations

from dataclasses import dataclass, field


class OcrMissing(RuntimeError):
    """tesseract (or pdftoppm) is not installed; ``str(e)`` carries the apt line.  Here, not in
    :mod:`.ocr`: a command catches it without loading the OCR's imports (PIL, numpy)."""


class OcrError(ValueError):
    """A page that could not be rasterised or OCR'd; ``str(e)`` names the file and page."""


@dataclass(frozen=True)
class Box:
    """A rectangle on one page: ``x0 < x1``, ``top < bottom`` (points, from the top left)."""

    page: int
    x0: float
    top: float
    x1: float
    bottom: float

    @staticmethod
    def around(boxes) -> "Box":
        """The smallest box holding every box of ``boxes`` (all on one page)."""
        boxes = list(boxes)
        return Box(boxes[0].page, min(b.x0 for b in boxes), min(b.top for b in boxes),
                   max(b.x1 for b in boxes), max(b.bottom for b in boxes))


@dataclass(frozen=True)
class Word:
    """One word as the page shows it: its box, its text and how sure the source is of it.

    ``confidence`` is 1.0 for a text layer and tesseract's word confidence / 100
    for OCR; ``source`` is ``"text"`` or ``"ocr"``.
    """

    box: Box
    text: str
    confidence: float = 1.0
    source: str = "text"

    @property
    def page(self) -> int:
        return self.box.page


@dataclass(frozen=True)
class Page:
    """One page's size (points) and words; ``ocr`` when the words came from tesseract.

    ``rules`` are the page's thin lines and rectangles (fraction bars, table
    rules) when the source knows them (a text layer; not OCR).
    ``rotation``: degrees (counter-clockwise, about the page's centre) an OCR'd
    page image was turned to read it upright and level (180 for a page scanned
    upside down, plus its skew); the words' boxes are in that turned page.
    """

    number: int
    width: float
    height: float
    words: tuple[Word, ...]
    ocr: bool = False
    rules: tuple[Box, ...] = ()
    rotation: float = 0.0


#: What a reading holds, per item kind (as :mod:`viewcalc.grading.submission` parses it):
#: a matrix — rows of number texts, ``(("1", "0", "0", "-5"), …)``; a point — number texts,
#: ``("0,4472", "-1.2", "0.8", "1")``; ``closest`` — ``("P1",)``, ``("P2",)`` or ``("equal",)``.
Values = tuple


@dataclass(frozen=True)
class Reading:
    """One item read from a report: the numbers exactly as printed, where, and why.

    ``item`` is a grading item name (:data:`viewcalc.grading.items.ITEMS`:
    ``"T"``, ``"WC_VC"``, ``"P1.NC"``, ``"closest"`` …).  ``box`` surrounds the
    numbers, ``label_box`` the label that named them (``None`` when the item
    was placed by the assignment's order alone).  ``evidence`` says in a few
    words how it was placed (``"label left: T ="``, ``"Octave block: R ="``,
    ``"results table, column P2, row NC"``) for the draft form and the teacher.
    """

    item: str
    values: Values
    box: Box
    label_box: Box | None = None
    evidence: str = ""
    words: tuple[Word, ...] = field(default=(), repr=False, compare=False)
    #: the label's words when they stand apart (a results table's row label and column
    #: header: ``label_box`` spans the cells between); empty: the label is ``label_box``'s
    label_words: tuple[Word, ...] = field(default=(), repr=False, compare=False)


@dataclass(frozen=True)
class Unplaced:
    """Something that looked like an answer but could not be placed without guessing."""

    box: Box
    text: str
    reason: str


@dataclass(frozen=True)
class ReportReading:
    """All that was read from one report file."""

    source: str
    pages: tuple[Page, ...]
    readings: tuple[Reading, ...]
    unplaced: tuple[Unplaced, ...] = ()

    def values(self) -> dict:
        """item → values in the shape a submission form holds (lists of number texts)."""
        out = {}
        for r in self.readings:
            if r.item == "closest":
                out[r.item] = r.values[0]
            elif r.values and isinstance(r.values[0], tuple):
                out[r.item] = [list(row) for row in r.values]
            else:
                out[r.item] = list(r.values)
        return out

    def reading(self, item: str) -> Reading | None:
        return next((r for r in self.readings if r.item == item), None)

    @property
    def ocr(self) -> bool:
        return any(p.ocr for p in self.pages)
