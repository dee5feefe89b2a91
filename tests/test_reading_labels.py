"""The label table, per style students write (pure), and who a report belongs to."""
import pytest

from viewcalc.reading import identify_student
from viewcalc.reading.labels import closest_claim, meaning, symbol_key
from viewcalc.reading.model import Box, Page, Word
from viewcalc.table import read_table

MATRIX_LABELS = [
    # LaTeX as pdfplumber joins it, pdftotext's split subscripts, lower case, arrows, words
    ("T =", "T"), ("R=", "R"), ("M =", "WC_VC"), ("MWC,VC =", "WC_VC"), ("MW C,V C", "WC_VC"),
    ("Mwc,vc", "WC_VC"), ("M_{WC→VC}", "WC_VC"), ("M_WC,VC:", "WC_VC"), ("M wc, vc", "WC_VC"),
    ("Mp =", "VC_PC"), ("MVC,PC", "VC_PC"), ("M_vcpc =", "VC_PC"), ("Tn =", "T_n"),
    ("T_norm", "T_n"), ("Tnorm", "T_n"), ("Sn", "S_n"), ("S_{norm}", "S_n"),
    ("MPC,NC =", "PC_NC"), ("MVC→NC", "VC_NC"), ("MNC,DC =", "NC_DC"), ("M nc, dc", "NC_DC"),
    ("viewmatrix M_WC,VC", "WC_VC"), ("translatie T", "T"), (">>> T", "T"), ("In [2]: R", "R"),
    ("perspectiefmatrix M_VC,PC", "VC_PC"), ("schaling S_n", "S_n"),
    # OCR: the arrow of M_{VC→NC} read as a 3
    ("MVC3NC=", "VC_NC"), ("MNC3DC=", "NC_DC"),
    # OCR: the arrow read as + or > (labels.without_ocr_marks keeps no doubt on it)
    ("MNC+DC=", "NC_DC"), ("MPC-+NC=", "PC_NC"), ("MVC>NC", "VC_NC"),
]
POINT_LABELS = [
    ("P1VC =", "P1", "VC"), ("P1V C", "P1", "VC"), ("P1P Ch", "P1", "PC_h"),
    ("P1,PCh =", "P1", "PC_h"), ("P 1vc", "P1", "VC"), ("P2 in NC:", "P2", "NC"),
    ("P1 in PC (homogeen):", "P1", "PC_h"), ("p2_dc", "P2", "DC"), ("P Ch", None, "PC_h"),
    ("V C", None, "VC"), ("P1 in view coordinates", "P1", "VC"),
    ("genormaliseerde coördinaten van P2", "P2", "NC"), ("P1 normalised", "P1", "NC"),
    ("Viewcoördinaten: P2VC", "P2", "VC"), ("DC", None, "DC"), ("P2", "P2", None),
    ("Punt 1", "P1", None), ("(P1 in PC)", "P1", "PC"), ("PC (homogeen)", None, "PC_h"),
    # OCR: a mark between a point's P and its number (P_2^{nc} read "P?2nc")
    ("P?2nc =", "P2", "NC"),
    # OCR: a sans serif 1's flag read as a 4 (P1 read "P41"); no point is numbered 4
    ("P41 in VC:", "P1", "VC"),
]


@pytest.mark.parametrize("text,item", MATRIX_LABELS)
def test_matrix_labels(text, item):
    assert meaning(text).item == item


@pytest.mark.parametrize("text,point,stage", POINT_LABELS)
def test_point_labels(text, point, stage):
    m = meaning(text)
    assert (m.item, m.point, m.stage) == (None, point, stage)


@pytest.mark.parametrize("text", ["De camera staat in C", "near", "ans", "x", "C", "Tabel",
                                  "P1 en P2 in VC en NC", "Mxyz",
                                  # a 3 is an arrow only between two stages
                                  "M3NC", "MVC3", "P3NC", "M3",
                                  # a script's trace: PC_h read "PC),"
                                  "PC),", "P2 PC)", "P1PC):"])
def test_other_words_name_nothing(text):
    m = meaning(text)
    assert m.item is None and not (m.point and m.stage)


def test_symbol_key_folds_once():
    assert symbol_key("M_{WC→VC}") == symbol_key("MW C,V C") == symbol_key("Mwc,vc") == "mwcvc"


@pytest.mark.parametrize("text,claim", [
    ("Het punt P2 ligt het dichtst bij de camera.", "P2"), ("P1 is closest to the camera", "P1"),
    ("P1 en P2 liggen allebei even dichtbij", "equal"), ("P1 ligt verder dan P2", None),
    ("De dichtste van P1 en P2", None)])
def test_closest_claims(text, claim):
    assert closest_claim(text) == claim


@pytest.mark.parametrize("text,typed,scanned", [
    # OCR's P1: Pl, PI, P1i (as in a label); never a 2, never inside a word
    ("Besluit: Pl ligt het dichtst bij de camera.", None, "P1"),
    ("Besluit: PI ligt het dichtst bij de", None, "P1"), ("Het punt P1i ligt dichtst", None, "P1"),
    ("Besluit: P2 ligt het dichtst bij de camera.", "P2", "P2"),
    ("P2 ligt dichter dan Pl", "P2", None), ("Pl en P2 liggen even dichtbij", "P2", "equal"),
    ("de pipeline ligt het dichtst bij", None, None), ("Pll ligt het dichtst", None, None), ("PiI ligt het dichtst", None, "P1"),
    ("Besluit: P41 ligt het dichtst bij de camera.", None, "P1"),
    ("P4 ligt het dichtst", None, None), ("P42 ligt het dichtst", None, None)])
def test_closest_claims_as_ocr_spells_the_point(text, typed, scanned):
    assert closest_claim(text) == typed and closest_claim(text, ocr=True) == scanned


def page_of(*lines):
    words = [Word(Box(0, 10.0 * i, 20.0 * n, 10.0 * i + 8, 20.0 * n + 10), w)
             for n, line in enumerate(lines) for i, w in enumerate(line.split())]
    return Page(0, 595, 842, tuple(words))


@pytest.fixture(scope="module")
def table():
    return read_table(None)


def test_identify_by_name_and_number(table):
    assert identify_student([page_of("Verslag", "Beuselinck — nr. 1")], table)[0].nr == 1
    assert identify_student([page_of("Naam: Caerlen Studentnummer: 3")], table)[0].nr == 3
    assert identify_student([page_of("Student: De Smedt")], table)[0].naam == "DeSmedt"


def test_identify_never_guesses(table):
    student, why = identify_student([page_of("Beuselinck nr. 2")], table)
    assert student is None and "spreken elkaar tegen" in why
    student, why = identify_student([page_of("Beuselinck en Caerlen")], table)
    assert student is None and "meerdere studenten" in why and "1 Beuselinck" in why
    student, why = identify_student([page_of("Verslag deel 1, 12 pagina's")], table)
    assert student is None and "geen naam of nr" in why


def test_identify_reads_a_line_whose_words_stand_a_little_apart_in_height(table):
    """OCR boxes one line's words at tops a few points apart (``12.`` at 154, ``nr`` at 156,
    a photo's): the number after ``nr`` is the next word on its line, not a matrix entry of
    the line below that sorts between them by its top."""
    words = [Word(Box(0, x0, top, x0 + width, top + h), text) for x0, top, width, h, text in [
        (119, 154, 40, 11, "Student:"), (164, 154, 18, 11, "Jan"), (185, 154, 28, 13, "Kindt,"),
        (219, 156, 10, 9, "nr"), (234, 154, 14, 11, "12."), (256, 174, 6, 11, "4"),
        (201, 177, 5, 48, "["), (206, 178, 5, 11, "1")]]
    student, why = identify_student([Page(0, 595, 842, tuple(words))], table)
    assert student is not None and student.nr == 12, why


def row_words(top, cells):
    """Words of one table row: ``cells`` are (x0, text); characters 6 pt wide, a point 3."""
    out = []
    for x0, text in cells:
        width = sum(3.0 if c in ".," else 6.0 for c in text)
        out.append(Word(Box(0, x0, top, x0 + width, top + 11), text))
    return out


def test_glued_entries_split_only_where_one_split_fits():
    """Writer's tab stops glue entries (``00.928477-0.371391``): split when one way fits."""
    from viewcalc.reading import read_pages
    cols = (158, 199, 240, 281)
    rows = [[(cols[0], "1"), (cols[1], "0"), (cols[2], "0"), (cols[3], "0")],
            [(cols[0], "00.928477-0.371391"), (cols[3], "0")],
            [(cols[0], "00.3713910.928477"), (cols[3], "0")],
            [(cols[0], "0"), (cols[1], "0"), (cols[2], "0"), (cols[3], "1")]]
    words = [Word(Box(0, 90, 100, 98, 111), "R"), Word(Box(0, 101, 100, 108, 111), "=")]
    for n, row in enumerate(rows):
        words += row_words(125 + 15 * n, row)
    got = read_pages("r", [Page(0, 595, 842, tuple(words))]).values()
    assert got["R"] == [["1", "0", "0", "0"], ["0", "0.928477", "-0.371391", "0"],
                        ["0", "0.371391", "0.928477", "0"], ["0", "0", "0", "1"]]
    # "1.51.52.5" under these columns, no other decimals on the page: no split fits, so the
    # matrix is not read, and the reading says why
    rows[1] = [(cols[0], "1.51.52.5"), (cols[3], "0")]
    words = words[:2] + [w for n, row in enumerate(rows) for w in row_words(125 + 15 * n, row)]
    reading = read_pages("r", [Page(0, 595, 842, tuple(words))])
    assert "R" not in reading.values()
    assert any("geplakte getallen" in u.reason for u in reading.unplaced)


def test_a_tuple_wrapped_onto_the_next_line_keeps_its_label():
    from viewcalc.reading import read_pages
    line1 = row_words(100, [(65, "Viewcoördinaten:"), (160, "P1VC"), (190, "="), (200, "(1,"),
                            (225, "0.2,"), (250, "3.6,"), (275, "1)"), (290, "en"), (310, "P2VC"),
                            (340, "="), (350, "(2,"), (375, "−1.4000,")])
    line2 = row_words(114, [(65, "−5.2000,"), (120, "1).")])
    got = read_pages("r", [Page(0, 595, 842, tuple(line1 + line2))]).values()
    assert got == {"P1.VC": ["1", "0.2", "3.6", "1"], "P2.VC": ["2", "−1.4000", "−5.2000", "1"]}
