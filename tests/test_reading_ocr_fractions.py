"""Typeset fractions on scanned pages: found by their bars (not a minus, an equals sign, a
table's rule or an underline), read as one word ``num/den``, doubtful when their reads are."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

from reading_support import pdflatex
from scan_support import needs_latex, needs_tesseract, scan_image
from viewcalc.reading import ocr
from viewcalc.reading.model import Box, Word
from viewcalc.reading.ocr_fractions import (READ_HEIGHTS, SURE, Fraction, find_fractions,
                                            fraction_words, lone_parts, stand_in,
                                            take_stand_ins)

FRACTIONS_TEX = r"""\documentclass[a4paper,12pt]{article}
\usepackage{amsmath}
\pagestyle{empty}
\begin{document}
\[ M = \begin{bmatrix} -\frac{5}{2} & 0 & 0\\ 0 & \frac{120}{19} & 1 \end{bmatrix} \]
\[ P = \left(-\frac{25}{36}, \frac{5}{36}, 1\right) \]

Een minteken $a - b = c$ en \underline{1234} onderstreept.

\begin{tabular}{cc} 12 & 34 \\ \hline 56 & 78 \end{tabular}
\qquad
\begin{tabular}{c} 90 \\ \hline 17 \end{tabular}
\end{document}
"""
#: What FRACTIONS_TEX prints as fractions, top to bottom, left to right.
PRINTED = ["\u22125/2", "120/19", "\u221225/36", "5/36"]


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    """The typed fractions scanned at 300 dpi, blurred as a copier does, ready as ocr.py
    reads a page (grey, straightened, brackets lifted)."""
    tex = tmp_path_factory.mktemp("fractions") / "fractions.tex"
    tex.write_text(FRACTIONS_TEX)
    img, dpi, _ = ocr.prepare(scan_image(pdflatex(tex), 300), 300)
    return ocr.despeckle(img, dpi)


def _reading_order(words):
    return sorted(words, key=lambda w: (round(w.box.top / 20), w.box.x0))


@needs_latex
def test_only_the_bars_of_fractions_are_found(page):
    """Four fractions, two sizes; the minus, the equals sign, the underline and both tables'
    rules (digits above and below them) are none."""
    cleaned, _ = ocr.lift_brackets(page, 300)
    found = find_fractions(cleaned, 300)
    assert len(found) == len(PRINTED)
    in_order = sorted(found, key=lambda f: (round(f.bar[1] / 50), f.bar[0]))
    assert [f.sign is not None for f in in_order] == [True, False, True, False]
    assert len({round(f.bar[1] / 50) for f in found}) == 3  # two matrix rows, one tuple
    for f in found:
        assert not f.stray
        # the box is centred on the bar and holds both parts
        x0, top, x1, bottom = f.box
        middle = (f.bar[1] + f.bar[3]) / 2
        assert abs((top + bottom) / 2 - middle) <= 1
        assert top <= f.numerator[1] and f.denominator[3] <= bottom
        assert x0 <= min(f.numerator[0], f.denominator[0], f.bar[0])


@needs_tesseract
@needs_latex
def test_a_scanned_fraction_is_one_word_as_typed(page):
    """The page read end to end: every sure fraction word is the fraction printed there, and
    the fractions' stand-ins leave no zero behind."""
    words = ocr.ocr_page_image(page, 300, 0, "fractions").words
    fractions = [w for w in words if "/" in w.text]
    sure = [w.text.strip("(),;") for w in _reading_order(fractions)
            if w.confidence >= ocr.MIN_CONFIDENCE]
    assert set(sure) <= set(PRINTED)
    assert len(sure) >= 3
    # the matrix's row 2 reads 0, 120/19, 1: no stand-in zero where a fraction stood
    for f in fractions:
        assert not [w for w in words if w is not f and w.text.strip("(),;") in ("0", "O")
                    and f.box.x0 < (w.box.x0 + w.box.x1) / 2 < f.box.x1
                    and f.box.top < (w.box.top + w.box.bottom) / 2 < f.box.bottom]


def _drawn(bar_width=30, above=True, below=True, rule_thick=3):
    """A bar with a digit-sized blot above and below it (or not), on white paper."""
    img = Image.new("L", (200, 160), 255)
    d = ImageDraw.Draw(img)
    d.rectangle((80, 80, 80 + bar_width - 1, 80 + rule_thick - 1), fill=0)
    if above:
        d.rectangle((87, 50, 101, 74), outline=0, width=3)  # a 0 as a box: 15 × 25
    if below:
        d.rectangle((87, 89, 101, 113), outline=0, width=3)
    return np.asarray(img)


def test_a_bar_with_digits_over_and_under_it_is_a_fraction():
    found = find_fractions(_drawn(), 300)
    assert len(found) == 1
    assert found[0].numerator[3] <= 80 <= found[0].denominator[1]
    assert found[0].sign is None


@pytest.mark.parametrize("kind", ["minus", "underline", "overline", "rule"])
def test_a_bar_without_its_two_parts_is_no_fraction(kind):
    """A minus has nothing over and under it, an underline nothing under it; a table's rule is
    far longer than the digits it parts."""
    grey = {"minus": _drawn(above=False, below=False), "underline": _drawn(below=False),
            "overline": _drawn(above=False), "rule": _drawn(bar_width=120)}[kind]
    assert find_fractions(grey, 300) == []


def test_a_thick_stroke_is_no_bar():
    assert find_fractions(_drawn(rule_thick=9), 300) == []


def _fraction(sign=False, stray=False):
    return Fraction((80, 80, 110, 83), (87, 50, 102, 75), (87, 89, 102, 114),
                    (50, 80, 70, 83) if sign else None, stray)


def _reads(texts, confidence=0.95):
    """Words as :func:`fraction_words` gets them: per read height, numerator then denominator."""
    return [[Word(Box(0, 0, 0, 10, 10), t, confidence, "ocr")] if t else [] for t in texts]


@pytest.mark.parametrize("texts, text, sure", [
    (["5", "2"] * len(READ_HEIGHTS), "\u22125/2", True),
    (["5", "2", "", "2", "5", "2"], "\u22125/2", True),     # one read found nothing: two agree
    (["5", "2", "5", "2", "6", "2"], "\u22125/2", False),   # one read says otherwise
    (["5", "2", "", "2", "", "2"], "\u22125/2", False),     # the numerator read once only
    (["5.", "2"] * len(READ_HEIGHTS), "\u22125./2", False),  # not digits only
])
def test_a_fraction_is_sure_only_when_its_reads_agree(texts, text, sure):
    (word,) = fraction_words([_fraction(sign=True)], _reads(texts), 0, 0.24, 0.8)
    assert word.text == text
    assert word.confidence == (SURE if sure else 0.0)
    # the sign's left end to the bar's right one, the numerator's top to the denominator's foot
    assert word.box.x0 == pytest.approx(50 * 0.24) and word.box.x1 == pytest.approx(110 * 0.24)
    assert word.box.top <= 50 * 0.24 and word.box.bottom >= 114 * 0.24


def test_a_doubtful_numerator_makes_the_fraction_doubtful():
    texts = ["5", "2"] * len(READ_HEIGHTS)
    (low,) = fraction_words([_fraction()], _reads(texts, confidence=0.6), 0, 1.0, 0.8)
    (stray,) = fraction_words([_fraction(stray=True)], _reads(texts), 0, 1.0, 0.8)
    assert low.confidence == 0.0 and stray.confidence == 0.0


def _word(text, x0, x1, top=60, bottom=100):
    return Word(Box(0, x0, top, x1, bottom), text, 0.97, "ocr")


def test_a_stand_in_gives_its_brackets_and_separators_to_its_fraction():
    fractions = [_word("\u22125/2", 100, 140, 40, 120), _word("7/2", 200, 230, 40, 120)]
    words = [_word("(0,", 90, 130), _word("0,1)", 205, 260), _word("P", 10, 30)]
    kept, taken = take_stand_ins(words, fractions)
    assert [w.text for w in taken] == ["(\u22125/2,", "7/2,"]
    assert all(w.confidence == 0.97 for w in taken)
    assert sorted(w.text for w in kept) == ["1)", "P"]
    assert next(w for w in kept if w.text == "1)").box.x0 >= 230  # after its fraction


@pytest.mark.parametrize("text", ["))", "10", "0,0", "5"])
def test_a_word_over_a_fraction_that_is_not_its_stand_in_makes_it_doubtful(text):
    """No zero of a stand-in stays a number, and no misread piece (``))`` for ``1)``) ends a
    tuple early."""
    fraction = _word("7/2", 100, 140, 40, 120)
    pieces = {"))": "0,))"}.get(text, text)
    kept, (taken,) = take_stand_ins([_word(pieces, 95, 160)], [fraction])
    assert kept == [] and taken.confidence == 0.0


def test_the_stand_in_is_a_ring_where_the_fraction_was():
    grey = _drawn()
    (f,) = find_fractions(grey, 300)
    out = stand_in(grey, [f])
    x0, top, x1, bottom = f.box
    inside = out[top:bottom, x0:x1] < 128
    assert inside.any()
    assert not inside[:, :2].any() and not inside[:, -2:].any()  # only the ring, centred
    assert (out < 128).sum() < (grey < 128).sum()


def test_ink_beside_a_bars_ends_is_no_part():
    """Glyphs just past a dash's ends, over and under it (a Word table's cells): no fraction,
    and no error."""
    img = Image.fromarray(_drawn(above=False, below=False))
    d = ImageDraw.Draw(img)
    d.rectangle((111, 50, 125, 74), outline=0, width=3)
    d.rectangle((111, 89, 125, 113), outline=0, width=3)
    assert find_fractions(np.asarray(img), 300) == []


def test_a_point_after_a_stand_in_is_its_comma():
    """A fraction has no decimal point: ``0.`` after it is the tuple's comma read small."""
    _, (taken,) = take_stand_ins([_word("0.", 95, 145)], [_word("38/39", 100, 140, 40, 120)])
    assert taken.text == "38/39," and taken.confidence == 0.97


RADICALS_TEX = r"""\documentclass[a4paper,12pt]{article}
\usepackage{amsmath}
\pagestyle{empty}
\begin{document}
\[ P = \left(2, -\frac{3\sqrt{5}}{5}, -\frac{9\sqrt{5}}{5}, 1\right) \]
\[ Q = \left(6, -\frac{9\sqrt{5}}{5}, -1.4160, \frac{9\sqrt{5}}{5}\right) \]
\[ R = \begin{bmatrix} 1 & 0 & 0\\ 0 & \frac{2\sqrt{5}}{5} & -\frac{\sqrt{5}}{5}\\
   0 & \frac{\sqrt{5}}{5} & \frac{2\sqrt{5}}{5} \end{bmatrix} \qquad
   S = \left(\frac{3}{7}, \frac{6}{35}, \frac{1640}{7}\right) \]
\end{document}
"""


@needs_latex
@pytest.mark.parametrize("dpi", [200, 300])
def test_a_fraction_over_a_radical_is_read_as_one_or_never_sure(tmp_path, dpi):
    """Every fraction whose numerator holds a radical (its bar over the digit, its check mark
    left of it, taller than the digits beside it) is read as a radical (its coefficient and
    radicand apart) or stray, whatever the scan's resolution; the plain fractions beside them
    are neither (a radical in the matrix's tight rows may be found as no fraction at all:
    then tesseract's read of it is doubted as any other)."""
    tex = tmp_path / "radicals.tex"
    tex.write_text(RADICALS_TEX)
    img, page_dpi, _ = ocr.prepare(scan_image(pdflatex(tex), dpi), dpi)
    cleaned, _ = ocr.lift_brackets(ocr.despeckle(img, page_dpi), page_dpi)
    found = find_fractions(cleaned, page_dpi)
    plain = [f for f in found if not f.stray and f.radical is None]
    assert len(found) - len(plain) == 8  # the eight radicals
    # the displayed ones (the two tuples, a coefficient each) are read
    displayed = [f for f in found if f.bar[1] < 900]
    assert len(displayed) == 4
    assert all(f.radical and f.radical[0] and not f.stray for f in displayed)
    # of 3/7, 6/35, 1640/7 right of the matrix, on its middle row, two at least
    assert 2 <= len(plain) <= 3
    row = [g for g in found if abs(g.bar[1] - plain[0].bar[1]) < 10]
    assert all(f.bar[0] > max(g.bar[2] for g in row if g.stray) for f in plain)


def test_a_digit_broken_by_a_light_row_is_joined():
    """The top of a numerator's digit the scan's blur left apart (a blank row through it) is
    the digit's: the part reaches up to it and, as tall as the denominator, is sure."""
    grey = _drawn()
    grey = grey.copy()
    grey[56, :] = 255  # a light row through the numerator's box
    (f,) = find_fractions(grey, 300)
    assert f.numerator[1] == 50 and not f.stray
    grey[56:60, :] = 255  # four rows: two things, not one digit
    assert all(f.stray or f.numerator[1] > 56 for f in find_fractions(grey, 300))


def test_a_part_read_once_is_read_again():
    """A part two of whose three reads found nothing is read again on its own; one read a
    part never found at all, of a stray fraction, is not (never sure anyway)."""
    reads = _reads(["5", "2", "", "2", "", "2"])
    assert lone_parts([_fraction()], reads) == [0]
    assert lone_parts([_fraction(stray=True)], reads) == []
    assert lone_parts([_fraction()], _reads(["5", "2", "5", "", "", "2"])) == []


@pytest.mark.parametrize("text, taken, kept", [
    # a tuple's commas all read as points after the stand-ins: a fraction has no point
    ("0.0.0.1)", ["\u221225/26,", "35/52,", "677/247,"], ["1)"]),
    # a stand-in's ring read as a copyright sign, a Q (a big one), or as two round marks
    ("\u00a9,0,0,1)", ["\u221225/26,", "35/52,", "677/247,"], ["1)"]),
    ("O0,0,0,1)", ["\u221225/26,", "35/52,", "677/247,"], ["1)"]),
    ("Q,0,0,1)", ["\u221225/26,", "35/52,", "677/247,"], ["1)"]),
])
def test_a_stand_in_read_otherwise_is_still_its_fractions(text, taken, kept):
    fractions = [_word("\u221225/26", 100, 140, 40, 120), _word("35/52", 150, 190, 40, 120),
                 _word("677/247", 200, 250, 40, 120)]
    out, got = take_stand_ins([_word(text, 105, 280)], fractions)
    assert [w.text for w in got] == taken and all(w.confidence == 0.97 for w in got)
    assert [w.text for w in out] == kept


@pytest.mark.parametrize("text", ["0.5", "0.0.5.0"])
def test_a_point_that_may_be_a_numbers_is_no_separator(text):
    """``0.5`` beside a fraction whose stand-in tesseract lost, or ``0.0.5.0`` over two (a
    tuple's ``0.5`` between them): the point may be the number's, so the word does not match
    the fractions under it."""
    fractions = [_word("3/7", 100, 140, 40, 120), _word("6/35", 150, 190, 40, 120)]
    _, got = take_stand_ins([_word(text, 105, 200)], fractions)
    assert all(w.confidence == 0.0 for w in got)


def test_a_commas_long_box_over_a_stand_in_leaves_it_to_its_own_word():
    """``(1,`` whose comma tesseract boxed on over the next fraction's ring, which ``0,``
    reads: ``(1,`` is a word beside the fraction, the fraction its stand-in's; a word with
    no stand-in over a fraction nobody's stand-in takes still makes it doubtful."""
    fraction = _word("\u22121/5", 120, 140, 40, 120)
    words = [_word("(1,", 90, 138), _word("0,", 124, 150)]
    kept, (taken,) = take_stand_ins(words, [fraction])
    assert [w.text for w in kept] == ["(1,"] and taken.text == "\u22121/5,"
    assert taken.confidence == 0.97
    kept, (taken,) = take_stand_ins(words[:1], [fraction])
    assert kept == [] and taken.confidence == 0.0


def _corpus_page(name, number):
    """A page of the corpus's scan, as ocr.py reads it (straightened, brackets lifted)."""
    from pypdf import PdfReader
    page = PdfReader(str(Path(__file__).parent / "corpus" / "scans" / name)).pages[number]
    img, dpi = ocr._scanned_image(page, float(page.mediabox.width), float(page.mediabox.height))
    img, dpi, _ = ocr.prepare(img, dpi)
    return ocr.lift_brackets(ocr.despeckle(img, dpi), dpi)[0], dpi


def test_a_radical_is_read_in_its_place_or_not_at_all():
    """The corpus's scan of ``\\frac{9\\sqrt5}{5}`` and its kin at 200 dpi: the radical, taller
    than the 5 under the bar, once made the numerator be cut to the denominator's height,
    which left the sign's bar out (read ``95/5``, sure at one height).  Each radical is now
    read as its coefficient and radicand apart, its sign as any fraction's; with its
    coefficient's digit touching its check mark (one piece: the coefficient may be lost) it
    is stray."""
    cleaned, dpi = _corpus_page("08-latex-frac-200dpi.pdf", 2)
    found = sorted(find_fractions(cleaned, dpi), key=lambda f: (f.bar[1] // 30, f.bar[0]))
    # −3√5/5, −9√5/5; −9√5/5, 9√5/5; 2√5/3; −2/5
    assert [(f.radical is not None, f.sign is not None, f.stray) for f in found] == [
        (True, True, False), (True, True, False), (True, True, False), (True, False, False),
        (True, False, False), (False, True, False)]
    for f in found[:5]:
        (cx0, _, cx1, _), (rx0, rtop, rx1, rbottom) = f.radical
        assert f.numerator[0] <= cx0 < cx1 < rx0 < rx1 <= f.numerator[2]  # coefficient, √, r
        assert f.numerator[1] < rtop and rbottom <= f.numerator[3]  # the bar over the radicand
        assert f.parts == [f.radical[0], f.radical[1], f.denominator]
    f = found[3]
    touched = cleaned.copy()
    (cx0, ctop, cx1, cbottom), (rx0, _, _, _) = f.radical
    touched[ctop + 10:cbottom - 10, cx1 - 1:rx0 - 20] = 0  # the 9 run into the check mark
    (again,) = [g for g in find_fractions(touched, dpi) if g.bar == f.bar]
    assert again.radical is None and again.stray


def test_a_radicals_parts_make_one_word():
    """Coefficient, radicand and denominator read as any parts (two reads agreeing, sure):
    ``−9√5/5``; without a coefficient ``√5/5``; a doubtful radicand makes it doubtful."""
    nine = Fraction((80, 80, 160, 83), (82, 30, 158, 75), (110, 89, 125, 114),
                    (50, 80, 70, 83), False, ((82, 42, 100, 75), (140, 42, 158, 75)))
    alone = replace(nine, sign=None, radical=(None, (140, 42, 158, 75)))
    reads = _reads(["9", "5", "5", "5", "3"] * len(READ_HEIGHTS))  # nine's 3 parts, alone's 2
    words = fraction_words([nine, alone], reads, 0, 1.0, 0.8)
    assert [(w.text, w.confidence) for w in words] == [("\u22129\u221a5/5", SURE),
                                                       ("\u221a5/3", SURE)]
    texts = ["9", "5", "5", "5", "3", "9", "6", "5", "5", "3", "9", "", "5", "5", "3"]
    assert [w.confidence for w in fraction_words([nine, alone], _reads(texts), 0, 1.0, 0.8)
            ] == [0.0, SURE]


@needs_latex
def test_a_radicals_bar_past_its_radicand_or_a_gap_in_it_is_doubted(tmp_path):
    """A radical's bar that runs on a digit's width past its radicand (a last digit run into
    the bar reads so), or a gap a digit wide inside the radicand: the radical is stray, never
    read short (``√1`` for ``√15``); the same radical set plainly is read."""
    tex = tmp_path / "long.tex"
    tex.write_text(r"""\\documentclass[a4paper,12pt]{article}
\\pagestyle{empty}
\\begin{document}
\\[ \\left(\\frac{2\\sqrt{5\\hphantom{1}}}{5}, \\frac{2\\sqrt{1\\hphantom{1}5}}{5},
   \\frac{2\\sqrt{15}}{5}\\right) \\]
\\end{document}
""".replace("\\\\", "\\"))
    img, dpi, _ = ocr.prepare(scan_image(pdflatex(tex), 200), 200)
    cleaned, _ = ocr.lift_brackets(ocr.despeckle(img, dpi), dpi)
    found = sorted(find_fractions(cleaned, dpi), key=lambda f: f.bar[0])
    *odd, plain = found
    assert plain.radical is not None and not plain.stray  # 2√15/5, its radicand's two digits
    assert plain.radical[1][2] - plain.radical[1][0] > 1.2 * plain.digit_height
    assert odd and all(f.stray and f.radical is None for f in odd)  # or found as no fraction
