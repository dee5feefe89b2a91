"""The marked copy a teacher hands back: ``NN-Naam.nagekeken.pdf`` from a reading and its grade.

First the feedback (score, every item's verdict, the named mistakes: the
grading report's own LaTeX body), then each of the student's pages as it was
handed in, on a page widened by a margin column (:data:`MARGIN` points):

- every item read is framed where it stands (:attr:`Reading.box`): green
  right, orange follow-through, red wrong, grey read but not graded (a value
  that could not be used); numbers that could not be placed get a dashed grey
  frame (:class:`Unplaced`);
- each frame carries a number, and the margin, at the frame's height (pushed
  down when notes would overlap), says under that number what the item is,
  its verdict and points, and for a wrong item the expected value and the
  named mistake.

Why LaTeX (the project's locked-down runner, :mod:`viewcalc.sheets.latex`) and
not a pypdf overlay: the notes need typeset matrices, wrapped Dutch text and
the same fonts as the feedback; ``\\includegraphics[page=N]`` places the
student's page untouched, and picture mode (LaTeX's own, no TikZ: TeX Live
here has no pgf) draws the frames in PDF points.  A scanned page that OCR
turned upright and level (:attr:`Page.rotation`) is shown turned the same way,
so the frames sit on the numbers.

:func:`annotated_latex` is pure; :func:`write_annotated` copies the student's
file into a fresh directory, runs pdflatex and moves the PDF into place
atomically (an error text, or None).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..grading import report
from ..grading.texts import verdict
from .. import latex
from ..latex.filters import escape
from .model import Box, ReportReading, Unplaced

#: Width of the notes' column right of the student's page (points).
MARGIN = 200.0
#: Frame colours per verdict (RGB 0–255); anything else read is grey.
COLOURS = {"correct": (0, 150, 60), "follow_through": (235, 120, 0), "wrong": (215, 0, 0),
           "grey": (128, 128, 128)}
#: Points of padding around a frame, so that it does not cross the ink it surrounds.
PAD = 2.0
#: The height (points) a note is reckoned at per line, to stack notes without overlap.
NOTE_LINE = 8.6
NOTE_CHARS = 44  # characters of a \scriptsize line in the margin

TEXTS = {
    "not_graded": {"nl": "gelezen, niet beoordeeld", "en": "read, not graded"},
    "unplaced": {"nl": "niet geplaatst", "en": "not placed"},
    "expected": {"nl": "verwacht", "en": "expected"},
    "page": {"nl": "Jouw verslag, pagina {n}", "en": "Your report, page {n}"},
}
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")


@dataclass(frozen=True)
class _Mark:
    """One frame on a page and its numbered note (LaTeX, reckoned at ``lines`` lines)."""

    box: Box
    colour: str
    tag: int
    note: str
    lines: int
    dashed: bool = False


def _colour(result) -> str:
    return result.verdict if result is not None and result.verdict in COLOURS else "grey"


def _note(number: int, reading, result, grade, lang: str) -> tuple[str, int]:
    """The margin note of one reading (LaTeX) and its height in lines."""
    if result is None or result.verdict not in ("correct", "follow_through", "wrong"):
        why = next((p.message for p in grade.problems if p.field == reading.item), "")
        text = f"{escape(TEXTS['not_graded'][lang])}" + (f": {escape(why)}" if why else "")
        return (rf"\textbf{{{number}~\texttt{{{escape(reading.item)}}}}} {text}",
                1 + len(why) // NOTE_CHARS)
    head = (rf"\textbf{{{number}~\texttt{{{escape(reading.item)}}}}} "
            rf"{escape(verdict(result.verdict, lang))} "
            rf"({report.points_text(result.points)}/{report.points_text(result.weight)})")
    lines, height = [head], 1
    if result.verdict == "wrong":
        expected = report.shown_expected(result)
        lines.append(rf"{escape(TEXTS['expected'][lang])}: {report.tex_value(expected)}")
        height += getattr(expected, "ndim", 1) == 2 and len(expected) + 1 or 1
    remark = report.remark(result, grade.convention, lang)
    if remark:
        lines.append(rf"\emph{{{escape(remark)}}}")
        height += 1 + len(remark) // NOTE_CHARS
    return r"\\ ".join(lines), height


def _frame(box: Box, page_height: float, colour: str, dashed: bool = False) -> str:
    x, y = box.x0 - PAD, page_height - box.bottom - PAD
    w, h = box.x1 - box.x0 + 2 * PAD, box.bottom - box.top + 2 * PAD
    shape = (rf"\dashbox{{2}}({w:.1f},{h:.1f}){{}}" if dashed
             else rf"\framebox({w:.1f},{h:.1f}){{}}")
    return rf"\put({x:.1f},{y:.1f}){{\color{{vc{colour}}}{shape}}}"


def _page_picture(page, include: str, marks: list[_Mark]) -> list[str]:
    """One widened page: the student's page, its frames, the numbered notes in the margin.

    ``marks`` in reading order (top down), numbered in that order.
    """
    w, h = page.width, page.height
    quarter = round(page.rotation / 90) % 2 == 1  # turned on its side: the original is h × w
    shown_w, shown_h = (h, w) if quarter else (w, h)
    picture = [rf"\put(0,0){{\makebox({w:.2f},{h:.2f}){{\rotatebox[origin=c]{{{page.rotation:.2f}}}"
               rf"{{\includegraphics[width={shown_w:.2f}bp,height={shown_h:.2f}bp{include}}}}}}}}}"]
    next_top = 24.0
    for m in marks:
        box, colour, tag, note, lines = m.box, m.colour, m.tag, m.note, m.lines
        picture.append(_frame(box, h, colour, dashed=m.dashed))
        picture.append(rf"\put({box.x1 + PAD:.1f},{h - box.top + PAD:.1f}){{\makebox(0,0)[bl]"
                       rf"{{\colorbox{{vc{colour}}}{{\tiny\bfseries\color{{white}}{tag}}}}}}}")
        top = max(box.top - PAD, next_top)
        if top + lines * NOTE_LINE > h - 6:  # the page is full: the note goes up, never off it
            top = max(24.0, h - 6 - lines * NOTE_LINE)
        picture.append(rf"\put({w + 6:.1f},{h - top:.1f}){{\makebox(0,0)[tl]{{\parbox[t]"
                       rf"{{{MARGIN - 12:.0f}bp}}{{\raggedright\scriptsize\color{{vc{colour}}}"
                       rf"\rule{{1.5pt}}{{6pt}}\color{{black}}~{note}}}}}}}")
        next_top = top + lines * NOTE_LINE + 3
    return picture


def annotated_latex(reading: ReportReading, grade, source_name: str, lang: str = "nl") -> str:
    """The LaTeX source of the marked copy; the student's file is ``source_name`` beside it."""
    results = {r.item: r for r in grade.items}
    image = Path(source_name).suffix.lower() in IMAGE_SUFFIXES
    lines = report.latex_preamble(lang) + [r"\usepackage{graphicx}", r"\usepackage{eso-pic}"]
    lines += [rf"\definecolor{{vc{name}}}{{RGB}}{{{r},{g},{b}}}"
              for name, (r, g, b) in COLOURS.items()]
    lines += [r"\begin{document}"] + report.latex_body(grade, lang)
    tag = 0
    for page in reading.pages:
        here = sorted([(rd.box, rd) for rd in reading.readings if rd.box.page == page.number]
                      + [(un.box, un) for un in reading.unplaced if un.box.page == page.number],
                      key=lambda pair: (pair[0].top, pair[0].x0))
        marks = []
        for box, found in here:
            tag += 1
            if isinstance(found, Unplaced):
                note = (rf"\textbf{{{tag}}} {escape(TEXTS['unplaced'][lang])}: "
                        rf"\texttt{{{escape(found.text[:60])}}} --- {escape(found.reason)}")
                height = 2 + (len(found.text[:60]) + len(found.reason)) // NOTE_CHARS
                marks.append(_Mark(box, "grey", tag, note, height, dashed=True))
            else:
                result = results.get(found.item)
                note, height = _note(tag, found, result, grade, lang)
                marks.append(_Mark(box, _colour(result), tag, note, height))
        include = "" if image else f",page={page.number + 1}"
        width = page.width + MARGIN
        lines += [r"\clearpage",
                  rf"\paperwidth={width:.2f}bp \paperheight={page.height:.2f}bp",
                  r"\pdfpagewidth=\paperwidth \pdfpageheight=\paperheight",
                  r"\AddToShipoutPictureFG*{\setlength{\unitlength}{1bp}",
                  *_page_picture(page, include + f"]{{{source_name}", marks),
                  rf"\put({page.width + 6:.1f},{page.height - 12:.1f}){{\makebox(0,0)[l]{{\small"
                  rf"\bfseries {escape(TEXTS['page'][lang].format(n=page.number + 1))}}}}}",
                  "}", r"\thispagestyle{empty}\null"]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


def annotated_document(reading: ReportReading, grade, lang: str = "nl") -> tuple[str, dict]:
    """``(tex, inputs)`` of the marked copy, for :func:`viewcalc.latex.compile_pdf`: the
    student's file goes beside the document under a fixed name."""
    source = Path(reading.source)
    suffix = source.suffix.lower() if source.suffix.lower() in IMAGE_SUFFIXES else ".pdf"
    name = f"verslag{suffix}"
    return annotated_latex(reading, grade, name, lang), {name: source}


def write_annotated(reading: ReportReading, grade, target: Path, lang: str = "nl") -> str | None:
    """Typeset the marked copy of ``reading.source`` into ``target``; an error text, or None.

    Raises :class:`viewcalc.latex.LatexMissing` without pdflatex.
    """
    tex, inputs = annotated_document(reading, grade, lang)
    result = latex.compile_pdf(tex, Path(target), inputs=inputs)
    return None if result.ok else f"{Path(target).name}: LaTeX: " + " | ".join(
        result.log_lines[:8])
