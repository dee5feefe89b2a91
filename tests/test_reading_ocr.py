"""OCR of scanned pages: words in points where the typed page has them, doubtful digits flagged,
upside-down and skewed pages, bounded images, a clear error without tesseract."""
from __future__ import annotations

import re
from pathlib import Path
from dataclasses import replace

import numpy as np
import pytest
from PIL import Image, ImageDraw

from scan_support import needs_latex, needs_tesseract, scan_image, scan_pdf, typeset
from viewcalc.grading.numbers_text import NumberError, parse_number
from viewcalc.reading import ocr
from viewcalc.reading.model import Box, Word


def _text_words(pdf):
    import pdfplumber

    with pdfplumber.open(pdf) as doc:
        return doc.pages[0].extract_words()


def _number(text):
    try:
        return parse_number(text.strip("(),;"))
    except (NumberError, ValueError):
        return None


_NUMBER = re.compile(r"[-\u2212]?\d+(?:\.\d+)?")  # the template prints decimal points


@pytest.fixture(scope="module")
def typed(tmp_path_factory):
    return typeset(tmp_path_factory.mktemp("typed"), "report")


@pytest.fixture(scope="module")
def scanned(typed):
    """The typed page scanned at 200 dpi, 1.2° askew, blurred, and OCR'd."""
    pdf = scan_pdf([scan_image(typed, 200, angle=1.2)], typed.with_name("scan.pdf"))
    return ocr.ocr_pdf_pages(pdf, [0])[0]


@needs_tesseract
@needs_latex
def test_words_land_where_the_typed_page_has_them(typed, scanned):
    text = _text_words(typed)
    assert scanned.ocr and abs(scanned.width - 595.3) < 1.5 and abs(scanned.height - 841.9) < 1.5
    found = [w for w in scanned.words if w.text == "Kindt"]
    assert found, [w.text for w in scanned.words]
    typed_kindt = next(w for w in text if w["text"] == "Kindt")
    assert abs(found[0].box.x0 - typed_kindt["x0"]) < 4
    assert abs(found[0].box.top - typed_kindt["top"]) < 4
    assert all(0 <= w.confidence <= 1 and w.source == "ocr" for w in scanned.words)


@needs_tesseract
@needs_latex
def test_a_confident_number_is_the_number_printed_there(typed, scanned):
    """No misread: every OCR number at or above the threshold equals the typed word under it."""
    text = _text_words(typed)
    checked = 0
    for w in scanned.words:
        value = _number(w.text)
        if value is None or w.confidence < ocr.MIN_CONFIDENCE:
            continue
        cx, cy = (w.box.x0 + w.box.x1) / 2, (w.box.top + w.box.bottom) / 2
        under = [t for t in text if t["x0"] - 3 <= cx <= t["x1"] + 3
                 and t["top"] - 3 <= cy <= t["bottom"] + 3]
        typed_values = {_number(n) for t in under for n in _NUMBER.findall(t["text"])}
        assert value in typed_values, (w, under)
        checked += 1
    assert checked >= 20  # most of the page's 36 numbers are read confidently


@needs_tesseract
@needs_latex
def test_upside_down_page_reads_as_upright(typed, scanned, tmp_path):
    pdf = scan_pdf([scan_image(typed, 200).rotate(180)], tmp_path / "up.pdf")
    page = ocr.ocr_pdf_pages(pdf, [0])[0]
    upright = [w.text for w in scanned.words]
    turned = [w.text for w in page.words]
    assert {"Verslag", "Kindt"} <= set(turned)
    assert turned.index("Verslag") < turned.index("Kindt")  # read top down, not mirrored
    assert len(turned) >= 0.8 * len(upright)
    assert abs(abs(page.rotation) - 180) < 0.5 and abs(scanned.rotation + 1.2) < 0.3


@needs_tesseract
@needs_latex
def test_photo_without_dpi_is_taken_as_a4(typed, tmp_path):
    photo = tmp_path / "foto.jpg"
    scan_image(typed, 150, angle=-0.8).save(photo, quality=85)  # no dpi in the file
    page = ocr.ocr_image(photo)[0]
    assert page.number == 0 and abs(page.width - ocr.A4_WIDTH_INCH * 72) < 2
    assert "Kindt" in {w.text for w in page.words}


@needs_latex
def test_skew_is_measured_both_ways(typed):
    img = scan_image(typed, 100, blur=0)
    for angle in (-2.5, -1.0, 0.0, 1.5, 3.0):
        turned = img.rotate(angle, resample=Image.BICUBIC, fillcolor=255)
        assert abs(ocr._skew_angle(turned) + angle) <= 0.25, angle


def test_prepare_caps_a_huge_photo():
    img = Image.new("L", (9000, 12000), 255)
    small, dpi, angle = ocr.prepare(img, 1200)
    assert angle == 0.0
    assert small.width * small.height <= ocr.MAX_PIXELS * 1.01
    assert dpi == pytest.approx(1200 * small.width / 9000, rel=0.01)


def _hocr(chars, height=30):
    spans = "".join(f"<span class='ocrx_cinfo' title='x_bboxes {x0} 100 {x1} {100 + height}; "
                    f"x_conf {conf}'>{t}</span>" for t, x0, x1, conf in chars)
    return (f"<html><body><span class='ocr_line' title='bbox 0 100 900 130'>"
            f"<span class='ocrx_word' title='bbox 0 100 900 130; x_wconf 90'>{spans}</span>"
            f"</span></body></html>")


def test_glued_matrix_entries_are_split_at_column_gaps():
    # "1 0 0" glued by tesseract (gaps of 30 px, characters 30 px high), "0.25" kept whole
    chars = [("1", 0, 18, 99), ("0", 48, 66, 98), ("0", 96, 114, 97),
             ("0", 200, 218, 99), (".", 220, 226, 95), ("2", 230, 248, 99), ("5", 252, 270, 99)]
    words, sure = ocr.words_from_hocr(_hocr(chars), page=2, scale=0.24)
    assert [w.text for w in words] == ["1", "0", "0", "0.25"]
    # a typewriter font: the narrow decimal point alone in a wide cell, gaps of 18 px round it
    mono = [("2", 0, 18, 99), ("4", 24, 42, 99), (".", 60, 66, 99), ("3", 84, 102, 99)]
    assert [w.text for w in ocr.words_from_hocr(_hocr(mono), 0, 1)[0]] == ["24.3"]
    two = _hocr(mono[:2]).replace("</span></span></body>", "</span><span class='ocrx_word' "
                                  "title='bbox 0 0 1 1'>" + _hocr(mono[2:]).split(
                                      "x_wconf 90'>")[1].split("</span></span>")[0]
                                  + "</span></span></body>")
    assert [w.text for w in ocr.words_from_hocr(two, 0, 1)[0]] == ["24.3"]  # two words joined
    assert words[3].confidence == pytest.approx(0.95)  # the least sure character
    assert words[1].box == Box(2, 48 * 0.24, 100 * 0.24, 66 * 0.24, 130 * 0.24)
    assert sure == 1.0  # every word sure (≥ 90 %)


def test_a_mark_boxed_over_the_rest_of_its_line_is_cut_to_a_mark():
    # "(−1.5," whose comma tesseract boxed to x 600, over the line's next numbers
    chars = [("(", 0, 10, 98), ("1", 14, 30, 99), (".", 34, 40, 99), ("5", 44, 62, 99),
             (",", 64, 600, 99)]
    word = ocr.words_from_hocr(_hocr(chars), 0, 1)[0][0]
    assert word.text == "(1.5," and word.box.x1 == 64 + 15
    chars[-1] = (",", 64, 72, 99)  # a comma boxed as a comma is left alone
    assert ocr.words_from_hocr(_hocr(chars), 0, 1)[0][0].box.x1 == 72


def test_a_comma_boxed_as_high_as_its_line_is_cut_to_a_mark():
    """Tesseract boxes a comma as high as its line (45 px, digits 30 high) and on over the
    tuple's next entry: three times its height is no bound then, twice the line's height is
    (a comma's box a little wider than a character is left alone: its ink may fill it)."""
    chars = [("0", 0, 18, 99), (".", 22, 28, 99), ("5", 32, 50, 99), (",", 54, 132, 99)]
    line = _hocr(chars).replace("x_bboxes 54 100 132 130", "x_bboxes 54 100 132 145")
    word = ocr.words_from_hocr(line, 0, 1)[0][0]
    assert word.text == "0.5," and word.box.x1 == 54 + 30
    wide = line.replace("x_bboxes 54 100 132 145", "x_bboxes 54 100 94 145")
    assert ocr.words_from_hocr(wide, 0, 1)[0][0].box.x1 == 94


def test_a_word_is_split_after_its_equals_sign():
    # Word's equations: P1^{VC}=(0.2,1) set without a space, read as one word
    text = "P1=(0.2,1,3)"
    chars = [(c, 10 * i, 10 * i + 8, 95) for i, c in enumerate(text)]
    assert [w.text for w in ocr.words_from_hocr(_hocr(chars), 0, 1)[0]] == ["P1=", "(0.2,1,3)"]
    # an "=" glued to the bracket that opens a tuple of fractions: the bracket opens it
    chars = [(c, 10 * i, 10 * i + 8, 95) for i, c in enumerate("=(")]
    assert [w.text for w in ocr.words_from_hocr(_hocr(chars), 0, 1)[0]] == ["=", "("]
    # but not a minus read as "=": −1.0000 read "=1.0000" must not lose its sign
    chars = [(c, 10 * i, 10 * i + 8, 95) for i, c in enumerate("=1.0000")]
    assert [w.text for w in ocr.words_from_hocr(_hocr(chars), 0, 1)[0]] == ["=1.0000"]


@pytest.mark.parametrize("text, read", [
    ("(0.200,1,3.600,1|", "(0.200,1,3.600,1)"),       # Word's tall parenthesis read as a bar
    ("|-6.600,\u22126,0.440,\u22124.600|", "(-6.600,\u22126,0.440,\u22124.600)"),
    ("|1.435,1.304,\u22120.096,", "(1.435,1.304,\u22120.096,"),
    ("|0,8575|", "|0,8575|"),     # two numbers could be one with a decimal comma: a table's cell
    ("0,8575|", "0,8575|"),       # no tuple opens here
    ("|x,1,2|", "|x,1,2|"),
    ("(0.083,\u22120.111,\u22120.567,1]", "(0.083,\u22120.111,\u22120.567,1)"),  # a bracket
    ("(2.200,2,4.600,1}", "(2.200,2,4.600,1)"),
    ("[1,2,3]", "[1,2,3]"),       # a row vector opened by its bracket keeps it
])
def test_a_tuples_parentheses_read_as_bars(text, read):
    assert ocr._tuple_bars(text) == read


@pytest.mark.parametrize("before, text, read", [
    ("(0.167,0.833,\u22120.567,", "1|", "1)"),   # the closing bar in a word of its own
    ("(0.167,0.833,", "1]", "1)"),
    ("(0.167,0.833)", "1|", "1|"),               # the tuple closed already
    ("=", "1|", "1|"),                           # no tuple before it
    ("(a,b,", "1|", "1|"),
])
def test_a_tuples_closing_bar_after_the_tuple(before, text, read):
    assert ocr._tuple_bars(text, before) == read


def test_a_digit_that_swallowed_a_minus_is_doubtful():
    words, _ = ocr.words_from_hocr(_hocr([("4", 0, 54, 97)], height=31), page=0, scale=1)
    assert words == [Word(Box(0, 0, 100, 54, 131), "4", 0.0, "ocr")]
    # after an exponent's e a sign may stand as well: "1e−4" read "1e4"
    words, _ = ocr.words_from_hocr(_hocr([("1", 0, 18, 99), ("e", 20, 38, 99),
                                          ("4", 40, 94, 97)], height=31), page=0, scale=1)
    assert [(w.text, w.confidence) for w in words] == [("1e4", 0.0)]


def _drawn(draw_more):
    """A white 200×200 page, dark pixels true, with a zero (a ring 22 wide, 31 high at x 60, y 100)
    and whatever ``draw_more`` adds; the zero boxed with it from x 20 to 90 (wide: 70 px)."""
    img = Image.new("L", (200, 200), 255)
    draw = ImageDraw.Draw(img)
    draw.ellipse((60, 100, 82, 131), outline=0, width=4)
    draw_more(draw)
    return np.asarray(img) < 128


@pytest.mark.parametrize("draw_more, sure", [
    (lambda d: d.rectangle((30, 108, 33, 111), fill=0), True),      # dust: a dot of 4 px
    (lambda d: d.rectangle((20, 100, 22, 131), fill=0), True),      # a table rule's piece
    (lambda d: d.rectangle((30, 114, 52, 117), fill=0), False),     # a minus sign
    (lambda d: d.rectangle((30, 104, 34, 131), fill=0), False),     # a stroke: a 1's part
    (lambda d: d.rectangle((55, 114, 64, 117), fill=0), False),     # a minus touching the 0
])
def test_a_wide_digit_boxed_over_dust_or_a_rule_stays_sure(draw_more, sure):
    ink = _drawn(draw_more)
    words, _ = ocr.words_from_hocr(_hocr([("0", 20, 90, 97)], height=31), 0, 1, ink=ink)
    assert words[0].confidence == (0.97 if sure else 0.0)
    # a sure one is boxed as the zero's ring, not over the dust or the rule
    assert (words[0].box.x0, words[0].box.x1) == ((60, 83) if sure else (20, 90))
    # without the image the box alone decides, as for a hOCR read with no ink at hand
    assert ocr.words_from_hocr(_hocr([("0", 20, 90, 97)], height=31), 0, 1)[0][0].confidence == 0


def test_a_wide_digit_after_a_letter_is_a_labels_and_keeps_its_confidence():
    # a label's "P2" (no sign stands between a letter and its digit), "MVC3NC" (the arrow as 3)
    for text in ("P2", "MVC3NC"):
        chars = [(t, 30 * k, 30 * k + (54 if t.isdigit() else 24), 97) for k, t in enumerate(text)]
        words, _ = ocr.words_from_hocr(_hocr(chars, height=31), page=0, scale=1)
        assert [(w.text, w.confidence) for w in words] == [(text, 0.97)]


def test_no_tesseract_is_an_install_hint(tmp_path, monkeypatch):
    img = tmp_path / "p.png"
    Image.new("L", (200, 200), 255).save(img)
    monkeypatch.setenv("PATH", str(tmp_path))  # neither tesseract nor pdftoppm
    with pytest.raises(ocr.OcrMissing, match="apt-get install tesseract-ocr tesseract-ocr-nld"):
        ocr.ocr_image(img)


def test_not_an_image_names_the_file(tmp_path):
    bad = tmp_path / "foto.jpg"
    bad.write_bytes(b"PK\x03\x04 a zip, renamed")
    with pytest.raises(ocr.OcrError, match="foto.jpg"):
        ocr.ocr_image(bad)


def test_a_page_beyond_the_pdf_names_file_and_page(tmp_path):
    pdf = scan_pdf([Image.new("L", (300, 400), 255)], tmp_path / "one.pdf")
    with pytest.raises(ocr.OcrError, match=r"one.pdf, pagina \(page\) 3"):
        ocr.ocr_pdf_pages(pdf, [2])


def test_an_item_on_a_doubtful_word_is_withheld_not_misread():
    from viewcalc.reading.model import Page, Reading, ReportReading

    def word(x, text, conf):
        return Word(Box(0, x, 100, x + 10, 110), text, conf, "ocr")

    sure = [word(100, "1", 0.99), word(130, "0", 0.97)]
    dropped = word(160, "4", 0.0)  # a digit that swallowed its minus, not in the reading
    doubtful_t = Reading("T", (("1", "0"),), Box(0, 100, 100, 170, 110), words=tuple(sure))
    clear_r = Reading("R", (("1",),), Box(0, 300, 100, 310, 110), words=(word(300, "1", 0.9),))
    page = Page(0, 595, 842, tuple(sure) + (dropped,) + clear_r.words, ocr=True)
    out = ocr.withhold_doubtful(ReportReading("s.pdf", (page,), (doubtful_t, clear_r)))
    assert [r.item for r in out.readings] == ["R"]
    assert out.unplaced[-1].box == doubtful_t.box and "'4' 0%" in out.unplaced[-1].reason
    assert out.values() == {"R": [["1"]]}
    typed = ReportReading("t.pdf", (Page(0, 595, 842, (), ocr=False),), (doubtful_t,))
    assert ocr.withhold_doubtful(typed) is typed  # a text layer's words are not OCR's doubts


@needs_tesseract
@needs_latex
def test_a_second_read_catches_a_confident_wrong_digit(typed, scanned, tmp_path):
    """Tesseract's 99 % "4" for a printed "1": the digits-only second read disagrees."""
    img, dpi, _ = ocr.prepare(scan_image(typed, 200, angle=1.2), 200)
    words = list(scanned.words)
    numbers = [i for i, w in enumerate(words) if w.confidence >= ocr.MIN_CONFIDENCE
               and sum(c.isdigit() for c in w.text) >= 2]
    assert numbers
    slipped = numbers[0]
    wrong_text = "".join(str((int(c) + 3) % 10) if c.isdigit() else c
                         for c in words[slipped].text)
    words[slipped] = Word(words[slipped].box, wrong_text, 0.99, "ocr")
    checked = ocr.second_opinion(img, words, tmp_path, 72 / dpi, "test")
    assert checked[slipped].confidence == 0.0
    kept = [i for i, w in enumerate(words) if i != slipped and w.confidence >= ocr.MIN_CONFIDENCE
            and any(c.isdigit() for c in w.text)]
    assert sum(checked[i].confidence > 0 for i in kept) >= 0.7 * len(kept)
    assert [w.text for w in checked] == [w.text for w in words]  # texts never changed


def test_a_number_the_second_read_disputes_is_kept_when_a_third_agrees(monkeypatch, tmp_path):
    """The decision, on reads given: two reads of three agree, or the number is not believed."""
    words = [Word(Box(0, 10 * k, 10, 10 * k + 8, 20), t, 0.95, "ocr")
             for k, t in enumerate(["0.5000", "14", "3"])]
    reads = iter([["0.6000", "11", "3"],      # the second read: the first two disputed
                  ["0.5000", "11"]])          # the third, of the disputed two at 4/3
    monkeypatch.setattr(ocr, "_digit_reads", lambda crops, work, what: next(reads))
    checked = ocr.second_opinion(Image.new("L", (60, 40), 255), words, tmp_path, 1.0, "test")
    assert [w.confidence for w in checked] == [0.95, 0.0, 0.95]


def _marks_then_digit(draw_mark):
    """A word's pixels: a mark drawn by ``draw_mark`` at x 10–34, then a digit (a ring, the
    height of the line: 40 px from y 20)."""
    img = Image.new("L", (120, 80), 255)
    draw = ImageDraw.Draw(img)
    draw_mark(draw)
    draw.rectangle((44, 20, 66, 60), outline=0, width=4)
    return img


@pytest.mark.parametrize("mark, text, read", [
    (lambda d: d.rectangle((10, 38, 34, 42), fill=0), "73", "\u22123"),         # a minus
    (lambda d: d.rectangle((10, 38, 34, 42), fill=0), "=3", "\u22123"),
    (lambda d: (d.rectangle((10, 38, 34, 42), fill=0),
                d.rectangle((14, 48, 18, 52), fill=0)), "70.5", "\u22120.5"),  # a speck under it
    (lambda d: d.rectangle((10, 38, 34, 42), fill=0), "[\u201c3", "[\u201c3"),  # no bracket drawn
    (lambda d: (d.rectangle((10, 20, 34, 24), fill=0),
                d.line((34, 22, 18, 60), fill=0, width=4)), "73", "73"),        # a seven
    (lambda d: (d.rectangle((10, 32, 34, 35), fill=0),
                d.rectangle((10, 45, 34, 48), fill=0)), "=3", "=3"),            # an equals sign
    (lambda d: d.rectangle((10, 22, 34, 26), fill=0), "73", "73"),              # a bar at the top
])
def test_a_minus_read_as_seven_or_equals_is_seen_in_the_ink(mark, text, read):
    img = _marks_then_digit(mark)
    word = Word(Box(0, 8, 18, 70, 62), text, 0.0, "ocr")  # scale 1: the box in pixels
    out = ocr.minus_by_ink([word], img, 1.0)[0]
    assert out.text == read
    assert out.confidence == (ocr.MIN_CONFIDENCE if read != text else 0.0)


@needs_latex
def test_matrix_brackets_are_lifted_and_paired(typed):
    """T and R's tall brackets: taken out of the page, paired, the entries between them."""
    img, dpi, _ = ocr.prepare(scan_image(typed, 200, angle=1.2), 200)
    cleaned, brackets = ocr.lift_brackets(img, dpi)
    assert sorted(b[0] for b in brackets) == ["[", "[", "]", "]"]
    for _side, x0, top, x1, bottom in brackets:
        assert (cleaned[top:bottom, x0:x1] < 128).sum() == 0  # no ink left where it stood
    regions = sorted(ocr.matrix_regions(brackets))
    assert len(regions) == 2
    scale = 72 / dpi
    entries = [w for w in _text_words(typed) if 180 < w["top"] < 240
               and _NUMBER.fullmatch(w["text"].strip("\uf8ee\uf8ef\uf8f0\uf8f9\uf8fa\uf8fb"))]
    for w in entries:  # every entry of T or R lies inside one region (1.2° of skew: ±4 pt)
        cx, cy = (w["x0"] + w["x1"]) / 2 / scale, (w["top"] + w["bottom"]) / 2 / scale
        assert any(x0 - 12 <= cx <= x1 + 12 and top - 12 <= cy <= bottom + 12
                   for x0, top, x1, bottom in regions), w


def _flood(mask, seed):
    """The reference: an 8-connected flood fill, one pixel at a time."""
    piece = np.zeros_like(mask)
    todo = [seed] if mask[seed] else []
    while todo:
        y, x = todo.pop()
        if 0 <= y < mask.shape[0] and 0 <= x < mask.shape[1] and mask[y, x] and not piece[y, x]:
            piece[y, x] = True
            todo += [(y + dy, x + dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if dy or dx]
    return piece


@pytest.mark.parametrize("density", [0.3, 0.45, 0.6])
def test_a_piece_of_ink_is_the_flood_fill_of_its_seed(density):
    """The bracket finder's component (walked over runs) is exactly the pixel flood fill:
    random masks around the percolation threshold, where pieces wind and touch diagonally."""
    rng = np.random.default_rng(int(density * 100))
    for _ in range(40):
        mask = rng.random((int(rng.integers(1, 40)), int(rng.integers(1, 40)))) < density
        seed = (int(rng.integers(mask.shape[0])), int(rng.integers(mask.shape[1])))
        assert np.array_equal(ocr._component(mask, seed), _flood(mask, seed))


def test_a_shadow_the_size_of_a_page_is_one_piece():
    """A photo's shadow (a dark ring 900 px across, winding through every row) is one piece,
    the whole of it; bench_reports times the photo."""
    y, x = np.mgrid[:900, :900]
    ring = np.abs(np.hypot(y - 450, x - 450) - 400) < 6
    assert np.array_equal(ocr._component(ring, (450, 50)), ring)
    assert not ocr._component(ring, (450, 450)).any()  # no ink at the seed: no piece


def _row(texts, y, confidence=0.99, width=30, gap=20, x=0):
    """Words of one matrix row at height ``y``: the texts left to right, ``width`` apart."""
    words = []
    for t in texts:
        words.append(Word(Box(0, x, y, x + width, y + 20), t, confidence, "ocr"))
        x += width + gap
    return words


def _voted(reads):
    return [[w.text for w in row] for row in ocr._rows(ocr.vote_rows(reads))]


@pytest.mark.parametrize("reads, expected", [
    # the page's read wins when another read agrees with it
    ([["0", "1"]], [["0", "1"]]),
    # two other reads that agree stand in for a slip of the first
    ([["0.78087", "O0"], ["0.78087", "0"], ["0.78087", "0"]], [["0.78087", "0"]]),
    # a dash or a hyphen before a digit is a minus in every read
    ([["—l"], ["-1"], ["\u22121"]], [["-1"]]),
    # an entry no two reads agree on stays as the first read has it (and its checks decide)
    ([["OQ"], ["0"], ["O0"]], [["OQ"]]),
    # a row only one other read found is not made up
    ([[], ["0", "1"], []], []),
    # a bracket's trace is no entry
    ([["\u00b0", "1"], ["1"], ["~", "1"]], [["1"]]),
    # nor is a speck read as a decimal mark between two entries, or a separator alone
    ([["0", ".", "0"], ["0", "0"], ["0", ",", "0", ":"]], [["0", "0"]]),
    # reads agree whatever the brackets and separators round the number, and the entry is
    # written as most reads wrote it (a speck read as parentheses is outvoted)
    ([["(0)", "1.,"], ["0", "1."], ["0", "1.],"]], [["0", "1.,"]]),
    # but a changed digit inside them is no agreement
    ([["(6)"], ["0"], ["(6)"]], [["(6)"]]),
    # a first read with a mark no number has is no sure read: two others outvote it
    ([["-!1"], ["-1"], ["-1"]], [["-1"]]),
])
def test_matrix_rows_are_voted_entry_by_entry(reads, expected):
    assert _voted([_row(r, 100) for r in reads]) == expected


def test_reads_never_outvote_a_sure_first_read():
    sure, other = _row(["0", "0"], 100), _row(["0", "6"], 100)
    voted = ocr.vote_rows([sure, other, _row(["0", "6"], 100)])
    assert [(w.text, w.confidence) for w in voted] == [("0", 0.99), ("0", 0.0)]
    # unsure reads that agree leave a sure first read as it is
    unsure = _row(["0", "04"], 100, confidence=0.0)
    voted = ocr.vote_rows([_row(["0", "0.4"], 100), unsure, unsure])
    assert [(w.text, w.confidence) for w in voted] == [("0", 0.99), ("0.4", 0.99)]


def test_a_word_read_across_two_entries_joins_their_columns():
    first = _row(["0", "1", "0", "0"], 100)
    glued = _row(["0", "1"], 100) + [Word(Box(0, 100, 100, 180, 120), "0.0", 0.9, "ocr")]
    third = _row(["0", "1", "0", "0"], 101, confidence=0.5)
    assert _voted([first, glued, third]) == [["0", "1", "0", "0"]]
    # agreeing reads give their words the surest confidence any of them had
    assert {w.confidence for w in ocr.vote_rows([third, glued, first])} == {0.99}


def test_agreeing_reads_give_the_pages_own_boxes():
    """All three reads agree, the smaller scale's boxes first from the left (tesseract boxes
    its 0 over the next column): the words are the page's own read, the first read's."""
    page = _row(["0", "1"], 100)
    small = [Word(Box(0, -5, 100, 60, 120), "0", 0.99, "ocr"), _row(["1"], 100, x=50)[0]]
    voted = ocr.vote_rows([page, small, _row(["0", "1"], 100)])
    assert [w.box for w in voted] == [w.box for w in page]


def test_rows_are_voted_each_at_its_own_height():
    reads = [_row(["1", "0"], 100) + _row(["0", "l"], 140),
             _row(["1", "0"], 101) + _row(["0", "1"], 141),
             _row(["1", "0"], 99) + _row(["0", "1"], 139)]
    assert _voted(reads) == [["1", "0"], ["0", "1"]]


@pytest.mark.parametrize("text, read", [
    ("O", "0"), ("o", "0"), ("o.,", "0.,"), ("[O.", "[0."), ("O.]])", "0.]])"), ("o,", "0,"),
    ("Oa", "Oa"), ("O1", "O1"), ("0.", "0."), ("Octave", "Octave"),
    # a zero read as two round marks or as Q; two zeros (00) and three marks are not one
    ("OO", "0"), ("oO", "0"), ("O0.", "0."), ("(O0,", "(0,"), ("Q", "0"), ("00", "00"),
    ("OOO", "OOO"),
])
def test_a_letter_o_in_a_matrix_is_a_zero_only_where_it_stands_for_one(text, read):
    assert ocr._zero_for_o([Word(Box(0, 0, 0, 9, 9), text, 0.9, "ocr")])[0].text == read


def _line(texts, y=100):
    """OCR words of one printed line, left to right, about as wide as their characters; a mark
    (``,``) is small and low."""
    words, x = [], 0
    for t in texts:
        low = ocr._JUNK.fullmatch(t) is not None
        words.append(Word(Box(0, x, y + (6 if low else 0), x + (4 if low else min(20, 8 * len(t))),
                              y + 10),
                          t, 0.95, "ocr"))
        x += 30
    return words


@pytest.mark.parametrize("texts, read", [
    # numpy's printout as OCR reads it: brackets as letters, a zero as O, commas apart
    (["L", "O.", ",", "1.", "J"], ["[", "0.", ",", "1.", "]"]),
    (["[L", "0.", "O", "-5.]"], ["[[", "0.", "0", "-5.]"]),
    (["[", "0.", "1.", "ID)"], ["[", "0.", "1.", "]])"]),
    # no number beside them: words, not a matrix's marks
    (["Octave", "O", "Lars", "J"], ["Octave", "O", "Lars", "J"]),
    # a bracket only at the row's ends, never inside it
    (["1.", "L", "2."], ["1.", "L", "2."]),
    (["0.", "1.", "J,"], ["0.", "1.", "],"]),
    # a parenthesis no one opened, inside a row: a speck
    (["0)", "1", "0", "-3"], ["0", "1", "0", "-3"]),
    (["0", "0,5000", "0)", "0"], ["0", "0,5000", "0", "0"]),
    # a tuple's end: after a separator, before the next tuple, or at the line's end
    (["(1,", "2,", "3)", "4"], ["(1,", "2,", "3)", "4"]),
    (["(1,2,3)", "(4,5,6)"], ["(1,2,3)", "(4,5,6)"]),
    (["2", "3)"], ["2", "3)"]),
    # a minus and a one read as a letter beside a number; alone, a letter
    (["0", "—l", "0"], ["0", "−1", "0"]),
    (["is", "-l", "en"], ["is", "-l", "en"]),
    # a speck over a decimal point
    (["0", "-0.:600", "0"], ["0", "-0.600", "0"]),
    # a quote mark before a zero: dust, or a minus the zero's value does not see
    (["0", "0", "\u20180"], ["0", "0", "0"]),
    (["\u201e0", "0", "1"], ["0", "0", "1"]),
    (["\u20181", "0"], ["\u20181", "0"]),           # before another digit it could be a sign
    (["0", "\u201c\u22121.3636", "\u22124.7273"], ["0", "\u22121.3636", "\u22124.7273"]),  # a sign
    (["zie", "\u20180\u2019"], ["zie", "\u20180\u2019"]),  # no number beside it: a quotation
    (["0.800", "0\u00b0", "\u22120.600"], ["0.800", "0", "\u22120.600"]),  # a raised speck after
    (["hoek", "36.87\u00b0"], ["hoek", "36.87\u00b0"]),                    # an angle in the text
])
def test_a_row_of_numbers_gets_its_zeros_and_brackets(texts, read):
    assert [w.text for w in sorted(ocr.grid_marks(_line(texts)), key=lambda w: w.box.x0)] == read


def test_a_rule_read_as_a_number_is_dropped_and_a_doubtful_one_kept():
    row = _line(["0", "1", "0"])
    rule = Word(Box(0, 0, 99, 200, 111), "0", 0.97, "ocr")      # a table's rule under the row
    doubtful = Word(Box(0, 0, 120, 200, 130), "1", 0.0, "ocr")  # kept: its doubt counts
    out = ocr.grid_marks(row + [rule, doubtful])
    assert rule not in out and doubtful in out and len(out) == 4


def test_the_margins_add_only_words_the_page_pass_has_not_read():
    img = Image.new("L", (1000, 2000), 255)
    scale = 0.5
    page = [Word(Box(0, 100, 900, 104, 910), "1", 0.99, "ocr")]   # a matrix's 1 at the foot
    band = int(img.height * ocr.MARGIN_BAND)
    shift = (img.height - 2 * band - 40) * scale
    found = [Word(Box(0, 100, 900 - shift, 120, 910 - shift), "1.", 0.97, "ocr"),  # the 1 again
             Word(Box(0, 250, 950 - shift, 254, 960 - shift), "2", 0.95, "ocr"),  # the footer
             Word(Box(0, 40, 20, 140, 30), "Naam", 0.95, "ocr")]                 # the header
    added = ocr.margin_words(found, img, page, 0, scale)
    assert [w.text for w in added] == ["2", "Naam"]
    assert added[0].box.top == 950


@pytest.mark.parametrize("texts, kept", [
    (["0.", ",", "1.", "\u201a", "0."], ["0.", "1.", "0."]),   # numpy's commas, read apart
    (["0", ".", "0"], ["0", "0"]),                             # a speck between two entries
    (["P1", ":", "(1,"], ["P1", ":", "(1,"]),                  # beside a word: kept
    (["1.5", ","], ["1.5", ","]),                              # at the line's end: kept
])
def test_marks_alone_between_two_numbers_are_dropped(texts, kept):
    out = ocr.marks_between_numbers(_line(texts))
    assert [w.text for w in sorted(out, key=lambda w: w.box.x0)] == kept


def test_specks_alone_are_painted_out_and_decimal_points_kept():
    dpi = 300
    page = np.full((300, 400), 255, np.uint8)
    page[100:130, 100:116] = 0      # a digit
    page[126:130, 121:125] = 0      # its decimal point, 5 px away
    page[100:130, 130:146] = 0      # the next digit
    page[40:44, 300:304] = 0        # a speck alone on the paper
    page[126:130, 200:204] = 0      # a speck between two entries, 54 px from the digits
    page[250:254, 100:104] = 0      # two dots close together: a colon, kept
    page[262:266, 100:104] = 0
    out = np.asarray(ocr.despeckle(Image.fromarray(page), dpi))
    assert (out[126:130, 121:125] == 0).all() and (out[100:130, 100:116] == 0).all()
    assert (out[40:44, 300:304] == 255).all() and (out[126:130, 200:204] == 255).all()
    assert (out[250:266, 100:104] == page[250:266, 100:104]).all()
    page[40:44, 300:304] = 255      # a page without specks is left as it is
    page[126:130, 200:204] = 255
    assert np.array_equal(np.asarray(ocr.despeckle(Image.fromarray(page), dpi)), page)


@pytest.mark.parametrize("r", [1, 2, 5])
def test_box_sums_count_the_square_round_each_pixel(r):
    mask = np.random.default_rng(r).random((40, 30)) < 0.3
    padded = np.pad(mask, r)
    expected = np.array([[padded[y:y + 2 * r + 1, x:x + 2 * r + 1].sum() for x in range(30)]
                         for y in range(40)])
    assert np.array_equal(ocr._box_sums(mask, r), expected)


@pytest.mark.parametrize("text, dot, read, confidence", [
    ("\u221215", (34, 36, 20, 24), "\u22121.5", 0.97),   # on the baseline between the digits
    ("15", None, "15", 0.97),                             # no dot: 15 is fifteen
    ("15", (18, 20, 20, 24), "15", 0.97),                 # at mid height: no decimal point
    ("15", (34, 36, 2, 6), "15", 0.97),                   # left of the first digit: a speck
    ("05,", (34, 36, 20, 24), "0.5,", 0.97),              # 05 for 0.5, its comma after it
    ("05", None, "05", 0.0),                              # no one prints 05: doubtful still
    ("155", (34, 36, 20, 24), "155", 0.0),                # digits and glyphs differ: doubtful
])
def test_a_point_tesseract_lost_is_put_back_where_the_ink_has_it(text, dot, read, confidence):
    ink = np.full((40, 60), 255, np.uint8)
    ink[4:36, 8:14] = 0          # the two digits, as tall as the box
    ink[4:36, 30:36] = 0
    if dot:
        top, bottom, x0, x1 = dot
        ink[top:bottom, x0:x1] = 0
    word = Word(Box(0, 0, 4, 50, 36), text, 0.97, "ocr")
    checked = ocr.lost_points([word], Image.fromarray(ink), 1.0)[0]
    assert (checked.text, checked.confidence) == (read, confidence)


def test_a_piece_under_a_digit_is_no_point_put_back():
    """150 at 150 dpi: the blur cut the 5's tail off; a dot, but under the 5, not between."""
    ink = np.full((40, 70), 255, np.uint8)
    ink[4:36, 8:14] = 0          # 1
    ink[4:30, 30:36] = 0         # 5, its tail apart below it
    ink[33:36, 30:34] = 0
    ink[4:36, 50:56] = 0         # 0
    word = Word(Box(0, 0, 4, 60, 36), "150", 0.97, "ocr")
    checked = ocr.lost_points([word], Image.fromarray(ink), 1.0)[0]
    assert (checked.text, checked.confidence) == ("150", 0.0)


def _closing(line, ocr_page=True):
    from viewcalc.reading import read_pages
    from viewcalc.reading.model import Page
    words = tuple(Word(Box(0, 60 + 40 * i, 700, 95 + 40 * i, 710), text, conf, "ocr")
                  for i, (text, conf) in enumerate(line))
    out = read_pages("s.pdf", [Page(0, 595, 842, words, ocr=ocr_page)])
    return ocr.withhold_doubtful(out).values().get("closest")


_SAYS = [("ligt", 0.96), ("het", 0.96), ("dichtst", 0.96), ("bij", 0.96), ("de", 0.96)]


@pytest.mark.parametrize("line,claim", [
    # a speck or a rule read "|" at 0 % doubts no claim; OCR's P1 ("Pl") names P1
    ([("Besluit:", 0.96), ("P2", 0.96), ("|", 0.0)] + _SAYS, "P2"),
    ([("Besluit:", 0.96), ("Pl", 0.93)] + _SAYS, "P1"),
    # a doubtful word with a letter or digit does: the point, a word, a digit
    ([("Besluit:", 0.96), ("P2", 0.5)] + _SAYS, None),
    ([("Besluit:", 0.96), ("P2", 0.96), ("rict", 0.0)] + _SAYS, None),
    ([("Besluit:", 0.96), ("P2", 0.96), ("1", 0.0)] + _SAYS, None)])
def test_the_closing_sentence_on_an_ocr_page(line, claim):
    assert _closing(line) == claim


def test_a_typed_sentence_names_a_point_by_its_digit_only():
    assert _closing([("Pl", 1.0)] + _SAYS, ocr_page=False) is None
    assert _closing([("P1", 1.0)] + _SAYS, ocr_page=False) == "P1"


@pytest.mark.parametrize("gap, rule", [(0, True), (1, True), (2, True), (4, False)])
def test_a_table_rule_broken_by_a_short_gap_is_one_rule(gap, rule):
    # a cell's double border breaks the vertical rule after 72 px; the rule is 3 lines long
    ink = np.zeros((300, 20), bool)
    ink[10:82, 8:11] = True
    ink[82 + gap:250, 8:11] = True
    found = ocr._rules(ink, 90)
    assert found[20:70, 8:11].all() == rule  # the short piece is a rule when the gap is bridged
    assert found[100:240, 8:11].all()
    assert not found[:, 15:].any()


def test_a_numbers_own_crop_leaves_out_its_neighbours_ink():
    # "206.7308,0.6363" set tight: the second read of the first must not see the next's 0
    page = np.full((60, 120), 255, np.uint8)
    page[20:40, 10:40] = 0    # this number's ink
    page[20:40, 44:70] = 0    # the next number's, 4 px away
    page[20:40, 2:6] = 0      # ink no word read, left of it: a lost minus, say
    words = [Word(Box(0, 10, 20, 40, 40), "206.7308,", 0.99, "ocr"),
             Word(Box(0, 44, 20, 70, 40), "0.6363,", 0.99, "ocr")]
    crop = np.asarray(ocr.own_crop(Image.fromarray(page), words, 0, scale=1.0))
    assert crop.shape == (32, 42)                       # the box and 6 px round it
    assert (crop[6:26, 6:36] == 0).all()                # its own ink
    assert (crop[:, 40:] == 255).all()                  # the neighbour's ink whitened
    assert (crop[6:26, 0:2] == 0).all()                 # unread ink kept (x 4-5 of the page)


CORPUS_SCANS = Path(__file__).parent / "corpus" / "scans"


@needs_tesseract
def test_a_decimal_comma_tuples_separator_is_no_digit_to_the_second_read(tmp_path):
    # 06's P1 in VC, "(0,4472; 1; -3,1305; 1)" scanned at 200 dpi: with no ";" to write, the
    # digits-only read wrote "1;" as "15" and the item was withheld
    pdf_page = ocr._pdf_pages(CORPUS_SCANS / "06-docx-caption-200dpi.pdf")[1]
    img, dpi = ocr._scanned_image(pdf_page, float(pdf_page.mediabox.width),
                                  float(pdf_page.mediabox.height))
    img, dpi, _ = ocr.prepare(img, dpi)
    scale = 72 / dpi
    words = [Word(Box(1, 278, 370, 286, 380), "1;", 0.99, "ocr"),
             Word(Box(1, 235, 370, 274, 380), "(0,4472;", 0.99, "ocr"),
             Word(Box(1, 290, 370, 332, 380), "-3,1305;", 0.99, "ocr")]
    assert [w.confidence for w in ocr.second_opinion(img, words, tmp_path, scale, "06")] == [0.99] * 3
