"""Drawing a class table: rows by the rules of :mod:`.rules`, unique, reproducible from a seed.

:func:`generate` gives every entrant a plane (the shares asked for, largest remainder, in an
order shuffled by the seed) and a number of points outside the view volume (0, 1 or 2: exactly
the asked share of all points, spread by the seed), then draws rows from the assignment's ranges
until one fits: all rules, that number, and no row or answers equal to an earlier row or to a
row of the tables to avoid. One :class:`random.Random` drives it all: the same seed and options give
the same table.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

from . import rules
from .rules import PLANES, Row

#: Draws per row before giving up (a good row is found in a few draws with the default ranges).
MAX_DRAWS = 20000


class GenerationError(ValueError):
    """The options ask for rows that cannot be made."""


@dataclass(frozen=True)
class Entrant:
    """A student of the new class: the name (and Toledo's username and student ID, if known)."""

    naam: str
    student_id: str = ""
    username: str = ""


@dataclass(frozen=True)
class Made:
    """A generated row for an entrant, with its float evaluation."""

    nr: int
    entrant: Entrant
    row: Row
    evaluation: rules.Evaluation


def plane_counts(n: int, shares: dict) -> dict:
    """``n`` split by ``shares`` (plane → weight), largest remainder first (ties: xy, xz, yz)."""
    total = sum(shares.values())
    exact = {p: n * shares[p] / total for p in PLANES}
    counts = {p: int(exact[p]) for p in PLANES}
    for p in sorted(PLANES, key=lambda p: (counts[p] - exact[p], PLANES.index(p)))[
            :n - sum(counts.values())]:
        counts[p] += 1
    return counts


def draw_row(rng: random.Random, plane: str) -> Row:
    """One row from the assignment's ranges (:mod:`.rules`)."""
    camera = [float(rng.choice(rules.CAMERA_GRID)) for _ in range(3)]
    camera[rules.ZERO_AXIS[plane]] = 0.0
    window = (rng.choice(rules.XWMIN), rng.choice(rules.XWMAX),
              rng.choice(rules.YWMIN), rng.choice(rules.YWMAX))
    return Row(b=rng.choice(rules.VIEWPORT_SIZES), h=rng.choice(rules.VIEWPORT_SIZES),
               camera=tuple(camera), window=window, near=rng.choice(rules.NEAR),
               far=rng.choice(rules.FAR), plane=plane)


def generate(entrants: list[Entrant], seed: int, shares: dict, outside: float,
             allow_ties: bool = False, avoid: tuple = ()) -> list[Made]:
    """A row per entrant (nr 1, 2, … in their order); see the module text.

    ``shares``: plane → weight; ``outside``: the share of points (P1 and P2 of every row) that
    lie outside the view volume; ``avoid``: :class:`Row` s that no new row may equal, in its
    numbers or its answers. Raises :class:`GenerationError` when no fitting row is found.
    """
    rng = random.Random(seed)
    n = len(entrants)
    planes = [p for p, k in plane_counts(n, shares).items() for _ in range(k)]
    rng.shuffle(planes)
    n_out = round(outside * 2 * n)
    flags = [True] * (2 * n - n_out) + [False] * n_out
    rng.shuffle(flags)
    seen_rows = {r.key() for r in avoid}
    seen_answers = {rules.evaluate(r).answers_key() for r in avoid}
    made = []
    for i, entrant in enumerate(entrants):
        wanted = (not flags[2 * i]) + (not flags[2 * i + 1])  # points outside in this row
        row, evaluation = _find(rng, planes[i], wanted, allow_ties, seen_rows, seen_answers)
        seen_rows.add(row.key())
        seen_answers.add(evaluation.answers_key())
        made.append(Made(i + 1, entrant, row, evaluation))
    return made


def _find(rng, plane, wanted, allow_ties, seen_rows, seen_answers):
    for _ in range(MAX_DRAWS):
        row = draw_row(rng, plane)
        if row.key() in seen_rows:
            continue
        evaluation = rules.evaluate(row)
        if sum(not evaluation.inside(p) for p in ("P1", "P2")) != wanted:
            continue
        if rules.problems(row, evaluation, allow_ties):
            continue
        if evaluation.answers_key() in seen_answers:
            continue
        return row, evaluation
    raise GenerationError(
        f"geen geldige rij gevonden na {MAX_DRAWS} pogingen voor het {plane}-vlak met {wanted} "
        f"punt(en) buiten het zichtvolume (no valid row found after {MAX_DRAWS} draws)")
