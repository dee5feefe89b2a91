"""The Ferris wheel's shape in model coordinates (mc, disc radius 1), as pure data.

Axes: the wheel turns about the z axis through the origin; y is up; the ground
is the plane y = GROUND_Y_MC.  A cabin hangs from its pivot on a connecting
cylinder at radius PIVOT_RADIUS_MC.

- The tub (kuipje, point 3): half of it is a bicubic-by-quintic Bézier surface
  (§8.5.1) on 6×4 control points: 6 "in de lengte" around the U-shaped
  profile (rim, side, bottom, bottom, side, rim), 4 "in de breedte" from the
  mirror plane (z = 0) to the closed end (z = 1).  In its unit box
  (x ∈ [-1,1], y ∈ [-1,0.05], z ∈ [0,1]) it is translated, scaled and rotated
  into place; the other half is the mirror image.
- The roof (dak, point 4): a quarter is a B-spline surface of order 4
  (degree 3) on C×C control points over the unit quadrant x, z ∈ [0,1] with
  height y = (1 - max(x, z))^1.6; clamped uniform knots, so the edges end on
  the corner points.  h(x, z) = h(z, x), so its three copies turned over 90°,
  180° and 270° join edge to edge.
"""
from __future__ import annotations

import math

import numpy as np

# wheel
DISC_Z_MC = 0.30            # the two discs at z = ±0.30
DISC_INNER_RADIUS_MC = 0.86  # the discs are rings (gluDisk with an inner radius): spokes show
AXLE_RADIUS_MC = 0.06
AXLE_HALF_LENGTH_MC = 0.55
PIVOT_RADIUS_MC = 0.92      # connecting cylinders between the discs
CONNECTOR_RADIUS_MC = 0.025
SPOKE_RADIUS_MC = 0.015
SPOKE_Z_MC = 0.27           # spokes just inside each disc
# supports: two on each side of the wheel, from the axle end to the ground
SUPPORT_Z_MC = 0.45
SUPPORT_FOOT_X_MC = 0.80
SUPPORT_HALF_WIDTH_MC = 0.045
GROUND_Y_MC = -1.55
GROUND_HALF_MC = 9.0        # the ground around the wheel (the window's reaches the horizon)
GROUND_STEP_MC = 0.64       # its grid near the wheel, fine enough for the spot's circle
# cabin, relative to its pivot
ROD_RADIUS_MC = 0.012
ROOF_BASE_Y_MC = -0.22
ROOF_HEIGHT_MC = 0.13
ROOF_HALF_MC = 0.19
TUB_RIM_Y_MC = -0.36
TUB_DEPTH_MC = 0.16
TUB_HALF_LENGTH_MC = 0.17   # along the cabin's x (parallel to the disc)
TUB_HALF_WIDTH_MC = 0.13    # along z (between the discs)
ROD_LENGTH_MC = -(TUB_RIM_Y_MC - TUB_DEPTH_MC)  # pivot down to the tub's floor
# more wheels (key n): each one further back and to the right
WHEEL_STEP_MC = (0.9, 0.0, -2.6)
ROOF_C = 5                  # C×C control points, C ≥ 4

# The U profile of the tub (x, y) in its unit box, rim to rim through the bottom.
_PROFILE = ((-1.0, 0.05), (-1.08, -0.65), (-0.75, -1.0), (0.75, -1.0), (1.08, -0.65), (1.0, 0.05))
_ACROSS_Z = (0.0, 0.6, 1.0, 1.0)          # mirror plane … closed end
_ACROSS_SCALE = (1.0, 1.0, 0.85)          # the profile's depth fades towards the end wall
_ACROSS_WIDTH = (1.0, 1.0, 0.92)
_END_WIDTH = 0.92


def tub_control_points() -> np.ndarray:
    """The half tub's control points, shape (6, 4, 3): [along][across][xyz], unit box.

    Row j = 0 lies in the mirror plane z = 0 and its neighbour j = 1 differs
    only in z, so the two mirrored halves meet with a common tangent plane.
    At the end (j = 3) the profile is flattened onto the rim (y = 0.05): the
    tub is closed there.
    """
    pts = np.empty((6, 4, 3))
    for i, (x, y) in enumerate(_PROFILE):
        for j in range(3):
            depth = _ACROSS_SCALE[j]
            pts[i, j] = (x * _ACROSS_WIDTH[j], 0.05 + (y - 0.05) * depth, _ACROSS_Z[j])
    # the end row is the straight rim line, evenly spaced so the edge does not fold
    pts[:, 3] = [(x, 0.05, 1.0) for x in np.linspace(-_END_WIDTH, _END_WIDTH, 6)]
    return pts


def roof_control_points(c: int = ROOF_C) -> np.ndarray:
    """A quarter roof's control points, shape (c, c, 3): [u][v][xyz], unit quadrant.

    Point (i, j) is (x_i, (1 - max(x_i, z_j))^1.6, z_j) with x_i = i/(c-1),
    z_j = j/(c-1): apex (0, 1, 0), eaves on x = 1 and z = 1 at height 0.
    """
    if c < 4:
        raise ValueError("the roof needs C >= 4 control points (order 4)")
    t = np.linspace(0.0, 1.0, c)
    x, z = np.meshgrid(t, t, indexing="ij")
    y = (1.0 - np.maximum(x, z)) ** 1.6
    return np.stack([x, y, z], axis=-1)


def clamped_knots(c: int = ROOF_C, order: int = 4) -> np.ndarray:
    """Clamped uniform knot vector for c control points of the given order (§8.4.1).

    Length c + order: ``order`` zeros, c - order interior knots evenly spaced,
    ``order`` ones; e.g. c = 5: (0,0,0,0, 0.5, 1,1,1,1).
    """
    interior = np.linspace(0.0, 1.0, c - order + 2)[1:-1]
    return np.concatenate([np.zeros(order), interior, np.ones(order)])


def cabin_angles_deg(cabins: int, wheel_angle_deg: float) -> list[float]:
    """Angle of each cabin's pivot about the axle: equally spaced, turned with the wheel."""
    return [wheel_angle_deg + 360.0 * k / cabins for k in range(cabins)]


def pivot_mc(angle_deg: float) -> tuple[float, float, float]:
    """The pivot of a cabin at that angle (centre of its connecting cylinder, z = 0)."""
    a = math.radians(angle_deg)
    return (PIVOT_RADIUS_MC * math.cos(a), PIVOT_RADIUS_MC * math.sin(a), 0.0)


def wheel_offset_mc(index: int) -> tuple[float, float, float]:
    """Where wheel ``index`` (0 = the first, at the origin) stands (key n)."""
    return tuple(index * s for s in WHEEL_STEP_MC)


def wheel_box_mc() -> list[tuple[float, float, float]]:
    """The 8 corners of the box around one wheel at the origin: discs, cabins (the lowest
    hangs below the disc), axle ends and the supports' feet on the ground."""
    x = PIVOT_RADIUS_MC + ROOF_HALF_MC
    return [(sx * x, y, sz * AXLE_HALF_LENGTH_MC) for sx in (-1, 1)
            for y in (GROUND_Y_MC, 1.0) for sz in (-1, 1)]


def ground_lines_mc(half_mc: float = GROUND_HALF_MC) -> np.ndarray:
    """The grid lines of the ground (the same along x and z), ascending, from -half to half.

    GROUND_STEP_MC apart within ±GROUND_HALF_MC, where the lights and the spot fall (they
    are computed per vertex); a ground that reaches farther (to the horizon) has one more
    line on each side, at ±half: long quads out there cost next to nothing to draw.
    """
    inner = min(half_mc, GROUND_HALF_MC)
    lines = np.linspace(-inner, inner, max(1, round(2 * inner / GROUND_STEP_MC)) + 1)
    if half_mc > inner:
        lines = np.concatenate([[-half_mc], lines, [half_mc]])
    return lines


def support_beams_mc() -> list[tuple[tuple[float, float, float], tuple[float, float, float]]]:
    """The four beams as (top, foot) points: top at an axle end, foot on the ground.

    Two beams on each side (z = ±SUPPORT_Z_MC), slanted to x = ±SUPPORT_FOOT_X_MC.
    """
    return [((0.0, 0.0, z), (x, GROUND_Y_MC, z))
            for z in (SUPPORT_Z_MC, -SUPPORT_Z_MC) for x in (-SUPPORT_FOOT_X_MC, SUPPORT_FOOT_X_MC)]


def ground_clip_plane() -> tuple[float, float, float, float]:
    """(A, B, C, D) of the clipping plane (§2.5) that keeps y ≥ GROUND_Y_MC: y - GROUND_Y = 0."""
    return (0.0, 1.0, 0.0, -GROUND_Y_MC)
