"""A class's pile of scanned reports, one PDF, split per student.  Pure (pages in, a split out).

Each page is attributed on its own by :func:`~.identify.identify_student`
(name or student number on the page; both, when given, must agree).  Then:

- a page that names one student belongs to that student's report (a student
  named again later — a pile put together out of order — gets those pages too);
- a page that names nobody continues the report of the page **right before
  it** (that page belongs to a report) by one of two rules:

  1. **the printed page numbers continue**: the page before shows ``k`` and
     this one ``k + 1`` (:func:`printed_page_number`: a bare number, ``k/n``,
     ``pagina k``, ``p. k``, ``- k -`` alone on the top or bottom line of the
     page, read sure, and only one such), and the layout does not differ where
     both pages let it be measured;
  2. **its items continue that report's, on a page of the same layout**: at
     least one item read sure on it (``ocr.withhold_doubtful`` keeps it), none
     of its items (sure or not) read on that report's pages already, each after
     that report's last one in the assignment's order (the points P1 then P2,
     or stage by stage: P1.VC, P2.VC, P1.PC_h, …); and — so that another
     student's first page without a name is not taken — none of its items is
     one of the assignment's first (:data:`FIRST_ITEMS`: T, R, M_WC,VC), it has
     no word of a title or "Gegevens" block (:data:`TITLE_WORDS`), and its
     layout matches the page before: the same paper size, the same left text
     edge (± :data:`MARGIN_TOLERANCE`) and the same height of printed digits,
     the font size (± :data:`FONT_TOLERANCE`), both measured
     (:func:`page_layout`);

  a continued page continues the chain for the page after it;
- everything else is listed with the reason — two students on one page, a
  name and a number that disagree, a numbering that jumps, a page a rule above
  cannot decide (no item read sure, a layout that differs or cannot be
  measured, a title block) — and never guessed.

Only labels, positions and the page's look decide; the numbers an item holds
never do (an item's identity is its label's, :mod:`.place`).
"""
from __future__ import annotations

import re
import statistics
from dataclasses import dataclass

from viewcalc.grading.items import ITEMS, MATRICES, POINTS, STAGES

from .identify import identify_student
from .model import Page
from .ocr import MIN_CONFIDENCE, withhold_doubtful
from .place import read_pages

#: Share of the page height at the top and at the bottom where a page number is looked for.
NUMBER_BAND = 0.16
#: Items that start a report: a page showing one of them is taken for a first page.
FIRST_ITEMS = ("T", "R", "WC_VC")
#: Words (folded) of a report's title or data block ("Gegevens"): a first page's.
TITLE_WORDS = frozenset({"computergrafieken", "computergrafiek", "graphics", "verslag",
                         "report", "gegevens", "given", "naam", "name", "student",
                         "studentnummer", "project", "opgave", "assignment"})
#: Points the left text edge of two pages of one report may differ by (a copier's feed
#: shifts a sheet by a few mm; LaTeX's and Word's margins differ by 25 pt).
MARGIN_TOLERANCE = 9.0
#: Relative difference allowed between two pages' digit heights (10 and 11 pt differ by 9 %;
#: one pixel at tesseract's 300 dpi is 3 % of a digit).
FONT_TOLERANCE = 0.07
#: Paper sizes (points) that differ by more than this share are different paper (A4, Letter).
PAPER_TOLERANCE = 0.02
#: Words needed to measure a page's margin (starts of lines) and its digits' height.
MIN_LINE_STARTS = 3
MIN_DIGITS = 8

_PAGE_NUMBER = re.compile(r"^(?:[-–—(]?)(\d{1,2})(?:/\d{1,2})?(?:[-–—)]?)$")
_PAGE_WORDS = {"pagina", "page", "p.", "blz.", "blz", "pag.", "p"}
#: A plain number: digits, a minus, a decimal point — no comma or parenthesis, whose
#: descender or height would count as the digits'.
_DIGITS = re.compile(r"^[-−–]?\d+(?:\.\d+)?\.?$")
#: The points' stages one after the other, both points at each stage (``P1.VC, P2.VC, …``).
_BY_STAGE = MATRICES + tuple(f"{p}.{s}" for s in STAGES for p in POINTS) + ("closest",)


@dataclass(frozen=True)
class PileReport:
    """One student's pages (numbers from 0 in the pile) and how each was attributed."""

    student: object
    pages: tuple[int, ...]
    how: tuple[str, ...]


@dataclass(frozen=True)
class PileSplit:
    """The reports found in a pile and the pages left over, each with its reason."""

    reports: tuple[PileReport, ...]
    unattributed: tuple[tuple[int, str], ...]


@dataclass(frozen=True)
class Layout:
    """A page's look, from its sure words (points): paper ``width`` × ``height``; ``margin``,
    the left text edge (the leftmost x where :data:`MIN_LINE_STARTS` words start within
    2 pt); ``digits``, the median height of plain numbers' boxes (the font size).  ``None``:
    too few words to measure."""

    width: float
    height: float
    margin: float | None
    digits: float | None


def _sure(page: Page):
    return [w for w in page.words if w.confidence >= MIN_CONFIDENCE
            and any(c.isalnum() for c in w.text)]


def page_layout(page: Page) -> Layout:
    """The :class:`Layout` of ``page``."""
    words = _sure(page)
    starts = sorted(w.box.x0 for w in words)
    margin = next((x for i, x in enumerate(starts)
                   if i + MIN_LINE_STARTS <= len(starts)
                   and starts[i + MIN_LINE_STARTS - 1] - x <= 2.0), None)
    heights = [w.box.bottom - w.box.top for w in words if _DIGITS.match(w.text)]
    digits = float(statistics.median(heights)) if len(heights) >= MIN_DIGITS else None
    return Layout(page.width, page.height, margin, digits)


def layout_difference(before: Layout, page: Layout, measured: bool) -> str | None:
    """Why the two layouts are not one report's (Dutch with English), or None.

    ``measured``: a margin or digit height that cannot be measured on one of the pages
    is a reason too (rule 2); else only what was measured on both is compared (rule 1).
    """
    if abs(before.width - page.width) > PAPER_TOLERANCE * before.width or \
            abs(before.height - page.height) > PAPER_TOLERANCE * before.height:
        return (f"ander papier (other paper): {before.width:.0f}×{before.height:.0f} → "
                f"{page.width:.0f}×{page.height:.0f} pt")
    for what, a, b, differs in (
            ("linkermarge (left margin)", before.margin, page.margin,
             lambda a, b: abs(a - b) > MARGIN_TOLERANCE),
            ("cijferhoogte (digit height)", before.digits, page.digits,
             lambda a, b: abs(a - b) > FONT_TOLERANCE * a)):
        if a is None or b is None:
            if measured:
                return f"{what} niet te meten (cannot be measured)"
        elif differs(a, b):
            return f"andere opmaak (other layout): {what} {a:.1f} → {b:.1f} pt"
    return None


def printed_page_number(page: Page) -> int | None:
    """The page number printed alone on the page's top or bottom line (in the top or bottom
    :data:`NUMBER_BAND`, read sure), or None (none, or several)."""
    band = NUMBER_BAND * page.height
    words = _sure(page)
    found = []
    for i, w in enumerate(words):
        m = _PAGE_NUMBER.match(w.text.strip())
        if not m or int(m.group(1)) == 0:
            continue
        footer = w.box.top >= page.height - band
        if not (footer or w.box.bottom <= band):
            continue
        line = [o for o in words if o is not w and o.box.top < w.box.bottom
                and o.box.bottom > w.box.top]
        if len(line) > 1 or (line and line[0].text.casefold() not in _PAGE_WORDS):
            continue
        # nothing of two letters or more beyond it: the page's last (or first) line
        if any(len(o.text) > 1 and (o.box.top > w.box.bottom if footer
                                    else o.box.bottom < w.box.top)
               for o in words):
            continue
        found.append(int(m.group(1)))
    return found[0] if len(found) == 1 else None


def _title_words(page: Page) -> list[str]:
    return sorted({w.text.casefold().strip(":.,;()") for w in page.words}
                  & TITLE_WORDS)


def _order_break(before: set, items: list) -> str | None:
    """Why ``items`` (this page's) do not continue ``before`` (the report's), or None."""
    again = sorted(set(items) & before, key=ITEMS.index)
    if again:
        return f"{', '.join(again)} al gelezen in dat verslag (already read in that report)"
    if not before:
        return None
    for order in (ITEMS, _BY_STAGE):
        if min(order.index(i) for i in items) > max(order.index(i) for i in before):
            return None
    last = max(before, key=ITEMS.index)
    return (f"{min(items, key=ITEMS.index)} komt niet na {last} "
            f"(does not come after {last} in the assignment's order)")


@dataclass
class _Chain:
    """The report the page before belongs to: its student's nr, its items, that page."""

    nr: int
    items: set
    number: int | None
    layout: Layout


def _continues(chain: _Chain, page: Page, number, layout: Layout, items, sure) -> tuple:
    """``(how, "")`` when ``page`` continues ``chain`` by rule 1 or 2, else ``("", why)``."""
    if chain.number is not None and number == chain.number + 1:
        differs = layout_difference(chain.layout, layout, measured=False)
        if differs is None:
            return (f"vervolg: pagina {number} na {chain.number} "
                    f"(continues: page {number} after {chain.number})"), ""
        return "", differs
    numbering = (f"de nummering loopt niet door (the numbering does not continue: "
                 f"pagina {_shown(chain.number)} → {_shown(number)})")
    if not sure:
        return "", f"{numbering}; geen item zeker gelezen (no item read sure)"
    first = [i for i in FIRST_ITEMS if i in items]
    titled = _title_words(page)
    why = (f"{', '.join(first)} staat erop: een eerste pagina? (a first page?)" if first else
           f"titel of gegevens ({', '.join(titled)}): een eerste pagina? (a first page?)"
           if titled else _order_break(chain.items, items)
           or layout_difference(chain.layout, layout, measured=True))
    if why:
        return "", f"{numbering}; {why}"
    shown = ", ".join(sorted(sure, key=ITEMS.index))
    return (f"vervolg: items {shown} na die van het verslag, zelfde opmaak "
            f"(continues: items after the report's, same layout)"), ""


def split_pile(pages, table) -> PileSplit:
    """Attribute every page of a pile (see the module text for the rules)."""
    reports: dict = {}  # student nr → [student, pages, how, items]
    unattributed = []
    chain = None  # the report of the page before
    for page in pages:
        student, reason = identify_student([page], table)
        number, layout = printed_page_number(page), page_layout(page)
        reading = read_pages("", [page])
        items = [r.item for r in reading.readings]
        sure = {r.item for r in withhold_doubtful(reading).readings}
        if student is not None:
            entry = reports.setdefault(student.nr, [student, [], [], set()])
            how = "naam/nr op de pagina (name/nr on the page)"
        elif reason.startswith("geen naam") and chain is not None:
            how, why = _continues(chain, page, number, layout, items, sure)
            entry = reports[chain.nr] if how else None
            reason = f"{reason}; {why}" if why else reason
        else:
            entry = None
        if entry is None:
            unattributed.append((page.number, reason))
            chain = None
            continue
        entry[1].append(page.number)
        entry[2].append(how)
        entry[3].update(items)
        chain = _Chain(entry[0].nr, entry[3], number, layout)
    return PileSplit(tuple(PileReport(s, tuple(p), tuple(h)) for s, p, h, _ in reports.values()),
                     tuple(unattributed))


def _shown(number) -> str:
    return "?" if number is None else str(number)
