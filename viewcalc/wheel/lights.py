"""The four light sources of point 5 (§6.2), as pure data computed from the state.

Positions are in model coordinates (mc, wheel radius 1), given after the view
transformation so the lights stay fixed in the scene (§6.2, "na de bepaling
van de positie van het oog").

- light 0: white ambient only (no direction);
- light 1: a point source, diffuse only, mostly green and blue, front left above;
- light 2: a point source, specular only, mostly red, front right, so its
  highlights show on the bars and the roofs seen from the default eye;
- light 3: a yellow spot (ambient, diffuse, specular) in front of the wheel at
  height ``spot_height_mc`` (keys h/H), aimed at the wheel's centre from every
  height: its direction is (centre − position)/|centre − position|.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .state import SceneState

RGBA = tuple[float, float, float, float]
BLACK: RGBA = (0.0, 0.0, 0.0, 1.0)
GLOBAL_AMBIENT: RGBA = (0.05, 0.05, 0.05, 1.0)  # low: with every light off the scene is dark
SPOT_Z_MC = 2.5
SPOT_TARGET_MC = (0.0, 0.0, 0.0)                 # the (first) wheel's centre, on its axle


@dataclass(frozen=True)
class Light:
    position_mc: tuple[float, float, float, float]   # w = 0: direction, w = 1: point
    ambient: RGBA
    diffuse: RGBA
    specular: RGBA
    spot_direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    spot_cutoff_deg: float = 180.0                   # 180: no spot
    spot_exponent: float = 0.0
    marker: tuple[float, float, float] = (1.0, 1.0, 1.0)  # colour of its position marker (j)


def spot_direction_mc(position_mc) -> tuple[float, float, float]:
    """The unit vector from the spot at ``position_mc`` (x, y, z) to the wheel's centre."""
    d = [t - p for t, p in zip(SPOT_TARGET_MC, position_mc)]
    length = math.sqrt(sum(c * c for c in d))
    return tuple(c / length for c in d)


def lights(state: SceneState) -> tuple[Light, Light, Light, Light]:
    """The four lights for this state (whether each is on is ``state.lights``)."""
    spot_mc = (0.0, state.spot_height_mc, SPOT_Z_MC)
    return (
        Light((0.0, 1.0, 0.0, 0.0), (0.5, 0.5, 0.5, 1.0), BLACK, BLACK,
              marker=(1.0, 1.0, 1.0)),
        Light((-3.0, 3.0, 3.0, 1.0), BLACK, (0.25, 0.9, 1.0, 1.0), BLACK,
              marker=(0.15, 0.75, 0.85)),
        Light((2.5, 1.0, 3.5, 1.0), BLACK, BLACK, (0.75, 0.15, 0.1, 1.0),
              marker=(1.0, 0.2, 0.15)),
        Light((*spot_mc, 1.0), (0.25, 0.25, 0.0, 1.0),
              (1.0, 1.0, 0.0, 1.0), (1.0, 1.0, 0.0, 1.0),
              spot_direction=spot_direction_mc(spot_mc), spot_cutoff_deg=state.spot_cutoff_deg,
              spot_exponent=state.spot_exponent, marker=(1.0, 1.0, 0.0)),
    )
