"""The OpenGL work in a process of its own: ``python -m viewcalc.referee.worker``.

PyOpenGL fixes its platform at the first import, so OSMesa cannot share a
process with a GLUT window (or anything else that imported OpenGL).
:func:`run_isolated` starts this module as a fresh interpreter, sends it the
probes as JSON on stdin and reads the readings back from stdout.  Exit status
of the worker: 0 done, 3 no OpenGL context (message on stderr).
"""
from __future__ import annotations

import json
import subprocess
import sys

from ..glcontext import ContextError, worker_env
from .probe import Probe, Readings

NO_CONTEXT = 3


def run_isolated(probes: list) -> Readings:
    """:func:`~viewcalc.referee.glrun.run_probes` in a fresh ``python`` process.

    Raises :class:`~viewcalc.glcontext.ContextError` when the worker cannot
    make a context, ``RuntimeError`` when it fails otherwise.
    """
    request = json.dumps([p.to_dict() for p in probes])
    done = subprocess.run([sys.executable, "-m", "viewcalc.referee.worker"], input=request,
                          capture_output=True, text=True, env=worker_env())
    if done.returncode == NO_CONTEXT:
        raise ContextError(done.stderr.strip())
    if done.returncode != 0:
        raise RuntimeError(f"OpenGL worker failed (exit {done.returncode}): {done.stderr.strip()}")
    return Readings.from_dict(json.loads(done.stdout))


def main() -> int:
    from .glrun import run_probes

    probes = [Probe.from_dict(d) for d in json.load(sys.stdin)]
    try:
        readings = run_probes(probes)
    except ContextError as exc:
        print(exc, file=sys.stderr)
        return NO_CONTEXT
    json.dump(readings.to_dict(), sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
