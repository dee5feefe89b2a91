"""Grading one submission against the student's own parameters: :func:`grade` → :class:`Grade`.

1. The engine solves the student's exercise in every convention (``opengl``,
   ``cursus``, ``kijkrichting``; CONVENTIONS.md).  The convention that explains
   most given items is the submission's; ties go in that order.  (``cursus`` is
   left out for a camera with a negative coordinate, where the syllabus's
   special case breaks down: note ``cursus_quadrant``.)
2. Item by item, in the pipeline's order (:data:`.items.ITEMS`):
   ``missing`` when not given (or unreadable); ``correct`` when it matches the
   chosen convention within tolerance, or another convention (then the mix is
   flagged); ``follow_through`` when it matches a value computed from the
   student's own earlier work (:mod:`.followthrough`); otherwise ``wrong``,
   with the named mistake it shows (:mod:`.diagnose`) and the wrong entries.
3. The score is the weights of the items times the share each earns (:mod:`.score`).

Pure: a :class:`~viewcalc.grading.submission.Submission` and a
:class:`~viewcalc.table.Student` in, a :class:`Grade` out.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..conventions import theta_of
from ..solution import solve
from . import diagnose, followthrough
from . import items as it
from .compare import (DEFAULT_TOLERANCE, Tolerance, is_trivial, matches, shaped_expected,
                      wrong_cells)
from .score import Weights, credit

CONVENTION_ORDER = ("opengl", "cursus", "kijkrichting")


@dataclass(frozen=True)
class Diagnosis:
    """A named mistake or remark (``code``, see :data:`.diagnose.ALL`) on some items."""

    code: str
    items: tuple
    params: dict = field(default_factory=dict)


@dataclass(frozen=True)
class ItemResult:
    """One item's verdict.  ``expected`` is the chosen convention's value (4×4, 4-vector, choice).

    ``convention``: the convention a correct value matched; ``basis``/``computed``:
    what a follow-through value was computed from, and its value; ``wrong_cells``:
    mask of the given entries outside tolerance; ``mistakes``: named mistake codes,
    ``params`` their details (the typo's cell, the unit mix-up).
    """

    item: str
    verdict: str
    expected: object
    given: object
    weight: float
    credit: float
    convention: str | None = None
    basis: str | None = None
    computed: object = None
    wrong_cells: object = None
    mistakes: tuple = ()
    params: dict = field(default_factory=dict)
    error: str | None = None

    @property
    def points(self) -> float:
        return self.weight * self.credit


@dataclass(frozen=True)
class Grade:
    source: str
    student: object
    convention: str
    items: tuple
    diagnoses: tuple
    problems: tuple
    matched: dict
    score: float
    max: float
    duplicates: tuple = ()  # every source graded for this student, when more than one

    def item(self, name: str) -> ItemResult:
        return next(r for r in self.items if r.item == name)


def answers(student) -> dict:
    """Convention → the right value per item (float), with the WC points as ``"P1.WC"``,
    ``"P2.WC"``."""
    out = {}
    for conv in CONVENTION_ORDER:
        sol = solve(student, conv, exact=False)
        if any(n.code == "cursus_quadrant" for n in sol.notes):
            continue
        values = it.expected_values(sol)
        for name, p in sol.points.items():
            values[f"{name}.WC"] = np.asarray(p.wc, dtype=float)
        out[conv] = values
    return out


def choose_convention(given: dict, right: dict, tol: Tolerance) -> tuple[str, dict]:
    """The convention matching most given items (ties: :data:`CONVENTION_ORDER`), and the counts."""
    counts = {c: sum(matches(i, v, exp[i], tol) for i, v in given.items())
              for c, exp in right.items()}
    best = max(counts, key=lambda c: (counts[c], -CONVENTION_ORDER.index(c)))
    return best, counts


def grade(sub, student, tol: Tolerance = DEFAULT_TOLERANCE,
          weights: Weights | None = None, right: dict | None = None) -> Grade:
    """Grade ``sub`` (a Submission) for ``student`` (see the module text for the rules);
    ``right``: :func:`answers` of ``student`` when the caller has them already."""
    if weights is None:
        weights = Weights()
    if right is None:
        right = answers(student)
    given = sub.values
    chosen, counts = choose_convention(given, right, tol)
    ordered = {chosen: right[chosen]} | {c: v for c, v in right.items() if c != chosen}
    exp = right[chosen]
    own = followthrough.own_values(given, exp)
    theta = theta_of(tuple(float(c) for c in student.camera), student.plane).radians
    predicted = diagnose.predictions(student.plane, theta, ordered, own)
    errors = {p.field: p.message for p in sub.problems}

    results = []
    for item in it.ITEMS:
        result = _grade_item(item, given.get(item), exp[item], ordered, own,
                             predicted.get(item, []), tol)
        mistakes = result.pop("mistakes", ())
        results.append(ItemResult(item=item, expected=exp[item], given=given.get(item),
                                  weight=float(weights.items[item]),
                                  credit=credit(result["verdict"], mistakes, weights),
                                  mistakes=mistakes, error=errors.get(item), **result))
    diagnoses = _diagnoses(results, chosen, student, right)
    score = sum(r.points for r in results)
    return Grade(source=sub.source, student=student, convention=chosen, items=tuple(results),
                 diagnoses=tuple(diagnoses), problems=sub.problems, matched=counts,
                 score=score, max=weights.total)


def _grade_item(item, given, expected, ordered, own, predicted, tol) -> dict:
    if given is None:
        return {"verdict": "correct" if expected is None and item != "closest" else "missing"}
    # a choice matches another convention by chance: closest is judged in the chosen one only
    for conv, values in (ordered.items() if item != "closest" else [next(iter(ordered.items()))]):
        if matches(item, given, values[item], tol):
            return {"verdict": "correct", "convention": conv}
    ft = _follow_through(item, given, own, ordered, tol)
    if ft is not None:
        return {"verdict": "follow_through", "basis": ft[0], "computed": ft[1]}
    out = {"verdict": "wrong"}
    reference = shaped_expected(item, given, expected)
    if isinstance(reference, np.ndarray):
        out["wrong_cells"] = wrong_cells(item, given, reference, tol)
    found = diagnose.named_mistake(item, given, predicted, tol)
    if found is None and not isinstance(given, str):
        references = [v[item] for v in ordered.values()]
        references += [value for _, value in _candidates(item, own, ordered)]
        found = diagnose.value_mistake(item, given, references, tol)
    if found is not None:
        out["mistakes"] = (found[0],)
        out["params"] = found[1]
    return out


def _candidates(item, own, ordered):
    exp = next(iter(ordered.values()))
    return [] if item == "closest" else followthrough.candidates(item, own, exp)


def _follow_through(item, given, own, ordered, tol):
    """``(basis, value)`` of the student's own work that ``given`` follows from, else ``None``."""
    exp = next(iter(ordered.values()))
    if item == "closest":
        mine = followthrough.closest_from(own, tol.absolute)
        return ("NC_z*", mine) if mine is not None and given == mine != exp["closest"] else None
    if is_trivial(given):
        return None
    for basis, value in _candidates(item, own, ordered):
        if matches(item, given, value, tol):
            return basis, value
    return None


def _diagnoses(results, chosen, student, right) -> list[Diagnosis]:
    """Per named mistake the items that show it; then the remarks on the whole submission."""
    out: dict = {}
    for r in results:
        for code in r.mistakes:
            out.setdefault(code, []).append(r.item)
    found = [Diagnosis(code, tuple(items), _params(results, code)) for code, items in out.items()]
    mixed = [r.item for r in results if r.convention not in (None, chosen)]
    if mixed:
        found.append(Diagnosis("mixed_conventions", tuple(mixed),
                               {"chosen": chosen,
                                "others": sorted({r.convention for r in results
                                                  if r.convention not in (None, chosen)})}))
    if student.plane == "yz" and "cursus" in right:
        # the syllabus's M_p (−near) after gluLookAt's R: NC outside the cube, right or carried on
        literal = [r.item for r in results if it.stage(r.item) == "NC"
                   and (r.convention == "cursus"
                        or (chosen == "cursus" and r.verdict == "follow_through"))
                   and diagnose.cube_outside(r.given)]
        if literal:
            found.append(Diagnosis("yz_literal_near", tuple(literal), {}))
    return found


def _params(results, code) -> dict:
    for r in results:
        if code in r.mistakes:
            return dict(r.params)
    return {}
