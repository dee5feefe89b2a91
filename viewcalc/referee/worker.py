"""The OpenGL work in a process of its own: ``python -m viewcalc.referee.worker``.

PyOpenGL fixes its platform at the first import, so OSMesa cannot share a
process with a GLUT window (or anything else that imported OpenGL).
:class:`GLWorker` starts this module as a fresh interpreter at once, so that
its OpenGL start-up overlaps the caller's (sympy, the table); :meth:`GLWorker.run`
sends it the probes as JSON on stdin, and the worker answers on stdout, one line
per reading as soon as GL has made it, so that the caller judges one student
while GL draws the next: the two halves of the work on the two cores.  Exit
status of the worker: 0 done, 3 no OpenGL context (message on stderr).
"""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading

from ..glcontext import FAST_GL, ContextError, end_worker, worker_env
from .probe import Probe, Reading, Readings

NO_CONTEXT = 3


class GLWorker:
    """``python -m viewcalc.referee.worker``, started at once; :meth:`run` gives it the probes.

    Raises (from :meth:`run` or its readings) :class:`~viewcalc.glcontext.ContextError`
    when the worker cannot make a context, ``RuntimeError`` when it fails otherwise.
    """

    def __init__(self):
        self._stderr = tempfile.TemporaryFile(mode="w+")
        self._proc = subprocess.Popen([sys.executable, "-m", "viewcalc.referee.worker"],
                                      stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                      stderr=self._stderr, text=True,
                                      env=dict(worker_env(), **FAST_GL))
        self._feed = None

    def run(self, probes: list):
        """``(renderer, version, readings)``: GL's ``GL_RENDERER`` and ``GL_VERSION``, and an
        iterator of one :class:`~.probe.Reading` per probe, in order, each as GL makes it."""
        request = json.dumps([p.to_dict() for p in probes])
        # a thread writes: the request can be larger than the pipe while the worker starts
        self._feed = threading.Thread(target=self._send, args=(request,), daemon=True)
        self._feed.start()
        head = json.loads(self._line())
        return head["renderer"], head["version"], (Reading.from_dict(json.loads(self._line()))
                                                   for _ in probes)

    def _send(self, request: str) -> None:
        try:
            self._proc.stdin.write(request)
            self._proc.stdin.close()
        except (BrokenPipeError, ValueError):  # the worker died first (or was closed): _line
            pass

    def _line(self) -> str:
        line = self._proc.stdout.readline()
        if line:
            return line
        self._proc.wait()
        self._stderr.seek(0)
        message = self._stderr.read().strip()
        if self._proc.returncode == NO_CONTEXT:
            raise ContextError(message)
        raise RuntimeError(f"OpenGL worker failed (exit {self._proc.returncode}): {message}")

    def close(self) -> None:
        """Stop the worker (if still running) and release its pipes."""
        end_worker(self._proc, self._feed, (self._proc.stdin, self._proc.stdout, self._stderr))

    def __enter__(self) -> "GLWorker":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def run_isolated(probes: list) -> Readings:
    """:func:`~viewcalc.referee.glrun.run_probes` in a fresh ``python`` process (a
    :class:`GLWorker`), all readings at once."""
    with GLWorker() as worker:
        renderer, version, readings = worker.run(probes)
        return Readings(renderer, version, list(readings))


def main() -> int:
    from .glrun import GLRunner

    probes = [Probe.from_dict(d) for d in json.load(sys.stdin)]
    try:
        runner = GLRunner()
    except ContextError as exc:
        print(exc, file=sys.stderr)
        return NO_CONTEXT
    try:
        print(json.dumps({"renderer": runner.renderer, "version": runner.version}), flush=True)
        for probe in probes:
            print(json.dumps(runner.reading(probe).to_dict()), flush=True)
    finally:
        runner.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
