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


def _table(nc_first_end: str):
    """A Word results table (rows stages, columns P1 and P2) whose NC cells wrap onto a second
    line; ``nc_first_end``: P1's last NC number as OCR read it there."""
    words = [_word(235, 100, "P1"), _word(380, 100, "P2")]
    for top, stage, p1, p2 in ((115, "VC", "(0,4472; 1; -3,1305; 1)", "(2,2361; 2; -4,4721; 1)"),
                               (130, "PC", "(0,4472; 1; 1,5179; 3,1305)",
                                "(2,2361; 2; 3,1034; 4,4721)")):
        words.append(_word(91, top, stage))
        for x0, cell in ((235, p1), (380, p2)):
            for part in cell.split():
                words.append(_word(x0, top, part))
                x0 += 5.0 * len(part) + 4
    words += [_word(91, 145, "NC"), _word(235, 145, "(0,1789;"), _word(280, 145, "-0,2261;"),
              _word(325, 145, "1,5179;"), _word(380, 145, "(0,8944;"), _word(425, 145, "-0,0944;"),
              _word(470, 145, "3,1034;"), _word(234, 158, nc_first_end), _word(378, 158, "4,4721)")]
    return _read(words)


def test_a_wrapped_cell_whose_close_ocr_lost_ends_at_the_next_cells_column():
    """``(0,1789; -0,2261; 1,5179;`` over ``3,1305`` — its ``)`` lost, the word running on into
    the next cell's ``4,4721)``: the cell ends at that cell's column, both points read."""
    values = _table("3,1305").values()
    assert values["P1.NC"] == ["0,1789", "-0,2261", "1,5179", "3,1305"]
    assert values["P2.NC"] == ["0,8944", "-0,0944", "3,1034", "4,4721"]
    assert values["P2.PC"] == ["2,2361", "2", "3,1034", "4,4721"]


def test_a_wrapped_cell_ending_in_a_separator_is_not_closed():
    """``3,1305;``: a number after it was lost too — P1's NC is not read (nor P2's, whose
    start it would swallow)."""
    values = _table("3,1305;").values()
    assert "P1.NC" not in values and "P2.NC" not in values
    assert values["P2.PC"] == ["2,2361", "2", "3,1034", "4,4721"]


def _numpy_point(first: str, last: str):
    """numpy's ``p2_dc =`` over ``[ 187.17478834 -244.88824081 0.30698723 1.]``, its ``[`` set
    apart from the first number and read ``first``, its ``1.]`` read ``last``."""
    words = [_word(65, 100, "p2_dc"), _word(95, 100, "="), _word(67, 112, first, width=3.0),
             _word(77, 112, "187.17478834"), _word(144, 112, "-244.88824081"),
             _word(233, 112, "0.30698723"), _word(307, 112, last)]
    return _read(words).values()


def test_a_brace_ocr_read_for_numpys_bracket_opens_the_row():
    assert _numpy_point("{", "1.]") == {"P2.DC": ["187.17478834", "-244.88824081", "0.30698723",
                                                 "1"]}


def test_a_row_opened_by_a_brace_that_does_not_close_is_no_point():
    assert _numpy_point("{", "1.") == {}


S_N = [["0.3333", "0", "0", "0"], ["0", "0.6667", "0", "0"], ["0", "0", "1.0000", "0"],
       ["0", "0", "0", "1.0000"]]
OCTAVE_COLS = (81, 128, 175, 222)


def _octave_pages(rows_after):
    """Octave's ``Sn =`` / ``Diagonal Matrix`` with two rows at the foot of a page (its number
    below them) and ``rows_after`` at the top of the next."""
    right = lambda v: 30 - 5.0 * len(v)   # noqa: E731  (Octave right-aligns its columns)
    first = [_word(66, 710, "Sn"), _word(80, 710, "="), _word(66, 734, "Diagonal"),
             _word(112, 734, "Matrix"), _word(296, 800, "1")]
    first += [_word(x + right(v), 758 + 12 * n, v) for n, row in enumerate(S_N[:2])
              for x, v in zip(OCTAVE_COLS, row)]
    second = [_word(x + right(v), 70 + 12 * n, v) for n, row in enumerate(rows_after)
              for x, v in zip(OCTAVE_COLS, row)]
    second += [_word(66, 120, ">>"), _word(81, 120, "Mp"), _word(66, 132, "Mp"),
               _word(81, 132, "=")]
    return ocr.withhold_doubtful(read_pages("s.pdf", [
        Page(0, 595, 842, tuple(first), ocr=True), Page(1, 595, 842, tuple(second), ocr=True)]))


def test_a_diagonal_matrix_broken_by_a_page_break_is_joined():
    reading = _octave_pages(S_N[2:])
    assert reading.values() == {"S_n": S_N}
    assert "vervolg op pagina 2" in reading.reading("S_n").evidence


def test_rows_after_a_page_break_that_do_not_complete_the_matrix_are_not_joined():
    reading = _octave_pages(S_N[1:])   # 2 + 3 rows: no 4×4, nothing read
    assert reading.values() == {}
    assert any(u.reason.startswith("Sn =") for u in reading.unplaced)
