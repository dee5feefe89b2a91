"""OCR for pages without a text layer: scanned PDF pages and photos (JPEG/PNG) → :class:`Page` s.

Tesseract 5 (Debian ``tesseract-ocr``, ``-nld``, ``-eng``) runs as a subprocess
on one page image at a time and returns hOCR with **character** boxes
(``-c hocr_char_boxes=1``).  Characters, not tesseract's words, are the unit
because tesseract glues the entries of a matrix into one word (``1 0 0`` →
``100``): a word is split again wherever the gap between two characters is
wider than :data:`SPLIT_GAP` × the line's character height — the space between
matrix columns, never the space inside a number.  Each word gets the lowest
confidence of its characters (÷ 100), so one doubtful digit makes the whole
number doubtful.

Before tesseract:

- the image is made grey and capped at :data:`MAX_PIXELS` (a photo of 48
  megapixels is scaled down, never OCR'd whole), and brought to about
  :data:`OCR_DPI` (tesseract reads best with characters some 30 px high);
- skew is measured on a small copy (the angle in ±:data:`MAX_SKEW` degrees
  whose horizontal ink profile is sharpest) and undone;
- orientation: a page read upright has nearly every word sure (≥ 90 %);
  when fewer than :data:`UPRIGHT_SURE` of them are, the page is read again
  turned 180° and the reading with more sure words wins.  (Tesseract's OSD,
  ``--psm 0``, costs 3 CPU-s a page here, more than the reading itself; a
  copier's scan is portrait, so only upside down is looked for.)

Tall brackets are lifted out of the page first (:func:`lift_brackets`) and
handed on as words ``[``/``]``; what stands between a pair is read on its own
as a block of rows (:func:`_pieces_words`), the page's text with the matrices
whitened out.  The labels are read again in their zones (:func:`label_zones`:
left of every matrix, ``=`` and tuple), their sub- and superscripts set on the
line (:mod:`.ocr_labels`), in the same tesseract run as the matrices, and
replace the page pass's words there.  The matrices are read again at other
scales (:data:`VOTE_SCALES`) and their entries voted on (:func:`vote_rows`).
The top and bottom bands are read again (:func:`margin_words`): the layout pass
drops a lone page number.  All these images go to one tesseract process.  Before
all this, typeset fractions are found by their bars, read digits only and replaced
by stand-ins (:mod:`.ocr_fractions`, :func:`_fraction_words`, :func:`_lines_again`).
After all this, printout lines in a monospace font (numpy's) are read again per character
cell, against glyphs of the same page (:mod:`.ocr_monospace`), before the rules below.

Coordinates: pixels of the straightened, scaled image → PDF points by the
image's dpi (``points = pixels · 72 / dpi``), origin top left, so a
:class:`~viewcalc.reading.model.Word` from a scan is in the same unit as one
from a text layer.  (A word's box is in the *straightened* page; with the
skews a copier makes, under 2°, that is within 1.5 % of the page size of the
scanned spot.)

Every subprocess has a timeout (:data:`PAGE_TIMEOUT`); a missing tesseract or
pdftoppm raises :class:`OcrMissing` (the CLI: exit 3, with the apt line), a
page that cannot be rasterised or read raises :class:`OcrError` naming the
file and page (exit 2).
"""
from __future__ import annotations

import collections
import os
import re
import subprocess
import tempfile
from dataclasses import dataclass, replace
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
from PIL import Image, ImageFilter, ImageOps

from .labels import meaning, without_ocr_marks
from ..grading.items import ITEMS
from .model import Box, OcrError, OcrMissing, Page, Reading, ReportReading, Unplaced, Word
from .ocr_fractions import (READ_HEIGHTS, find_fractions, fraction_lines, fraction_words,
                             lone_parts, part_crops, stand_in, take_stand_ins)
from .ocr_labels import flatten, glyph_runs, label_zone, run_box
from .ocr_monospace import read_by_cells

#: Tesseract reads best at about this resolution; scans are resampled to it.
OCR_DPI = 300
#: No image is OCR'd bigger than this (an A4 page at 300 dpi is 8.7 million pixels).
MAX_PIXELS = 12_000_000
#: Grey levels below this are ink where a glyph's pixels are looked at (a digit's box, unread
#: ink beside a number, a minus's bar).
INK = 128
#: Grey levels above this are paper (a scan's background is 230–245, speckles darker).
PAPER = 200
#: Largest skew looked for, in degrees (a copier's is under 2°, a careless photo's more).
MAX_SKEW = 5.0
#: A gap between two characters wider than this × the line's character height splits a word.
SPLIT_GAP = 0.55
#: A label word read below this confidence does not name an item (``P2,nc`` read ``P2,vc¢`` at
#: 89 %; a zone's label counts only its letters and digits, a stray mark makes it 0).
LABEL_CONFIDENCE = 0.90
#: A number read below this confidence is "not read", never a value (see the README's figures).
MIN_CONFIDENCE = 0.80
#: A page with fewer sure words (≥ 90 %) than this share is read turned 180° as well.
UPRIGHT_SURE = 0.85
#: Share of the page at the top and at the bottom read again for lone words (page numbers).
MARGIN_BAND = 0.16  # as pile.NUMBER_BAND: where page numbers are printed
#: A stroke of ink taller than this (inches) is a bracket or a bar: taller than any letter.
BRACKET_MIN_INCH = 0.2
#: A spot of ink no larger than this (inches: a decimal point's size at 12 pt) with no other ink
#: within :data:`SPECK_CLEAR_INCH` of it is a speck (:func:`despeckle`).
SPECK_INCH = 0.02
SPECK_CLEAR_INCH = 0.06
#: Pixels between the pieces stacked into one image for one tesseract run.
STACK_GAP = 36
#: The matrices are read again at these scales of the page's (see :func:`vote_rows`).
VOTE_SCALES = (2 / 3, 4 / 3)
#: A digit's box wider than this × its height holds more than the digit (a swallowed minus).
DIGIT_WIDTH = 0.9
#: Seconds one tesseract or pdftoppm run may take before the page is given up.
PAGE_TIMEOUT = 60.0
#: Dpi assumed for a photo without a resolution: its width taken as an A4 page's.
A4_WIDTH_INCH = 8.27
LANGUAGES = "nld+eng"
INSTALL_HINT = "apt-get install tesseract-ocr tesseract-ocr-nld"


# ---------------------------------------------------------------- subprocesses
def _run(cmd: list[str], what: str, timeout: float = PAGE_TIMEOUT) -> subprocess.CompletedProcess:
    # one thread per tesseract: the pages of a pile run side by side instead (2 cores)
    env = dict(os.environ, OMP_THREAD_LIMIT="1")
    try:
        done = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True,
                              timeout=timeout, env=env)
    except FileNotFoundError as exc:
        hint = INSTALL_HINT if cmd[0] == "tesseract" else "apt-get install poppler-utils"
        raise OcrMissing(f"{cmd[0]} niet gevonden (not found); installeer (install): "
                         f"{hint}") from exc
    except subprocess.TimeoutExpired as exc:
        raise OcrError(f"{what}: {cmd[0]} duurde langer dan {timeout:g} s "
                       f"(took longer than {timeout:g} s)") from exc
    if done.returncode != 0:
        err = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise OcrError(f"{what}: {cmd[0]} faalde (failed): {' | '.join(err[-3:])}")
    return done


# ---------------------------------------------------------------- hOCR → characters
@dataclass(frozen=True)
class _Char:
    text: str
    x0: int
    top: int
    x1: int
    bottom: int
    conf: float


class _HocrChars(HTMLParser):
    """Collects ``ocrx_cinfo`` characters grouped per ``ocrx_word`` and per ``ocr_line``."""

    def __init__(self, ink: np.ndarray | None = None):
        super().__init__()
        self.ink = ink
        self.lines: list[list[list[_Char]]] = []
        self._stack: list[str] = []
        self._char: dict | None = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        cls, title = a.get("class", ""), a.get("title", "")
        self._stack.append(cls)
        if cls in ("ocr_line", "ocr_caption", "ocr_header", "ocr_textfloat"):
            self.lines.append([])
        elif cls == "ocrx_word" and self.lines:
            self.lines[-1].append([])
        elif cls == "ocrx_cinfo" and self.lines and self.lines[-1]:
            fields = dict(f.strip().split(" ", 1) for f in title.split(";") if " " in f.strip())
            box = [int(v) for v in fields.get("x_bboxes", "0 0 0 0").split()]
            self._char = {"box": box, "conf": float(fields.get("x_conf", 0)), "text": ""}

    def handle_data(self, data):
        if self._char is not None:
            self._char["text"] += data

    def handle_endtag(self, tag):
        cls = self._stack.pop() if self._stack else ""
        if cls == "ocrx_cinfo" and self._char is not None:
            c = self._char
            if c["text"].strip():
                word = self.lines[-1][-1]
                word.append(_doubt_wide_digit(_Char(c["text"].strip(), *c["box"], c["conf"]),
                                              word[-1] if word else None, self.ink))
            self._char = None


def _clip_mark(c: _Char, height: int) -> _Char:
    """A decimal mark or separator boxed over three times as wide as high, cut to half its
    height (boxed over the bracket after it, the bracket's ink is its own still); or over
    twice as wide as the line's characters are high (``height``: tesseract boxes a comma as
    high as its line), cut to that height.

    Tesseract now and then boxes a number's last comma over the rest of its line
    (``(−1.81357,`` 455 px wide, over ``2, −5.46852,``): the word then covers its
    neighbours, its second read (a crop of its box) reads them all and disputes it, and
    ink beside it looks read.  A mark is never that wide; what it covered is left to the
    words that read it — or, unread, to :func:`doubt_unread_ink`.
    """
    if c.text not in (".", ",", ";", ":"):
        return c
    if c.x1 - c.x0 > 3 * (c.bottom - c.top):
        return _Char(c.text, c.x0, c.top, c.x0 + (c.bottom - c.top) // 2, c.bottom, c.conf)
    if c.x1 - c.x0 > 2 * height:
        return _Char(c.text, c.x0, c.top, c.x0 + height, c.bottom, c.conf)
    return c


def _digit_alone(ink: np.ndarray, c: _Char) -> tuple[int, int] | None:
    """The columns (x0, x1) of the digit in a digit's box (in ``ink``, the image tesseract
    read) when the box holds it and nothing that could be a sign: one glyph no wider than a
    digit, and beside it only dust (dots under a fifth of its height) or a table rule's piece
    (thin, edge to edge); else None."""
    left, top = max(0, c.x0), max(0, c.top)
    crop = ink[top:c.bottom, left:c.x1]
    pieces = sorted(glyph_runs(crop), key=lambda runs: -sum(end - start for _, start, end in runs))
    if not pieces:
        return None
    glyph = run_box(pieces[0])
    height = glyph[1] - glyph[0]
    if glyph[3] - glyph[2] > DIGIT_WIDTH * height:
        return None
    for runs in pieces[1:]:
        y0, y1, x0, x1 = run_box(runs)
        speck = max(y1 - y0, x1 - x0) < height / 5
        rule = min(y1 - y0, x1 - x0) <= height / 6 and (
            x0 == 0 and x1 == crop.shape[1] or y0 == 0 and y1 == crop.shape[0])
        if not (speck or rule):
            return None
    return left + glyph[2], left + glyph[3]


def _doubt_wide_digit(c: _Char, before: _Char | None, ink: np.ndarray | None = None) -> _Char:
    """Confidence 0 for a digit wider than :data:`DIGIT_WIDTH` × its height where a minus
    could stand before it (not after a digit, a decimal mark or a letter).

    Tesseract now and then takes a thin minus sign into the next digit's box
    and reads ``−4`` as ``4`` at 97 % confidence — a misread, the worst outcome.
    A digit is narrower than it is tall in every font; a box this wide holds
    more than the digit, so the number is doubtful.  Inside a number
    (``−0.600``'s last zeros, boxed over each other) the wide box is only
    tesseract's estimate: no sign stands there; nor after a letter, in a label,
    whose digits tesseract boxes wide as well (``P2``'s ``2`` 47 px wide, 33 high;
    ``MVC3NC``, the arrow read ``3``) — but after an exponent's ``e`` (``1e−4``
    read ``1e4``) a sign may stand.  Where the ink shows the box holds the digit alone,
    boxed over a speck of dust or a table's rule (:func:`_digit_alone`), it stays sure, its
    box cut to the digit (a box over the next column's ink would join two columns).
    """
    last = before.text[-1:] if before is not None else ""
    inside = last.isdigit() or last.isalpha() and last not in "eE" or last in (".", ",")
    if c.text.isdigit() and len(c.text) == 1 and not inside and \
            c.x1 - c.x0 > DIGIT_WIDTH * (c.bottom - c.top):
        alone = _digit_alone(ink, c) if ink is not None else None
        if alone is None:
            return _Char(c.text, c.x0, c.top, c.x1, c.bottom, 0.0)
        return _Char(c.text, alone[0], c.top, alone[1], c.bottom, c.conf)  # the digit's box
    return c


def _words_of_line(words: list[list[_Char]]) -> list[list[_Char]]:
    """Tesseract's words of one line split again at gaps wider than :data:`SPLIT_GAP` × height,
    and after an ``=`` that ends a label (Word's equations set ``P1^{VC}=(0.200,1,…)``
    without a space: the label is read in its zone, the tuple as numbers; a minus read
    ``=``, ``=1.0000``, stays one word: no number) or that a bracket follows (``=(``
    before a tuple of fractions: the bracket opens it)."""
    chars = [c for w in words for c in w]
    if not chars:
        return []
    heights = sorted(c.bottom - c.top for c in chars)
    height = heights[len(heights) // 2]
    out = []
    for w in ([_clip_mark(c, height) for c in w] for w in words):
        part = [w[0]] if w else []
        for prev, c in zip(w, w[1:]):
            # a decimal mark binds both sides: a typewriter font's 246.3571 has wide gaps
            if c.x0 - prev.x1 > SPLIT_GAP * height and not {prev.text, c.text} & {".", ","} \
                    or prev.text == "=" and (any(p.text.isalpha() for p in part)
                                             or c.text in "(["):
                out.append(part)
                part = []
            part.append(c)
        if part:
            out.append(part)
    joined = out[:1]
    for part in out[1:]:  # tesseract's own words 246 and .3571: one number
        last = joined[-1][-1]
        if last.text[-1:].isdigit() and part[0].text in (".", ",") and len(part) > 1 \
                and part[0].x0 - last.x1 < height:
            joined[-1] = joined[-1] + part
        else:
            joined.append(part)
    return joined


#: Tesseract reads the long minus of printed maths as a dash (or a dash and a hyphen,
#: ``—-1``); before a digit it is a minus.
_DASH_MINUS = re.compile(r"(?:[\u2010-\u2015~]-*|-+[\u2010-\u2015~]|--+)(?=\d)")
_LOST_POINT = re.compile(r"[(\[]?[-\u2212]?(?:\d{4,}|0\d+)[,;)\]]*")
_PLUS_SIGN = re.compile(r"(?:^|[(,;\[])\+(?=\d)")


def _tuple_bars(text: str, before: str = "") -> str:
    """A tuple's parentheses read as bars, ``|0.200,1,3.600,1|`` (Word's tall ones), made
    parentheses: a word of numbers and commas, a bar at an end beside a digit or sign; its
    closing one read as a bracket, ``(0.083,−0.111,−0.567,1]``, too — or as a bar or a bracket
    in a word of its own after the tuple's open rest (``before``): ``(0.167,0.833,`` ``1|``."""
    if _TUPLE_END.fullmatch(text) and _TUPLE_OPEN.fullmatch(before):
        return text[:-1] + ")"
    if not _TUPLE_BODY.fullmatch(text):
        return text
    return re.sub(r"(?<=\d)[|\]}]$", ")", re.sub(r"^\|", "(", text))


#: A tuple's start to its end as one word: an opening mark, three numbers or more and their
#: commas (two numbers could be one with a decimal comma), maybe a bar or a bracket.
_TUPLE_BODY = re.compile(
    r"[(|][-\u2212]?\d[\d.\-\u2212]*(?:,[-\u2212]?\d[\d.\-\u2212]*){2,},?[|\]}]?")
#: A tuple's opening to its last comma (numbers only), and its last number with a bar for ``)``.
_TUPLE_OPEN = re.compile(r"[(|][-\u2212]?\d[-\u2212\d.,]*,")
_TUPLE_END = re.compile(r"[-\u2212]?\d[\d.]*[|\]}]")


def words_from_hocr(hocr: str, page: int, scale: float, labels_from: float = float("inf"),
                    ink: np.ndarray | None = None) -> tuple[list[Word], float]:
    """The words of an hOCR text (``scale``: points per pixel) and the share of sure words.

    The share (words at ≥ 90 % confidence) is what decides between a page and
    the page turned 180° (:func:`ocr_page_image`).  Words below the row
    ``labels_from`` (px) are labels: their confidence is that of their letters and
    digits, the only characters that name an item (a subscript's comma read as
    ``;`` at 87 % names the same item).  ``ink``: the image read, dark pixels true, where
    a wide digit's box is looked into (:func:`_doubt_wide_digit`).
    """
    parser = _HocrChars(ink)
    parser.feed(hocr)
    words = []
    for line in parser.lines:
        before = ""
        for chars in _words_of_line(line):
            text = _tuple_bars(_DASH_MINUS.sub("\u2212", "".join(c.text for c in chars)), before)
            before = text
            box = Box(page, min(c.x0 for c in chars) * scale, min(c.top for c in chars) * scale,
                      max(c.x1 for c in chars) * scale, max(c.bottom for c in chars) * scale)
            named = [c for c in chars if c.text.isalnum()] \
                if min(c.top for c in chars) >= labels_from else []
            # nobody prints "+3" in a matrix: a plus before a digit is a minus misread
            # (1435 for 1.435 or 05 for 0.5 is never sure either: see lost_points)
            conf = 0.0 if _PLUS_SIGN.search(text) else \
                min(c.conf for c in (named or chars)) / 100.0
            words.append(Word(box, text, conf, "ocr"))
    return words, (sum(w.confidence >= 0.9 for w in words) / len(words) if words else 0.0)


# ---------------------------------------------------------------- the image
def _skew_angle(img: Image.Image) -> float:
    """The rotation (degrees, counter-clockwise) that makes the text lines horizontal.

    On a copy some 800 px wide: the angle in ±:data:`MAX_SKEW` (steps of 0.1°
    near the best of a 0.5° sweep) whose rows of ink differ most — level lines
    give sharp peaks and empty gaps.
    """
    small = img.copy()
    small.thumbnail((800, 800))
    ink = ImageOps.invert(small).point(lambda v: 255 if v > 96 else 0)

    def sharpness(angle: float) -> float:
        rows = np.asarray(ink.rotate(angle, resample=Image.NEAREST), dtype=np.float32).sum(1)
        return float(np.square(np.diff(rows)).sum())

    def best(angles) -> float:  # ties (a blank page) go to the smallest turn
        return float(max(angles, key=lambda a: (sharpness(a), -abs(a))))

    coarse = best(np.arange(-MAX_SKEW, MAX_SKEW + 0.01, 0.5))
    return round(best(np.arange(coarse - 0.4, coarse + 0.41, 0.1)), 2)


def prepare(img: Image.Image, dpi: float) -> tuple[Image.Image, float, float]:
    """Grey, at most :data:`MAX_PIXELS`, at about :data:`OCR_DPI`, paper white (above
    :data:`PAPER`), straightened; its dpi and the angle (degrees counter-clockwise) it was
    turned by."""
    img = ImageOps.exif_transpose(img).convert("L")
    factor = min(OCR_DPI / dpi, (MAX_PIXELS / (img.width * img.height)) ** 0.5)
    if abs(factor - 1) > 0.05:
        img = img.resize((max(1, round(img.width * factor)), max(1, round(img.height * factor))),
                         Image.LANCZOS)
        dpi *= factor
    # paper is light grey in a scan: white, so that no crop of it has edges tesseract reads
    img = img.point(lambda v: 255 if v > PAPER else v)
    angle = _skew_angle(img)
    if abs(angle) < 0.1:
        return img, dpi, 0.0
    return img.rotate(angle, resample=Image.BICUBIC, expand=False, fillcolor=255), dpi, angle


def _box_sums(mask: np.ndarray, r: int) -> np.ndarray:
    """For every pixel, how many pixels of ``mask`` lie in the square of side 2r+1 round it."""
    def along_rows(a: np.ndarray) -> np.ndarray:  # numpy sums along a row fastest
        c = np.pad(a, ((0, 0), (r + 1, r))).cumsum(1, dtype=np.int32)
        return c[:, 2 * r + 1:] - c[:, :-2 * r - 1]
    return along_rows(np.ascontiguousarray(along_rows(mask).T)).T


def despeckle(img: Image.Image, dpi: float) -> Image.Image:
    """``img`` without the specks of dust and toner that stand alone on the paper.

    A copier leaves dots of a decimal point's size all over a page; between two entries of a
    matrix tesseract reads one as a decimal mark (``0.0`` for ``0  0``), beside one as a
    parenthesis or a colon.  A dot whose square of :data:`SPECK_INCH` holds all the ink of
    the larger square of :data:`SPECK_CLEAR_INCH` round it is painted white.  A decimal
    point always has a digit nearer than that (in a typewriter font too), the dot of an
    ``i`` its stem, a colon's dot the other one.
    """
    grey = np.asarray(img)
    ink = grey < PAPER
    # on cells of k × k pixels (about 100 dpi): a tenth of the work, the same specks
    k = max(1, round(dpi / 100))
    h, w = ink.shape[0] // k * k, ink.shape[1] // k * k
    cells = np.zeros((h // k, w // k), bool)
    for dy in range(k):
        for dx in range(k):
            cells |= ink[dy:h:k, dx:w:k]
    r = max(1, round(SPECK_INCH * dpi / k / 2))
    alone = (_box_sums(cells, r) == _box_sums(cells, round(SPECK_CLEAR_INCH * dpi / k))) & cells
    if not alone.any():
        return img
    # the whole speck, not only the cells whose square it fills
    grown = np.zeros_like(ink)
    grown[:h, :w] = np.repeat(np.repeat(_box_sums(alone, r) > 0, k, axis=0), k, axis=1)
    out = grey.copy()
    out[grown & ink] = 255
    return Image.fromarray(out)


def _save(img: Image.Image, path: Path) -> None:
    """An image for tesseract, as a plain grey map (``.pgm``: a page's PNG took 0.3–0.7 CPU-s
    to compress, the PGM 0.02)."""
    img.save(path, format="PPM")


def _tesseract_words(image: Path, page: int, scale: float, what: str, psm: int = 3,
                     labels_from: float = float("inf")) -> tuple[list[Word], float]:
    return _tesseract_many([image], page, scale, what, psm, labels_from)[0]


def _tesseract_many(images: list[Path], page: int, scale: float, what: str, psm: int = 3,
                    labels_from: float = float("inf"), allowed: str = ""
                    ) -> list[tuple[list[Word], float]]:
    """Each image's words (:func:`words_from_hocr`), all read by one tesseract process (a
    list of images: its start, some 0.6 CPU-s with two languages, paid once); only the
    characters ``allowed`` when given."""
    source = str(images[0])
    if len(images) > 1:
        source = str(images[0].with_name("images.txt"))
        Path(source).write_text("".join(f"{p}\n" for p in images), encoding="utf-8")
    only = ["-c", f"tessedit_char_whitelist={allowed}"] if allowed else []
    done = _run(["tesseract", source, "-", "-l", LANGUAGES, "--psm", str(psm),
                 "--dpi", str(OCR_DPI), "-c", "hocr_char_boxes=1", *only, "hocr"], what)
    hocr = done.stdout.decode("utf-8", "replace")
    parts = re.split(r"(?=<div class=.ocr_page.)", hocr)[1:] or [hocr]
    inks = []
    for path in images:
        with Image.open(path) as img:
            inks.append(np.asarray(img.convert("L")) < INK)
    return [words_from_hocr(part, page, scale, labels_from if k == 0 else float("inf"), ink)
            for k, (part, ink) in enumerate(zip(parts, inks))]


def margin_strip(img: Image.Image) -> Image.Image:
    """The top and bottom :data:`MARGIN_BAND` of the page, one above the other, 40 px apart."""
    band = int(img.height * MARGIN_BAND)
    strip = Image.new("L", (img.width, 2 * band + 40), 255)
    strip.paste(img.crop((0, 0, img.width, band)), (0, 0))
    strip.paste(img.crop((0, img.height - band, img.width, img.height)), (0, band + 40))
    return strip


def margin_words(found: list[Word], img: Image.Image, words: list[Word], number: int,
                 scale: float) -> list[Word]:
    """Words of the :func:`margin_strip` (``found``, read as a plain block of lines) that the
    page pass (``words``) left out, in the page's coordinates.

    Tesseract's page layout drops a lone footer number (``2``) as noise; the two
    bands are read again with ``--psm 6`` (sparse text, 11, drops it too), and a word
    found there that touches no word of the first pass is added (a matrix at the page's
    foot is read in the band too, its ``1`` there ``1.`` with the bracket's trace).
    """
    band = int(img.height * MARGIN_BAND)
    shift = (img.height - 2 * band - 40) * scale  # the bottom band back to its place
    added = []
    for w in found:
        if w.box.top >= (band + 20) * scale:
            w = Word(Box(number, w.box.x0, w.box.top + shift, w.box.x1, w.box.bottom + shift),
                     w.text, w.confidence, w.source)
        if not any(o.box.x0 < w.box.x1 and w.box.x0 < o.box.x1 and
                   o.box.top < w.box.bottom and w.box.top < o.box.bottom for o in words):
            added.append(w)
    return added


def _stack(crops: list[Image.Image]) -> tuple[Image.Image, list[tuple[int, int]]]:
    """Image pieces one below the other, :data:`STACK_GAP` px apart, and each one's rows."""
    sheet = Image.new("L", (max(c.width for c in crops) + 2 * STACK_GAP,
                            sum(c.height + STACK_GAP for c in crops) + STACK_GAP), 255)
    slots, y = [], STACK_GAP
    for c in crops:
        sheet.paste(c, (STACK_GAP, y))
        slots.append((y, y + c.height))
        y += c.height + STACK_GAP
    return sheet, slots


def _vertical_strokes(ink: np.ndarray, min_run: int) -> list[tuple[int, int, int]]:
    """Columns' runs of ink at least ``min_run`` pixels long: (column, top, bottom).  Only
    the columns with that much ink in all are looked at (a page's few: 0.3 CPU-s less)."""
    columns = np.flatnonzero(np.count_nonzero(ink, axis=0) >= min_run)
    padded = np.zeros((ink.shape[0] + 2, len(columns)), dtype=np.int8)
    padded[1:-1] = ink[:, columns]
    edges = np.diff(padded, axis=0).T
    starts, ends = np.nonzero(edges == 1), np.nonzero(edges == -1)
    return [(int(columns[k]), int(top), int(bottom))
            for k, top, bottom in zip(starts[0], starts[1], ends[1]) if bottom - top >= min_run]


def _component(mask: np.ndarray, seed: tuple[int, int]) -> np.ndarray:
    """The 8-connected piece of ``mask`` holding ``seed``, from its runs of ink
    (:func:`.ocr_labels.glyph_runs`; a photo's shadow is one piece hundreds of pixels
    across, which a pixel-at-a-time growth took a minute a page to fill)."""
    piece = np.zeros_like(mask)
    y, x = seed
    for runs in glyph_runs(mask):
        if any(row == y and start <= x < end for row, start, end in runs):
            for row, start, end in runs:
                piece[row, start:end] = True
            break
    return piece


def lift_brackets(img: Image.Image, dpi: float) -> tuple[np.ndarray, list[tuple]]:
    """The page without its tall brackets, and each bracket: (side, x0, top, x1, bottom) in px.

    Tesseract reads the tall brackets of a typeset matrix as letters (``[``
    beside four rows becomes ``Re``, ``is``).  Every connected piece of ink
    with a vertical stroke taller than :data:`BRACKET_MIN_INCH`, at most a third
    as wide as it is tall, is painted white (with its blurred halo); its side
    is ``[`` when the stroke is in its left half (an opening bracket), else ``]``.
    """
    grey = np.asarray(img)
    min_run = int(BRACKET_MIN_INCH * dpi)
    # a hairline is light grey in a blurred scan; the piece is filled on darker ink (its halo
    # would join it to the entries beside it) and its halo painted over by growing it
    runs = _vertical_strokes(grey < 192, min_run)
    dark = grey < 160
    cleaned, seen, found = grey.copy(), np.zeros(grey.shape, bool), []
    for col, top, bottom in runs:
        mid = top + int(np.argmin(grey[top:bottom, col]))  # the stroke's darkest pixel
        if seen[mid, col] or not dark[mid, col]:
            continue
        x0, x1 = max(0, col - min_run), min(grey.shape[1], col + min_run)
        reach = min_run  # grown while the piece runs out of the window at the top or bottom
        for _ in range(5):
            y0, y1 = max(0, top - reach), min(grey.shape[0], bottom + reach)
            piece = _component(dark[y0:y1, x0:x1], (mid - y0, col - x0))
            rows, cols = np.nonzero(piece.any(axis=1))[0], np.nonzero(piece.any(axis=0))[0]
            if (rows[0] > 0 or y0 == 0) and (rows[-1] < piece.shape[0] - 1
                                              or y1 == grey.shape[0]):
                break
            reach *= 2
        seen[y0:y1, x0:x1] |= piece
        height, width = rows[-1] - rows[0] + 1, cols[-1] - cols[0] + 1
        touches = rows[0] == 0 or cols[0] == 0 or rows[-1] == piece.shape[0] - 1 \
            or cols[-1] == piece.shape[1] - 1
        if width * 3 > height or touches:  # a frame, a rule round text, a blot: left alone
            continue
        grown = np.asarray(Image.fromarray(piece.astype(np.uint8) * 255)
                           .filter(ImageFilter.MaxFilter(7))) > 0
        cleaned[y0:y1, x0:x1][grown] = 255
        side = "[" if col - x0 - cols[0] < width / 2 else "]"
        found.append((side, x0 + cols[0], y0 + rows[0], x0 + cols[-1] + 1, y0 + rows[-1] + 1))
    return cleaned, found


def matrix_regions(brackets: list[tuple]) -> list[tuple[int, int, int, int]]:
    """(x0, top, x1, bottom) between each opening bracket and the nearest closing one right of
    it that spans the same rows (within a quarter of its height)."""
    regions = []
    for side, x0, top, x1, bottom in brackets:
        if side != "[":
            continue
        tall = bottom - top
        partners = [b for b in brackets if b[0] == "]" and b[1] > x1
                    and abs(b[2] - top) < tall / 4 and abs(b[4] - bottom) < tall / 4]
        if partners:
            close = min(partners, key=lambda b: b[1])
            regions.append((x1, min(top, close[2]), close[1], max(bottom, close[4])))
    return regions


_POINT_NAME = re.compile(r"P[^\w\s]?\w?[^\w\s]?")
_TUPLE_START = re.compile(r"^\((?:[-\u2212\u2010-\u2015]|\d)")
#: A mark no label holds: the trace of a script OCR did not read (``P2PC*`` for ``P_2^{PC_h}``),
#: save the marks OCR reads for an arrow or beside a point's number (labels.without_ocr_marks).
_STRAY_MARK = re.compile(r"[^\w,.=:;()\-\u2212 ]")


def _text_height(words: list[Word], scale: float) -> float:
    """The median height (px) of the page's words with letters (0: none)."""
    text = [w.box.bottom - w.box.top for w in words if any(c.isalpha() for c in w.text)]
    return float(np.median(text)) / scale if text else 0.0


def label_zones(grey: np.ndarray, words: list[Word], brackets, regions, scale: float
                ) -> list[tuple[int, int, int, int, int]]:
    """Where the page's label symbols stand (px): (x0, top, x1, bottom, middle row), left of
    every ``=`` the page pass read and left of every matrix's opening bracket (whose
    ``T =`` the page pass may have dropped); overlapping zones once."""
    height = _text_height(words, scale)
    if not height:
        return []
    ends = []  # the surest middle row first: a matrix's, an "=" alone, a word and its "="
    for x0, top, _x1, bottom in regions:
        opening = [b for b in brackets if b[0] == "[" and b[3] == x0]
        if opening:
            ends.append((opening[0][1] - 1, (top + bottom) // 2))
    for w in sorted((w for w in words if w.text.endswith("=")), key=lambda w: w.text != "="):
        ends.append((int(w.box.x1 / scale) + 1, int((w.box.top + w.box.bottom) / 2 / scale)))
    # a tuple's "(" when its "=" was read as a dash or not at all
    ends += [(int(w.box.x0 / scale) - 1, int((w.box.top + w.box.bottom) / 2 / scale))
             for w in words if _TUPLE_START.match(w.text)]
    # a point's name alone, a table's column header or a heading: "P," for P_1
    ends += [(int(w.box.x1 / scale + height / 2), int((w.box.top + w.box.bottom) / 2 / scale))
             for w in words if _POINT_NAME.fullmatch(w.text)]
    zones: list[tuple[int, int, int, int, int]] = []
    for right, middle in ends:
        zone = label_zone(grey, right, middle, height)
        if zone is None or zone[2] - zone[0] < 0.5 * height:
            continue
        inside = [w for w in words if _inside(w, _zone_box(zone, words[0].page, scale))]
        if inside and all(_is_number(w.text) for w in inside):
            continue  # numbers read there: a table's cell before the tuple, not its label
        if not any(z[0] < zone[2] and zone[0] < z[2] and z[1] < zone[3] and zone[1] < z[3]
                   for z in zones):
            zones.append(zone + (middle,))
    return zones


def _region_words(found: list[Word], slots, regions, factor: float = 1.0
                  ) -> list[list[Word]]:
    """Words read on a stacked sheet of matrix crops (each scaled by ``factor``) → each region's
    words, in the page's pixels."""
    out: list[list[Word]] = [[] for _ in regions]
    for w in found:
        k = next((k for k, (a, b) in enumerate(slots[:len(regions)])
                  if a <= _middle([w]) <= b), None)
        if k is None:
            continue
        dx, dy = regions[k][0], regions[k][1]
        left, top = STACK_GAP, slots[k][0]  # the crop's corner on the sheet
        out[k].append(Word(Box(w.box.page, (w.box.x0 - left) / factor + dx,
                               (w.box.top - top) / factor + dy, (w.box.x1 - left) / factor + dx,
                               (w.box.bottom - top) / factor + dy),
                           w.text, w.confidence, w.source))
    return out


#: A letter O standing for a zero in a matrix: alone, or as a printout writes the zero (``0.,``);
#: or a zero read as two round marks (``oO``, ``O0``) or as ``Q``.  The digits-only second read
#: (:func:`second_opinion`) checks each: two zeros glued read ``00`` there, and are doubted.
_LETTER_ZERO = re.compile(r"([\[(]*)(?:[Oo0]{2}(?<!00)|[Oo]|Q)((?:\.,?|,)?[\]),;]*)")


def _zero_for_o(words: list[Word]) -> list[Word]:
    """A matrix's or a row's words with a letter O read for a zero made the zero: there
    is no letter in a grid of numbers."""
    return [replace(w, text=_LETTER_ZERO.sub(r"\g<1>0\g<2>", w.text))
            if _LETTER_ZERO.fullmatch(w.text) else w for w in words]


def _number_neighbours(words: list[Word]) -> list[tuple[Word, Word | None, Word | None]]:
    """Each word, in the order given, with the numbers next to it on its line, left and right
    (None where the neighbour is no number, or there is none), past the marks alone
    (:data:`_JUNK`; a mark, a comma lower than the digits, counts on the line its middle is
    in)."""
    marks = [k for k, w in enumerate(words) if _JUNK.fullmatch(words[k].text)]
    beside: dict[int, tuple] = {k: (None, None) for k in marks}
    rest = [k for k in range(len(words)) if k not in beside]
    placed: set[int] = set()
    for line in _rows([words[k] for k in rest]):
        top, bottom = min(w.box.top for w in line), max(w.box.bottom for w in line)
        ids = {id(w) for w in line}
        mine = [k for k in marks if k not in placed and top <= _middle([words[k]]) <= bottom]
        placed.update(mine)
        for k in [k for k in rest if id(words[k]) in ids] + mine:
            x = _middle_x(words[k])
            left = [n for n in line if _middle_x(n) < x]
            right = [n for n in line if _middle_x(n) > x]
            near = (max(left, key=_middle_x) if left else None,
                    min(right, key=_middle_x) if right else None)
            beside[k] = tuple(n if n is not None and _is_number(n.text) else None for n in near)
    return [(w, *beside[k]) for k, w in enumerate(words)]


def _middle_x(w: Word) -> float:
    return (w.box.x0 + w.box.x1) / 2


#: What OCR reads for a printout's square brackets at the ends of a row of numbers.
_OPENING_LIKE = re.compile(r"[\[L]+")
_CLOSING_LIKE = re.compile(r"[\]J}]+,?|[IJ]N?D\)")  # numpy's ]]) read ID), JD), IND)
#: A number with a parenthesis it never opened: a speck beside the digits, read ``0)``.
_STRAY_CLOSE = re.compile(r"[-\u2212]?\d[\d.,]*\)")
#: A minus and a one read as a letter: ``—l``.
_MINUS_ONE = re.compile(r"[-\u2212\u2010-\u2015]+[lI]")
#: A speck over a decimal point read as a colon beside it: ``-0.:600000``.
_SPECK_COLON = re.compile(r"[-\u2212]?\d+(?:\.:|:\.)\d+")
#: A quote mark glued before a zero or a sign: a speck — or before a zero a minus, which its
#: value does not see (a digit read as the mark is the digits-only read's to find:
#: ``second_opinion``); before a sign no digit stands.
_MARK_ZERO = re.compile(
    r"[\u2018\u2019\u201a\u201e\u201c\u201d`'\"]+(0(?:[.,]0*)?|[-\u2212]\d[\d.,]*)")
#: A raised mark glued after a number (``0°``): a speck; no digit is raised in a matrix.
_MARK_AFTER = re.compile(r"([-\u2212]?\d[\d.,]*)[\u00b0\u2018\u2019`'\"]+")


#: A character is at most this many times as wide as the word is high (a minus, a zero: about
#: 0.6); a number read far wider is a table's rule read as ``0`` or ``OO``, with a digit or not.
RULE_WIDTH = 1.5


def _rule_read(w: Word) -> bool:
    """A sure number, or round marks for a zero, in a box too wide for its characters (a
    doubtful word is kept: it is the doubt of whatever it stands in)."""
    return w.confidence >= MIN_CONFIDENCE and \
        bool(_is_number(w.text) or _LETTER_ZERO.fullmatch(w.text)) and \
        w.box.x1 - w.box.x0 > RULE_WIDTH * (w.box.bottom - w.box.top) * len(w.text)


def grid_marks(words: list[Word]) -> list[Word]:
    """A page's words as a row of numbers means them: a letter O beside a number is the zero
    (:func:`_zero_for_o`), ``L`` or ``[L`` before a row's first number its bracket ``[``,
    ``J`` or ``}`` after its last ``]`` and ``ID)`` numpy's closing ``]])`` (Octave's and
    numpy's printouts have no tall brackets to find them by), and a ``)`` no ``(`` opened
    inside a row (``0) 1 0 -3``: a tuple's last number has a separator before it, and the
    next tuple opens) a speck, ``—l`` beside a number the minus one, a colon beside a
    number's decimal point, a quote mark before a zero or a sign (``‘0``, ``„0``, ``“−1.36``)
    and a raised mark after a number (``0°``) specks; a table's rule read as a number (:func:`_rule_read`) is
    dropped.  No digit is made up but the zero and the one."""
    # a label zone's words share the box of the ink they cover (_pieces_words): not too wide
    boxes = collections.Counter(w.box for w in words)
    words = [w for w in words if boxes[w.box] > 1 or not _rule_read(w)]
    words = [_zero_for_o([w])[0] if left or right else w
             for w, left, right in _number_neighbours(words)]
    out = []
    for w, left, right in _number_neighbours(words):  # the zeros are numbers now
        if right and not left and _OPENING_LIKE.fullmatch(w.text):
            w = replace(w, text="[" * len(w.text))
        elif left and not right and _CLOSING_LIKE.fullmatch(w.text):
            w = replace(w, text="]])" if w.text.endswith(")") else re.sub("[J}]", "]", w.text))
        elif right and _STRAY_CLOSE.fullmatch(w.text) and right.text[:1] not in "([" and \
                not (left and left.text.endswith((",", ";"))):
            w = replace(w, text=w.text[:-1])
        elif (left or right) and _MINUS_ONE.fullmatch(w.text):
            w = replace(w, text="\u22121")
        elif _SPECK_COLON.fullmatch(w.text):
            w = replace(w, text=w.text.replace(":", ""))
        elif (left or right) and (speck := _MARK_ZERO.fullmatch(w.text) or
                                  _MARK_AFTER.fullmatch(w.text)):
            w = replace(w, text=speck[1])
        out.append(w)
    return out


def marks_between_numbers(words: list[Word]) -> list[Word]:
    """A page's words without the marks that stand alone between two numbers on a line
    (:data:`_JUNK`: numpy's ``0. ,`` read with its comma apart, a speck): the layout would
    end a matrix's row at them.  Done last, when the rules that look for ink no word
    accounts for have seen them."""
    return [w for w, left, right in _number_neighbours(words)
            if not (left and right and _JUNK.fullmatch(w.text))]


def _middle(words: list[Word]) -> float:
    """The mean of the words' vertical middles."""
    return sum((w.box.top + w.box.bottom) / 2 for w in words) / len(words)


def _rows(words: list[Word]) -> list[list[Word]]:
    """A matrix's words in rows, top to bottom (a word joins the row whose middle is within
    half its height of its own), each row left to right."""
    rows: list[list[Word]] = []
    for w in sorted(words, key=lambda w: _middle([w])):
        if rows and abs(_middle([w]) - _middle(rows[-1])) <= (w.box.bottom - w.box.top) / 2:
            rows[-1].append(w)
        else:
            rows.append([w])
    return [sorted(r, key=lambda w: w.box.x0) for r in rows]


#: Marks that stand for no number: a bracket's or a speck's trace read inside a matrix (a
#: decimal mark, a printout's separator or a colon alone, between entries, is a speck or says
#: nothing).
_JUNK = re.compile(r"[\u00b0~\"'`\u2018-\u201e\u00ab\u00bb^*\u2022\u00b7.,:;]+")


def _same_text(text: str) -> str:
    """A word as reads are compared: every dash before a digit and every hyphen a minus, without
    the brackets and separators round it (one read sees ``1.,`` where another sees ``1.``,
    a speck beside a digit is read as a parenthesis: ``0)``; a changed digit never is)."""
    return _DASH_MINUS.sub("\u2212", text).replace("-", "\u2212").strip("()[],;")


def _columns(row_reads: dict[int, list[Word]]) -> list[dict[int, list[Word]]]:
    """The words of one row as several reads read it, in columns: words whose spans overlap
    (through one another: ``0.0`` read across two entries joins their columns), left to
    right, each column's words per read."""
    spans = sorted(((w.box.x0, w.box.x1, k, w) for k, row in row_reads.items() for w in row),
                   key=lambda t: t[0])
    columns: list[tuple[float, dict[int, list[Word]]]] = []
    for x0, x1, k, w in spans:
        if columns and x0 < columns[-1][0]:
            right, words = columns[-1]
            columns[-1] = (max(right, x1), words)
        else:
            columns.append((x1, {}))
        columns[-1][1].setdefault(k, []).append(w)
    return [words for _, words in columns]


def _sure(words: list[Word]) -> bool:
    """Numbers all, each read sure (a number that lost its point, :data:`_LOST_POINT`, is not,
    nor one with a character no number is written with: ``-!1``)."""
    return bool(words) and all(w.confidence >= MIN_CONFIDENCE and _is_number(w.text)
                               and not _LOST_POINT.fullmatch(w.text)
                               and set(w.text) <= set(_NUMBER_CHARS + "[]") for w in words)


def vote_rows(reads: list[list[Word]]) -> list[Word]:
    """One matrix's words from several reads of it (the first the page's own), entry by entry:
    in each row, each column as at least two reads read it; else as the first read has it.

    Tesseract's slips in a matrix depend on the scale it reads at (``01 0 0`` for
    ``0 1 0 0`` at one, ``0.78087 O0`` for ``0.78087 0`` at another, ``—l`` for ``−1``
    at a third), so two reads that agree on an entry stand in for a first read that is
    not sure of it.  Words the reads agree on keep the highest confidence any of them
    gave (a word zeroed by a rule — a plus sign, a lost point, a swallowed minus — is
    zeroed in each), and are written as most of them wrote them (``0`` for ``(0)``, ``0``,
    ``0``: reads agree on a number whatever the brackets and separators round it, which a
    speck can add).  Reads never outvote a sure first read: when two sure reads agree on
    other numbers than it (``6`` for ``0``, twice), the entry is doubtful.  An entry no
    two reads agree on is left to the first read and the checks after it: voting never
    makes a number up.  Marks that stand for no number (:data:`_JUNK`) are dropped first.
    """
    rows = [_rows([w for w in words if not _JUNK.fullmatch(w.text)]) for words in reads]
    used = [set() for _ in reads]
    out: list[Word] = []
    for i, read_rows in enumerate(rows):
        for j, row in enumerate(read_rows):
            if j in used[i]:
                continue
            middle, half = _middle(row), max(w.box.bottom - w.box.top for w in row) / 2
            same_place = {i: j}  # the row in every other read that stands at the same height
            for k in range(i + 1, len(reads)):
                near = [m for m, r in enumerate(rows[k])
                        if m not in used[k] and abs(_middle(r) - middle) <= half]
                if near:
                    same_place[k] = near[0]
            for k, m in same_place.items():
                used[k].add(m)
            for column in _columns({k: rows[k][m] for k, m in same_place.items()}):
                groups: dict[tuple, list[int]] = {}
                for k, ws in column.items():
                    groups.setdefault(tuple(_same_text(w.text) for w in ws), []).append(k)
                agreed = sorted(max(groups.values(), key=len))  # of three, one pair at most
                first = column.get(0, [])
                if len(agreed) < 2:
                    out += first
                    continue
                peers = [column[k] for k in agreed]
                raw = [tuple(w.text for w in column[k]) for k in agreed]
                model = column[agreed[max(range(len(raw)), key=lambda n: (raw.count(raw[n]), -n))]]
                voted = [replace(w, confidence=max(p[n].confidence for p in peers))
                         for n, w in enumerate(model)]
                if 0 in agreed or not _sure(first):
                    out += voted
                elif _sure(voted):  # sure reads that differ: neither is believed
                    out += [replace(w, confidence=0.0) for w in first]
                else:
                    out += first
    return out


def _points(words: list[Word], scale: float) -> list[Word]:
    """Words with boxes in pixels → in points (``scale``: points per pixel)."""
    return [Word(Box(w.box.page, w.box.x0 * scale, w.box.top * scale, w.box.x1 * scale,
                     w.box.bottom * scale), w.text, w.confidence, w.source) for w in words]


def _pieces_words(cleaned: np.ndarray, text_only: np.ndarray, regions, zones, height: float,
                  work: Path, number: int, scale: float, what: str, extra=()
                  ) -> tuple[list[Word], list[list[Word]], list[list[Word]]]:
    """The words inside the matrices, read on their own as blocks of rows, each label zone's
    words, its scripts set on the line (:func:`.ocr_labels.flatten`), and the words of each
    ``extra`` image (in its pixels): all of a page's matrices and labels stacked into one
    image, read as a block (``--psm 6``); the matrices read again at each of
    :data:`VOTE_SCALES` and their entries voted on (:func:`vote_rows`); one tesseract run
    for all the images."""
    crops = [Image.fromarray(cleaned[top:bottom, x0:x1]) for x0, top, x1, bottom in regions]
    flats = []
    for x0, top, x1, bottom, middle in zones:
        band = (int(middle - 0.4 * height) - top, int(middle + 0.4 * height) - top)
        flats.append(flatten(text_only[top:bottom, x0:x1], band))
    pieces = crops + [f[0] for f in flats if f]
    images, sheets, slots, labels_from = [], [], [], float("inf")
    if pieces:
        sheet, slots = _stack(pieces)
        images.append(sheet)
        if len(slots) > len(regions):
            labels_from = slots[len(regions)][0] - STACK_GAP / 2
    for factor in VOTE_SCALES if regions else ():
        scaled, scaled_slots = _stack([c.resize((max(1, round(c.width * factor)),
                                                 max(1, round(c.height * factor))),
                                                Image.LANCZOS) for c in crops])
        images.append(scaled)
        sheets.append((scaled_slots, factor))
    images += extra
    paths = [work / f"pieces{n}.pgm" for n in range(len(images))]
    for image, path in zip(images, paths):
        _save(image, path)
    read = [words for words, _ in _tesseract_many(paths, number, 1.0, what, psm=6,
                                                  labels_from=labels_from)]
    found = read[0] if pieces else []
    reads = [_region_words(found, slots, regions)] + [
        _region_words(words, scaled_slots, regions, factor)
        for words, (scaled_slots, factor) in zip(read[1:], sheets)]
    matrix_words = _points([w for k in range(len(regions))
                            for w in vote_rows([_zero_for_o(r[k]) for r in reads])], scale)
    owner = list(range(len(regions))) + [k for k, f in enumerate(flats) if f]
    label_words: list[list[Word]] = [[] for _ in zones]
    for w in found:
        middle = (w.box.top + w.box.bottom) / 2
        slot = next((k for k, (a, b) in enumerate(slots) if a <= middle <= b), None)
        if slot is None or slot < len(regions):
            continue
        k = owner[slot]
        x0, top, x1, bottom, middle_row = zones[k]
        # back to the page: the parts of the flat label the word covers
        fx0, fx1 = w.box.x0 - STACK_GAP, w.box.x1 - STACK_GAP
        covered = [p for p in flats[k][1] if p[0] < fx1 and p[1] > fx0] or flats[k][1]
        label_words[k].append(Word(Box(number, (x0 + min(p[2] for p in covered)) * scale,
                                       (middle_row - height / 2) * scale,
                                       (x0 + max(p[3] for p in covered)) * scale,
                                       (middle_row + height / 2) * scale),
                                   w.text, 0.0 if _STRAY_MARK.search(without_ocr_marks(w.text))
                                   else w.confidence, w.source))
    return matrix_words, label_words, read[len(read) - len(extra):]


def _replace_in_zones(words: list[Word], zones, label_words, scale: float) -> list[Word]:
    """``words`` with the page pass's words inside each label zone replaced by the zone's own
    (when it read any)."""
    out = list(words)
    for zone, found in zip(zones, label_words):
        if found:
            box = _zone_box(zone, found[0].page, scale)
            out = [w for w in out if not _inside(w, box)] + found
    return out


def _zone_box(zone, page: int, scale: float) -> Box:
    """A label zone (px) as a box in points, a point wider each way."""
    x0, top, x1, bottom = zone[:4]
    return Box(page, x0 * scale - 1, top * scale - 1, x1 * scale + 1, bottom * scale + 1)


def _is_number(text: str) -> bool:
    """Digits and no letters: a number (``P1VC=``, a label from its zone, is not one)."""
    return any(c.isdigit() for c in text) and not any(c.isalpha() for c in text)


def _digits(text: str) -> str:
    """A number's digits, which two reads must agree on (the second read drops minus signs
    and sees specks as points: signs are guarded by :func:`_doubt_wide_digit` and the plus
    rule instead)."""
    return re.sub(r"[^0-9]", "", text)


#: What a number is written with: the characters a digits-only read allows.
_NUMBER_CHARS = "0123456789.,-\u2212()"
#: What a number's second read allows: a decimal-comma tuple's separator too (``(0,4472; 1;``:
#: with no ``;`` to write, tesseract writes ``1;`` as ``15``).
_SECOND_READ_CHARS = _NUMBER_CHARS + ";"


def _fraction_words(grey: np.ndarray, fractions, work: Path, number: int, scale: float,
                    what: str) -> list[Word]:
    """The page's fractions as words (:func:`.ocr_fractions.fraction_words`): their parts read
    at each of the read heights, all in one tesseract run that allows only
    :data:`_NUMBER_CHARS`; the parts those reads mostly missed (:func:`.ocr_fractions.lone_parts`)
    read again in a second run, each on an image of its own."""
    if not fractions:
        return []
    crops = part_crops(grey, fractions)
    each = len(crops) // len(READ_HEIGHTS)
    sheets = [_stack(crops[k * each:(k + 1) * each]) for k in range(len(READ_HEIGHTS))]
    paths = [work / f"fractions{n}.pgm" for n in range(len(sheets))]
    for (sheet, _), path in zip(sheets, paths):
        _save(sheet, path)
    read = _tesseract_many(paths, number, 1.0, what, psm=6, allowed=_NUMBER_CHARS)
    nowhere = [(0, 0, 0, 0)] * each
    parts = [ws for (found, _), (_, slots) in zip(read, sheets)
             for ws in _region_words(found, slots, nowhere)]
    lone = lone_parts(fractions, parts)
    if lone:  # each on an image of its own, at each height, as one line (--psm 7)
        places = [s * each + i for i in lone for s in range(len(READ_HEIGHTS))]
        paths = [work / f"part{k}.pgm" for k in range(len(places))]
        for k, path in zip(places, paths):
            _save(crops[k], path)
        for k, (found, _) in zip(places, _tesseract_many(paths, number, 1.0, what, psm=7,
                                                         allowed=_NUMBER_CHARS)):
            parts[k] = found
    return fraction_words(fractions, parts, number, scale, MIN_CONFIDENCE)


def _lines_again(words: list[Word], text_only: np.ndarray, lines, work: Path, number: int,
                 scale: float, what: str) -> list[Word]:
    """``words`` with those on the ``lines`` (rows (top, bottom) of ``text_only``, px) replaced
    by the lines' own words, read stacked as a block (``--psm 6``)."""
    if not lines:
        return words
    sheet, slots = _stack([Image.fromarray(text_only[top:bottom]) for top, bottom in lines])
    path = work / "lines.pgm"
    _save(sheet, path)
    found, _ = _tesseract_words(path, number, 1.0, what, psm=6)
    width = text_only.shape[1]
    again = _region_words(found, slots, [(0, top, width, bottom) for top, bottom in lines])
    return [w for w in words if not any(top * scale <= _middle([w]) <= bottom * scale
                                        for top, bottom in lines)] + \
        _points([w for ws in again for w in ws], scale)


def _digit_reads(crops: list[Image.Image], work: Path, what: str) -> list[str]:
    """The text of each crop, stacked one per line into one image and read as a block
    (``--psm 6``) with only digits, signs, decimal marks, separators and parentheses allowed."""
    sheet, slots = _stack(crops)
    path = work / "numbers.pgm"
    _save(sheet, path)
    done = _run(["tesseract", str(path), "-", "--psm", "6", "-c",
                 f"tessedit_char_whitelist={_SECOND_READ_CHARS}", "tsv"], what)
    read = [""] * len(crops)
    for row in done.stdout.decode("utf-8", "replace").splitlines()[1:]:
        cells = row.split("\t")
        if len(cells) < 12 or not cells[11].strip():
            continue
        middle = int(cells[7]) + int(cells[9]) / 2
        slot = next((k for k, (a, b) in enumerate(slots)
                     if a - STACK_GAP / 2 <= middle <= b + STACK_GAP / 2), None)
        if slot is not None:
            read[slot] += cells[11].strip()
    return read


def own_crop(img: Image.Image, words: list[Word], i: int, scale: float, pad: int = 6
             ) -> Image.Image:
    """Word ``i``'s box cut out of the page with ``pad`` pixels round it, the ink of the other
    words' boxes in that margin whitened: a tuple set tight (``206.7308,0.6363``) would
    lend the next number's digits to the second read of this one.  Ink no word accounts for
    stays: digits tesseract left unread make the reads differ, as they must."""
    b = words[i].box
    x0, top = max(0, int(b.x0 / scale) - pad), max(0, int(b.top / scale) - pad)
    crop = np.array(img.crop((x0, top, int(b.x1 / scale) + pad, int(b.bottom / scale) + pad)))
    own = (int(b.x0 / scale) - x0, int(b.x1 / scale) - x0)
    for k, o in enumerate(words):
        if k == i or o.box.bottom <= b.top - pad * scale or o.box.top >= b.bottom + pad * scale:
            continue
        rows = slice(max(0, int(o.box.top / scale) - top), max(0, int(o.box.bottom / scale) - top))
        left, right = int(o.box.x0 / scale) - x0, int(o.box.x1 / scale) - x0
        for a, z in ((max(0, left), min(own[0], right)), (max(own[1], left), right)):
            if a < z:
                crop[rows, a:z] = 255
    return Image.fromarray(crop)


def second_opinion(img: Image.Image, words: list[Word], work: Path, scale: float,
                   what: str) -> list[Word]:
    """``words`` with every number that a second, digits-only read disagrees with made doubtful.

    Tesseract's confidence does not see its worst slips: ``1`` read as ``4`` at
    99 % beside a big parenthesis.  The numbers it is sure of are cut out and read
    again, digits only (:func:`_digit_reads`); a number whose digits differ between the
    two reads, or that the second read does not find, is read a third time, at
    :data:`VOTE_SCALES`' larger scale: where that read disagrees too, it gets confidence
    0 ("not read") — two reads of three agree or the number is not believed.
    """
    sure = [i for i, w in enumerate(words) if w.confidence >= MIN_CONFIDENCE and _is_number(w.text)]
    if not sure:
        return words
    crops = [own_crop(img, words, i, scale) for i in sure]
    read = _digit_reads(crops, work, what)
    differ = [k for k, i in enumerate(sure) if _digits(read[k]) != _digits(words[i].text)]
    if differ:
        factor = max(VOTE_SCALES)
        again = _digit_reads([crops[k].resize((round(crops[k].width * factor),
                                               round(crops[k].height * factor)), Image.LANCZOS)
                              for k in differ], work, what)
        differ = [k for k, text in zip(differ, again)
                  if _digits(text) != _digits(words[sure[k]].text)]
    out = list(words)
    for k in differ:
        w = words[sure[k]]
        out[sure[k]] = Word(w.box, w.text, 0.0, w.source)
    return out


#: A table rule broken by a gap this short (pixels) is one rule: a cell's double border
#: leaves one, a scanner's noise another.
RULE_GAP = 2


def _rules(ink: np.ndarray, length: int) -> np.ndarray:
    """The pixels of ``ink`` on vertical runs at least ``length`` long, grown a pixel aside;
    a run goes on over gaps of up to :data:`RULE_GAP` pixels."""
    # a bridged run is at least a third ink (1 px of it, 2 of gap): only such columns can hold one
    columns = np.flatnonzero(np.count_nonzero(ink, axis=0) * (RULE_GAP + 1) >= length)
    some = ink[:, columns]
    joined = some.copy()
    for gap in range(1, RULE_GAP + 1):
        bridged = some[:-gap - 1] & some[gap + 1:]
        for k in range(1, gap + 1):
            joined[k:len(some) - gap - 1 + k] |= bridged
    out = np.zeros_like(ink)
    for col, top, bottom in _vertical_strokes(joined, length):
        col = int(columns[col])
        out[top:bottom, max(0, col - 1):col + 2] = True
    return out


def _unread(free: np.ndarray, height: int) -> int:
    """Pixels of ink in ``free`` that are not specks (a speck: a dot under a fifth of the
    character ``height`` either way — dust; a minus is flat and wider, a digit taller)."""
    if not free.any():
        return 0
    total = 0
    for runs in glyph_runs(free):
        top, bottom, x0, x1 = run_box(runs)
        if max(bottom - top, x1 - x0) >= height / 5:
            total += sum(end - start for _, start, end in runs)
    return total


def doubt_unread_ink(words: list[Word], img: Image.Image, scale: float) -> list[Word]:
    """Confidence 0 for a number with ink beside it that no word accounts for.

    Tesseract now and then reads ``246.3571`` as ``246`` and drops the rest:
    a sure, wrong number.  Ink within a character height right of a number (half
    one left of it, when it begins with a digit: a sign or a bracket is its first
    character), from its middle down to its baseline, outside every word's box,
    makes it doubtful.
    """
    ink = np.asarray(img) < INK
    covered = np.zeros_like(ink)
    for w in words:
        top, bottom = int(w.box.top / scale), int(w.box.bottom / scale)
        # tesseract draws a long minus's box short at its left end, and a round glyph's edge
        # blurred by the scan a few pixels outside its box (a zero's left side)
        lead = (bottom - top) // 4 if w.text[:1] in ("-", "\u2212") else (bottom - top) // 10
        covered[max(0, top - 2):bottom + 3,
                max(0, int(w.box.x0 / scale) - 2 - lead):int(w.box.x1 / scale) + 3] = True
    height = _text_height(words, scale)
    if height:  # a table's rules: strokes longer than three lines of text, no digit's part
        covered |= _rules(ink, int(3 * height)) | _rules(ink.T, int(3 * height)).T
    free = ink & ~covered
    out = []
    for w in words:
        if w.confidence > 0 and _is_number(w.text):
            top, bottom = int(w.box.top / scale), int(w.box.bottom / scale)
            x0, x1, h = int(w.box.x0 / scale), int(w.box.x1 / scale), bottom - top
            rows = slice(top + h // 5, bottom + 1)  # down to the baseline: a decimal point
            beside = _unread(free[rows, x1:x1 + h], h)
            if w.text[:1].isdigit():  # a sign or a bracket first: nothing of it is left of it
                beside += _unread(free[rows, max(0, x0 - h // 2):x0], h)
            if beside >= max(4, h // 3):
                w = Word(w.box, w.text, 0.0, w.source)
        out.append(w)
    return out


#: What OCR reads for a printout's minus sign before a number: a ``7``, an ``=``, a quote.
_MINUS_LIKE = re.compile(r"([(\[]*)[7=\u201c\u201d\"~](\d.*)")


def _flat_bar(ink: np.ndarray, leading: int) -> bool:
    """Whether the first glyph of ``ink`` (a word's pixels) after ``leading`` brackets is one
    flat bar at the middle of the digit after it: a minus, not a ``7`` (its bar at the top
    and a stroke down to the baseline) nor an ``=`` (two bars)."""
    pieces = sorted((run_box(runs) for runs in glyph_runs(ink)), key=lambda b: b[2])
    pieces = [b for b in pieces if max(b[1] - b[0], b[3] - b[2]) > 0.3 * ink.shape[0]]  # specks
    if len(pieces) < leading + 2:
        return False
    (top, bottom, x0, x1), digit = pieces[leading], pieces[leading + 1]
    h = digit[1] - digit[0]
    middle = (top + bottom) / 2 - digit[0]
    return x1 <= digit[2] and bottom - top <= 0.2 * h and x1 - x0 >= max(2 * (bottom - top),
                                                                        0.25 * h) \
        and 0.3 * h <= middle <= 0.75 * h


def minus_by_ink(words: list[Word], img: Image.Image, scale: float) -> list[Word]:
    """Numbers whose first mark OCR read as ``7``, ``=`` or a quote (:data:`_MINUS_LIKE`)
    with the minus its ink shows (:func:`_flat_bar`), at :data:`MIN_CONFIDENCE`: the checks
    after (a lost point, unread ink, the second read) see it as any number.

    In a printout's mono font tesseract reads ``-3.5`` as ``73.5``, ``-1.47619`` as
    ``=1.47619`` or ``“1.47619`` — sure of the ``=``, unsure of the ``7``; a wrong sign is
    a misread, so such a number was only ever doubtful.  The pixels decide: one flat bar at
    the digits' middle height is a minus.
    """
    grey = np.asarray(img)
    out = []
    for w in words:
        m = _MINUS_LIKE.fullmatch(w.text)
        if m:
            box = grey[int(w.box.top / scale):int(w.box.bottom / scale) + 1,
                       int(w.box.x0 / scale):int(w.box.x1 / scale) + 1] < INK
            if box.size and _flat_bar(box, len(m.group(1))):
                w = Word(w.box, f"{m.group(1)}\u2212{m.group(2)}", MIN_CONFIDENCE, w.source)
        out.append(w)
    return out


def _lost_point(ink: np.ndarray, text: str) -> tuple[bool, int | None]:
    """Whether the ink of a number read without a decimal mark holds one, and where.

    A decimal point is a dot (at most a quarter of the box's height either way) whose
    middle is in the box's lowest third, between the number's first and last digit (its
    pieces taller than half the box; a bracket or parenthesis the text has is one too).
    Where there is one such dot, in a gap between two digits (not under one), and as
    many digits as the text has, the second value is how many of them stand left of it;
    else None.
    """
    height = ink.shape[0]
    pieces = [run_box(runs) for runs in glyph_runs(ink)]
    tall = sorted((p for p in pieces if p[1] - p[0] > height / 2), key=lambda p: p[2])
    inner = text.lstrip("([")
    unled = inner.rstrip(",;")
    core = unled.rstrip(")]")
    opened, closed = len(text) - len(inner), len(unled) - len(core)
    digits = tall[opened:len(tall) - closed]
    if len(digits) < 2:
        return False, None
    left, right = digits[0][3], digits[-1][2]
    dots = [(x0, x1) for t, b, x0, x1 in pieces if b - t <= height / 4 and
            x1 - x0 <= height / 4 and (t + b) / 2 > 2 * height / 3 and left < x0 and x1 < right]
    # a point stands in a gap between two digits; a piece under a digit is its own (a 5's
    # tail the blur cut off)
    apart = [d for d in dots if all(d[1] <= p[2] or d[0] >= p[3] for p in digits)]
    if len(dots) != 1 or len(apart) != 1 or len(digits) != sum(c.isdigit() for c in core):
        return bool(dots), None
    middle = sum(apart[0]) / 2
    return True, sum((p[2] + p[3]) / 2 < middle for p in digits)


def _with_point(text: str, k: int) -> str:
    """``text`` with a decimal point after its ``k``-th digit."""
    seen = 0
    for i, c in enumerate(text):
        seen += c.isdigit()
        if seen == k:
            return text[:i + 1] + "." + text[i + 1:]
    return text


def lost_points(words: list[Word], img: Image.Image, scale: float) -> list[Word]:
    """Numbers read without a decimal mark, as their ink writes them.

    A faint decimal point is what a soft scan loses first: tesseract reads
    ``−1.5`` as ``−15`` or ``0.5`` as ``05``, in each of its reads and at every
    scale, and sure of it.  The ink inside the number's box (darker than the
    paper's :data:`PAPER`) is cut into pieces: where one dot stands on the baseline
    between the digits (:func:`_lost_point`), the point is put back there (the digits
    are tesseract's, the point the ink's); a number whose ink holds a dot that cannot
    be placed so, or that no one prints without a point (:data:`_LOST_POINT`: four
    digits or more, a leading 0), gets confidence 0.
    """
    grey = np.asarray(img)
    out = []
    for w in words:
        if w.confidence > 0 and _is_number(w.text) and not {".", ","} & set(w.text.rstrip(",;")):
            box = grey[max(0, int(w.box.top / scale)):int(w.box.bottom / scale) + 2,
                       max(0, int(w.box.x0 / scale)):int(w.box.x1 / scale) + 1]
            seen, k = _lost_point(box < PAPER, w.text) if box.size else (False, None)
            if k:
                w = replace(w, text=_with_point(w.text, k))
            elif seen or _LOST_POINT.fullmatch(w.text):
                w = replace(w, confidence=0.0)
        out.append(w)
    return out


def ocr_page_image(img: Image.Image, dpi: float, number: int, what: str) -> Page:
    """One page image (any mode, ``dpi`` its resolution) → a :class:`Page` of OCR words.

    ``what`` names the file and page in errors.
    """
    img, dpi, turned = prepare(img, dpi)
    img = despeckle(img, dpi)
    scale = 72.0 / dpi
    with tempfile.TemporaryDirectory(prefix="viewcalc-ocr-") as work:
        def read(image: Image.Image) -> tuple[list[Word], float, list[Word], np.ndarray]:
            """The page's words: text and labels, the matrices' rows, the brackets, the
            fractions (also on their own: read twice already, see :mod:`.ocr_fractions`);
            and the page without its tall brackets."""
            cleaned, brackets = lift_brackets(image, dpi)
            lifted = cleaned
            fractions = find_fractions(cleaned, dpi)
            in_fractions = _fraction_words(cleaned, fractions, Path(work), number, scale, what)
            cleaned = stand_in(cleaned, fractions)
            regions = matrix_regions(brackets)
            text_only = cleaned.copy()
            for x0, top, x1, bottom in regions:
                text_only[top:bottom, x0:x1] = 255
            path = Path(work) / "page.pgm"
            _save(Image.fromarray(text_only), path)
            words, sure = _tesseract_words(path, number, scale, what)
            words = _lines_again(words, text_only, fraction_lines(fractions, regions),
                                 Path(work), number, scale, what)
            zones = label_zones(text_only, words, brackets, regions, scale)
            in_matrices, in_zones, (margins,) = _pieces_words(
                cleaned, text_only, regions, zones, _text_height(words, scale), Path(work),
                number, scale, what, extra=[margin_strip(image)])
            words, in_fractions = take_stand_ins(
                _replace_in_zones(words, zones, in_zones, scale) + in_matrices, in_fractions)
            words += in_fractions
            words += margin_words(_points(margins, scale), image, words, number, scale)
            words += [Word(Box(number, x0 * scale, top * scale, x1 * scale, bottom * scale),
                           side, 0.99, "ocr") for side, x0, top, x1, bottom in brackets]
            return words, sure, in_fractions, lifted

        words, sure, fractions, lifted = read(img)
        if sure < UPRIGHT_SURE:  # garbage, or upside down: read it turned as well
            words_180, sure_180, fractions_180, lifted_180 = read(img.rotate(180))
            if sure_180 > sure:
                words, turned, img = words_180, turned + 180, img.rotate(180)
                fractions, lifted = fractions_180, lifted_180
        words = minus_by_ink(grid_marks(read_by_cells(words, img, scale)), img, scale)
        words = lost_points(doubt_unread_ink(words, img, scale), img, scale)
        read_twice = set(fractions)  # a fraction's second read, digits only, was its own
        # read without the brackets: a 0 beside one, cut out with it, reads 01
        words = second_opinion(Image.fromarray(lifted), [w for w in words if w not in read_twice],
                               Path(work), scale, what) + [w for w in words if w in read_twice]
        words = marks_between_numbers(words)
    return Page(number, img.width * scale, img.height * scale, tuple(words), ocr=True,
                rotation=(turned + 180) % 360 - 180)


# ---------------------------------------------------------------- the two entry points
def _pdf_pages(path: Path) -> list:
    """The PDF's pages (pypdf page objects), or :class:`OcrError` naming the file."""
    from pypdf import PdfReader
    from pypdf.errors import PyPdfError

    try:
        return list(PdfReader(str(path)).pages)
    except (PyPdfError, OSError, ValueError, KeyError) as exc:
        raise OcrError(f"{path}: geen leesbare PDF (not a readable PDF): {exc}") from exc


def _scanned_image(pdf_page, width: float, height: float):
    """A scanner's page — one image, the page's shape — as (image, dpi), or None.

    Decoding the scan's own JPEG costs a tenth of rasterising the page with
    pdftoppm at 300 dpi; anything else (text and images, several images, an
    image turned or cropped, a decoding error) is rasterised instead.
    """
    try:
        images = list(pdf_page.images)
        if len(images) != 1 or pdf_page.rotation % 360:
            return None
        img = images[0].image
    except Exception:  # noqa: BLE001 — any odd image: pdftoppm renders the page instead
        return None
    if img is None or abs(img.width / img.height - width / height) > 0.01 * width / height:
        return None
    return img, img.width * 72.0 / width


def ocr_pdf_pages(path, page_numbers) -> list[Page]:
    """The pages ``page_numbers`` (from 0) of the PDF ``path``, OCR'd.

    A page that is one scanned image is read from that image at its own
    resolution; any other page is rasterised by pdftoppm at :data:`OCR_DPI`
    (lower when the page is so large that it would pass :data:`MAX_PIXELS`).
    Then each is read as :func:`ocr_page_image` describes.
    """
    path = Path(path)
    pdf_pages = _pdf_pages(path)
    pages = []
    with tempfile.TemporaryDirectory(prefix="viewcalc-ocr-") as work:
        for n in page_numbers:
            what = f"{path}, pagina (page) {n + 1}"
            if not 0 <= n < len(pdf_pages):
                raise OcrError(f"{what}: de PDF heeft {len(pdf_pages)} pagina's "
                               f"(the PDF has {len(pdf_pages)} pages)")
            box = pdf_pages[n].mediabox
            width, height = float(box.width), float(box.height)
            if pdf_pages[n].rotation % 180:
                width, height = height, width
            scanned = _scanned_image(pdf_pages[n], width, height)
            if scanned is not None:
                pages.append(ocr_page_image(scanned[0], scanned[1], n, what))
                continue
            dpi = min(OCR_DPI, (MAX_PIXELS / max(width * height / 72 ** 2, 1e-6)) ** 0.5)
            pgm = Path(work) / f"p{n}.pgm"  # pdftoppm -gray's own format: nothing to compress
            _run(["pdftoppm", "-f", str(n + 1), "-l", str(n + 1), "-r", f"{dpi:.2f}", "-gray",
                  "-singlefile", str(path), str(pgm.with_suffix(""))], what)
            with Image.open(pgm) as img:
                pages.append(ocr_page_image(img, dpi, n, what))
            pgm.unlink()
    return pages


def ocr_image(path) -> list[Page]:
    """A photo or scan as an image file (JPEG, PNG, TIFF) → one OCR'd :class:`Page` (number 0).

    The resolution is the file's own when it states a plausible one (72–1200
    dpi), else the image's width is taken as an A4 page's (:data:`A4_WIDTH_INCH`).
    """
    path = Path(path)
    what = f"{path}"
    try:
        with Image.open(path) as img:
            dpi = img.info.get("dpi", (0, 0))[0] or 0
            if not 72 <= dpi <= 1200:
                dpi = img.width / A4_WIDTH_INCH
            if img.format == "JPEG":  # decoded at about the size it is read at: fast, small
                full = img.width
                img.draft("L", (int(img.width * OCR_DPI / dpi), int(img.height * OCR_DPI / dpi)))
                dpi *= img.width / full
            return [ocr_page_image(img, dpi, 0, what)]
    except (OSError, Image.DecompressionBombError, SyntaxError) as exc:
        raise OcrError(f"{what}: geen leesbare afbeelding (not a readable image): {exc}") from exc


# ---------------------------------------------------------------- trusting what was read
def _inside(word: Word, box: Box) -> bool:
    cx, cy = (word.box.x0 + word.box.x1) / 2, (word.box.top + word.box.bottom) / 2
    return word.page == box.page and box.x0 <= cx <= box.x1 and box.top <= cy <= box.bottom


def withhold_doubtful(reading: ReportReading, threshold: float = MIN_CONFIDENCE) -> ReportReading:
    """``reading`` with every item that rests on a doubtful OCR word made "not read".

    An item is withheld (moved to ``unplaced``, with the reason) when one of
    its words, or any word whose centre lies inside its box — a digit the
    layout left out because it could not be parsed — has a confidence below
    ``threshold``, or a word of its label one below :data:`LABEL_CONFIDENCE`
    (``P2,nc`` read as ``P2,vc¢`` at 89 % names the wrong item; the label: the
    words in ``label_box``, or in the boxes of ``label_words`` when it has them — a
    results table's row label and column header, not the cells between), or its label
    names a point on a line below its numbers on their page (a results table's next row,
    taken when OCR could not read the row's own ``P_1``) — save, in the closing sentence that
    says which point is closest, a doubtful mark without a letter or digit (``P2 | ligt``: a
    speck or a rule; the claim is its point's name and its words): a missed item
    costs the teacher a look, a misread one a wrong grade.  Readings from a text layer
    (confidence 1) are untouched.

    One doubt is lifted: a label whose only doubtful words are still above ``threshold``
    (``P2PC=`` at 88 %) is kept when the assignment's order confirms it — the sure items
    just before and after it on the pages are the items just before and after it in
    :data:`~viewcalc.grading.items.ITEMS` (``P2.PC_h`` above, ``P2.NC`` below): two
    sources then name the same item, and a report that keeps another order is withheld.
    """
    ocr_words = [w for p in reading.pages if p.ocr for w in p.words]
    sure, doubted = [], []
    for r in reading.readings:
        parts = [w.box for w in r.label_words] or [r.label_box] * (r.label_box is not None)
        label = [w for w in ocr_words if any(_inside(w, part) for part in parts)]
        weak = [w for w in r.words if w.confidence < threshold] + [
            w for w in ocr_words if w.confidence < threshold and _inside(w, r.box)] + [
            w for w in label if w.page == r.box.page and w.box.top > r.box.bottom
            and meaning(w.text).point]  # a label continued from the page before is above
        if r.item == "closest":  # a sentence's claim rests on its words, not on a mark
            weak = [w for w in weak if any(c.isalnum() for c in w.text)]
        unsure = [w for w in label
                  if w.confidence < LABEL_CONFIDENCE and any(c.isalpha() for c in w.text)]
        if weak or unsure:
            fair = not weak and all(w.confidence >= threshold for w in unsure)
            doubted.append((r, weak + unsure, fair))
        else:
            sure.append(r)
    kept = sure + [r for r, _, fair in doubted if fair and _order_confirms(r, sure)]
    withheld = [Unplaced(r.box, r.item, f"{r.item}: OCR onzeker (OCR unsure): " + ", ".join(
        f"'{w.text}' {w.confidence:.0%}" for w in weak[:3])) for r, weak, _ in doubted
        if r not in kept]
    if not withheld:
        return reading
    kept.sort(key=reading.readings.index)
    return replace(reading, readings=tuple(kept), unplaced=reading.unplaced + tuple(withheld))


def _order_confirms(r: Reading, sure: list[Reading]) -> bool:
    """The sure readings nearest before and after ``r`` on the pages (page, then top, then
    left) are the items before and after ``r.item`` in the assignment's order."""
    k = ITEMS.index(r.item)
    if not 0 < k < len(ITEMS) - 1:
        return False

    def at(o: Reading) -> tuple:
        return o.box.page, o.box.top, o.box.x0
    before = [o for o in sure if at(o) < at(r)]
    after = [o for o in sure if at(o) > at(r)]
    return bool(before and after) and max(before, key=at).item == ITEMS[k - 1] \
        and min(after, key=at).item == ITEMS[k + 1]
