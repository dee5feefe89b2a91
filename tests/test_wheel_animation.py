"""The animation's clock without GL or a window: time is injected (viewcalc.wheel.animation)."""
from dataclasses import replace

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from viewcalc.wheel.animation import Ticker, moving
from viewcalc.wheel.state import TURN_SPEED_DEG_S, SceneState, advance

STILL = SceneState()
TURNING = replace(SceneState(), turning=True)


def test_a_still_scene_schedules_no_timer():
    ticker = Ticker()
    for now in (0.0, 1.0, 5.0):                  # keys, reshapes, menu choices
        assert ticker.after_input(STILL, now) is False
    assert not ticker.pending and not moving(STILL)


def test_g_starts_the_timer_once_and_it_stops_when_nothing_moves():
    ticker = Ticker()
    assert ticker.after_input(TURNING, 10.0) is True
    assert ticker.after_input(TURNING, 10.005) is False, "one timer, not one per key"
    assert ticker.on_tick(TURNING, 10.016) == pytest.approx(0.016)
    assert ticker.on_tick(TURNING, 10.090) == pytest.approx(0.074), "the time that passed"
    assert ticker.pending
    # g again: the wheel stops; the pending tick fires once more and ends the timer
    assert ticker.after_input(STILL, 10.1) is False
    assert ticker.on_tick(STILL, 10.106) is None and not ticker.pending
    # started again later: the pause does not count
    assert ticker.after_input(TURNING, 20.0) is True
    assert ticker.on_tick(TURNING, 20.02) == pytest.approx(0.02)


def test_swinging_alone_runs_the_timer_and_fps_runs_it_always():
    assert Ticker().after_input(replace(STILL, swinging=True), 0.0)
    continuous = Ticker(continuous=True)
    assert continuous.after_input(STILL, 0.0)
    assert continuous.on_tick(STILL, 0.5) == pytest.approx(0.5)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.001, 0.5), min_size=1, max_size=40))
def test_the_wheel_turns_by_real_time_whatever_the_frame_rate(gaps):
    """However irregular the ticks, the angle is TURN_SPEED × the time since g."""
    ticker, state, now = Ticker(), TURNING, 100.0
    assert ticker.after_input(state, now)
    for gap in gaps:
        now += gap
        state = advance(state, ticker.on_tick(state, now))
    expected = math.radians(TURN_SPEED_DEG_S * (now - 100.0))
    assert math.cos(math.radians(state.wheel_angle_deg)) == pytest.approx(math.cos(expected),
                                                                          abs=1e-9)
    assert math.sin(math.radians(state.wheel_angle_deg)) == pytest.approx(math.sin(expected),
                                                                          abs=1e-9)
