"""SIGINT, SIGHUP and SIGTERM as an exception in the main thread, so that a run cleans up.

Within :func:`signals_raise` the first of these signals raises :class:`Interrupted`
where the main thread is; the code it unwinds ends its child processes and removes
its temporary directories (``with`` blocks), and the command exits with
``128 + signal`` (130 for Ctrl-C).  Further signals during that clean-up are
ignored, so that it finishes.
"""
from __future__ import annotations

import contextlib
import signal

SIGNALS = (signal.SIGINT, signal.SIGHUP, signal.SIGTERM)


class Interrupted(BaseException):
    """A stop signal arrived (a BaseException, like KeyboardInterrupt: no handler for
    ``Exception`` swallows it)."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum

    @property
    def exit_status(self) -> int:
        return 128 + self.signum

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name


@contextlib.contextmanager
def signals_raise():
    """The stop signals raise :class:`Interrupted` (once) while the block runs."""
    raised = []

    def handler(signum, frame):
        if not raised:
            raised.append(signum)
            raise Interrupted(signum)

    previous = {s: signal.signal(s, handler) for s in SIGNALS}
    try:
        yield
    finally:
        for s, old in previous.items():
            signal.signal(s, old)
