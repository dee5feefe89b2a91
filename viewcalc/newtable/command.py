"""``viewcalc table new``: options in, a checked and verified class table out, a summary printed.

A row that OpenGL disagrees with is avoided and the table drawn again from the same seed (at
most :data:`VERIFY_ROUNDS` tables). Exit codes (as :mod:`viewcalc.cli`): 0 written; 1 OpenGL
still disagrees (nothing written); 2 bad options or input files; 3 no OpenGL context.
"""
from __future__ import annotations

import csv
import io
import random
import sys
from pathlib import Path

from ..table import COLUMNS, Table, bundled_table_path, parse_table, read_table
from . import rules
from .generate import Entrant, GenerationError, generate
from .names import NamesError, read_names
from .texts import word

MAX_COUNT = 10000
#: Tables drawn at most: a row OpenGL disagrees with (never seen) is avoided in the next one.
VERIFY_ROUNDS = 3


class OptionError(ValueError):
    pass


def parse_shares(text: str) -> dict:
    """``'6:9:9'`` → ``{'xy': 6, 'xz': 9, 'yz': 9}`` (weights ≥ 0, not all 0)."""
    parts = text.split(":")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        values = []
    if len(values) != 3 or min(values) < 0 or sum(values) <= 0:
        raise OptionError(f"--planes '{text}': verwacht drie gewichten xy:xz:yz, bv. 1:1:1 "
                          "(expected three weights xy:xz:yz, e.g. 1:1:1)")
    return dict(zip(rules.PLANES, values))


def table_csv(made) -> str:
    """The table in ``students.csv``'s shape (plus ``student_id``, ``username`` when known)."""
    extra = [c for c in ("student_id", "username") if any(getattr(m.entrant, c) for m in made)]
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(list(COLUMNS) + extra)
    for m in made:
        r = m.row
        writer.writerow([m.nr, m.entrant.naam, r.b, r.h,
                         *(rules.number_text(x) for x in (*r.camera, *r.window, r.near, r.far)),
                         *(getattr(m.entrant, c) for c in extra)])
    return buf.getvalue()


def summary(made, seed: int, out: str, avoided: list, verifications: dict, lang: str) -> str:
    counts = {p: sum(m.row.plane == p for m in made) for p in rules.PLANES}
    outside = [sum(not m.evaluation.inside(p) for p in ("P1", "P2")) for m in made]
    kappas = [m.row.kappa for m in made]
    first = next(iter(verifications.values()))
    lines = [word("title", lang, n=len(made), seed=seed, out=out),
             word("planes", lang, counts=", ".join(f"{p} {k}" for p, k in counts.items())),
             word("points", lang, inside=2 * len(made) - sum(outside), outside=sum(outside),
                  rows="/".join(str(outside.count(k)) for k in (0, 1, 2))),
             word("kappa", lang, low=f"{min(kappas):.3g}", high=f"{max(kappas):.3g}"),
             word("verified", lang, gl=first.gl_name, n=len(made),
                  ok=sum(v.ok for v in verifications.values()),
                  dev=max(v.max_deviation for v in verifications.values())),
             word("avoided", lang, tables=", ".join(avoided))]
    return "\n".join(lines) + "\n"


def _entrants(args) -> list[Entrant]:
    if args.names:
        return read_names(args.names)
    if not 1 <= args.count <= MAX_COUNT:
        raise OptionError(f"--count {args.count}: kies 1 … {MAX_COUNT} (choose 1 … {MAX_COUNT})")
    width = max(3, len(str(args.count)))
    return [Entrant(f"Student{i:0{width}d}") for i in range(1, args.count + 1)]


def _check_out(args) -> None:
    target = Path(args.out).resolve()
    inputs = [p for p in [args.names, *args.avoid] if p]
    if any(Path(p).resolve() == target for p in inputs):
        raise OptionError(f"--out {args.out}: dat is een invoerbestand; kies een ander "
                          "(that is an input file; choose another)")
    if not 0 <= args.outside <= 1:
        raise OptionError(f"--outside {args.outside:g}: kies 0 … 1 (choose 0 … 1)")


def run_new(args) -> int:
    from ..files import write_atomic
    from ..referee import ContextError, verify_students
    from ..referee.report import no_context

    try:
        _check_out(args)
        shares = parse_shares(args.planes)
        entrants = _entrants(args)
    except (OptionError, NamesError) as exc:
        print(f"viewcalc: {exc}", file=sys.stderr)
        return 2
    avoid_tables: list[Table] = [read_table(bundled_table_path())]
    avoid_tables += [read_table(p) for p in args.avoid]
    avoid = tuple(rules.row_of_student(s) for t in avoid_tables for s in t.students)
    seed = args.seed if args.seed is not None else random.SystemRandom().randrange(2**31)
    rejected: tuple = ()
    for _ in range(VERIFY_ROUNDS):
        try:
            made = generate(entrants, seed, shares, args.outside, args.allow_ties,
                            avoid + rejected)
        except GenerationError as exc:
            print(f"viewcalc: {exc}", file=sys.stderr)
            return 2
        text = table_csv(made)
        students = parse_table(text, args.out).students  # as every command will read them
        try:
            verifications = verify_students(students, isolated=None)
        except ContextError as exc:
            print(no_context(exc, args.lang), file=sys.stderr)
            return 3
        bad = [m for m in made if not verifications[m.nr].ok]
        if not bad:
            break
        rejected += tuple(m.row for m in bad)  # drawn again, from the same seed
    else:
        print(f"viewcalc: {word('disagree', args.lang, rows=', '.join(str(m.nr) for m in bad))}",
              file=sys.stderr)
        return 1
    write_atomic(Path(args.out), text.encode("utf-8"))
    sys.stdout.write(summary(made, seed, args.out, [t.source for t in avoid_tables],
                             verifications, args.lang))
    return 0
