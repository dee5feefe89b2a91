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

import sys

__all__ = ["verify_students", "probes_of", "verdicts", "Verification", "CheckResult",
           "Departure", "Difference", "ContextError"]


def __getattr__(name: str):
    """The types load on first use, not with the package: the command line imports
    :mod:`.texts` for its help (``verify``'s parser, and the whole one for ``--help``)."""
    if name == "ContextError":
        from ..glcontext import ContextError
        return ContextError
    if name in ("CheckResult", "Departure", "Difference", "Verification"):
        from . import verdict
        return getattr(verdict, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def probes_of(students) -> list:
    """What GL must compute for ``students``: plain :class:`~.probe.Probe` s (JSON-able).

    With :func:`verdicts`, a process that runs GL anyway (the answer sheets'
    picture worker) can carry the referee's work: it runs
    :func:`.glrun.run_probes` on these and sends back the :class:`~.probe.Readings`.
    """
    from .probe import probe_of

    return [probe_of(s) for s in students]


def verdicts(students, readings) -> dict:
    """``{nr: Verification}``: GL's ``readings`` of :func:`probes_of` judged against the engine."""
    from .judge import judge, solutions_of

    return {s.nr: judge(solutions_of(s), r, readings.renderer, readings.version)
            for s, r in zip(students, readings.readings)}


def verify_students(students, *, isolated: bool | None = True, worker=None) -> dict:
    """``{nr: Verification}`` for ``students`` (:class:`~viewcalc.table.Student` s), all on
    one OpenGL context.

    ``isolated=True`` (default) runs the GL work in a fresh process (a
    :class:`~.worker.GLWorker`, or ``worker``, one the caller started earlier), so the
    caller may use any other PyOpenGL platform (GLUT), and judges each student here
    while GL draws the next; ``False`` runs it here (this process's PyOpenGL becomes
    OSMesa); ``None`` runs it here unless this process has already imported OpenGL.
    Raises :class:`~viewcalc.glcontext.ContextError` when no context can be made.
    """
    students = list(students)
    if isolated is None:
        isolated = "OpenGL" in sys.modules
    probes = probes_of(students)
    if not (isolated or worker):
        from .glrun import run_probes

        return verdicts(students, run_probes(probes))
    from .judge import judge, solutions_of
    from .worker import GLWorker

    with worker or GLWorker() as gl:
        renderer, version, readings = gl.run(probes)
        out = {}
        for s in students:
            solutions = solutions_of(s)  # while GL draws this student and the next
            out[s.nr] = judge(solutions, next(readings), renderer, version)
        return out
