"""What the keys and the menu do: one small pure function per action (state → new state).

The keymap (:mod:`.keymap`) names these functions; nothing here touches GL.
Limits: spot cutoff 5°–90° (§6.2: "tussen 0 en 90 graden"), spot exponent and
shininess 0–128 (GL's range), spot height -1.5…2.0 mc, 1…MAX_WHEELS wheels.
"""
from __future__ import annotations

from dataclasses import replace

from .materials import MATERIALS, PART_FIELDS
from .state import MAX_WHEELS, SceneState

EYE_STEP_WC = 0.5
SPOT_HEIGHT_STEP_MC = 0.1
SPOT_HEIGHT_RANGE_MC = (-1.5, 2.0)
SPOT_CUTOFF_STEP_DEG = 2.0
SPOT_CUTOFF_RANGE_DEG = (5.0, 90.0)
EXPONENT_STEP = 5.0          # spot exponent and shininess: steps of 5 (points 7)
EXPONENT_RANGE = (0.0, 128.0)


def _clamp(value: float, bounds: tuple[float, float]) -> float:
    return min(max(value, bounds[0]), bounds[1])


def move_eye(state: SceneState, axis: int, step: float) -> SceneState:
    """x/X, y/Y, z/Z: the eye moves ``step`` wc along world axis ``axis`` (0, 1, 2)."""
    eye = list(state.eye_wc)
    eye[axis] = round(eye[axis] + step, 9)
    return replace(state, eye_wc=tuple(eye))


def set_light(state: SceneState, index: int, on: bool) -> SceneState:
    """a/A … d/D: light ``index`` on (lower case) or off (upper case)."""
    lights = list(state.lights)
    lights[index] = on
    return replace(state, lights=tuple(lights))


def set_smooth(state: SceneState, smooth: bool) -> SceneState:
    """s: GL_FLAT, S: GL_SMOOTH (Gouraud, §6.3)."""
    return replace(state, smooth=smooth)


def change_spot_cutoff(state: SceneState, step: float) -> SceneState:
    return replace(state,
                   spot_cutoff_deg=_clamp(state.spot_cutoff_deg + step, SPOT_CUTOFF_RANGE_DEG))


def change_spot_exponent(state: SceneState, step: float) -> SceneState:
    return replace(state, spot_exponent=_clamp(state.spot_exponent + step, EXPONENT_RANGE))


def change_shininess(state: SceneState, step: float) -> SceneState:
    return replace(state, shininess=_clamp(state.shininess + step, EXPONENT_RANGE))


def change_spot_height(state: SceneState, step: float) -> SceneState:
    height = round(state.spot_height_mc + step, 9)
    return replace(state, spot_height_mc=_clamp(height, SPOT_HEIGHT_RANGE_MC))


def toggle(state: SceneState, field: str) -> SceneState:
    """l, j, k, g, G, t, f, m, M: switch one on/off field."""
    return replace(state, **{field: not getattr(state, field)})


def toggle_fog_exp(state: SceneState) -> SceneState:
    """M: exponential fog (GL_EXP) instead of linear; it switches the fog on."""
    return replace(state, fog_exp=not state.fog_exp, fog=True)


def more_wheels(state: SceneState) -> SceneState:
    """n: one wheel more beside the others, back to one after MAX_WHEELS."""
    return replace(state, wheels=state.wheels % MAX_WHEELS + 1)


def fewer_wheels(state: SceneState) -> SceneState:
    return replace(state, wheels=max(1, state.wheels - 1))


def set_material(state: SceneState, part: str, choice: str) -> SceneState:
    """The menu: material ``choice`` for ``part`` (kuipje, stangen, dak)."""
    if choice not in MATERIALS[part]:
        raise ValueError(f"no material {choice!r} for {part!r}")
    return replace(state, **{PART_FIELDS[part]: choice})
