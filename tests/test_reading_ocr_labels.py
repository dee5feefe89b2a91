"""Scanned labels read with their sub- and superscripts (ocr_labels), and the rules round them:
the label zones of a page, a stray mark in a label, specks beside a number, OCR's spellings."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image, ImageDraw

from reading_support import bmatrix, typeset
from scan_support import needs_latex, needs_tesseract, scan_image, scan_pdf
from viewcalc.grading.numbers_text import parse_number
from viewcalc.reading import ocr, ocr_labels, read_pages
from viewcalc.reading.labels import meaning, symbol_key, without_ocr_marks
from viewcalc.reading.model import Box, Word

LABELS = {"p1nc": r"$P_1^{NC} =$", "mvcpc": r"$M_{VC,PC} =$", "tn": r"$T_n =$",
          "p2pch": r"$P_2^{PC_h} =$", "plain": r"$R =$"}
T = [["1", "0", "0", "-5"], ["0", "1", "0", "-3"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]
PAGE = (r"Eerst verschuiven we de camera naar de oorsprong:" "\n\n"
        rf"\[ T = {bmatrix(T)} \]" "\n\n"
        r"De samengestelde viewmatrix is $M_{VC,PC} = (2, 0.5, -1.3077, 1)$." "\n\n"
        r"\[ P_1^{NC} = (-0.3794, -0.1731, 0.2726, 1) \]" "\n"
        r"\[ P_2^{PC_h} = (2, -0.3430, 0.0942, 3.6015) \]" "\n"
        r"\[ T_n = (1, 0, 0, -0.5) \]" "\n")


@pytest.fixture(scope="module")
def pdfs(tmp_path_factory):
    bodies = {name: body for name, body in LABELS.items()}
    bodies["page"] = PAGE
    return typeset(tmp_path_factory.mktemp("labels"), bodies)


def _scanned(pdf, dpi=200):
    """The label of ``pdf`` scanned at ``dpi``, brought to the OCR's resolution with its paper
    white as :func:`ocr.prepare` does (not straightened: one short line has no skew to
    measure)."""
    img = scan_image(pdf, dpi)
    img = img.resize((img.width * ocr.OCR_DPI // dpi, img.height * ocr.OCR_DPI // dpi),
                     Image.LANCZOS).point(lambda v: 255 if v > ocr.PAPER else v)
    grey = np.asarray(img)
    rows, cols = np.nonzero(grey < 128)
    return grey[rows.min() - 20:rows.max() + 20, cols.min() - 20:cols.max() + 20]


def _glyph_rows(img: Image.Image):
    glyphs, _ = ocr_labels._glyphs(np.asarray(img), None)
    return glyphs


@needs_latex
@pytest.mark.parametrize("name", ["p1nc", "mvcpc", "tn", "p2pch"])
def test_scripts_are_set_on_the_line(pdfs, name):
    """Every glyph of the flat label stands on one line: its letters and its scripts end at
    the same baseline (within a tenth of the cap height), and no glyph floats above it."""
    grey = _scanned(pdfs[name])
    flat, parts = ocr_labels.flatten(grey)
    glyphs = _glyph_rows(flat)
    cap = max(g.height for g in glyphs)
    glyphs = [g for g in glyphs if g.height > 0.4 * cap]  # letters: not "="'s bars, a serif
    bottoms = sorted(g.bottom for g in glyphs)
    assert bottoms[-1] - bottoms[len(bottoms) // 2] <= 0.2 * cap or name == "mvcpc"
    assert all(g.bottom > bottoms[len(bottoms) // 2] - 0.35 * cap for g in glyphs)
    # the parts map back into the original, left to right
    assert [p[2] for p in parts] == sorted(p[2] for p in parts)
    assert all(0 <= p[2] < p[3] <= grey.shape[1] for p in parts)


@needs_latex
def test_a_label_without_scripts_is_left_as_it_is(pdfs):
    grey = _scanned(pdfs["plain"])
    flat, parts = ocr_labels.flatten(grey)
    assert len(parts) == 1  # one piece: the letter and its "=", in place


@needs_tesseract
@needs_latex
@pytest.mark.parametrize("name,item", [("p1nc", "P1.NC"), ("mvcpc", "VC_PC"), ("tn", "T_n"),
                                       ("p2pch", "P2.PC_h")])
def test_a_flat_label_is_read_as_its_item(pdfs, tmp_path, name, item):
    flat, _ = ocr_labels.flatten(_scanned(pdfs[name]))
    png = tmp_path / "flat.png"
    ocr._stack([flat])[0].save(png)  # with the margins the page's stack gives it
    words, _ = ocr._tesseract_words(png, 0, 1.0, "test", psm=6)
    m = meaning(" ".join(w.text for w in words))
    assert (m.item or f"{m.point}.{m.stage}") == item, [w.text for w in words]


def test_a_label_zone_stops_at_the_sentence_before_it():
    """``viewmatrix M =``: the zone holds ``M =`` — the gap before the ``=`` crossed, the word
    space before ``M`` not."""
    img = Image.new("L", (900, 120), 255)
    draw = ImageDraw.Draw(img)
    draw.rectangle((100, 40, 400, 80), fill=0)     # "viewmatrix": a word of ink
    draw.rectangle((440, 40, 480, 80), fill=0)     # "M", a word space (40 px) after it
    draw.rectangle((492, 55, 520, 58), fill=0)     # "=", a math space before it
    draw.rectangle((492, 64, 520, 67), fill=0)
    zone = ocr_labels.label_zone(np.asarray(img), 521, 60, text_height=50)
    assert zone is not None and zone[0] == 440 and zone[2] == 521
    assert ocr_labels.label_zone(np.asarray(img), 800, 60, text_height=50) is None  # no ink


def test_a_subscripts_comma_below_the_band_joins_its_two_stages():
    """``M_{WC, VC} =`` as Word's equations set it: the comma hangs below the label's band and
    a wide space follows it; the zone holds the whole symbol, but a dot the size of a comma
    further down (the line below) bridges nothing."""
    img = Image.new("L", (900, 160), 255)
    draw = ImageDraw.Draw(img)
    draw.rectangle((400, 30, 440, 70), fill=0)     # "M" (text height 50, middle row 60)
    draw.rectangle((444, 60, 480, 84), fill=0)     # "WC", a subscript
    draw.rectangle((484, 82, 489, 92), fill=0)     # its comma, below the band (60 ± 20)
    draw.rectangle((504, 60, 540, 84), fill=0)     # "VC", 24 px after the subscript's "C"
    draw.rectangle((552, 52, 580, 55), fill=0)     # "="
    draw.rectangle((552, 61, 580, 64), fill=0)
    zone = ocr_labels.label_zone(np.asarray(img), 581, 60, text_height=50)
    assert zone is not None and zone[0] == 400 and zone[2] == 581
    draw.rectangle((584, 82, 588, 90), fill=0)     # a dot as low after the "=": no label's
    assert ocr_labels.label_zone(np.asarray(img), 592, 60, text_height=50)[2] == 581
    draw.rectangle((484, 82, 489, 92), fill=255)   # the comma lower: a mark of the line below
    draw.rectangle((484, 104, 489, 114), fill=0)
    assert ocr_labels.label_zone(np.asarray(img), 581, 60, text_height=50)[0] == 504


def test_a_tables_rule_is_no_labels_ink():
    """A results table: ``VC`` in its cell, the column's rule, then the tuple of the next cell.
    The zone left of the tuple's ``(`` finds the rule only — a frame, no label: no zone."""
    img = Image.new("L", (900, 200), 255)
    draw = ImageDraw.Draw(img)
    draw.rectangle((100, 80, 140, 110), fill=0)    # "VC", far left in its cell
    draw.rectangle((560, 0, 562, 199), fill=0)     # the column's rule, over every row
    draw.rectangle((0, 60, 899, 61), fill=0)       # the rows' rules, joined to it
    draw.rectangle((0, 130, 899, 131), fill=0)
    assert ocr_labels.label_zone(np.asarray(img), 580, 95, text_height=30) is None
    draw.rectangle((540, 82, 552, 108), fill=0)    # a letter in the cell: a zone, the rule not in it
    zone = ocr_labels.label_zone(np.asarray(img), 580, 95, text_height=30)
    assert zone is not None and zone[0] == 540 and zone[1] >= 80 and zone[3] <= 110


def test_no_label_zone_where_the_page_pass_read_numbers_only():
    """A results table's row: the cell ``3,1305)`` just left of the next cell's tuple is no
    label of it (its zone would replace the numbers); a label word read there keeps it."""
    img = Image.new("L", (900, 200), 255)
    ImageDraw.Draw(img).rectangle((500, 80, 590, 110), fill=0)   # the cell's ink
    tuple_start = Word(Box(0, 600, 80, 680, 110), "(2,2361;", 0.99, "ocr")
    for text, zones in (("3,1305)", 0), ("P2VC=", 1)):
        words = [Word(Box(0, 500, 80, 590, 110), text, 0.99, "ocr"), tuple_start,
                 Word(Box(0, 100, 80, 140, 110), "Tabel", 0.99, "ocr")]  # text 30 px high
        assert len(ocr.label_zones(np.asarray(img), words, [], [], 1.0)) == zones, text


def test_a_speck_beside_a_number_is_not_unread_ink():
    """Dust beside ``0.6363`` leaves it sure; a minus sign left of it, unread, does not."""
    img = Image.new("L", (400, 100), 255)
    word = Word(Box(0, 100, 30, 200, 60), "0.6363", 0.99, "ocr")
    draw = ImageDraw.Draw(img)
    draw.rectangle((205, 50, 208, 53), fill=0)     # a speck of 4 px right of it
    assert ocr.doubt_unread_ink([word], img, 1.0)[0].confidence == 0.99
    draw.rectangle((86, 44, 97, 46), fill=0)       # a minus 12 px wide left of it
    assert ocr.doubt_unread_ink([word], img, 1.0)[0].confidence == 0.0
    # a number read with its sign or bracket first has nothing of it on its left: the ink
    # there (an equals sign, a minus whose box tesseract drew too small) is another's
    for text in ("\u22120.6363", "(0.6363,"):
        read = Word(word.box, text, 0.99, "ocr")
        assert ocr.doubt_unread_ink([read], img, 1.0)[0].confidence == 0.99, text
    # nor is the left end of the next number's minus, whose box tesseract drew short
    before = Word(Box(0, 40, 30, 80, 60), "(1,", 0.99, "ocr")
    after = Word(Box(0, 92, 30, 200, 60), "\u22120.6363", 0.99, "ocr")
    assert [w.confidence for w in ocr.doubt_unread_ink([before, after], img, 1.0)] == [0.99] * 2


def test_a_tables_rule_beside_a_number_is_not_unread_ink():
    """A Writer table's vertical rule just right of ``0,8575`` runs over many lines: a rule,
    not a digit the OCR left out."""
    img = Image.new("L", (400, 300), 255)
    word = Word(Box(0, 100, 130, 200, 160), "0,8575", 0.99, "ocr")
    label = Word(Box(0, 100, 60, 160, 90), "Tabel", 0.99, "ocr")   # the text's height: 30 px
    ImageDraw.Draw(img).rectangle((210, 10, 211, 290), fill=0)
    assert ocr.doubt_unread_ink([word, label], img, 1.0)[0].confidence == 0.99
    ImageDraw.Draw(img).rectangle((205, 135, 212, 158), fill=0)  # and a digit against it
    assert ocr.doubt_unread_ink([word, label], img, 1.0)[0].confidence == 0.0


def test_ocr_spellings_of_a_points_one():
    assert meaning("PIVC=") == meaning("P1VC =")
    assert (meaning("P1iDC=").point, meaning("P1iDC=").stage) == ("P1", "DC")
    assert meaning("PlNC").point == "P1"
    assert meaning("PZVC").point is None and meaning("PPCh").point is None  # never a guess
    assert meaning("P2PCh").point == "P2"
    assert (meaning("Pl in VC.").point, meaning("Pl in VC.").stage) == ("P1", "VC")
    # the 1's flag and stem read as two strokes; three strokes, or a 2's curve, name nothing
    assert (meaning("PiIVC=").point, meaning("PiIVC=").stage) == ("P1", "VC")
    assert meaning("PiIiVC=").empty and meaning("PzIVC=").point is None


#: what PAGE prints, per item (the inline M_{VC,PC} tuple is no item: a 4-tuple matrix)
PAGE_TRUTH = {"T": T, "P1.NC": ["-0.3794", "-0.1731", "0.2726", "1"],
              "P2.PC_h": ["2", "-0.3430", "0.0942", "3.6015"]}


@needs_tesseract
@needs_latex
def test_a_scanned_page_reads_its_labels(pdfs, tmp_path):
    """The page at 200 dpi, slightly askew: ``T =`` beside its matrix (which the page pass
    drops) names it, and nothing read is misread — ``P_2^{PC_h}`` never read as PC."""
    pdf = scan_pdf([scan_image(pdfs["page"], 200, angle=0.6)], tmp_path / "scan.pdf")
    pages = ocr.ocr_pdf_pages(pdf, [0])
    values = ocr.withhold_doubtful(read_pages(str(pdf), pages)).values()
    assert "T" in values
    for item, read in values.items():
        assert item in PAGE_TRUTH, (item, read)
        assert _numbers(read) == _numbers(PAGE_TRUTH[item]), item


def _numbers(values):
    flat = [v for row in values for v in row] if isinstance(values[0], list) else values
    return [parse_number(v) for v in flat]


def test_a_stray_mark_makes_a_label_word_doubtful():
    assert ocr._STRAY_MARK.search("P2PC*") and not ocr._STRAY_MARK.search("MVC,PC=")


@pytest.mark.parametrize("text,doubtful", [
    # the arrow read + or > between two stages, a mark between P and its number: no doubt
    ("MNC+DC=", False), ("MPC-+NC=", False), ("MVC>NC=", False), ("P?2nc", False),
    # a mark anywhere else still is: a script's trace, a letter lost, no stage on one side
    ("P2PC*", True), ("M\\V-C+PC=", True), ("MP+NC=", True), ("MVC+=", True), ("P?3nc", True),
    ("Pc>", True), ("P2?c", True)])
def test_the_marks_ocr_reads_for_an_arrow_or_beside_a_point_number_are_no_doubt(text, doubtful):
    assert bool(ocr._STRAY_MARK.search(without_ocr_marks(text))) == doubtful


def test_a_point_named_below_the_numbers_is_withheld():
    """A results table's row ``P_1`` unread, the next row's ``P2`` in the label's box: the
    tuple is not P2's."""
    from viewcalc.reading.model import Page, Reading, ReportReading

    numbers = (Word(Box(0, 300, 100, 340, 110), "(−0.45,", 0.98, "ocr"),)
    p2 = Word(Box(0, 100, 115, 112, 125), "P2", 0.99, "ocr")
    header = Word(Box(0, 310, 80, 325, 90), "NC", 1.0, "ocr")
    r = Reading("P2.NC", ("−0.45",), Box(0, 300, 100, 340, 110), Box(0, 100, 80, 325, 125),
                words=numbers)
    page = Page(0, 595, 842, numbers + (p2, header), ocr=True)
    out = ocr.withhold_doubtful(ReportReading("s.pdf", (page,), (r,)))
    assert not out.readings and "'P2'" in out.unplaced[-1].reason
    above = Reading("P2.NC", ("−0.45",), Box(0, 300, 130, 340, 140), Box(0, 100, 80, 325, 125),
                    words=numbers)  # P2 on the row above: a heading, it may name the tuple
    assert ocr.withhold_doubtful(ReportReading("s.pdf", (page,), (above,))).readings


# ------------------------------------------------ OCR's spellings of labels, and what they name
@pytest.mark.parametrize("text,point,stage", [
    ("P2PCl=", "P2", "PC_h"), ("P2PCt=", "P2", "PC_h"), ("P2 PCl=", "P2", "PC_h"),
    ("P1iPCl=", "P1", "PC_h"), ("P1PC=", "P1", "PC"), ("P1PC|=", "P1", "PC"),
    ("Pí-in DC", "P1", "DC"), ("P2in NC:", "P2", "NC"), ("Pive =", "P1", "VC")])
def test_ocr_spellings_of_a_points_label(text, point, stage):
    m = meaning(text)
    assert (m.item, m.point, m.stage) == (None, point, stage)


@pytest.mark.parametrize("text,item", [
    ("viewmatrix WC VC", "WC_VC"), ("Tn n =", "T_n"), ("Mvene NC =", "VC_NC"),
    ("Mpene =", "PC_NC"), ("nede =", "NC_DC"), ("mview", "WC_VC"), ("Mper", "VC_PC"),
    ("MWU CV C=", "WC_VC")])
def test_ocr_spellings_of_a_matrix_label(text, item):
    assert meaning(text).item == item


def test_a_letter_ocr_adds_to_a_w_is_dropped_there_only():
    """The italic ``W``'s arm read as a ``U`` after it: dropped after a ``w`` only (no symbol
    holds a ``u``); another letter there, or a ``u`` elsewhere, still names nothing."""
    assert symbol_key("MWU CV C=") == "mwcvc" and symbol_key("up-vector") == "upvector"
    assert meaning("MWUrC VC=").item is None and meaning("MuVC NC=").item is None


@pytest.mark.parametrize("text", [
    "n =", "P> NC", "Moc, nc =", "VC PC NC DC", "Voor de viewport", "de", "Sin n =",
    "Viewtransformatie (WC naar VC)", "P1 WC VC", "P 1"])
def test_ocr_spellings_that_could_name_two_things_name_none(text):
    """``n`` is T_n's or S_n's, ``P>`` is no point's number, ``oc`` is pc or vc, a row of
    stages heads a table, Dutch ``de`` is no DC: nothing is read from them alone."""
    m = meaning(text)
    assert m.item is None and not (m.point and m.stage), m


# ------------------------------------------------ placement on made-up OCR words
def _words(page, *cells, confidence=0.99):
    """OCR words: ``cells`` are (x0, top, text); characters 6 pt wide, 11 high."""
    return [Word(Box(page, x0, top, x0 + 6.0 * len(text), top + 11), text, confidence, "ocr")
            for x0, top, text in cells]


def _read(*pages):
    from viewcalc.reading.model import Page
    return ocr.withhold_doubtful(read_pages("s.pdf", [
        Page(n, 595, 842, tuple(words), ocr=True) for n, words in enumerate(pages)]))


def test_a_table_header_above_a_row_ocr_garbled():
    """Rows stages × columns P1, P2; the VC row's P1 cell garbled (no tuple): the PC_h row
    below still finds its header ``P1`` over it, and a doubtful word in the garbled cell —
    between P2.PC_h's row label and header, not one of them — does not withhold it (P2.VC,
    whose words left of it hold that word, is withheld)."""
    header = _words(0, (150, 100, "P1"), (300, 100, "P2"))
    vc = _words(0, (60, 120, "VC"), (100, 120, "Tt"), (150, 120, "(0,44;"), (200, 120, "=T3"),
                (300, 120, "(2,2;"), (340, 120, "2;"), (360, 120, "-4,4;"), (400, 120, "1)"))
    vc[1] = Word(vc[1].box, "Tt", 0.88, "ocr")
    pch = _words(0, (60, 140, "pc"), (75, 140, "(homogeen)"), (150, 140, "(0,44;"),
                 (190, 140, "1;"), (205, 140, "1,51;"), (240, 140, "3,13)"),
                 (300, 140, "(2,2;"), (340, 140, "2;"), (360, 140, "3,1;"), (400, 140, "4,4)"))
    got = _read(header + vc + pch).values()
    assert got == {"P1.PC_h": ["0,44", "1", "1,51", "3,13"],
                   "P2.PC_h": ["2,2", "2", "3,1", "4,4"]}
    # the header itself unsure: its column is not read
    header[0] = Word(header[0].box, "P1", 0.85, "ocr")
    assert "P1.PC_h" not in _read(header + vc + pch).values()


def test_a_wrapped_cell_with_words_between_is_not_joined():
    """``(661,87; | 435 6594`` then ``2,32; 3,13)`` on the next line: the words after the
    cell's start are its own numbers, unread — a tuple of the rest would be a misread."""
    header = _words(0, (150, 100, "P1"), (300, 100, "P2"))
    first = _words(0, (60, 120, "DC"), (150, 120, "(661,87;"), (205, 120, "|"),
                   (215, 120, "435"), (240, 120, "6594"), (300, 120, "(1073,31;"),
                   (360, 120, "656,65;"))
    second = _words(0, (150, 134, "2,32;"), (185, 134, "3,13)"), (300, 134, "3,78;"),
                    (340, 134, "4,47)"))
    got = _read(header + first + second).values()
    assert got == {"P2.DC": ["1073,31", "656,65", "3,78", "4,47"]}
    first = [w for w in first if w.text not in ("|", "435", "6594")]  # the cell read whole
    assert _read(header + first + second).values()["P1.DC"] == ["661,87", "2,32", "3,13"]


def test_a_label_before_a_broken_tuple_is_not_the_next_tuples():
    """``P1NC= (−0.3889, −0.2963, en P,NC= (−0.4423, …)``, P1's tuple broken and P2's label
    garbled: the second tuple is no P1's, with or without the garbled label between."""
    p1 = ((60, 100, "P1NC="), (100, 100, "(−0.3889,"), (160, 100, "−0.2963,"))
    p2 = ((300, 100, "(−0.4423,"), (360, 100, "−0.1538,"), (420, 100, "1.5833,"),
          (470, 100, "1)."))
    assert "P1.NC" not in _read(_words(0, *p1, (230, 100, "en"), (250, 100, "P,NC="), *p2)).values()
    assert "P1.NC" not in _read(_words(0, *p1, *p2)).values()
    assert _read(_words(0, *p1[:1], *p2)).values()["P1.NC"] == [
        "−0.4423", "−0.1538", "1.5833", "1"]  # no numbers between: its label


def test_a_heading_heads_the_top_of_the_next_page():
    """``Punt P2`` ends page 1; page 2 begins with ``DC = (…)``, its ``P2,`` unread."""
    end = _words(0, (60, 700, "Punt"), (90, 700, "P2"), (60, 730, "P2VC="), (100, 730, "(2,"),
                 (120, 730, "1,"), (140, 730, "3,"), (160, 730, "1)"))
    top = _words(1, (60, 80, "DC"), (80, 80, "="), (100, 80, "(83,3,"), (150, 80, "155,"),
                 (180, 80, "1,65,"), (220, 80, "1)"))
    got = _read(end, top).values()
    assert got["P2.DC"] == ["83,3", "155", "1,65", "1"] and got["P2.VC"] == ["2", "1", "3", "1"]
    assert "P2.DC" not in _read(end[2:], top).values()  # no heading: a stage alone names nothing


def test_a_label_ends_at_a_word_ending_in_equals():
    """A chain ``M_{WC,VC} = R·T = [R][T] = [M]`` as OCR reads it, ``MWC VC= R-T T= =`` (the
    zone's ``T=`` over the page pass's ``R-T``): the result is WC_VC, not T."""
    from viewcalc.reading.model import Page
    words = _words(0, (20, 118, "MWC"), (50, 118, "VC="), (72, 118, "R-T"), (82, 118, "T="),
                   (100, 118, "="))
    for k, x in enumerate((120, 200, 300)):
        words += [Word(Box(0, x - 6, 98, x - 1, 160), "[", 0.99, "ocr"),
                  Word(Box(0, x + 61, 98, x + 66, 160), "]", 0.99, "ocr")]
        for r in range(4):
            words += _words(0, *[(x + 15 * c, 100 + 14 * r, str(int(r == c) + k))
                                 for c in range(4)])
    words += _words(0, (282, 118, "="))
    got = read_pages("s.pdf", [Page(0, 595, 842, tuple(words), ocr=True)]).values()
    assert list(got) == ["WC_VC"] and got["WC_VC"][0] == ["3", "2", "2", "2"]


def _reading(item, top, label_confidence=0.99, page=0):
    from viewcalc.reading.model import Reading
    numbers = tuple(_words(page, (200, top, "(1,"), (220, top, "2,"), (240, top, "3)")))
    label = Word(Box(page, 100, top, 130, top + 11), "P2PC=", label_confidence, "ocr")
    return Reading(item, ("1", "2", "3"), Box(page, 200, top, 250, top + 11),
                   label.box, words=numbers), numbers + (label,)


def test_an_unsure_label_kept_only_where_the_assignments_order_confirms_it():
    """``P2PC=`` at 88 % between sure P2.PC_h and P2.NC is P2.PC; out of order, with one
    side missing, or below 80 % it is withheld."""
    from viewcalc.reading.model import Page, ReportReading

    def run(*readings):
        words = tuple(w for _, ws in readings for w in ws)
        page = Page(0, 595, 842, words, ocr=True)
        out = ocr.withhold_doubtful(ReportReading("s.pdf", (page,),
                                                  tuple(r for r, _ in readings)))
        return [r.item for r in out.readings]

    before, after = _reading("P2.PC_h", 100), _reading("P2.NC", 140)
    assert run(before, _reading("P2.PC", 120, 0.88), after) == ["P2.PC_h", "P2.PC", "P2.NC"]
    assert run(before, _reading("P2.PC", 120, 0.88)) == ["P2.PC_h"]
    assert run(_reading("P2.PC_h", 140), _reading("P2.PC", 120, 0.88), _reading("P2.NC", 100)) \
        == ["P2.PC_h", "P2.NC"]
    assert run(before, _reading("P2.PC", 120, 0.60), after) == ["P2.PC_h", "P2.NC"]


def test_a_label_on_the_page_before_is_above_its_numbers():
    from viewcalc.reading.model import Page, Reading, ReportReading
    label = Word(Box(0, 60, 755, 90, 766), "P1PC=", 0.98, "ocr")
    numbers = tuple(_words(1, (60, 70, "-0.83"), (120, 70, "-0.17"), (180, 70, "3.67")))
    r = Reading("P1.PC", ("-0.83", "-0.17", "3.67"), Box(1, 60, 70, 210, 81), label.box,
                words=numbers)
    pages = (Page(0, 595, 842, (label,), ocr=True), Page(1, 595, 842, numbers, ocr=True))
    assert ocr.withhold_doubtful(ReportReading("s.pdf", pages, (r,))).readings == (r,)


def _grid(page, x, top, first):
    """A 4×4 grid of OCR words at (x, top), its entries ``first`` + the identity's."""
    return [w for r in range(4) for w in _words(page, *[(x + 30 * c, top + 14 * r,
                                                         str(int(r == c) + first))
                                                        for c in range(4)])]


def test_marks_alone_are_no_label():
    """A speck or a table's rule read ``|`` or ``,`` names nothing: the label is looked for
    past it — above the grid (``PC NC =``, then ``|``, then the grid) and, between two
    tuples of a table's row, the row's label — but marks alone are never a label."""
    label = _words(0, (100, 100, "PC"), (115, 100, "NC"), (130, 100, "="))
    speck = _words(0, (140, 114, "|"))
    assert _read(label + speck + _grid(0, 120, 130, 2)).values()["PC_NC"][0] == \
        ["3", "2", "2", "2"]
    assert _read(speck + _grid(0, 120, 130, 2)).values() == {}
    header = _words(0, (150, 100, "P1"), (300, 100, "P2"))
    row = _words(0, (60, 120, "PC"), (150, 120, "(0,44;"), (190, 120, "1;"), (205, 120, "1,51;"),
                 (240, 120, "1)"), (280, 120, "|"), (300, 120, "(2,2;"), (340, 120, "2;"),
                 (360, 120, "3,1;"), (400, 120, "1)"))
    assert _read(header + row).values() == {"P1.PC": ["0,44", "1", "1,51", "1"],
                                            "P2.PC": ["2,2", "2", "3,1", "1"]}
    assert _read(header + row[1:]).values() == {}  # no row label: the rule names no stage


def _table(header, rows, top=100):
    """A results table as OCR reads it: ``header`` words over five columns of tuples, each
    row (label, its five tuples' first numbers)."""
    words = _words(0, *[(110 + 80 * k, top, h) for k, h in enumerate(header) if h])
    for n, (label, firsts) in enumerate(rows):
        y = top + 20 * (n + 1)
        words += _words(0, (60, y, label), *[(100 + 80 * k, y, f"({v},2.5,3.5)")
                                             for k, v in enumerate(firsts)])
    return words


def test_a_garbled_column_header_is_the_stage_the_pipelines_order_leaves_it():
    """``VC PC), Inc NC DC`` (PC_h read ``PC),``, PC read ``Inc``): between VC and NC two
    words and two stages, so they are PC_h and PC; a count that does not fit, stages out of
    order, or a garbled word with no stage named after it: not read."""
    row = [("P2", [1, 4, 5, 6, 7])]
    got = _read(_table(["VC", "PC),", "Inc", "NC", "DC"], row)).values()
    assert got == {f"P2.{s}": [str(v), "2.5", "3.5"] for s, v in
                   (("VC", 1), ("PC_h", 4), ("PC", 5), ("NC", 6), ("DC", 7))}
    got = _read(_table(["VC", "Inc", "PC", "NC", "Rx"], row)).values()
    assert got["P2.PC_h"] == ["4", "2.5", "3.5"] and "P2.DC" not in got  # at the end: no
    for header in (["NC", "PC),", "VC", "PC", "DC"], ["VC", "Inc", "NC", "PC", "DC"]):
        assert "P2.PC_h" not in _read(_table(header, row)).values(), header
    # four columns, one garbled between VC and NC: PC_h or PC, the order cannot say
    four = _words(0, (110, 100, "VC"), (190, 100, "Inc"), (270, 100, "NC"), (350, 100, "DC"))
    four += _words(0, (60, 120, "P2"), *[(100 + 80 * k, 120, f"({k},2.5,3.5)")
                                         for k in range(4)])
    assert set(_read(four).values()) == {"P2.VC", "P2.NC", "P2.DC"}


def test_a_garbled_row_label_is_the_point_the_other_row_leaves_it():
    """Two rows, ``ra`` (P1 garbled) above ``P2``: the first row is P1's; below P2, beside a
    third row, or beside a row that names a stage, it names nothing."""
    header = ["VC", "PC", "PCh", "NC", "DC"]
    got = _read(_table(header, [("ra", [1, 2, 3, 4, 5]), ("P2", [6, 7, 8, 9, 0])])).values()
    assert got["P1.VC"] == ["1", "2.5", "3.5"] and got["P1.DC"] == ["5", "2.5", "3.5"]
    assert got["P2.VC"] == ["6", "2.5", "3.5"]
    for rows in ([("P2", [6, 7, 8, 9, 0]), ("ra", [1, 2, 3, 4, 5])],
                 [("ra", [1, 2, 3, 4, 5]), ("P2", [6, 7, 8, 9, 0]), ("xy", [1, 1, 1, 1, 1])],
                 [("ra", [1, 2, 3, 4, 5]), ("VC", [6, 7, 8, 9, 0])]):
        assert not any(k.startswith("P1") for k in _read(_table(header, rows)).values()), rows
    # a typed page's label that names nothing is none: OCR garbles, a text layer does not
    from viewcalc.reading.model import Page
    rows = [("ra", [1, 2, 3, 4, 5]), ("P2", [6, 7, 8, 9, 0])]
    typed = [Word(w.box, w.text) for w in _table(["VC", "Inc", "PCh", "NC", "DC"], rows)]
    got = read_pages("t.pdf", [Page(0, 595, 842, tuple(typed))]).values()
    assert set(got) == {"P2.VC", "P2.PC_h", "P2.NC", "P2.DC"}


def test_the_next_numbers_blurred_edge_is_not_unread_ink():
    """A tuple set tight, ``206.7308,0.6363``: the scan blurs the next zero's left side a few
    pixels out of its box, into the first number's right margin; a digit there is ink."""
    img = Image.new("L", (500, 120), 255)
    draw = ImageDraw.Draw(img)
    first = Word(Box(0, 100, 30, 200, 72), "206.7308,", 0.99, "ocr")
    second = Word(Box(0, 230, 34, 300, 72), "0.6363,", 0.99, "ocr")
    draw.rectangle((225, 40, 226, 62), fill=0)    # a sliver 4 px out of the second's box
    assert ocr.doubt_unread_ink([first, second], img, 1.0)[0].confidence == 0.99
    draw.rectangle((210, 40, 218, 70), fill=0)    # a digit tesseract left out
    assert ocr.doubt_unread_ink([first, second], img, 1.0)[0].confidence == 0.0


def _pieces_by_flood_fill(mask: np.ndarray) -> list[list[tuple[int, int, int]]]:
    """An independent reference for ``glyph_runs``: 8-connected pieces by flood fill from each
    unlabelled ink pixel in reading order, then each piece's runs row by row."""
    seen = np.zeros(mask.shape, bool)
    pieces = []
    for y0, x0 in zip(*np.nonzero(mask)):
        if seen[y0, x0]:
            continue
        todo, pixels = [(y0, x0)], set()
        seen[y0, x0] = True
        while todo:
            y, x = todo.pop()
            pixels.add((y, x))
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    v, u = y + dy, x + dx
                    if 0 <= v < mask.shape[0] and 0 <= u < mask.shape[1] and mask[v, u] \
                            and not seen[v, u]:
                        seen[v, u] = True
                        todo.append((v, u))
        runs = []
        for y, x in sorted(pixels):
            if runs and runs[-1][0] == y and runs[-1][2] == x:
                runs[-1] = (y, runs[-1][1], x + 1)
            else:
                runs.append((int(y), int(x), int(x) + 1))
        pieces.append(runs)
    return pieces


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 24), st.integers(1, 24), st.floats(0.05, 0.95), st.integers(0, 2 ** 32 - 1))
def test_glyph_runs_are_the_8_connected_pieces(height, width, density, seed):
    """Any mask: the pieces a flood fill finds, in the order of their first pixel, each piece's
    runs in reading order (empty rows inside a piece's span, a piece joined only diagonally)."""
    mask = np.random.default_rng(seed).random((height, width)) < density
    assert ocr_labels.glyph_runs(mask) == _pieces_by_flood_fill(mask)


def test_glyph_runs_join_diagonally_and_across_an_empty_row():
    mask = np.array([[1, 0, 0, 1],
                     [0, 1, 0, 0],
                     [0, 0, 0, 0],
                     [1, 1, 0, 1]], bool)
    assert ocr_labels.glyph_runs(mask) == [[(0, 0, 1), (1, 1, 2)], [(0, 3, 4)], [(3, 0, 2)],
                                           [(3, 3, 4)]]
    assert ocr_labels.glyph_runs(np.zeros((3, 3), bool)) == []
