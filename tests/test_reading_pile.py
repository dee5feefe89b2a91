"""Splitting a pile of scanned reports per student: named pages, continuation pages by their
printed numbering, and every other page listed with its reason, never guessed."""
from __future__ import annotations

import pytest

from viewcalc.reading.model import Box, Page, Word
from viewcalc.reading.pile import printed_page_number, split_pile
from viewcalc.table import read_table

H = 842.0


def _page(number, *texts, footer=None, header=None):
    """A page with lines of body text every 20 pt from 80 pt down, an optional footer/header."""
    words, y = [], 80.0
    for line in texts:
        x = 72.0
        for t in line.split():
            words.append(Word(Box(number, x, y, x + 6 * len(t), y + 10), t, 0.95, "ocr"))
            x += 6 * len(t) + 5
        y += 20
    for text, top in ((footer, H - 40), (header, 30)):
        if text:
            x = 290.0
            for t in text.split():
                words.append(Word(Box(number, x, top, x + 6 * len(t), top + 10), t, 0.95, "ocr"))
                x += 6 * len(t) + 5
    return Page(number, 595.0, H, tuple(words), ocr=True)


@pytest.fixture(scope="module")
def table():
    return read_table()


@pytest.mark.parametrize("footer,number", [("2", 2), ("- 3 -", 3), ("-3-", 3), ("2/4", 2),
                                           ("pagina 5", 5), ("p. 7", 7), ("Page 2", 2),
                                           (None, None), ("2 3", None)])
def test_printed_page_numbers(footer, number):
    assert printed_page_number(_page(0, "T = 1 0 0 5", footer=footer)) == number


def test_a_number_in_the_body_is_no_page_number():
    page = _page(0, "T = 1 0 0 5", "a", "b", "c", "d", "2")  # y = 180 pt, below the band
    assert printed_page_number(page) is None
    assert printed_page_number(_page(0, "x", header="3")) == 3


def test_named_pages_and_continued_numbering(table):
    pages = [_page(0, "Verslag Beuselinck nr 1", footer="1"),
             _page(1, "T = 1 0 0 -5", footer="2"),
             _page(2, "P1 = 0.5", footer="3"),
             _page(3, "Verslag Kindt, studentnummer 12", footer="1"),
             _page(4, "R = 0 1", footer="2")]
    split = split_pile(pages, table)
    assert [(r.student.nr, r.pages) for r in split.reports] == [(1, (0, 1, 2)), (12, (3, 4))]
    assert split.unattributed == ()
    assert "2 na 1" in split.reports[0].how[1]


def test_unnamed_pages_are_listed_unless_the_numbering_continues(table):
    pages = [_page(0, "losse bladzijde zonder naam"),            # nothing before it
             _page(1, "Verslag DeWit nr 9", footer="1"),
             _page(2, "vervolg", footer="3"),                   # 1 → 3: a page is missing
             _page(3, "vervolg", footer="4"),                   # after a listed page
             _page(4, "Verslag Lerner nr 13"),                  # named, no number
             _page(5, "vervolg", footer="2")]                   # no number before it
    split = split_pile(pages, table)
    assert [(r.student.nr, r.pages) for r in split.reports] == [(9, (1,)), (13, (4,))]
    listed = dict(split.unattributed)
    assert sorted(listed) == [0, 2, 3, 5]
    assert "1 → 3" in listed[2] and "? → 2" in listed[5]


def test_two_students_or_a_disagreeing_number_are_listed(table):
    pages = [_page(0, "Verslag Beuselinck nr 1", footer="1"),
             _page(1, "Beuselinck en Kindt samen", footer="2"),
             _page(2, "vervolg", footer="3"),                   # the chain broke on page 1
             _page(3, "Kindt nr 3", footer="1")]
    split = split_pile(pages, table)
    assert [(r.student.nr, r.pages) for r in split.reports] == [(1, (0,))]
    listed = dict(split.unattributed)
    assert sorted(listed) == [1, 2, 3]
    assert "meerdere" in listed[1] and "tegen" in listed[3]


def test_a_student_named_again_later_gets_those_pages(table):
    pages = [_page(0, "Kindt nr 12"), _page(1, "DeWit nr 9"), _page(2, "Kindt nr 12 bijlage")]
    split = split_pile(pages, table)
    assert [(r.student.nr, r.pages) for r in split.reports] == [(12, (0, 2)), (9, (1,))]
