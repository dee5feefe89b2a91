"""The command line: wires arguments to the modules that do the work, step by step.

Every subcommand has an ``_add_<name>`` that declares its arguments and a
``_run_<name>`` that reads the input, calls the pure modules and writes the
output.  Exit codes: 0 fine, 1 a disagreement or failed item, 2 bad input,
3 a missing component (no OpenGL context, no LaTeX).
"""
from __future__ import annotations

import argparse
import sys

from . import i18n
from .table import TableError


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
    from .conventions import CONVENTIONS

    p = sub.add_parser("solve", help=i18n.HELP["solve"])
    _add_table_args(p)
    p.add_argument("--convention", choices=sorted(CONVENTIONS), default="opengl",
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
        sys.stdout.write(report_text.render_all(solutions, args.lang))
    return 0


_COMMANDS = [_add_solve]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="viewcalc", description=i18n.HELP["prog"])
    sub = parser.add_subparsers(dest="command", required=True)
    for add in _COMMANDS:
        add(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except TableError as exc:
        print(f"viewcalc: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `viewcalc solve | head`
        return 0


if __name__ == "__main__":
    sys.exit(main())
