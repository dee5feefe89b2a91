"""The text layer of real PDFs: words with sub/superscripts and fractions, bad files, limits."""
import io
import time
import zipfile
from pathlib import Path

import pypdf
import pytest
from hypothesis import given, settings, strategies as st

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


# ---------------------------------------------------------------- words from characters, indexed
def _runs_trying_every_line(chars, spaces):
    """:func:`pdf_layer._runs`'s rule without its index of lines by baseline: every character
    tried against every line made so far, the first that takes it wins."""
    chars = sorted(chars, key=lambda c: (c["x0"], c["top"]))
    lines = []
    for c in chars:
        size = float(c["size"]) or (c["bottom"] - c["top"])
        base = c["baseline"]
        if c["text"] == "√":
            nxt = next((d for d in chars if -0.5 <= d["x0"] - c["x1"] < 1.0 and d["text"] != "√"
                        and abs(float(d["size"]) - size) < 0.3
                        and abs(d["top"] - c["top"]) < 1.5 * size), None)
            base = nxt["baseline"] if nxt else base
        for line in lines:
            last = line[-1]
            gap = (0.35 if c["text"] == "√" else pdf_layer._GAP) * size
            if abs(last["_size"] - size) < 0.3 and abs(last["_base"] - base) < 0.2 * size \
                    and -0.35 * size < c["x0"] - last["x1"] < gap \
                    and not any(last["x1"] - 0.2 <= s["x0"] and s["x1"] <= c["x0"] + 0.2 and
                                s["top"] < c["bottom"] and s["bottom"] > c["top"]
                                for s in spaces):
                line.append(dict(c, _size=size, _base=base))
                break
        else:
            lines.append([dict(c, _size=size, _base=base)])
    return [pdf_layer._Run("".join(c["text"] for c in line), min(c["x0"] for c in line),
                           min(c["top"] for c in line), max(c["x1"] for c in line),
                           max(c["bottom"] for c in line), line[0]["_size"], line[0]["_base"], [])
            for line in lines]


@st.composite
def _page_chars(draw):
    """Characters crowded on a few baselines a fraction of a point apart, in mixed sizes
    (scripts, bigger hosts), some touching, some with a space between them."""
    chars = []
    for _ in range(draw(st.integers(1, 60))):
        size = draw(st.sampled_from([5.0, 7.0, 10.0, 10.1, 10.5, 14.0]))
        base = draw(st.sampled_from([100.0, 100.9, 101.5, 103.0, 107.0])) + \
            draw(st.integers(-3, 3)) / 4
        x0 = draw(st.integers(0, 120)) / 2
        text = draw(st.sampled_from(["M", "P", "1", "V", "C", ",", "√", "5", " "]))
        chars.append({"text": text, "x0": x0, "x1": x0 + 0.5 * size, "top": base - 0.75 * size,
                      "bottom": base + 0.25 * size, "size": size, "baseline": base,
                      "fontname": "F"})
    return chars


@settings(max_examples=300, deadline=None)
@given(_page_chars())
def test_words_are_those_of_trying_every_line(chars):
    """The index of lines by baseline (speed) changes no word: the same words as trying every
    line, on crowded random pages."""
    fast = pdf_layer.words_from_chars(chars, 0)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(pdf_layer, "_runs", _runs_trying_every_line)
        slow = pdf_layer.words_from_chars(chars, 0)
    assert fast == slow


def test_grading_a_typed_report_loads_no_sympy_no_ocr_no_latex(loaded_after):
    """``grade X.pdf --format json`` grades in floats from the table's Fractions: sympy (0.4 s
    of a fresh process), the OCR's imports and LaTeX stay unloaded; and with sympy loaded
    (``pipeline.is_exact`` then looks at sympy's types) the JSON is the same."""
    report = Path(__file__).parent / "corpus" / "reports" / "02-latex-pmatrix.pdf"
    code = ("import contextlib, io, json, sys\n"
            "from viewcalc import cli\n"
            "def graded():\n"
            "    out = io.StringIO()\n"
            "    with contextlib.redirect_stdout(out):\n"
            f"        assert cli.main(['grade', {str(report)!r}, '--no-pdf', '--format', "
            "'json']) == 0\n"
            "    return out.getvalue()\n"
            "first = graded()\n"
            "assert json.loads(first)[0]['student']['nr'] == 2\n"
            "loaded = [m for m in ('sympy', 'PIL', 'viewcalc.reading.ocr', 'viewcalc.latex',"
            " 'jinja2') if m in sys.modules]\n"
            "import sympy\n"
            "assert graded() == first\n"
            "print(*loaded)\n")
    assert loaded_after(code, ()) == set()
