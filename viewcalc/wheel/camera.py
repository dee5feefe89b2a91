"""Window, projection and view for the wheel (point 1 "raam"; §5.4–5.6), pure numpy.

``projection_call`` gives the GL/GLU call the reshape callback makes, with its
arguments, for the window's aspect ratio a = w/h; the x extent grows with a so
the picture is never distorted:

- ``o``: ``glOrtho(-H·a, H·a, -H, H, near, far)`` with H = 2.2·radius·k;
- ``p``: ``gluPerspective(fovy, a, near, far)`` (symmetric), tan(fovy/2) = k·tan(22.5°);
- ``f``: ``glFrustum(l, r, b, t, near, far)`` (general: the window at the near
  plane is off-centre, b = -0.66·k, t = 0.36·k, centre x = 0.06·a·k, half-width
  (t − b)·a/2 = 0.51·a·k).

k ≥ 1 (:func:`fit_scale`) widens the window just enough that every wheel's bounding
box, seen from the default eye, lies within NC ±``FIT_MARGIN``: 1 for
one wheel in a landscape window; more for three wheels or a tall, narrow window.  It
depends on the wheels, the projection and the aspect only, not on the eye, so the
eye keys still bring the wheel closer.  The far plane lies ``FAR_VC`` away, beyond the
ground's horizon line (:data:`GROUND_HALF_MC`), so the ground fills the view up to it.

gluLookAt aims at :func:`target_wc`, the middle of the wheels (on the first wheel's
axle for one wheel), a little below the axle so the wheel and its feet sit centred.

``projection_mat`` builds the same matrices from the formulas of §5.5
(4×4, VC → clip coordinates, :mod:`viewcalc.pipeline`), independently of GL;
``view_mat`` is gluLookAt's M_WC,VC = R·T with up (0, 1, 0) (CONVENTIONS.md,
convention ``opengl``).
"""
from __future__ import annotations

import numpy as np

from .. import pipeline as pl
from . import geometry as geo
from .state import DEFAULT_EYE_WC, SceneState

NEAR_VC, FAR_VC = 1.0, 150.0
FOVY_DEG = 45.0
ORTHO_HALF_HEIGHT = 2.2                     # × radius
FRUSTUM_WINDOW = (0.06, 0.51, -0.66, 0.36)  # x centre, half-width (per unit aspect), bottom, top
FIT_MARGIN = 0.92
TARGET_Y_MC = -0.25
# The window's ground reaches past the far plane in every direction the eye can see (for
# any radius ≥ 1 wc per mc), so its visible edge is the far plane's, a horizontal line.
GROUND_HALF_MC = 2.0 * FAR_VC


def target_wc(state: SceneState) -> np.ndarray:
    """The point gluLookAt aims at: the middle of the wheels, TARGET_Y_MC below the axles."""
    offsets = np.array([geo.wheel_offset_mc(w) for w in range(state.wheels)])
    centre = (offsets.min(0) + offsets.max(0)) / 2
    centre[1] = TARGET_Y_MC
    return centre * state.radius


def scene_box_wc(state: SceneState) -> np.ndarray:
    """The corners of every wheel's bounding box (supports, discs, cabins), shape (8·wheels, 3)."""
    return np.concatenate([(np.asarray(geo.wheel_box_mc()) + geo.wheel_offset_mc(w))
                           for w in range(state.wheels)]) * state.radius


def _unit_window(state: SceneState, aspect: float) -> tuple[float, float, float, float]:
    """(left, right, bottom, top) of the projection for k = 1: at the near plane (z = -1)
    for the perspectives, in VC units for glOrtho."""
    if state.projection == "o":
        h = ORTHO_HALF_HEIGHT * state.radius
        return -h * aspect, h * aspect, -h, h
    if state.projection == "p":
        t = float(np.tan(np.radians(FOVY_DEG / 2)))
        return -t * aspect, t * aspect, -t, t
    cx, half, bottom, top = FRUSTUM_WINDOW
    return (cx - half) * aspect, (cx + half) * aspect, bottom, top


def fit_scale(state: SceneState, aspect: float) -> float:
    """k ≥ 1: how much the unit window must grow so that every corner of
    :func:`scene_box_wc`, seen from the default eye, lies within FIT_MARGIN of it."""
    corners = np.c_[scene_box_wc(state), np.ones(8 * state.wheels)]
    vc = corners @ view_mat(DEFAULT_EYE_WC, target_wc(state)).T
    xy = vc[:, :2] if state.projection == "o" else NEAR_VC * vc[:, :2] / -vc[:, 2:3]
    left, right, bottom, top = _unit_window(state, aspect)
    # the window shrunk to FIT_MARGIN about its own centre (NC within ±FIT_MARGIN); it
    # holds the axis (0, 0), so a coordinate s needs k·edge beyond it on its side: k ≥ s/edge
    (left, right), (bottom, top) = ((c - FIT_MARGIN * h, c + FIT_MARGIN * h)
                                    for c, h in (((left + right) / 2, (right - left) / 2),
                                                 ((bottom + top) / 2, (top - bottom) / 2)))
    need = np.concatenate([np.where(xy[:, 0] > 0, xy[:, 0] / right, xy[:, 0] / left),
                           np.where(xy[:, 1] > 0, xy[:, 1] / top, xy[:, 1] / bottom)])
    return max(1.0, float(need.max()))


def projection_call(state: SceneState, aspect: float) -> tuple[str, tuple[float, ...]]:
    """``(GL function name, arguments)`` for the projection of ``state.projection``."""
    k = fit_scale(state, aspect)
    left, right, bottom, top = (k * e for e in _unit_window(state, aspect))
    if state.projection == "o":
        return "glOrtho", (left, right, bottom, top, NEAR_VC, FAR_VC)
    if state.projection == "p":
        return "gluPerspective", (float(np.degrees(2 * np.arctan(top))), aspect, NEAR_VC, FAR_VC)
    return "glFrustum", (left, right, bottom, top, NEAR_VC, FAR_VC)


def projection_mat(state: SceneState, aspect: float) -> np.ndarray:
    """M_VC,clip (4×4) of that call, from §5.5.1 (orthogonal) and §5.5.2 (perspective)."""
    name, args = projection_call(state, aspect)
    build = {"glOrtho": pl.ortho, "gluPerspective": pl.symmetric_frustum,
             "glFrustum": pl.frustum}[name]
    return build(*(float(a) for a in args))


def view_mat(eye_wc, target_wc=(0.0, 0.0, 0.0)) -> np.ndarray:
    """gluLookAt(eye, target, up=(0,1,0)): rows u, v, n of R, times T(-eye) (4×4)."""
    return pl.look_at(tuple(float(c) for c in eye_wc), tuple(float(c) for c in target_wc))


def project_dc(state: SceneState, points_wc, width: int, height: int) -> np.ndarray:
    """Pixel positions (column, row from the top) of world points, shape (N, 2).

    WC → VC → clip → NC (÷w) → DC with glViewport(0, 0, width, height); the row
    is counted from the top so it indexes an image read top row first.
    """
    pts = np.asarray(points_wc, dtype=float).reshape(-1, 3)
    clip = np.c_[pts, np.ones(len(pts))] @ (projection_mat(state, width / height)
                                             @ view_mat(state.eye_wc, target_wc(state))).T
    nc = clip[:, :3] / clip[:, 3:4]
    col = (nc[:, 0] + 1) * width / 2
    row_from_bottom = (nc[:, 1] + 1) * height / 2
    return np.c_[col, height - row_from_bottom]


def wheels_rect_dc(state: SceneState, width: int, height: int, pad: int = 2
                   ) -> tuple[int, int, int, int]:
    """The window rectangle (x0, y0, x1, y1), pixels from the bottom left, that holds every
    wheel's bounding box on screen (whatever the wheel's angle and the swing), ``pad``
    pixels more, within the window; the whole window when a corner lies behind the eye."""
    box = scene_box_wc(state)
    vc_z = (np.c_[box, np.ones(len(box))] @ view_mat(state.eye_wc, target_wc(state)).T)[:, 2]
    if (vc_z > -NEAR_VC).any():
        return 0, 0, width, height
    col, row = project_dc(state, box, width, height).T
    x0, x1 = np.floor(col.min()) - pad, np.ceil(col.max()) + pad
    y0, y1 = np.floor(height - row.max()) - pad, np.ceil(height - row.min()) + pad
    return (int(max(x0, 0)), int(max(y0, 0)), int(min(x1, width)), int(min(y1, height)))
