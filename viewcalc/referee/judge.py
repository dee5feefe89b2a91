"""One student's :class:`~viewcalc.referee.verdict.Verification` from the engine's three
solutions and GL's reading: pure (no GL here; the reading is plain numbers)."""
from __future__ import annotations

from ..solution import solve
from .compare import opengl_checks, tolerance_of
from .relations import departure, relation_checks
from .verdict import CheckResult, Verification

OTHER_CONVENTIONS = ("cursus", "kijkrichting")


def solutions_of(student) -> dict:
    """The engine's float solutions in all three conventions."""
    return {c: solve(student, c, exact=False) for c in ("opengl",) + OTHER_CONVENTIONS}


def judge(solutions: dict, reading, renderer: str, version: str) -> Verification:
    """Every check for one student.  ``solutions``: convention → float
    :class:`~viewcalc.solution.Solution`; ``reading``: GL's numbers for the same student
    (:class:`~viewcalc.referee.probe.Reading`)."""
    sol = solutions["opengl"]
    if reading.error:
        checks = [CheckResult("opengl", 0.0, False, tolerance_of(sol.student),
                              {"error": reading.error})]
        checks += relation_checks(solutions, None)
    else:
        checks = opengl_checks(sol, reading) + relation_checks(solutions, reading)
    departures = tuple(departure(solutions[c], sol) for c in OTHER_CONVENTIONS)
    return Verification(nr=sol.student.nr, naam=sol.student.naam, renderer=renderer,
                        version=version, checks=tuple(checks), departures=departures)
