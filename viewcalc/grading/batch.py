"""Grading files: read every submission, grade each on its own, write the feedback atomically.

:func:`grade_files` never stops at a bad submission: a file that cannot be
read, an unknown student or an unexpected failure becomes an :class:`Outcome`
with an ``error`` (its class-CSV row says why) and the others go on.
:func:`write_outputs` writes per graded submission ``<stem>.md``, ``<stem>.json``
and (optionally) ``<stem>.pdf`` — plus ``<stem>.nagekeken.pdf``, the marked
copy, for a report read from a PDF or scan — and ``klas.csv`` for the gradebook; every file
is written to a temporary file beside it and moved into place, so a reader
never sees half a file.  Submission files are only ever read.
"""
from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass, replace
from pathlib import Path

from .. import files
from ..neutralise import csv_cell
from ..table import TableError, select_students
from . import report
from .compare import DEFAULT_TOLERANCE, Tolerance
from .copies import CopyCheck
from .grade import Grade, grade
from .score import Weights
from .safe_load import LoadError, open_regular
from .submission import Problem, Submission, SubmissionError, from_reading, read_submissions
from .texts import label

CLASS_CSV = "klas.csv"
#: Files read as reports (typed PDFs, scans, photos) rather than as forms or class sheets.
REPORT_SUFFIXES = (".pdf", ".jpg", ".jpeg", ".png", ".tif", ".tiff")


def read_report_submission(path: Path, table, student=None) -> Submission:
    """A report file read by its layout, its student ``student`` or the one named on its pages.

    Raises :class:`SubmissionError` naming the file for a PDF that cannot be
    read and for a report that names no student, or more than one; lets
    ``viewcalc.reading.ocr.OcrMissing`` through (no tesseract: exit 3).
    """
    from ..reading import identify_student, read_report
    from ..reading.pdf_layer import PdfError

    try:
        open_regular(Path(path)).close()  # no link to another file, no FIFO to hang on
    except LoadError as exc:
        raise SubmissionError(str(exc)) from exc
    try:
        reading = read_report(path)
    except PdfError as exc:
        raise SubmissionError(str(exc)) from exc
    except ValueError as exc:  # the OCR's OcrError: a page that could not be rasterised
        raise SubmissionError(str(exc)) from exc
    found, why = (student, "") if student is not None else \
        identify_student(reading.pages, table)
    if found is None:
        raise SubmissionError(f"{path}: {why}")
    return from_reading(reading, str(found.nr))


def nothing_read(reading) -> bool:
    """A scan or photo of which OCR read no item (graded as empty, with a problem saying so)."""
    return reading is not None and reading.ocr and not reading.readings


@dataclass(frozen=True)
class Outcome:
    """One submission's result: a :class:`Grade`, or the ``error`` that stopped it."""

    source: str
    grade: Grade | None = None
    error: str | None = None
    nr: str = ""
    naam: str = ""
    reading: object = None  # the ReportReading of a PDF or scan, for the marked copy


def _resolve(sub, table, lang: str):
    """The submission's student, and its problems plus a name mismatch if any."""
    if not sub.student:
        raise SubmissionError(f"{sub.source}: veld 'student' ontbreekt (field 'student' missing)")
    try:
        found = select_students(table, [sub.student])
    except TableError as exc:
        raise SubmissionError(f"{sub.source}: {exc.message} ({table.source})") from exc
    if len(found) > 1:
        raise SubmissionError(f"{sub.source}: '{sub.student}' is dubbelzinnig, geef het nr "
                              f"(ambiguous, give the nr): {', '.join(s.label for s in found)}")
    student = found[0]
    problems = sub.problems
    if sub.naam and sub.naam.casefold() != student.naam.casefold() and sub.student != sub.naam:
        problems += (Problem("naam", label("naam_mismatch", lang, given=sub.naam,
                                           nr=student.nr, naam=student.naam)),)
    return student, problems


def grade_files(paths, table, tol: Tolerance = DEFAULT_TOLERANCE, weights: Weights | None = None,
                lang: str = "nl", copies_from: tuple = (), piles=()) -> list[Outcome]:
    """Every submission in ``paths`` (forms, class sheets, reports) and every student's
    report in the scanned ``piles`` graded against ``table``, checked for numbers of another
    row of it or of the tables ``copies_from`` (:mod:`.copies`), and a student graded twice
    flagged.  Raises ``viewcalc.reading.ocr.OcrMissing`` without tesseract (exit 3)."""
    if weights is None:
        weights = Weights()
    copies = CopyCheck([(s, "") for s in table.students]
                       + [(s, Path(t.source).name) for t in copies_from for s in t.students], tol)
    outcomes = []
    for path in paths:
        try:
            subs = [read_report_submission(Path(path), table)] \
                if Path(path).suffix.lower() in REPORT_SUFFIXES else read_submissions(Path(path))
        except SubmissionError as exc:
            outcomes.append(Outcome(str(path), error=str(exc)))
            continue
        outcomes += [grade_one(sub, table, tol, weights, lang, copies) for sub in subs]
    for pile in piles:
        outcomes += _grade_pile(Path(pile), table, tol, weights, lang, copies)
    return _flag_duplicates(outcomes, lang)


def grade_one(sub, table, tol: Tolerance, weights: Weights, lang: str, copies) -> Outcome:
    """One submission graded and checked for copied numbers (a :class:`CopyCheck`), or the
    error that stopped it (never raises)."""
    try:
        student, problems = _resolve(sub, table, lang)
        if nothing_read(sub.reading):
            # its 0 says so, first (klas.csv shortens a long remark); the marked copy shows
            # what was seen, the draft (form --from) is where to type it in
            problems = (Problem("items", label("nothing_read", lang)),) + problems
        result = grade(sub, student, tol, weights, copies.answers_of(student))
        if problems != sub.problems:
            result = replace(result, problems=problems)
        copied = copies.check(sub.values, student)
        if copied:
            result = replace(result, diagnoses=result.diagnoses + (copied,))
        return Outcome(sub.source, grade=result, nr=str(student.nr), naam=student.naam,
                       reading=sub.reading)
    except SubmissionError as exc:
        return Outcome(sub.source, error=str(exc), nr=sub.student or "", naam=sub.naam or "")
    except Exception as exc:  # one student's odd data never stops the class
        return Outcome(sub.source, nr=sub.student or "", naam=sub.naam or "",
                       error=f"{sub.source}: interne fout (internal error): "
                             f"{type(exc).__name__}: {exc}")


def _flag_duplicates(outcomes: list[Outcome], lang: str) -> list[Outcome]:
    """Every graded outcome of a student graded more than once says so (a problem, which
    ``klas.csv`` shows, and :attr:`Grade.duplicates`); all are kept: the teacher decides."""
    sources: dict = {}
    for o in outcomes:
        if o.grade is not None:
            sources.setdefault(o.grade.student.nr, []).append(o.source)
    out = []
    for o in outcomes:
        twice = tuple(sources[o.grade.student.nr]) if o.grade is not None else ()
        if len(twice) > 1:
            note = Problem("student", label("duplicate", lang, sources=", ".join(twice)))
            o = replace(o, grade=replace(o.grade, duplicates=twice,
                                         problems=o.grade.problems + (note,)))
        out.append(o)
    return out


def _pages_text(numbers) -> str:
    return ", ".join(str(n + 1) for n in numbers)


def _grade_pile(path, table, tol: Tolerance, weights: Weights, lang: str,
                copies) -> list[Outcome]:
    """A pile of scanned reports (one PDF) split per student (:mod:`viewcalc.reading.pile`),
    each student's pages read and graded; every page not attributed is an error outcome.

    Raises ``viewcalc.reading.ocr.OcrMissing`` without tesseract (the CLI: exit 3).
    """
    from ..reading import read_pages, read_report
    from ..reading.ocr import OcrError, withhold_doubtful
    from ..reading.pdf_layer import PdfError
    from ..reading.pile import split_pile

    try:
        pages = read_report(path).pages
    except (OcrError, PdfError) as exc:
        return [Outcome(str(path), error=str(exc))]
    split = split_pile(pages, table)
    outcomes = []
    for report_pages in split.reports:
        source = f"{path}, pagina's (pages) {_pages_text(report_pages.pages)}"
        reading = withhold_doubtful(read_pages(str(path), [pages[n] for n in report_pages.pages]))
        sub = replace(from_reading(reading, str(report_pages.student.nr)), source=source)
        outcomes.append(grade_one(sub, table, tol, weights, lang, copies))
    for n, reason in split.unattributed:
        outcomes.append(Outcome(f"{path}, pagina (page) {n + 1}",
                                error=f"{path}, pagina (page) {n + 1}: aan geen student "
                                      f"toegewezen (attributed to no student): {reason}"))
    return outcomes


# ---------------------------------------------------------------- writing
def class_csv(outcomes, lang: str = "nl") -> str:
    """The gradebook CSV: one row per submission, graded or not (then the row says why);
    no cell a spreadsheet would run as a formula (:func:`viewcalc.neutralise.csv_cell`)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(report.class_header())
    for o in outcomes:
        row = (report.class_row(o.grade, lang) if o.grade else
               report.error_row(o.nr, o.naam, o.error, lang))
        writer.writerow([csv_cell(cell) for cell in row])
    return buf.getvalue()


def _stems(outcomes) -> list[str | None]:
    """A unique file stem per graded outcome (``12-Kindt``, ``12-Kindt-2`` for a second one)."""
    seen: dict = {}
    out = []
    for o in outcomes:
        if o.grade is None:
            out.append(None)
            continue
        stem = files.file_stem(o.grade.student.nr, o.grade.student.naam)
        seen[stem] = seen.get(stem, 0) + 1
        out.append(stem if seen[stem] == 1 else f"{stem}-{seen[stem]}")
    return out


def write_outputs(outcomes, out_dir: Path, lang: str = "nl", pdf: bool = True) -> list[str]:
    """Feedback files per graded submission and ``klas.csv``; returns the PDF errors, if any.

    Raises :class:`viewcalc.latex.LatexMissing` when PDFs are asked for
    and pdflatex is not installed (after the Markdown, JSON and CSV are written).
    """
    out_dir = files.out_dir(out_dir)
    jobs = []
    for o, stem in zip(outcomes, _stems(outcomes)):
        if o.grade is None:
            continue
        files.write_atomic(out_dir / f"{stem}.md", report.markdown(o.grade, lang).encode("utf-8"))
        data = json.dumps(report.grade_dict(o.grade, lang), ensure_ascii=False, indent=1,
                          allow_nan=False)
        files.write_atomic(out_dir / f"{stem}.json", (data + "\n").encode("utf-8"))
        if pdf:
            jobs.append((report.latex(o.grade, lang), out_dir / f"{stem}.pdf"))
        if pdf and o.reading is not None:
            from ..reading.annotate import annotated_document

            tex, inputs = annotated_document(o.reading, o.grade, lang)
            jobs.append((tex, out_dir / f"{stem}.nagekeken.pdf", inputs))
    files.write_atomic(out_dir / CLASS_CSV, class_csv(outcomes, lang).encode("utf-8"))
    if not jobs:
        return []
    from .. import latex  # here: JSON and Markdown need no LaTeX

    results = latex.compile_all(jobs)
    return [f"{target.name}: LaTeX: " + " | ".join(result.log_lines[:8])
            for (_, target, *_), result in zip(jobs, results) if not result.ok]
