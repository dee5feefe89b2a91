"""The text layer of real PDFs: words with sub/superscripts and fractions, bad files, limits."""
import io
import time
import zipfile

import pypdf
import pytest

from reading_support import bmatrix, typeset
from viewcalc.cli import main
from viewcalc.reading import pdf_layer, read_report
from viewcalc.reading.pdf_layer import PdfError, read_pdf

GOOD = r"""
\[ M_{WC,VC} = """ + bmatrix([["1", "0", "0", "-5"], ["0", "1", "0", "-3"], ["0", "0", "1", "0"],
                             ["0", "0", "0", "1"]]) + r""" \]
\[ P_1^{VC} = (\frac{24}{11}, -0.5, 3, 1) \]
\[ T = """ + bmatrix([["1", "0", "0", "-5"], ["0", "1", "0", "-3"], ["0", "0", "1", "0"],
                      ["0", "0", "0", "1"]]) + r""" \]
"""


@pytest.fixture(scope="session")
def good(tmp_path_factory):
    return typeset(tmp_path_factory.mktemp("pdf"), {"good": GOOD})["good"]


def test_subscripts_superscripts_and_fractions_are_joined(good):
    words = [w.text for p in read_pdf(good).pages for w in p.words]
    assert "MWC,VC" in words and "P1VC" in words and "24/11" in words
    assert "−5" in words  # a minus and its digit are one word
    assert read_report(good).values()["P1.VC"] == ["24/11", "−0.5", "3", "1"]


def test_a_page_upside_down_reads_the_same(good, tmp_path):
    writer = pypdf.PdfWriter(clone_from=good)
    writer.pages[0].rotate(180)
    turned = tmp_path / "turned.pdf"
    writer.write(turned)
    assert read_report(turned).values() == read_report(good).values() != {}


def bad_files(tmp_path, good):
    out = {}
    out["empty.pdf"] = b""
    out["not.pdf"] = b"Hallo, dit is geen PDF.\n" * 10
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("word/document.xml", "<w:document/>")
    out["verslag.docx.pdf"] = buf.getvalue()
    data = good.read_bytes()
    out["damaged.pdf"] = data[:200] + b"\x00garbage" * 50
    writer = pypdf.PdfWriter(clone_from=good)
    writer.encrypt("geheim")
    enc = io.BytesIO()
    writer.write(enc)
    out["encrypted.pdf"] = enc.getvalue()
    many = pypdf.PdfWriter()
    for _ in range(pdf_layer.MAX_PAGES + 1):
        many.add_blank_page(100, 100)
    big = io.BytesIO()
    many.write(big)
    out["many.pdf"] = big.getvalue()
    paths = {}
    for name, content in out.items():
        (tmp_path / name).write_bytes(content)
        paths[name] = tmp_path / name
    huge = tmp_path / "huge.pdf"
    with huge.open("wb") as f:
        f.write(b"%PDF-1.4\n")
        f.truncate(pdf_layer.MAX_BYTES + 1)
    paths["huge.pdf"] = huge
    return paths


EXPECTED = {"empty.pdf": "leeg bestand", "not.pdf": "geen PDF", "verslag.docx.pdf": "zip",
            "damaged.pdf": "beschadigd", "encrypted.pdf": "versleuteld (encrypted)",
            "many.pdf": "meer dan 200", "huge.pdf": "groter dan 50 MB"}


def test_bad_pdfs_give_a_clear_message_naming_the_file(tmp_path, good):
    for name, path in bad_files(tmp_path, good).items():
        with pytest.raises(PdfError) as err:
            read_pdf(path)
        assert str(path) in str(err.value) and EXPECTED[name] in str(err.value), name


def test_grading_bad_pdfs_exits_2_and_still_grades_the_good_one(tmp_path, good, capsys):
    paths = bad_files(tmp_path, good)
    out = tmp_path / "out"
    assert main(["grade", str(paths["encrypted.pdf"]), str(paths["verslag.docx.pdf"]),
                 str(good), "--out", str(out), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert "encrypted.pdf: versleuteld" in err and "verslag.docx.pdf: een zip" in err
    assert "good.pdf: geen naam of nr" in err  # the good PDF names no student: not guessed
    assert (out / "klas.csv").read_text().count("\n") == 4
    assert not list(out.glob(".*part"))


def test_a_hanging_parse_is_stopped(monkeypatch, good):
    monkeypatch.setattr(pdf_layer, "TIME_LIMIT", 1.0)
    monkeypatch.setattr(pdf_layer, "_parse", lambda path: time.sleep(30))
    start = time.monotonic()
    with pytest.raises(PdfError, match="langer dan 1 s"):
        read_pdf(good)
    assert time.monotonic() - start < 10


def test_a_parse_that_eats_memory_is_stopped(monkeypatch, good):
    monkeypatch.setattr(pdf_layer, "MEMORY_LIMIT", 512 * 2 ** 20)
    monkeypatch.setattr(pdf_layer, "_parse", lambda path: bytearray(4 * 2 ** 30))
    with pytest.raises(PdfError, match="geheugen"):
        read_pdf(good)
