"""The command line: wires arguments to the modules that do the work, step by step.

Every subcommand has an ``_add_<name>`` that declares its arguments and a
``_run_<name>`` that reads the input, calls the pure modules and writes the
output.  Exit codes: 0 fine, 1 a disagreement or failed item, 2 bad input,
3 a missing component (no OpenGL context, no LaTeX).
"""
from __future__ import annotations

import argparse
import contextlib
import gc
import math
import os
import sys

from . import i18n
from .neutralise import visible


# ---------------------------------------------------------------- option values
#: More parallel pdflatex runs than this only thrash (a run needs some 60 MB).
MAX_JOBS = 64


def _jobs(text: str) -> int:
    """``--jobs``: a whole number from 1 to :data:`MAX_JOBS`."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if not 1 <= value <= MAX_JOBS:
        raise argparse.ArgumentTypeError(f"'{visible(text)}': een geheel getal van 1 tot "
                                         f"{MAX_JOBS} (a whole number from 1 to {MAX_JOBS})")
    return value


def _tolerance(below: float):
    """A tolerance: a finite number, at least 0 and less than ``below``."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and 0 <= value < below):
            raise argparse.ArgumentTypeError(f"'{visible(text)}': een getal >= 0 en < {below:g} "
                                             f"(a number >= 0 and < {below:g})")
        return value
    return parse


def _add_table_args(p: argparse.ArgumentParser, *, selection: bool = True) -> None:
    p.add_argument("--table", metavar="PATH", help=i18n.HELP["table"])
    if selection:
        p.add_argument("--student", action="append", metavar="NAAM|NR", default=[],
                       help=i18n.HELP["student"])
        p.add_argument("--all", action="store_true", help=i18n.HELP["all"])
    p.add_argument("--lang", choices=("nl", "en"), default="nl", help=i18n.HELP["lang"])


def _load_students(args):
    from .table import read_table, select_students

    table = read_table(args.table)
    return select_students(table, args.student if not getattr(args, "all", False) else [])


# ---------------------------------------------------------------- solve
def _add_solve(sub) -> None:
    p = sub.add_parser("solve", help=i18n.HELP["solve"])
    _add_table_args(p)
    p.add_argument("--convention", choices=i18n.CONVENTION_NAMES, default="opengl",
                   help=i18n.HELP["convention"])
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(run=_run_solve)


def _run_solve(args) -> int:
    from . import report_json, report_text
    from .solution import solve

    students = _load_students(args)
    exact = args.format == "text"
    solutions = [solve(s, args.convention, exact=exact) for s in students]
    if args.format == "json":
        sys.stdout.write(report_json.dumps(solutions, args.lang) + "\n")
    else:
        sys.stdout.write(visible(report_text.render_all(solutions, args.lang), keep="\n"))
    return 0


# ---------------------------------------------------------------- verify
def _add_verify(sub) -> None:
    from .referee.texts import HELP

    p = sub.add_parser("verify", help=HELP["verify"])
    _add_table_args(p)
    p.add_argument("--format", choices=("text", "json"), default="text", help=HELP["format"])
    p.set_defaults(run=_run_verify)


def _run_verify(args) -> int:
    from .referee.worker import GLWorker

    # first the GL worker: its OpenGL start-up overlaps sympy's import and the table
    with GLWorker() as worker:
        from .referee import ContextError, verify_students
        from .referee import report

        students = _load_students(args)
        try:
            verifications = verify_students(students, worker=worker)
        except ContextError as exc:
            print(visible(report.no_context(exc, args.lang), keep="\n"), file=sys.stderr)
            return 3
    if args.format == "json":
        sys.stdout.write(report.dumps(students, verifications, args.lang) + "\n")
    else:
        sys.stdout.write(visible(report.render_all(students, verifications, args.lang),
                                 keep="\n"))
    return 0 if all(v.ok for v in verifications.values()) else 1


# ---------------------------------------------------------------- wheel
def _add_wheel(sub) -> None:
    from .wheel.texts import HELP

    p = sub.add_parser("wheel", help=HELP["wheel"])
    p.add_argument("-z", "--cabins", type=int, default=6, metavar="N", help=HELP["cabins"])
    p.add_argument("--projection", choices=("o", "p", "f"), default="p", help=HELP["projection"])
    p.add_argument("--roof", choices=("bspline", "kegel"), default="bspline", help=HELP["roof"])
    p.add_argument("--offscreen", metavar="PNG", help=HELP["offscreen"])
    p.add_argument("--size", default="800x600", metavar="BxH", help=HELP["size"])
    p.add_argument("--keys", default="", metavar="TOETSEN", help=HELP["keys"])
    p.add_argument("--time", type=float, default=0.0, metavar="S", help=HELP["time"])
    p.add_argument("--fps", action="store_true", help=HELP["fps"])
    p.add_argument("--keys-help", action="store_true", help=HELP["keys_help"])
    p.add_argument("--verbose", action="store_true", help=HELP["verbose"])
    p.add_argument("--lang", choices=("nl", "en"), default="nl", help=i18n.HELP["lang"])
    p.set_defaults(run=_run_wheel)


def _run_wheel(args) -> int:
    from .wheel.run import main as run_wheel

    return run_wheel(args)


# ---------------------------------------------------------------- sheets, sheet
def _add_sheet_args(p: argparse.ArgumentParser, out_default: str) -> None:
    from .sheets.words import HELP

    _add_table_args(p)
    p.add_argument("--convention", choices=i18n.CONVENTION_NAMES, default="opengl",
                   help=i18n.HELP["convention"])
    p.add_argument("--out", default=out_default, metavar="DIR", help=HELP["out"])
    p.add_argument("--jobs", type=_jobs, default=None, metavar="N", help=HELP["jobs"])
    p.add_argument("--keep-tex", metavar="DIR", help=HELP["keep_tex"])


def _add_sheets(sub) -> None:
    from .sheets.words import HELP

    p = sub.add_parser("sheets", help=HELP["sheets"])
    _add_sheet_args(p, "out")
    p.add_argument("--no-key", action="store_true", help=HELP["no_key"])
    p.set_defaults(run=_run_sheets)


def _add_sheet(sub) -> None:
    from .sheets.words import HELP

    p = sub.add_parser("sheet", help=HELP["sheet"])
    _add_sheet_args(p, ".")
    p.set_defaults(run=_run_sheets, no_key=True)


@contextlib.contextmanager
def _without_cycle_collector():
    """For a run of seconds: the collector's passes over sympy's objects cost `sheets` 0.03 s
    and would free some 7000 objects (2.5 MB). Switched back on after, for a caller in the
    same process (the tests)."""
    from .interrupt import Interrupted

    collecting, interrupted = gc.isenabled(), False
    gc.disable()
    try:
        yield
    except Interrupted:  # the process ends now: a full collection would cost up to a second
        interrupted = True
        raise
    finally:
        if collecting and not interrupted:
            gc.enable()


def _run_sheets(args) -> int:
    from . import files, latex
    from .glcontext import ContextError
    from .interrupt import Interrupted, signals_raise
    from .sheets.pictures import PictureWorker

    if args.command == "sheet" and not args.student:
        print("viewcalc sheet: --student NAAM|NR is verplicht (required)", file=sys.stderr)
        return 2
    try:
        # first the GL worker: its OpenGL start-up overlaps sympy's import and the table
        with signals_raise(), _without_cycle_collector(), PictureWorker() as worker:
            from .sheets import build

            students = _load_students(args)
            files.out_dir(args.out)  # a file, a device or an unwritable place: refused first
            if args.keep_tex:
                files.out_dir(args.keep_tex)
            try:
                result = build.build(students, args.out, lang=args.lang,
                                     convention=args.convention, jobs=args.jobs,
                                     key=not args.no_key, keep_tex=args.keep_tex,
                                     progress=sys.stderr.isatty(), worker=worker)
            except (latex.LatexMissing, ContextError) as exc:
                print("viewcalc: " + visible(exc, keep="\n"), file=sys.stderr)
                return 3
    except Interrupted as stop:
        return _interrupted(stop)
    build.report(result, sys.stderr)
    return 0 if result.ok else 1


# ---------------------------------------------------------------- form, grade
def _add_form(sub) -> None:
    from .grading.texts import HELP

    p = sub.add_parser("form", help=HELP["form"])
    _add_table_args(p)
    p.add_argument("--from", dest="from_pdf", metavar="PDF", help=HELP["from"])
    p.add_argument("--format", choices=("yaml", "csv"), default="yaml", help=HELP["form_format"])
    p.add_argument("--out", metavar="PATH", help=HELP["form_out"])
    p.set_defaults(run=_run_form)


def _interrupted(stop) -> int:
    """A run stopped by a signal (:mod:`.interrupt`): say so; exit 128 + the signal."""
    print(f"viewcalc: onderbroken door {stop.name} (interrupted)", file=sys.stderr)
    return stop.exit_status


def _run_form(args) -> int:
    from .grading.commands import run_form
    from .interrupt import Interrupted, signals_raise

    try:
        with signals_raise():  # a scan's OCR workers end with the run
            return run_form(args, _load_students(args))
    except Interrupted as stop:
        return _interrupted(stop)


def _add_grade(sub) -> None:
    from .grading.texts import HELP

    p = sub.add_parser("grade", help=HELP["grade"])
    p.add_argument("submissions", nargs="*", metavar="SUBMISSION", help=HELP["submissions"])
    p.add_argument("--scan", action="append", default=[], metavar="STAPEL.pdf", help=HELP["scan"])
    _add_table_args(p, selection=False)
    p.add_argument("--out", metavar="DIR", help=HELP["grade_out"])
    p.add_argument("--format", choices=("text", "json"), default="text", help=HELP["grade_format"])
    p.add_argument("--weights", metavar="PATH", help=HELP["weights"])
    # a relative tolerance of 1 passes any value of the right sign, an absolute one of 1
    # every NC (the cube is [-1, 1]); 100 pixels is a fifth of the course's viewports
    p.add_argument("--rel-tol", type=_tolerance(1), default=1e-3, metavar="R",
                   help=HELP["rel_tol"])
    p.add_argument("--abs-tol", type=_tolerance(1), default=5e-4, metavar="A",
                   help=HELP["abs_tol"])
    p.add_argument("--pixel-tol", type=_tolerance(100), default=0.5, metavar="PX",
                   help=HELP["pixel_tol"])
    p.add_argument("--no-pdf", action="store_true", help=HELP["no_pdf"])
    p.add_argument("--copies-from", action="append", default=[], metavar="TABLE",
                   help=HELP["copies_from"])
    p.add_argument("--gradebook", metavar="EXPORT", help=HELP["gradebook"])
    p.add_argument("--column", metavar="NAAM", help=HELP["column"])
    p.add_argument("--gradebook-out", metavar="UPLOAD", help=HELP["gradebook_out"])
    p.set_defaults(run=_run_grade)


def _run_grade(args) -> int:
    from .reading.pdf_layer import read_ahead

    read_ahead(args.submissions)  # the first report's parse overlaps the grader's imports
    from .grading.commands import run_grade
    from .interrupt import Interrupted, signals_raise
    from .table import read_table

    try:
        with signals_raise():  # the scans' OCR workers and pdflatex end with the run
            return run_grade(args, read_table(args.table))
    except Interrupted as stop:
        return _interrupted(stop)


# ---------------------------------------------------------------- table new
def _add_table(sub) -> None:
    from .newtable.texts import HELP

    p = sub.add_parser("table", help=HELP["table"])
    actions = p.add_subparsers(dest="action", required=True)
    new = actions.add_parser("new", help=HELP["new"])
    who = new.add_mutually_exclusive_group(required=True)
    who.add_argument("--names", metavar="FILE", help=HELP["names"])
    who.add_argument("--count", type=int, metavar="N", help=HELP["count"])
    new.add_argument("--seed", type=int, metavar="S", help=HELP["seed"])
    new.add_argument("--out", required=True, metavar="FILE", help=HELP["out"])
    new.add_argument("--avoid", action="append", default=[], metavar="TABLE", help=HELP["avoid"])
    new.add_argument("--planes", default="1:1:1", metavar="XY:XZ:YZ", help=HELP["planes"])
    new.add_argument("--outside", type=float, default=0.0, metavar="F", help=HELP["outside"])
    new.add_argument("--allow-ties", action="store_true", help=HELP["allow_ties"])
    new.add_argument("--lang", choices=("nl", "en"), default="nl", help=i18n.HELP["lang"])
    new.set_defaults(run=_run_table_new)


def _run_table_new(args) -> int:
    from .newtable.command import run_new

    return run_new(args)


#: Each subcommand's name and what declares it, in the order ``viewcalc --help`` lists them.
_COMMANDS = {"solve": _add_solve, "verify": _add_verify, "wheel": _add_wheel,
             "sheets": _add_sheets, "sheet": _add_sheet, "form": _add_form, "grade": _add_grade,
             "table": _add_table}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line; with ``command``, only that subcommand (what a run of it parses:
    the other commands' help texts cost a report's grading 40 ms of imports)."""
    parser = argparse.ArgumentParser(prog="viewcalc", description=i18n.HELP["prog"])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, add in _COMMANDS.items():
        if command in (None, name):
            add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = build_parser(argv[0] if argv and argv[0] in _COMMANDS else None).parse_args(argv)
    try:
        return args.run(args)
    except BrokenPipeError:  # `viewcalc solve | head`
        return 0
    except Exception as exc:
        # imported here, not at the top: a command starts its worker before its own modules
        # load (`sheets` its OpenGL worker, `grade` a report's parse)
        from .files import OutputError
        from .table import TableError

        if not isinstance(exc, (TableError, OutputError)):
            raise
        print(f"viewcalc: {visible(exc)}", file=sys.stderr)
        return 2


def run() -> None:
    """The ``viewcalc`` process: :func:`main` with the process's own settings around it."""
    # numpy's OpenBLAS starts a thread per core at import that spins for work: 0.1 CPU-s a
    # process taken from pdflatex, and viewcalc's matrices are 4×4 (before numpy's import)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    code = main()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except BrokenPipeError:  # `viewcalc solve | head`
        pass
    # out without the interpreter's teardown: freeing sympy's module graph takes 0.1 s,
    # and every file and child process is closed by now (the commands' with-blocks)
    os._exit(code)


if __name__ == "__main__":
    run()
