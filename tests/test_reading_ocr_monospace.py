"""Printout lines in a monospace font read per character cell (ocr_monospace): a pdflatex
``verbatim`` numpy printout scanned at 200 dpi and OCR'd by tesseract, and DejaVu Sans Mono
lines drawn by Pillow; a character without a template stays doubtful; a proportional font is
not taken for monospace."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image, ImageDraw, ImageFont

from reading_support import pdflatex
from scan_support import needs_latex, needs_tesseract, scan_image
from viewcalc.reading import ocr, ocr_monospace
from viewcalc.reading.model import Box, Word

PRINTOUT = """\
>>> M_vcnc
array([[-1.4   ,  0.    ,  0.4   ,  0.    ],
       [ 0.    , -2.3333,  0.3333,  0.    ],
       [ 0.    ,  0.    , -1.6087,  9.1304],
       [ 0.    ,  0.    , -1.    ,  0.    ]])
>>> T
array([[ 1.,  0.,  0., -3.],
       [ 0.,  1.,  0.,  5.],
       [ 0.,  0.,  1., -4.],
       [ 0.,  0.,  0.,  1.]])
"""
TOKENS = PRINTOUT.split()


def _noisy(img: Image.Image, seed: int = 3) -> Image.Image:
    """Grey noise and a few specks of dust, as a copier adds."""
    rng = np.random.default_rng(seed)
    a = np.asarray(img, np.float32) + rng.normal(0, 6, (img.height, img.width))
    for y, x in zip(rng.integers(0, img.height, 40), rng.integers(0, img.width, 40)):
        a[y:y + 2, x:x + 2] = 60
    return Image.fromarray(np.clip(a, 0, 255).astype(np.uint8))


@pytest.fixture(scope="module")
def verbatim_page(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("mono")
    tex = tmp / "printout.tex"
    tex.write_text("\\documentclass[a4paper,11pt]{article}\\pagestyle{empty}\\begin{document}\n"
                   "Berekend met numpy:\n\\begin{verbatim}\n" + PRINTOUT +
                   "\\end{verbatim}\n\\end{document}\n")
    img, dpi, _ = ocr.prepare(_noisy(scan_image(pdflatex(tex), 200)), 200)
    img = ocr.despeckle(img, dpi)
    path = tmp / "page.pgm"
    img.save(path, format="PPM")
    scale = 72.0 / dpi
    words, _ = ocr._tesseract_words(path, 0, scale, "test")
    return img, words, scale


@needs_tesseract
@needs_latex
def test_a_verbatim_printout_is_read_by_its_cells(verbatim_page):
    img, words, scale = verbatim_page
    out = ocr_monospace.read_by_cells(words, img, scale)
    by_cells = [w for w in out if w.confidence == ocr_monospace.CELL_CONFIDENCE]
    numbers = [t for t in TOKENS if any(c.isdigit() for c in t)]  # 32
    read = [w.text for w in by_cells if any(c.isdigit() for c in w.text)]
    # every word the cells wrote is one the printout has; most of its numbers are read so
    assert by_cells and {w.text for w in by_cells} <= set(TOKENS), [w.text for w in by_cells]
    assert len(read) >= 0.6 * len(numbers), read
    # the prose line above is left as tesseract read it
    assert any(w.text == "Berekend" for w in out)
    assert all(w.box.page == 0 and w.box.x0 < w.box.x1 for w in out)


def _drawn(lines: list[str], font_file: str, dpi: int = 200):
    """Lines drawn at 10 pt in ``font_file`` on a page strip at ``dpi``, with noise, brought
    to the OCR's resolution; and for each line its words' boxes in that image's pixels."""
    size = round(10 * dpi / 72)
    font = ImageFont.truetype(font_file, size)
    img = Image.new("L", (1600, 60 + 2 * size * len(lines)), 255)
    draw = ImageDraw.Draw(img)
    boxes = []
    for n, line in enumerate(lines):
        x, y = 60, 30 + 2 * size * n
        draw.text((x, y), line, font=font, fill=0)
        spans, start = [], None
        for k, c in enumerate(line + " "):
            if c != " " and start is None:
                start = k
            elif c == " " and start is not None:
                spans.append((line[start:k], x + font.getlength(line[:start]),
                              x + font.getlength(line[:k])))
                start = None
        top, bottom = y + font.getbbox(line)[1], y + font.getbbox(line)[3]
        boxes.append([(t, x0, top, x1, bottom) for t, x0, x1 in spans])
    img, ocr_dpi, _ = ocr.prepare(_noisy(img), dpi)
    f = ocr_dpi / dpi
    return img, 72.0 / ocr_dpi, [[(t, x0 * f, top * f, x1 * f, bottom * f)
                                  for t, x0, top, x1, bottom in line] for line in boxes]


def _words(boxes, scale, doubtful=()):
    """Words as tesseract would give them, sure but for the texts ``doubtful``."""
    return [Word(Box(0, x0 * scale, top * scale, x1 * scale, bottom * scale), t,
                 0.3 if t in doubtful else 0.99, "ocr")
            for line in boxes for t, x0, top, x1, bottom in line]


MONO = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"
SANS = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
ROWS = ["[[ 1.  0.  0.  0.5]", " [ 0.  1.  0. -1. ]", " [ 0.  0.  1.  0.5]",
        " [ 0.  0.  0.  1. ]]", " [ 0.5 0.  0.  1. ]]", " [ 0.  7.5 0.  1. ]]"]


def test_dejavu_mono_cells_read_and_a_char_without_template_stays_doubtful():
    img, scale, boxes = _drawn(ROWS, MONO)
    # tesseract "misread" the fifth row and doubted the 7.5 of the last: their cells decide
    words = _words(boxes, scale, doubtful={"7.5"})
    words = [w if w.text != "0.5" or w.box.top < boxes[4][0][2] * scale
             else Word(w.box, "6.5", 0.97, "ocr") for w in words]
    out = ocr_monospace.read_by_cells(words, img, scale)
    rows = ocr._rows(out)
    assert len(rows) == len(ROWS)
    texts = [[w.text for w in row] for row in rows]
    assert texts[:4] == [r.split() for r in ROWS[:4]]
    assert texts[4] == ["[", "0.5", "0.", "0.", "1.", "]]"]  # the cells mend the sure 6.5
    # no 7 on the page but this one: its cell has no template, its word stays doubtful
    seven = [w for w in rows[5] if "7" in w.text]
    assert [(w.text, w.confidence) for w in seven] == [("7.5", 0.3)]


def test_a_proportional_font_is_not_taken_for_monospace():
    lines = ["De matrix is berekend met 0.5 en 1.25 als factor.",
             "Berekend in de Python-shell met numpy, waarna 3.75 volgt."]
    img, scale, boxes = _drawn(lines, SANS)
    words = _words(boxes, scale)
    found, _ = ocr_monospace._mono_lines(words, np.asarray(img) < ocr_monospace.INK, scale)
    assert found == []
    assert ocr_monospace.read_by_cells(words, img, scale) == words
    # the same lines in the mono font are
    img, scale, boxes = _drawn(lines, MONO)
    found, pitch = ocr_monospace._mono_lines(_words(boxes, scale),
                                             np.asarray(img) < ocr_monospace.INK, scale)
    assert len(found) == 2 and pitch > 0
