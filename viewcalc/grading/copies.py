"""Copied numbers (issue 10, item 4): a submission whose numbers belong to another row.

Every given item (not ``closest``, a choice that matches half the class by chance, and not a
trivial value such as an identity matrix) is compared, within the grading tolerance, with every
row's answer in all three conventions (:func:`.grade.answers`): the rows of the class table and
of the other years' tables the teacher names (``grade --copies-from TABLE``). For a row ``r``
other than the student's own:

- ``fit(r)``: the items whose value is ``r``'s answer;
- ``evidence(r)``: the items whose value is ``r``'s answer and **not** the student's own answer
  in any convention. Rows that share numbers with the own row (the same camera, near/far or
  viewport) fit those items too, but they are no evidence: a student cannot get them from
  anywhere but that other row (or a coincidence a wrong value rarely has, five times over).

The submission is flagged (diagnosis ``copied``) when some row has ``evidence(r) ≥``
:data:`MIN_EVIDENCE`; the row with the most evidence is named (then the most fitting items,
then the class table before other tables, then the lower nr), with ``fit(r)`` out of the items
compared, and how many items fit the own row. A row with the very same numbers as the own one
(another year's table that reused it) is left out: it is the same exercise. The flag costs
nothing: the score is the one computed with the own row.

Pure: per (item, shape) the answers of every row are stacked once (NaN where a convention or a
value is missing), and per set of items given (most reports give the same) laid side by side
with their tolerances, so a submission costs a few vectorised operations.
"""
from __future__ import annotations

import numpy as np

from . import items as it
from .compare import DEFAULT_TOLERANCE, Tolerance, allowed, is_trivial
from .grade import CONVENTION_ORDER, Diagnosis, answers

#: Items that fit another row and not one's own, from which a submission is flagged.
MIN_EVIDENCE = 5


def _numbers(student) -> tuple:
    return (student.b, student.h, *student.camera, student.xwmin, student.xwmax, student.ywmin,
            student.ywmax, student.near, student.far, *student.p1, *student.p2)


class CopyCheck:
    """The class table's rows and the other tables' rows, their answers cached per row.

    ``rows``: ``(student, table)`` pairs, ``table`` the other year's table's name or ``""`` for
    the class table. :meth:`check` gives a ``copied`` :class:`~.grade.Diagnosis` or ``None``.
    """

    def __init__(self, rows, tol: Tolerance = DEFAULT_TOLERANCE):
        self.rows = list(rows)
        self.tol = tol
        self._index = {(st.nr, table): i for i, (st, table) in enumerate(self.rows)}
        self._numbers = [_numbers(st) for st, _ in self.rows]
        self._answers: list = [None] * len(self.rows)
        self._stacks: dict = {}
        self._layouts: dict = {}

    def _answers_of(self, i: int) -> dict:
        if self._answers[i] is None:
            self._answers[i] = answers(self.rows[i][0])
        return self._answers[i]

    def answers_of(self, student) -> dict:
        """:func:`.grade.answers` of a class-table student, computed once (grading reuses it)."""
        return self._answers_of(self._index[(student.nr, "")])

    def _stack(self, item: str, shape: tuple) -> np.ndarray:
        """Every row's answer to ``item`` in ``shape``: (rows, conventions, *shape), NaN where
        there is none."""
        key = (item, shape)
        if key not in self._stacks:
            out = np.full((len(self.rows), len(CONVENTION_ORDER), *shape), np.nan)
            for i in range(len(self.rows)):
                for c, conv in enumerate(CONVENTION_ORDER):
                    full = self._answers_of(i).get(conv, {}).get(item)
                    part = it.reduce_to(item, full, shape)
                    if part is not None and part.shape == shape:
                        out[i, c] = part
            self._stacks[key] = out
        return self._stacks[key]

    def _layout(self, key: tuple) -> tuple:
        """For the items and shapes ``key`` of a submission: every row's answers side by side
        (rows, conventions, entries), their allowed deviations, which (row, convention, item)
        have an answer, and where each item's entries start."""
        if key not in self._layouts:
            stacks = [self._stack(item, shape) for item, shape in key]
            flat = [st.reshape(len(self.rows), len(CONVENTION_ORDER), -1) for st in stacks]
            tol = [allowed(item, st, self.tol).reshape(f.shape)
                   for (item, _), st, f in zip(key, stacks, flat)]
            valid = np.stack([~np.isnan(f).any(axis=2) for f in flat], axis=2)
            starts = np.cumsum([0] + [f.shape[2] for f in flat[:-1]])
            self._layouts[key] = (np.concatenate(flat, axis=2), np.concatenate(tol, axis=2),
                                  valid, starts)
        return self._layouts[key]

    def _fits(self, compared: list, given: dict) -> np.ndarray:
        """items × rows: does the given value equal the row's answer in some convention?"""
        values, tol, valid, starts = self._layout(tuple((i, given[i].shape) for i in compared))
        flat = np.concatenate([given[i].ravel() for i in compared])
        bad = np.logical_or.reduceat(np.abs(flat - values) > tol, starts, axis=2)
        return (valid & ~bad).any(axis=1).T

    def check(self, given: dict, student) -> Diagnosis | None:
        """The ``copied`` diagnosis of a submission's ``given`` values for ``student``, or None."""
        own = self._index.get((student.nr, ""))
        if own is None:
            return None
        compared = [item for item in it.ITEMS if item != "closest"
                    and isinstance(given.get(item), np.ndarray) and not is_trivial(given[item])]
        if not compared:
            return None
        fits = self._fits(compared, given)
        evidence = (fits & ~fits[:, own:own + 1]).sum(axis=0)
        total = fits.sum(axis=0)
        candidates = [i for i in range(len(self.rows))
                      if i != own and self._numbers[i] != self._numbers[own]]
        if not candidates:
            return None
        best = max(candidates, key=lambda i: (evidence[i], total[i], self.rows[i][1] == "",
                                              -self.rows[i][0].nr))
        if evidence[best] < MIN_EVIDENCE:
            return None
        other, table = self.rows[best]
        items = tuple(item for item, row in zip(compared, fits) if row[best] and not row[own])
        return Diagnosis("copied", items, {"nr": other.nr, "naam": other.naam, "table": table,
                                           "fit": int(total[best]), "given": len(compared),
                                           "own": int(total[own])})
