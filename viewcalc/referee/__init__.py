"""Real OpenGL as the referee (issue 3): every number of the ``opengl`` convention checked
against Mesa's OSMesa (llvmpipe), and the ``cursus``/``kijkrichting`` readings against it.

- :mod:`.probe`: the plain numbers that go to GL and come back;
- :mod:`.glrun`: the only module that touches GL (one context for a whole table);
- :mod:`.worker`: the same in a process of its own (``python -m viewcalc.referee.worker``);
- :mod:`.compare`, :mod:`.relations`, :mod:`.judge`: pure comparisons → :class:`Verification`;
- :mod:`.report`: text (nl/en) and JSON.

Use :func:`verify_students`; ``sol.verification = result[student.nr]`` attaches a result
to a solution for the answer sheets (``Verification.stamp(lang)``).
"""
from __future__ import annotations

import os
import sys

from ..glcontext import ContextError
from .verdict import CheckResult, Departure, Difference, Verification

__all__ = ["verify_students", "probes_of", "verdicts", "Verification", "CheckResult",
           "Departure", "Difference", "ContextError"]


def probes_of(students) -> list:
    """What GL must compute for ``students``: plain :class:`~.probe.Probe` s (JSON-able).

    With :func:`verdicts`, a process that runs GL anyway (the answer sheets'
    picture worker) can carry the referee's work: it runs
    :func:`.glrun.run_probes` on these and sends back the :class:`~.probe.Readings`.
    """
    from .probe import probe_of

    return [probe_of(s) for s in students]


def verdicts(students, readings, solutions=None) -> dict:
    """``{nr: Verification}``: GL's ``readings`` of :func:`probes_of` judged against the engine
    (``solutions``: :func:`.judge.solutions_of` per student, when the caller has them)."""
    from .judge import judge, solutions_of

    if solutions is None:
        solutions = [solutions_of(s) for s in students]
    return {s.nr: judge(sol, r, readings.renderer, readings.version)
            for s, sol, r in zip(students, solutions, readings.readings)}


def verify_students(students, *, isolated: bool | None = True) -> dict:
    """``{nr: Verification}`` for ``students`` (:class:`~viewcalc.table.Student` s), all on
    one OpenGL context.

    ``isolated=True`` (default) runs the GL work in a fresh process, so the
    caller may use any other PyOpenGL platform (GLUT), and solves the students
    here meanwhile; ``False`` runs it here (this process's PyOpenGL becomes
    OSMesa); ``None`` runs it in a process of its own when this one has already
    imported OpenGL or has a second core for the engine (a table of 1000: 8 s
    instead of 12 on two cores), else here.  Raises
    :class:`~viewcalc.glcontext.ContextError` when no context can be made.
    """
    from .judge import solutions_of

    students = list(students)
    if isolated is None:
        isolated = "OpenGL" in sys.modules or len(os.sched_getaffinity(0)) > 1
    probes = probes_of(students)
    if isolated:
        from concurrent.futures import ThreadPoolExecutor

        from .worker import run_isolated

        with ThreadPoolExecutor(1) as pool:  # the thread only waits for the GL process
            gl = pool.submit(run_isolated, probes)
            solutions = [solutions_of(s) for s in students]
            readings = gl.result()
    else:
        from .glrun import run_probes

        readings = run_probes(probes)
        solutions = None
    return verdicts(students, readings, solutions)
