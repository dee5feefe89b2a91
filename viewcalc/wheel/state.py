"""The scene's state: everything a key, the menu or the clock can change (pure, no GL).

Lengths in the scene are *model coordinates* (mc): the wheel's disc radius is 1.
``radius`` scales mc to world coordinates (wc), so ``radius = 1.5`` makes a wheel
1.5 wc units in radius centred on the origin, ground at y = -1.55·radius.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

TURN_SPEED_DEG_S = 20.0     # the wheel turns 20°/s when `g` is on
SWING_AMPLITUDE_DEG = 12.0  # the cabins swing ±12° when `G` is on
SWING_FREQUENCY_HZ = 0.5
MAX_WHEELS = 3
LIGHT_NAMES = ("ambient", "diffuus", "specular", "spot")
DEFAULT_EYE_WC = (2.8, 1.6, 6.6)


@dataclass(frozen=True)
class SceneState:
    """One frame's worth of scene parameters; actions return new instances."""

    cabins: int = 6
    wheels: int = 1
    radius: float = 1.5                       # wc per mc: the wheel's radius in world units
    roof: str = "bspline"                     # "bspline" (full version) or "kegel" (cone)
    projection: str = "p"                     # o: glOrtho, p: gluPerspective, f: glFrustum
    eye_wc: tuple[float, float, float] = DEFAULT_EYE_WC
    lights: tuple[bool, bool, bool, bool] = (True, True, True, False)
    smooth: bool = True
    spot_height_mc: float = 0.0
    spot_cutoff_deg: float = 15.0
    spot_exponent: float = 20.0
    shininess: float = 10.0
    wire: bool = False
    axes: bool = False
    control_points: bool = False
    turning: bool = False
    swinging: bool = False
    textures: bool = False
    glass: bool = False
    fog: bool = False
    fog_exp: bool = False
    tub_material: str = "grijs"
    bar_material: str = "brons"
    roof_material: str = "geel"
    wheel_angle_deg: float = 0.0
    swing_time_s: float = 0.0
    background: tuple[float, float, float] = (0.62, 0.74, 0.86)

    def __post_init__(self):
        if self.cabins < 1:
            raise ValueError(f"cabins must be >= 1, not {self.cabins}")
        if self.roof not in ("bspline", "kegel"):
            raise ValueError(f"roof must be 'bspline' or 'kegel', not {self.roof!r}")
        if self.projection not in ("o", "p", "f"):
            raise ValueError(f"projection must be o, p or f, not {self.projection!r}")


def swing_angle_deg(state: SceneState) -> float:
    """The cabins' swing about their pivot: A·sin(2π f t), 0 when `G` is off."""
    import math

    if not state.swinging:
        return 0.0
    return SWING_AMPLITUDE_DEG * math.sin(2 * math.pi * SWING_FREQUENCY_HZ * state.swing_time_s)


def advance(state: SceneState, dt_s: float) -> SceneState:
    """The animation (§2.7) after ``dt_s`` seconds: only what is switched on moves."""
    angle = state.wheel_angle_deg
    if state.turning:
        angle = (angle + TURN_SPEED_DEG_S * dt_s) % 360.0
    swing = state.swing_time_s + dt_s if state.swinging else state.swing_time_s
    return replace(state, wheel_angle_deg=angle, swing_time_s=swing)
