"""Splitting a pile of scanned reports per student: named pages, continuation pages by their
printed numbering or by their items on the same layout, and every other page listed with its
reason, never guessed — another student's unnamed first page, a page of another layout, items
going back, a shuffled pile among them."""
from __future__ import annotations

import random

import pytest

from viewcalc.reading.model import Box, Page, Word
from viewcalc.reading.pile import (FONT_TOLERANCE, MARGIN_TOLERANCE, printed_page_number,
                                   split_pile)
from viewcalc.table import read_table

H = 842.0
A4, LETTER = (595.0, H), (612.0, 792.0)
M4 = [["1", "0", "0", "-5"], ["0", "1", "0", "-3"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]


def _page(number, *blocks, footer=None, header=None, margin=72.0, size=10.0, paper=A4,
          confidence=0.95):
    """A page of OCR words: text lines (a string) or labelled matrices (``(label, rows)``)
    from 80 pt down, left edge ``margin``, characters ``size`` pt high; a footer/header."""
    words, y = [], 80.0

    def put(x, top, text):
        words.append(Word(Box(number, x, top, x + 0.6 * size * len(text), top + size), text,
                          confidence, "ocr"))
        return x + 0.6 * size * len(text) + 0.5 * size

    for block in blocks:
        if isinstance(block, str):
            x = margin
            for t in block.split():
                x = put(x, y, t)
            y += 2 * size
            continue
        label, rows = block
        x = margin
        for t in label.split():  # beside the middle of the matrix
            x = put(x, y + 1.5 * size * (len(rows) - 1) / 2, t)
        for row in rows:
            for j, t in enumerate(row):
                put(x + 2 * size + 6 * size * j, y, t)
            y += 1.5 * size
        y += size
    for text, top in ((footer, paper[1] - 40), (header, 30)):
        if text:
            x = 290.0
            for t in text.split():
                x = put(x, top, t)
    return Page(number, paper[0], paper[1], tuple(words), ocr=True)


def _report(numbers, student, **look):
    """A three-page report (numbers ``numbers``): the first names ``student`` (None: nobody)
    above its title and data block, T, R and M_WC,VC; then four matrices; then the rest."""
    first, second, third = numbers
    return [_page(first, "Computergrafieken verslag Deel 1",
                  f"Student: {student}" if student else "Student:",
                  "Gegevens: camera (3, 4, 0)", ("T =", M4), ("R =", M4), ("MWC,VC =", M4),
                  **look),
            _page(second, ("MVC,PC =", M4), ("Tn =", M4), ("Sn =", M4), ("MPC,NC =", M4),
                  **look),
            _page(third, ("MVC,NC =", M4), ("MNC,DC =", M4), "P1,VC = (0.5, 1, 2, 1)",
                  "P2,VC = (1.5, -1, 2, 1)", "Besluit: P1 ligt het dichtst bij de camera",
                  **look)]


def _owners(split):
    return {p: r.student.nr for r in split.reports for p in r.pages}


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


# ---------------------------------------------------------------- page numbers, read sure
def test_a_page_number_must_be_sure_and_alone_on_the_last_line():
    assert printed_page_number(_page(0, "T = 1 0 0 5", footer="2", confidence=0.5)) is None
    # a matrix in the bottom band: its entries are no page number, the footer's is
    low = _page(0, *["x"] * 30, ("T =", M4), footer="4")
    assert any(w.box.top > H * 0.84 and w.text == "0" for w in low.words)
    assert printed_page_number(low) == 4
    assert printed_page_number(_page(0, *["x"] * 30, ("T =", M4))) is None
    assert printed_page_number(_page(0, "x", footer="0")) is None  # no page 0


# ---------------------------------------------------------------- rule 2: items, same layout
def test_unnumbered_pages_continue_by_their_items_on_the_same_layout(table):
    pages = _report((0, 1, 2), "Kindt nr 12") + _report((3, 4, 5), "DeWit nr 9", margin=90.0)
    split = split_pile(pages, table)
    assert _owners(split) == {0: 12, 1: 12, 2: 12, 3: 9, 4: 9, 5: 9}
    assert split.unattributed == ()
    assert "items VC_PC, T_n, S_n, PC_NC" in split.reports[0].how[1]


def test_a_copiers_shift_and_a_pixel_of_font_still_continue(table):
    first, second, third = _report((0, 1, 2), "Kindt nr 12")
    shifted = _report((0, 1, 2), None, margin=72.0 + 0.8 * MARGIN_TOLERANCE,
                      size=10.0 * (1 + 0.8 * FONT_TOLERANCE))[1]
    assert _owners(split_pile([first, shifted, third], table)) == {0: 12, 1: 12, 2: 12}


@pytest.mark.parametrize("look,why", [
    ({"margin": 72.0 + 1.5 * MARGIN_TOLERANCE}, "linkermarge"),
    ({"size": 10.0 * (1 + 1.5 * FONT_TOLERANCE)}, "cijferhoogte"),
    ({"paper": LETTER}, "ander papier")])
def test_a_page_of_another_layout_is_listed(table, look, why):
    """The other student's second page, its items right after the first page's."""
    pages = [_report((0, 1, 2), "Kindt nr 12")[0], _report((0, 1, 2), None, **look)[1]]
    split = split_pile(pages, table)
    assert _owners(split) == {0: 12}
    assert why in dict(split.unattributed)[1]


def test_a_layout_that_cannot_be_measured_is_listed(table):
    words_only = _page(1, "vervolg", "P1,VC = (0.5, 1, 2, 1)")  # one line start, 4 digits
    split = split_pile([_report((0, 1, 2), "Kindt nr 12")[0], words_only], table)
    assert "niet te meten" in dict(split.unattributed)[1]


@pytest.mark.parametrize("blocks,why", [
    # another student's first page without a name: title and data block, T, R, M_WC,VC
    ((), "T, R, WC_VC staat erop"),
    # no title, but it starts with T
    ((("T =", M4), ("MVC,PC =", M4)), "T staat erop"),
    # a title block above later items
    (("Verslag Deel 1", "Gegevens: camera (3, 4, 0)", ("MVC,PC =", M4), ("Tn =", M4)),
     "gegevens, verslag"),
])
def test_another_students_unnamed_first_page_is_listed(table, blocks, why):
    kindt = _report((0, 1, 2), "Kindt nr 12")
    other = _page(3, *blocks) if blocks else _report((3, 4, 5), None)[0]
    split = split_pile(kindt[:1] + [other], table)
    assert _owners(split) == {0: 12}
    assert why in dict(split.unattributed)[3] and "eerste pagina" in dict(split.unattributed)[3]


def test_items_going_back_or_read_twice_are_listed(table):
    first, _, third = _report((0, 2, 1), "Kindt nr 12")
    split = split_pile([first, third, _report((2, 2, 2), None)[1]], table)
    assert _owners(split) == {0: 12, 1: 12}
    assert "VC_PC komt niet na closest" in dict(split.unattributed)[2]
    second = _report((0, 1, 2), None)[1]
    split = split_pile([first, second, _report((2, 2, 2), None)[1]], table)
    assert "VC_PC, T_n, S_n, PC_NC al gelezen" in dict(split.unattributed)[2]


def test_points_stage_by_stage_continue(table):
    first = _report((0, 1, 2), "Kindt nr 12")[0]
    vc = _page(1, ("MVC,PC =", M4), "P1,VC = (0.5, 1, 2, 1)", "P2,VC = (1.5, -1, 2, 1)",
               "P1,NC = (0.5, 1, 2, 1)")
    pc = _page(2, "Verder:", "P1,PC = 0.5 1 2 1", "P2,PC = 1.5 -1 2 1")  # Octave's rows
    split = split_pile([first, vc, pc], table)
    # P1.PC after P1.NC: neither order (P1 then P2, stage by stage) has it → listed
    assert _owners(split) == {0: 12, 1: 12}
    assert "komt niet na" in dict(split.unattributed)[2]
    vc = _page(1, ("MVC,PC =", M4), "P1,VC = (0.5, 1, 2, 1)", "P2,VC = (1.5, -1, 2, 1)")
    assert _owners(split_pile([first, vc, pc], table)) == {0: 12, 1: 12, 2: 12}


def test_an_item_read_unsure_is_no_evidence(table):
    first, second, _ = _report((0, 1, 2), "Kindt nr 12")
    unsure = Page(1, second.width, second.height,
                  tuple(Word(w.box, w.text, 0.5, "ocr") for w in second.words), ocr=True)
    split = split_pile([first, unsure], table)
    assert "geen item zeker gelezen" in dict(split.unattributed)[1]


def test_numbered_pages_of_another_layout_are_listed(table):
    pages = [_report((0, 1, 2), "Kindt nr 12", paper=A4)[0], _page(1, "vervolg", footer="2",
                                                                    paper=LETTER)]
    pages[0] = Page(0, *A4, pages[0].words + _page(0, footer="1").words, ocr=True)
    split = split_pile(pages, table)
    assert _owners(split) == {0: 12} and "ander papier" in dict(split.unattributed)[1]


def test_a_shuffled_pile_of_different_layouts_is_never_misattributed(table):
    """Three students, three layouts, every order of the pile: a page is given to its own
    student or listed; never to another."""
    looks = ({}, {"margin": 90.0}, {"size": 12.0})
    pages, truth = [], {}
    for k, (who, nr) in enumerate((("Kindt nr 12", 12), ("DeWit nr 9", 9),
                                   ("Lerner nr 13", 13))):
        numbers = (3 * k, 3 * k + 1, 3 * k + 2)
        pages += _report(numbers, who, **looks[k])
        truth.update(dict.fromkeys(numbers, nr))
    rng = random.Random(10)
    continued = 0
    for _ in range(20):
        rng.shuffle(pages)
        split = split_pile(pages, table)
        owners = _owners(split)
        assert all(truth[p] == nr for p, nr in owners.items())
        assert len(owners) + len(split.unattributed) == len(pages)
        continued += sum(1 for r in split.reports for h in r.how if h.startswith("vervolg"))
    assert continued > 0  # the rule did attribute pages that followed their own report
