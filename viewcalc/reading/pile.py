"""A class's pile of scanned reports, one PDF, split per student.  Pure (pages in, a split out).

Each page is attributed on its own by :func:`~.identify.identify_student`
(name or student number on the page; both, when given, must agree).  Then:

- a page that names one student belongs to that student's report (a student
  named again later — a pile put together out of order — gets those pages too);
- a page that names nobody continues the report of the page **right before
  it** only when that page belongs to a report and the printed page numbers
  continue: the page before shows ``k`` and this one ``k + 1`` (a bare
  number, ``k/n``, ``pagina k``, ``p. k``, ``- k -`` in the top or bottom
  :data:`NUMBER_BAND` of the page, and only one such); a continued page
  continues the chain for the page after it;
- everything else is listed with the reason — two students on one page, a
  name and a number that disagree, an unnumbered page without a name, a
  numbering that jumps — and never guessed.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .identify import identify_student
from .model import Page

#: Share of the page height at the top and at the bottom where a page number is looked for.
NUMBER_BAND = 0.16
_PAGE_NUMBER = re.compile(r"^(?:[-–—(]?)(\d{1,2})(?:/\d{1,2})?(?:[-–—)]?)$")
_PAGE_WORDS = {"pagina", "page", "p.", "blz.", "blz", "pag.", "p"}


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


def printed_page_number(page: Page) -> int | None:
    """The page number printed in the page's top or bottom band, or None (none, or several)."""
    band = NUMBER_BAND * page.height
    margin = [w for w in page.words
              if w.box.bottom <= band or w.box.top >= page.height - band]
    found = set()
    for i, w in enumerate(margin):
        text = w.text.strip()
        m = _PAGE_NUMBER.match(text)
        before = margin[i - 1].text.casefold() if i else ""
        if m and (before in _PAGE_WORDS or _alone(w, margin)):
            found.add(int(m.group(1)))
    return found.pop() if len(found) == 1 else None


def _alone(word, words) -> bool:
    """No other word on the word's line within a few characters (a footer's bare number;
    dashes around it, ``- 3 -``, do not count)."""
    gap = 3 * (word.box.bottom - word.box.top)
    return not any(o is not word and o.text.strip("-–—") and o.box.top < word.box.bottom
                   and o.box.bottom > word.box.top
                   and (o.box.x0 - gap < word.box.x1 and o.box.x1 + gap > word.box.x0)
                   for o in words)


def split_pile(pages, table) -> PileSplit:
    """Attribute every page of a pile (see the module text for the rules)."""
    reports: dict = {}  # student nr → [student, pages, how]
    unattributed = []
    current = None  # nr of the report the page before belongs to, and its printed number
    previous_number = None
    for page in pages:
        student, reason = identify_student([page], table)
        number = printed_page_number(page)
        if student is not None:
            entry = reports.setdefault(student.nr, [student, [], []])
            entry[1].append(page.number)
            entry[2].append("naam/nr op de pagina (name/nr on the page)")
            current, previous_number = student.nr, number
            continue
        named_nobody = reason.startswith("geen naam")
        if named_nobody and current is not None and previous_number is not None \
                and number == previous_number + 1:
            entry = reports[current]
            entry[1].append(page.number)
            entry[2].append(f"vervolg: pagina {number} na {previous_number} "
                            f"(continues: page {number} after {previous_number})")
            previous_number = number
            continue
        if named_nobody and current is not None:
            reason = (f"{reason}; de nummering van het verslag ervoor loopt niet door "
                      f"(pagina {_shown(previous_number)} → {_shown(number)}) "
                      f"(the report before's numbering does not continue)")
        unattributed.append((page.number, reason))
        current = previous_number = None
    return PileSplit(tuple(PileReport(s, tuple(p), tuple(h)) for s, p, h in reports.values()),
                     tuple(unattributed))


def _shown(number) -> str:
    return "?" if number is None else str(number)
