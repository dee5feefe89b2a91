"""When the window redraws, and by how much the scene moves (§2.7), pure: time is passed in.

The scene moves by the time that really passed between two timer ticks (a monotonic
clock, read by the caller), not by a fixed step per tick, so the wheel turns at
``TURN_SPEED_DEG_S`` however fast frames are drawn.  When nothing moves (neither
``g`` nor ``G``) no timer runs at all: the window redraws on a key, the menu or a
reshape only, and a still window costs no CPU.  ``continuous`` (``--fps``) keeps the
timer running so that frames per second can be measured.
"""
from __future__ import annotations

from dataclasses import dataclass

from .state import SceneState

TICK_MS = 16  # the timer's interval: at most ≈ 60 frames per second


def moving(state: SceneState) -> bool:
    """Whether the picture changes by itself: the wheel turns (g) or the cabins swing (G)."""
    return state.turning or state.swinging


@dataclass
class Ticker:
    """The timer's bookkeeping: whether a tick is scheduled and when the scene last moved."""

    continuous: bool = False
    pending: bool = False          # a glutTimerFunc is scheduled and has not fired yet
    last_s: float | None = None    # the clock at the last tick (or at the start)

    def _runs(self, state: SceneState) -> bool:
        return self.continuous or moving(state)

    def after_input(self, state: SceneState, now_s: float) -> bool:
        """After a key, the menu or a reshape: True when the caller must schedule a tick now
        (something started moving and no tick is pending); the clock starts at ``now_s``."""
        if self.pending or not self._runs(state):
            return False
        self.pending, self.last_s = True, now_s
        return True

    def on_tick(self, state: SceneState, now_s: float) -> float | None:
        """The tick fired at ``now_s``: the seconds to advance the scene by (the time since the
        last tick; then redraw and schedule the next tick), or None: the timer stops."""
        self.pending = False
        if not self._runs(state):
            self.last_s = None
            return None
        dt_s = now_s - self.last_s
        self.pending, self.last_s = True, now_s
        return dt_s
