"""Grids from OCR'd words (hand-made pages): what OCR adds between and inside a grid's rows that
is no text — a row's commas read as a line of their own, a table's vertical rule read as ``|``,
a speck read as ``_`` — does not break it; a word there still does."""
from __future__ import annotations

from viewcalc.reading import ocr, read_pages
from viewcalc.reading.model import Box, Page, Word

T = [["1", "0", "0", "-3"], ["0", "1", "0", "-5"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]
COLS = (150, 200, 250, 300)


def _word(x0, top, text, height=9.0, width=None):
    width = 5.0 * len(text) if width is None else width
    return Word(Box(0, x0, top, x0 + width, top + height), text, 0.99, "ocr")


def _rows(rows, top=120, pitch=15, cols=COLS, text=lambda v: v):
    return [_word(x, top + pitch * n, text(v)) for n, row in enumerate(rows)
            for x, v in zip(cols, row)]


def _read(words):
    return ocr.withhold_doubtful(read_pages("s.pdf", [Page(0, 595, 842, tuple(words), ocr=True)]))


def _label(top=140):
    return [_word(90, top, "T"), _word(100, top, "=")]


def test_a_row_commas_read_as_a_line_below_it_do_not_end_the_grid():
    """numpy's ``[[ 1., 0., …`` with the first row's commas read apart, on a line of their own
    just below it: still one 4×4 grid."""
    words = _label() + _rows(T, text=lambda v: v + ".,")
    words += [_word(x + 12, 127, ",", height=3.0) for x in COLS[:2]]
    assert _read(words).values() == {"T": T}


def test_a_word_between_two_rows_still_ends_the_grid():
    words = _label() + _rows(T) + [_word(200, 127, "en", height=6.0)]
    reading = _read(words)
    assert reading.values() == {}
    assert any(u.reason.startswith("T =") for u in reading.unplaced)   # listed, not guessed


def test_a_speck_read_as_an_underscore_between_rows_does_not_end_the_grid():
    words = _label() + _rows(T) + [_word(280, 131, "_", height=1.2, width=1.2)]
    assert _read(words).values() == {"T": T}


def test_a_table_rule_read_as_a_bar_between_two_cells_does_not_split_the_row():
    """A Word table's vertical rule, read as one ``|`` beside a cell of one row (its pieces on
    the other rows not read): the row stays one run of four."""
    words = _label() + _rows(T) + [_word(290, 132, "|", height=13.0, width=4.5)]
    assert _read(words).values() == {"T": T}


def test_bars_on_every_row_are_a_bracket_between_two_matrices():
    """The same bar on every row (two side-by-side matrices' brackets): the rows split there,
    and no 4×4 is read."""
    bars = [_word(230, 118 + 15 * n, "|", height=13.0, width=4.5) for n in range(4)]
    reading = _read(_label() + _rows(T) + bars)
    assert "T" not in reading.values()


def test_a_lone_bar_on_a_typed_page_is_still_a_bracket():
    words = [Word(w.box, w.text) for w in _label() + _rows(T) +
             [_word(230, 133, "|", height=13.0, width=4.5)]]
    reading = read_pages("t.pdf", [Page(0, 595, 842, tuple(words))])
    assert "T" not in reading.values()
