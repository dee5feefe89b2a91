"""The marked copy: the score first, then the student's pages with a frame of the verdict's
colour around every item read — checked on the rendered pixels."""
from __future__ import annotations

import subprocess

import numpy as np
import pytest
from PIL import Image

from grading_support import right_values, student
from scan_support import needs_latex, needs_tesseract, scan_image, scan_pdf
from viewcalc.grading.grade import grade
from viewcalc.grading.submission import Submission
from viewcalc.reading import annotate, ocr
from viewcalc.reading.model import Box, Page, Reading, ReportReading, Unplaced

ITEMS = ("T", "R", "P1.VC")


def _tex_matrix(m) -> str:
    rows = (" & ".join(f"{v:.4f}".rstrip("0").rstrip(".") for v in row) for row in m)
    return r"\begin{bmatrix}" + r"\\".join(rows) + r"\end{bmatrix}"


@pytest.fixture(scope="module")
def handed_in(tmp_path_factory):
    """Student 12's report: T right, R with one wrong entry, P1.VC right — typeset by pdflatex."""
    tmp = tmp_path_factory.mktemp("annotate")
    right = right_values(student(12))
    wrong_r = right["R"].copy()
    wrong_r[1, 2] = 0.3714  # the sign lost
    vc = ", ".join(f"{v:.4f}" for v in right["P1.VC"])
    tex = (r"\documentclass[a4paper,11pt]{article}\usepackage{amsmath}\pagestyle{empty}"
           r"\begin{document}\section*{Verslag 12 Kindt}"
           rf"\[T = {_tex_matrix(right['T'])}\]\vspace{{1cm}}"
           rf"\[R = {_tex_matrix(wrong_r)}\]\vspace{{1cm}}"
           rf"\[P1_{{VC}} = ({vc})\]\end{{document}}")
    (tmp / "verslag.tex").write_text(tex)
    subprocess.run(["pdflatex", "-interaction=nonstopmode", "verslag.tex"], cwd=tmp,
                   check=True, capture_output=True, timeout=60)
    values = {"T": right["T"], "R": wrong_r, "P1.VC": right["P1.VC"]}
    return tmp / "verslag.pdf", values


def _number_blocks(pdf):
    """The number words of page 1 in blocks split by vertical gaps (T, R, P1.VC, in order)."""
    import pdfplumber

    with pdfplumber.open(pdf) as doc:
        page = doc.pages[0]
        words = [w for w in page.extract_words() if any(c.isdigit() for c in w["text"])
                 and w["top"] > 130]  # below the heading "Verslag 12 Kindt"
        size = (page.width, page.height)
    blocks, last = [], None
    for w in sorted(words, key=lambda w: w["top"]):
        if last is None or w["top"] - last > 20:
            blocks.append([])
        blocks[-1].append(w)
        last = w["bottom"]
    return [Box.around(Box(0, w["x0"], w["top"], w["x1"], w["bottom"]) for w in b)
            for b in blocks], size


def _reading(pdf, values):
    boxes, (width, height) = _number_blocks(pdf)
    assert len(boxes) == 3
    readings = tuple(Reading(item, (), box, evidence="test") for item, box in zip(ITEMS, boxes))
    unplaced = (Unplaced(Box(0, 60, 40, 120, 52), "0,37?", "test: not placed"),)
    return ReportReading(str(pdf), (Page(0, width, height, ()),), readings, unplaced)


def _render(pdf, page: int) -> np.ndarray:
    stem = pdf.with_name(f"{pdf.stem}-{page}")
    subprocess.run(["pdftoppm", "-f", str(page), "-l", str(page), "-r", "72", "-png",
                    "-singlefile", str(pdf), str(stem)], check=True, timeout=60)
    return np.asarray(Image.open(f"{stem}.png").convert("RGB")).astype(int)


def _ring(px: np.ndarray, box: Box, colour) -> int:
    """Pixels of ``colour`` (±45 per channel) on the frame's line around ``box`` (72 dpi)."""
    x0, top = int(box.x0 - annotate.PAD - 2), int(box.top - annotate.PAD - 2)
    x1, bottom = int(box.x1 + annotate.PAD + 3), int(box.bottom + annotate.PAD + 3)
    area = px[top:bottom, x0:x1]
    inner = np.zeros(area.shape[:2], bool)
    inner[5:-5, 5:-5] = True
    near = (np.abs(area - np.array(colour)).max(axis=2) < 45) & ~inner
    return int(near.sum())


@needs_latex
def test_frames_have_the_verdicts_colours(handed_in, tmp_path):
    pdf, values = handed_in
    st = student(12)
    graded = grade(Submission(str(pdf), "12", values), st)
    assert [graded.item(i).verdict for i in ITEMS] == ["correct", "wrong", "correct"]
    reading = _reading(pdf, values)
    target = tmp_path / "12-Kindt.nagekeken.pdf"
    assert annotate.write_annotated(reading, graded, target) is None
    info = subprocess.run(["pdfinfo", str(target)], capture_output=True, text=True).stdout
    pages = int(next(line.split()[-1] for line in info.splitlines() if line.startswith("Pages")))
    first = subprocess.run(["pdftotext", "-f", "1", "-l", "1", str(target), "-"],
                           capture_output=True, text=True).stdout
    assert "Score:" in first and "12 Kindt" in first  # the score table comes first
    last = subprocess.run(["pdftotext", "-f", str(pages), "-l", str(pages), str(target), "-"],
                          capture_output=True, text=True).stdout
    assert "verwacht" in last and "0.3714" in last  # the note: expected value, given kept
    px = _render(target, pages)
    assert px.shape[1] == pytest.approx(reading.pages[0].width + annotate.MARGIN, abs=2)
    red, green = annotate.COLOURS["wrong"], annotate.COLOURS["correct"]
    t_box, r_box, vc_box = (r.box for r in reading.readings)
    assert _ring(px, r_box, red) > 2 * (r_box.x1 - r_box.x0)  # a red frame round R
    assert _ring(px, r_box, green) == 0
    for box in (t_box, vc_box):
        assert _ring(px, box, green) > 2 * (box.x1 - box.x0)
        assert _ring(px, box, red) == 0
    # the student's own ink is still there inside the frames
    x0, x1 = int(r_box.x0), int(r_box.x1)
    assert (px[int(r_box.top):int(r_box.bottom), x0:x1].max(axis=2) < 100).sum() > 50


@needs_latex
def test_english_notes_and_no_half_file_on_a_missing_source(handed_in, tmp_path):
    pdf, values = handed_in
    graded = grade(Submission(str(pdf), "12", values), student(12))
    source = annotate.annotated_latex(_reading(pdf, values), graded, "verslag.pdf", "en")
    assert "expected" in source and "verwacht" not in source
    gone = ReportReading(str(tmp_path / "weg.pdf"), (), ())
    target = tmp_path / "x.nagekeken.pdf"
    error = annotate.write_annotated(gone, graded, target)
    assert error and "weg.pdf" in error and not target.exists()
    assert not list(tmp_path.glob(".*part"))


@needs_tesseract
@needs_latex
def test_a_scan_turned_upright_is_shown_upright(handed_in, tmp_path):
    """An upside-down scan: OCR reads it turned; the copy shows it turned, frames on the words."""
    pdf, values = handed_in
    scan = scan_pdf([scan_image(pdf, 150).rotate(180)], tmp_path / "scan.pdf", dpi=150)
    page = ocr.ocr_pdf_pages(scan, [0])[0]
    assert abs(abs(page.rotation) - 180) < 1
    verslag = next(w for w in page.words if w.text == "Verslag")
    reading = ReportReading(str(scan), (page,), (Reading("T", (), verslag.box),))
    graded = grade(Submission(str(scan), "12", {"T": values["T"]}), student(12))
    target = tmp_path / "scan.nagekeken.pdf"
    assert annotate.write_annotated(reading, graded, target) is None
    info = subprocess.run(["pdfinfo", str(target)], capture_output=True, text=True).stdout
    pages = int(next(line.split()[-1] for line in info.splitlines() if line.startswith("Pages")))
    px = _render(target, pages)
    box = verslag.box
    inside = px[int(box.top):int(box.bottom), int(box.x0):int(box.x1)]
    assert (inside.max(axis=2) < 100).sum() > 30  # the word's ink is inside its frame
    assert _ring(px, box, annotate.COLOURS["correct"]) > 2 * (box.x1 - box.x0)
