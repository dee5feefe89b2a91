"""``viewcalc form`` and ``viewcalc grade``: arguments in, files and a summary out.

Exit codes (as :mod:`viewcalc.cli`): 0 everything done; 2 bad input (a
submission that could not be graded, a bad weights file, a PDF that cannot be
read, a report naming no student, a page of a pile attributed to no student) —
the other submissions are still graded and written; 3 pdflatex missing, or
tesseract missing for a scanned page.
"""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

from .. import files
from ..neutralise import visible
from ..reading.model import OcrMissing
from ..table import Table, read_table
from . import batch, report
from . import items as it
from .compare import Tolerance
from .score import Weights, WeightsError, read_weights
from .submission import SubmissionError
from .texts import label


def _fail(message: str) -> int:
    print(f"viewcalc: {visible(message)}", file=sys.stderr)
    return 2


def run_form(args, students) -> int:
    """Blank forms (one per student), a class sheet (``--format csv``) or a draft from a PDF."""
    from .form import class_sheet_text, form_text

    if args.format == "csv":
        text = class_sheet_text(students)
        return _emit(text, args.out)
    if args.from_pdf:
        return _draft(Path(args.from_pdf), students, args)
    # --out is a directory with --all, for several students, or when it is one (``forms/``)
    to_dir = args.out and (args.all or len(students) > 1 or args.out.endswith(os.sep)
                           or os.path.isdir(args.out))
    if not to_dir:
        if len(students) > 1:
            return _fail("meerdere studenten: geef --out MAP (several students: give --out DIR)")
        return _emit(form_text(students[0], args.lang), args.out)
    forms = files.out_dir(args.out)
    for st in students:
        files.write_atomic(forms / f"{files.file_stem(st.nr, st.naam)}.yaml",
                           form_text(st, args.lang).encode("utf-8"))
    return 0


def _draft(path: Path, students, args) -> int:
    """A draft form from a report: each item with its page, box and evidence; the unplaced listed.

    The student is the one chosen (``--student``) or, among the chosen, the one
    the report names.
    """
    from .form import form_text

    table = Table(str(path), tuple(students))
    try:
        sub = batch.read_report_submission(path, table,
                                           students[0] if len(students) == 1 else None)
    except SubmissionError as exc:
        return _fail(str(exc))
    except OcrMissing as exc:
        print(f"viewcalc: {visible(exc)}", file=sys.stderr)
        return 3
    reading = sub.reading
    student = next(s for s in students if str(s.nr) == sub.student)
    found = reading.values()
    missing = [i for i in it.ITEMS if i not in found]
    where = {r.item: label("read_at", args.lang, page=r.box.page + 1, x0=r.box.x0, top=r.box.top,
                           x1=r.box.x1, bottom=r.box.bottom, evidence=r.evidence)
             for r in reading.readings}
    unplaced = [f"p. {u.box.page + 1}: {u.text[:80]} — {u.reason}" for u in reading.unplaced]
    print(label("not_found", args.lang, items=", ".join(missing)) if missing
          else label("all_found", args.lang), file=sys.stderr)
    return _emit(form_text(student, args.lang, found, missing, where, unplaced), args.out)


def _emit(text: str, out: str | None) -> int:
    if out:
        files.write_atomic(Path(out), text.encode("utf-8"))
    else:
        sys.stdout.write(text)
    return 0


def run_grade(args, table) -> int:
    """Grade every submission; feedback into ``--out``; a summary (text or JSON) on stdout."""
    try:
        weights = read_weights(Path(args.weights)) if args.weights else Weights()
    except WeightsError as exc:
        return _fail(str(exc))
    book = None
    if args.gradebook or args.column or args.gradebook_out:
        from ..gradebook import GradebookError  # here: a run without Toledo's export skips it

        try:
            book = _open_gradebook(args)
        except GradebookError as exc:
            return _fail(str(exc))
    tol = Tolerance(relative=args.rel_tol, absolute=args.abs_tol, pixels=args.pixel_tol)
    if not args.submissions and not args.scan:
        return _fail("geef inzendingen of --scan STAPEL.pdf (give submissions or --scan)")
    copies_from = tuple(read_table(p) for p in args.copies_from)
    try:
        outcomes = batch.grade_files(args.submissions, table, tol, weights, args.lang,
                                     copies_from, piles=[Path(p) for p in args.scan])
    except OcrMissing as exc:
        print(f"viewcalc: {visible(exc)}", file=sys.stderr)
        return 3
    for o in outcomes:
        if o.error:
            print(f"viewcalc: {visible(o.error)}", file=sys.stderr)
            continue
        if batch.nothing_read(o.reading):
            print(f"viewcalc: {visible(o.source)}: {visible(label('nothing_read', args.lang))}",
                  file=sys.stderr)
        if o.grade.duplicates:
            print(f"viewcalc: {visible(o.source)}: " +
                  visible(label("duplicate", args.lang, sources=", ".join(o.grade.duplicates))),
                  file=sys.stderr)
    status = 2 if any(o.error for o in outcomes) else 0
    if args.out:
        from ..latex import LatexMissing  # here: a run without --out writes no document
        from .overview_pdf import write_overview

        try:
            errors = batch.write_outputs(outcomes, Path(args.out), args.lang,
                                         pdf=not args.no_pdf)
            errors.append(write_overview(outcomes, Path(args.out), args.lang,
                                         pdf=not args.no_pdf))
            for error in filter(None, errors):
                print(f"viewcalc: {visible(error)}", file=sys.stderr)
                status = max(status, 1)
        except LatexMissing as exc:
            print(f"viewcalc: {visible(exc)}", file=sys.stderr)
            return 3
    if book:
        status = max(status, _fill_gradebook(args, *book, outcomes))
    if args.format == "json":
        data = [report.grade_dict(o.grade, args.lang) if o.grade else
                {"source": o.source, "error": o.error} for o in outcomes]
        sys.stdout.write(json.dumps(data, ensure_ascii=False, indent=1, allow_nan=False) + "\n")
    elif args.out:
        for o in outcomes:
            sys.stdout.write(_summary(o) + "\n")
    else:
        for o in outcomes:
            sys.stdout.write(report.markdown(o.grade, args.lang) + "\n" if o.grade
                             else visible(f"{o.source}: {o.error}") + "\n")
    return status


def _open_gradebook(args):
    """``(export, column)`` of ``--gradebook``, checked before anything is graded."""
    from .. import gradebook
    from ..gradebook import GradebookError

    given = [args.gradebook, args.column, args.gradebook_out]
    if not all(given):
        raise GradebookError("--gradebook, --column en --gradebook-out horen samen "
                             "(go together)")
    export = gradebook.read_export(args.gradebook)
    out = Path(args.gradebook_out)
    if out.resolve() == Path(args.gradebook).resolve() or (
            out.exists() and out.samefile(args.gradebook)):
        raise GradebookError(f"--gradebook-out {out}: dat is de export zelf; die wordt nooit "
                             "overschreven (that is the export; it is never written over)")
    return export, gradebook.find_column(export, args.column)


def _fill_gradebook(args, export, column, outcomes) -> int:
    """The scores into the upload file; 1 when a graded student could not be placed."""
    from .. import gradebook

    scores = [(o.grade.student, gradebook.score_text(o.grade.score)) for o in outcomes
              if o.grade]
    found = gradebook.match(scores, export)
    files.write_atomic(Path(args.gradebook_out),
                       gradebook.filled(export, column, {row: value for row, (_, value)
                                                         in found.placed.items()}))
    lang = args.lang
    print(label("gradebook_done", lang, n=len(found.placed), column=export.header[column],
                out=args.gradebook_out), file=sys.stderr)
    if found.unmatched:
        print(visible(label("gradebook_unmatched", lang, students=", ".join(
            report.student_label(s) for s in found.unmatched))), file=sys.stderr)
    if found.ambiguous:
        print(visible(label("gradebook_ambiguous", lang, students="; ".join(
            f"{report.student_label(s)} → " + (", ".join(p.label for p in people) or "?")
            for s, people in found.ambiguous))), file=sys.stderr)
    return 1 if found.unmatched or found.ambiguous else 0


def _summary(o) -> str:
    if o.grade is None:
        return visible(f"{o.source}: {o.error}")
    g = o.grade
    return visible(f"{report.student_label(g.student)}: {g.score:g}/{g.max:g} ({g.convention})")
