"""The four light sources of point 5 (§6.2), as pure data computed from the state.

Positions are in model coordinates (mc, wheel radius 1), given after the view
transformation so the lights stay fixed in the scene (§6.2, "na de bepaling
van de positie van het oog").

- light 0: white ambient only (no direction);
- light 1: a point source, diffuse only, mostly green and blue, front left above;
- light 2: a point source, specular only, mostly red, front right, so its
  highlights show on the bars and the roofs seen from the default eye;
- light 3: a yellow spot (ambient, diffuse, specular) in front of the wheel at
  height ``spot_height_mc``, aimed horizontally at the wheel (-z).
"""
from __future__ import annotations

from dataclasses import dataclass

from .state import SceneState

RGBA = tuple[float, float, float, float]
BLACK: RGBA = (0.0, 0.0, 0.0, 1.0)
GLOBAL_AMBIENT: RGBA = (0.05, 0.05, 0.05, 1.0)  # low: with every light off the scene is dark
SPOT_Z_MC = 2.5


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


def lights(state: SceneState) -> tuple[Light, Light, Light, Light]:
    """The four lights for this state (whether each is on is ``state.lights``)."""
    return (
        Light((0.0, 1.0, 0.0, 0.0), (0.7, 0.7, 0.7, 1.0), BLACK, BLACK,
              marker=(1.0, 1.0, 1.0)),
        Light((-3.0, 3.0, 3.0, 1.0), BLACK, (0.25, 0.9, 1.0, 1.0), BLACK,
              marker=(0.15, 0.75, 0.85)),
        Light((2.5, 1.0, 3.5, 1.0), BLACK, BLACK, (1.0, 0.2, 0.15, 1.0),
              marker=(1.0, 0.2, 0.15)),
        Light((0.0, state.spot_height_mc, SPOT_Z_MC, 1.0), (0.25, 0.25, 0.0, 1.0),
              (1.0, 1.0, 0.0, 1.0), (1.0, 1.0, 0.0, 1.0),
              spot_direction=(0.0, 0.0, -1.0), spot_cutoff_deg=state.spot_cutoff_deg,
              spot_exponent=state.spot_exponent, marker=(1.0, 1.0, 0.0)),
    )
