"""Word reports typeset by LibreOffice for real (a small .docx written here, ``soffice --headless
--convert-to pdf``): equations (OMML, which LibreOffice draws with Math) and rows on tab stops
that glue wide entries together.

- Math draws a matrix's bracket as one OpenSymbol glyph scaled to the matrix, in a font that
  declares no descent: its box must reach the last row, and two matrices' brackets stay two;
  the label is an equation too (``M_{WC,VC} =``, its subscript a smaller run lower down), and
  a point's separators stand before its numbers (``(0.200, 1 ,3.600 ,1)``).
- Right-aligned tab stops too close together glue entries (``0-0.500000``, ``00.500000``): a
  glued row is split against the nearest whole row of its matrix, above it or, for the first
  rows, below it, and only where one split fits.
"""
import shutil
import subprocess
import zipfile

import pytest

from viewcalc.reading import read_pages, read_report
from viewcalc.reading.model import Box, Page, Word

M = [["0.800", "0", "−0.600", "0"], ["0", "1", "0", "0"], ["−0.600", "0", "−0.800", "5"],
     ["0", "0", "0", "1"]]
T = [["1", "0", "0", "−3"], ["0", "1", "0", "0"], ["0", "0", "1", "−4"], ["0", "0", "0", "1"]]
P1_VC = ["0.200", "1", "3.600", "1"]
P1_PC_H = ["−0.600", "−3", "2.040", "−3.600"]
# rows that glue on tab stops 1.45 cm apart: the middle rows (00.3713910.928477 splits six
# ways into numbers, one of them in the columns), the first row, the first two rows
R = [["1", "0", "0", "0"], ["0", "0.928477", "-0.371391", "0"], ["0", "0.371391", "0.928477", "0"],
     ["0", "0", "0", "1"]]
T_N = [["1", "0", "0", "-0.500000"], ["0", "1", "0", "0"], ["0", "0", "1", "0"],
       ["0", "0", "0", "1"]]
PC_NC = [["0.500000", "0", "0", "-0.250000"], ["0", "0.500000", "0", "0"], ["0", "0", "1", "0"],
         ["0", "0", "0", "1"]]

W = 'xmlns:w="http://schemas.openxmlformats.org/wordprocessingml/2006/main"'
MATH = 'xmlns:m="http://schemas.openxmlformats.org/officeDocument/2006/math"'
CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
<Default Extension="xml" ContentType="application/xml"/>
<Override PartName="/word/document.xml"
 ContentType="application/vnd.openxmlformats-officedocument.wordprocessingml.document.main+xml"/>
</Types>"""
RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
<Relationship Id="rId1" Target="word/document.xml"
 Type="http://schemas.openxmlformats.org/officeDocument/2006/relationships/officeDocument"/>
</Relationships>"""


def _text(text: str, font: str = "Liberation Sans") -> str:
    return (f'<w:r><w:rPr><w:rFonts w:ascii="{font}" w:hAnsi="{font}"/><w:sz w:val="22"/>'
            f'</w:rPr><w:t xml:space="preserve">{text}</w:t></w:r>')


def _para(text: str, font: str = "Liberation Sans") -> str:
    return f"<w:p>{_text(text, font)}</w:p>"


def _mr(text: str) -> str:
    return f"<m:r><m:t>{text}</m:t></m:r>"


def _equation(*parts: str) -> str:
    return f"<w:p><m:oMathPara><m:oMath>{''.join(parts)}</m:oMath></m:oMathPara></w:p>"


def omml_matrix(base: str, sub: str, rows) -> str:
    """``base_sub = [rows]`` as Word's equation editor stores it."""
    label = f"<m:sSub><m:e>{_mr(base)}</m:e><m:sub>{_mr(sub)}</m:sub></m:sSub>" if sub else \
        _mr(base)
    body = "".join("<m:mr>" + "".join(f"<m:e>{_mr(v)}</m:e>" for v in row) + "</m:mr>"
                   for row in rows)
    matrix = ('<m:d><m:dPr><m:begChr m:val="["/><m:endChr m:val="]"/></m:dPr>'
              f"<m:e><m:m>{body}</m:m></m:e></m:d>")
    return _equation(label, _mr("="), matrix)


def omml_point(point: str, stage: str, values) -> str:
    label = f"<m:sSup><m:e>{_mr(point)}</m:e><m:sup>{_mr(stage)}</m:sup></m:sSup>"
    body = "".join(_mr(v if k == 0 else f", {v}") for k, v in enumerate(values))
    return _equation(label, _mr("="), f"<m:d><m:e>{body}</m:e></m:d>")


def tab_rows(label: str, rows, font: str = "Liberation Sans") -> str:
    """``label =`` and each row on right-aligned tab stops 2.6 cm + 1.45 cm × k (twips)."""
    stops = "".join(f'<w:tab w:val="right" w:pos="{round((2.6 + 1.45 * k) / 2.54 * 1440)}"/>'
                    for k in range(len(rows[0])))
    out = _para(f"{label} =", font)
    for row in rows:
        cells = "".join(f"<w:r><w:tab/></w:r>{_text(v, font)}" for v in row)
        out += (f'<w:p><w:pPr><w:spacing w:after="0"/><w:tabs>{stops}</w:tabs></w:pPr>'
                f"{cells}</w:p>")
    return out


def docx(path, body: str) -> None:
    document = (f'<?xml version="1.0" encoding="UTF-8"?><w:document {W} {MATH}><w:body>'
                f'{body}<w:sectPr><w:pgSz w:w="11906" w:h="16838"/></w:sectPr>'
                "</w:body></w:document>")
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS)
        z.writestr("word/document.xml", document)


@pytest.fixture(scope="session")
def word_pdfs(tmp_path_factory):
    soffice = shutil.which("soffice") or shutil.which("libreoffice")
    assert soffice, "LibreOffice Writer and Math (libreoffice-*-nogui) are part of the setup"
    folder = tmp_path_factory.mktemp("word")
    docx(folder / "omml.docx", _para("Verslag Deel 1 — VanAeken, nr. 15") +
         omml_matrix("T", "", T) + omml_matrix("M", "WC,VC", M) +
         omml_point("P1", "VC", P1_VC) + omml_point("P1", "PCh", P1_PC_H))
    for name, font in (("tabs", "Liberation Sans"), ("tabs-wide", "DejaVu Sans")):
        docx(folder / f"{name}.docx", _para("Verslag Deel 1 — Kindt, nr. 12", font) +
             tab_rows("R", R, font) + tab_rows("T_n", T_N, font) +
             tab_rows("M_PC,NC", PC_NC, font))
    names = ("omml", "tabs", "tabs-wide")
    subprocess.run([soffice, "--headless", f"-env:UserInstallation=file://{folder}/profile",
                    "--convert-to", "pdf", "--outdir", str(folder)] +
                   [str(folder / f"{name}.docx") for name in names],
                   check=True, capture_output=True, timeout=180)
    return {name: folder / f"{name}.pdf" for name in names}


def test_word_equations_matrices_and_points(word_pdfs):
    reading = read_report(word_pdfs["omml"])
    assert reading.values() == {"T": T, "WC_VC": M, "P1.VC": P1_VC, "P1.PC_h": P1_PC_H}
    assert not reading.unplaced
    # the bracket as drawn reaches below the last row (its font box alone ends above it)
    page = reading.pages[0]
    last_row = max(w.box.bottom for w in reading.reading("T").words)
    bracket = next(w for w in page.words if w.text == "[")
    assert bracket.box.bottom > last_row
    assert reading.reading("WC_VC").evidence == "links (left): MWC,VC ="


def test_rows_glued_by_tab_stops_split_against_the_row_below(word_pdfs):
    reading = read_report(word_pdfs["tabs"])
    words = " ".join(w.text for p in reading.pages for w in p.words)
    for glued in ("00.3713910.928477", "0-0.500000", "00.500000"):  # LibreOffice glued them
        assert glued in words
    assert reading.values() == {"R": R, "T_n": T_N, "PC_NC": PC_NC}
    assert not reading.unplaced


def test_a_glued_row_geometry_cannot_split_is_listed_not_guessed(word_pdfs):
    """In DejaVu Sans (wider digits) both 0|0.371391|0.928477 and 0|0.37139|10.928477 push
    their pieces past the stops: the same glyphs at the same places.  R stays empty and is
    listed; the matrices after it, their labels between, are read."""
    reading = read_report(word_pdfs["tabs-wide"])
    assert reading.values() == {"T_n": T_N, "PC_NC": PC_NC}
    assert [u for u in reading.unplaced if u.text.startswith("00.3713910.928477")]
    assert [u for u in reading.unplaced if u.reason.startswith("R =") and "geplakte" in u.reason]


def row_words(top, cells):
    """Words of one row placed by hand: ``cells`` are (x0, text); a character 6 pt wide, a
    point 3 (Liberation Sans at 11 pt, about)."""
    return [Word(Box(0, x0, top, x0 + sum(3.0 if c in ".," else 6.0 for c in text), top + 11),
                 text) for x0, text in cells]


def glued_page(rows, label: str = "T_n"):
    words = [Word(Box(0, 90, 100, 109, 111), label), Word(Box(0, 112, 100, 118, 111), "=")]
    for n, row in enumerate(rows):
        words += row_words(125 + 15 * n, row)
    return Page(0, 595, 842, tuple(words))


COLS = (158, 199, 240, 281)   # one-character entries right-aligned on stops at 164, 205, …


def test_a_glued_first_row_no_split_fits_is_listed_not_guessed():
    # "115.5-1" is 1|15.5|-1 or 11|5.5|-1, and past the last stop neither stands in the
    # columns of the row below: the matrix is not read, and the reason says why
    rows = [[(COLS[0], "0"), (330, "115.5-1")],
            [(COLS[0], "0"), (COLS[1], "1"), (COLS[2], "0"), (COLS[3], "0")],
            [(COLS[0], "0"), (COLS[1], "0"), (COLS[2], "1"), (COLS[3], "0")],
            [(COLS[0], "0"), (COLS[1], "0"), (COLS[2], "0"), (COLS[3], "1")]]
    reading = read_pages("r", [glued_page(rows)])
    assert reading.values() == {}
    assert [u for u in reading.unplaced if "T_n" in u.reason and "geplakte" in u.reason]


def test_a_zero_before_a_digit_is_never_read_as_one_number():
    """``00.500000`` is a 0 and a 0.500000 pushed onto it: with no whole row to split it
    against, nothing of it is read (never a 3×3 R with 0.5 in its first column)."""
    glued = [(COLS[0], "00.500000"), (COLS[2], "0"), (COLS[3], "0")]
    reading = read_pages("r", [glued_page([glued] * 3, "R")])
    assert reading.values() == {}
    assert [u for u in reading.unplaced if "00.500000" in u.text]


def ocr_row(top, cells):
    """An OCR'd row: ``cells`` are (x0, x1, text), the ink's boxes as tesseract gives them."""
    return [Word(Box(0, x0, top, x1, top + 8.6), text, 0.99, "ocr") for x0, x1, text in cells]


# 12-docx-tabs scanned at 200 dpi (NimbusSans 11 pt): its R's first row and its glued third
ZEROS = [(158.4, 161.76, "1"), (198.72, 204.48, "0"), (240.0, 245.52, "0"), (281.28, 286.56, "0")]
GLUED_INK = [(157.92, 255.36, "00.3713910.928477"), (281.28, 286.56, "0")]


def _ink_page(glued_row, source="ocr"):
    words = [Word(Box(0, 90, 285, 107, 294), "R=", 0.99, "ocr")] + ocr_row(310.6, ZEROS)
    words += [Word(w.box, w.text, w.confidence, source) for w in ocr_row(325.7, glued_row)]
    return Page(0, 595, 842, tuple(words), ocr=True)


def test_a_glued_ocr_word_is_split_by_its_ink_box():
    """The ink lacks the glyphs' outer side bearings: estimated as advances, 0|0.37139|10.928477
    ended its second piece at the 0.371391's stop too, and the two splits left the row unread;
    from the ink, 0.37139 ends short of its stop and only 0|0.371391|0.928477 fits."""
    from viewcalc.reading.layout import lines_of, split_glued
    lines = lines_of(_ink_page(GLUED_INK))
    upper, run = ([t for t in ln.tokens if t.numbers or t.glued] for ln in lines[1:3])
    split = split_glued(run, upper)
    assert [t.text for t in split] == ["0", "0.371391", "0.928477", "0"]
    assert all(a.box.x1 <= b.box.x0 for a, b in zip(split, split[1:]))  # in order, apart
    assert split[1].box.x1 > upper[1].box.x1   # pushed past its stop by the piece before it
    # the same boxes taken as a text layer's advances: both splits fit, none is chosen
    lines = lines_of(_ink_page(GLUED_INK, source="text"))
    upper, run = ([t for t in ln.tokens if t.numbers or t.glued] for ln in lines[1:3])
    assert split_glued(run, upper) is None


def test_a_glued_ocr_word_whose_pieces_fit_no_stop_is_not_split():
    # the same word 9 pt further left: its pieces end short of the stops, no split stands
    shifted = [(148.92, 246.36, "00.3713910.928477"), (281.28, 286.56, "0")]
    from viewcalc.reading.layout import lines_of, split_glued
    lines = lines_of(_ink_page(shifted))
    upper, run = ([t for t in ln.tokens if t.numbers or t.glued] for ln in lines[1:3])
    assert split_glued(run, upper) is None
