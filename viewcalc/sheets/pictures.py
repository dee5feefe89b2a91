"""Runs :mod:`viewcalc.sheets.gl_pictures` for a whole class in one background process.

:class:`PictureWorker` starts the process at once and returns, so that its imports
overlap the caller's; :meth:`send` hands it the work; :meth:`readings`
blocks until the referee's GL readings have come back (the worker sends them
first); :meth:`wait` blocks until one student's PNG files are written, so that
LaTeX starts on a sheet while the pictures of the next students are still being drawn.
"""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import threading

from ..glcontext import FAST_GL, ContextError, end_worker, worker_env
from ..referee.probe import Readings

NO_CONTEXT = 3


class PictureError(RuntimeError):
    """The GL worker stopped before it drew a student's pictures."""


class PictureWorker:
    """``python -m viewcalc.sheets.gl_pictures``, started at once: its OpenGL start-up
    overlaps the caller's (sympy, the table); :meth:`send` gives it the work."""

    def __init__(self):
        self._readings = None
        self._killed = False
        self._read_readings = threading.Event()
        self._done = {}
        self._finished = threading.Event()
        self._stderr = tempfile.TemporaryFile(mode="w+")
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "viewcalc.sheets.gl_pictures"], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=self._stderr, text=True,
            env=dict(worker_env(), **FAST_GL))  # the cores belong to pdflatex
        self._reader = threading.Thread(target=self._read, daemon=True)

    def send(self, request: dict) -> None:
        """The work, once per worker: :func:`viewcalc.sheets.geometry.request` of the
        pictures' jobs and the referee's probes."""
        self._done = {job["nr"]: threading.Event() for job in request["jobs"]}
        try:
            self._proc.stdin.write(json.dumps(request))
            self._proc.stdin.close()
        except BrokenPipeError:  # the worker died at start-up: _read reports why
            pass
        self._reader.start()

    def _read(self) -> None:
        for line in self._proc.stdout:
            if self._readings is None:
                self._readings = Readings.from_dict(json.loads(line))
                self._read_readings.set()
            else:
                self._done[int(line)].set()
        self._proc.wait()
        self._finished.set()

    def _failure(self) -> Exception:
        self._stderr.seek(0)
        message = self._stderr.read().strip()
        if self._proc.returncode == NO_CONTEXT:
            return ContextError(message)
        return PictureError(f"OpenGL-tekenproces gestopt (exit {self._proc.returncode}): "
                            f"{message[-2000:]}")

    def readings(self) -> Readings:
        """The referee's GL readings (the worker's first line); raises when it died first."""
        self._wait_for(self._read_readings)
        return self._readings

    def wait(self, nr: int) -> None:
        """Until student ``nr``'s pictures exist; raises when the worker died first."""
        self._wait_for(self._done[nr])

    def _wait_for(self, done: threading.Event) -> None:
        while not done.wait(0.05):
            if self._killed:
                raise PictureError("OpenGL-tekenproces gestopt (stopped)")
            if self._finished.is_set() and not done.is_set():
                raise self._failure()

    def kill(self) -> None:
        """Stop the worker now, without waiting for it to go (an interrupted run: the
        system reaps it; tearing down its GL memory takes up to seconds under load)."""
        self._killed = True
        if self._proc.poll() is None:
            self._proc.kill()

    def close(self) -> None:
        """Stop the worker (if still running) and release its pipes."""
        if self._killed:
            return
        end_worker(self._proc, self._reader,  # the reader: started by send
                   (self._proc.stdin, self._proc.stdout, self._stderr))

    def __enter__(self) -> "PictureWorker":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
