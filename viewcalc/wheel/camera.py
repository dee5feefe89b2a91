"""Window, projection and view for the wheel (point 1 "raam"; §5.4–5.6), pure numpy.

``projection_call`` gives the GL/GLU call the reshape callback makes, with its
arguments, for the window's aspect ratio a = w/h; the x extent grows with a so
the picture is never distorted:

- ``o``: ``glOrtho(-H·a, H·a, -H, H, near, far)`` with H = 2.2·radius;
- ``p``: ``gluPerspective(45°, a, near, far)`` (symmetric);
- ``f``: ``glFrustum(l, r, b, t, near, far)`` (general: the window at the near
  plane is off-centre, b = -0.50, t = 0.22, centre x = 0.05, half-width 0.36·a).

``projection_mat`` builds the same matrices from the formulas of §5.5
(4×4, VC → clip coordinates, :mod:`viewcalc.pipeline`), independently of GL;
``view_mat`` is gluLookAt's M_WC,VC = R·T with up (0, 1, 0) (CONVENTIONS.md,
convention ``opengl``).
"""
from __future__ import annotations

import numpy as np

from .. import pipeline as pl
from .state import SceneState

NEAR_VC, FAR_VC = 1.0, 40.0
FOVY_DEG = 45.0
FRUSTUM_WINDOW = (0.05, 0.36, -0.50, 0.22)  # x centre, half-width per unit aspect, bottom, top


def projection_call(state: SceneState, aspect: float) -> tuple[str, tuple[float, ...]]:
    """``(GL function name, arguments)`` for the projection of ``state.projection``."""
    if state.projection == "o":
        h = 2.2 * state.radius
        return "glOrtho", (-h * aspect, h * aspect, -h, h, NEAR_VC, FAR_VC)
    if state.projection == "p":
        return "gluPerspective", (FOVY_DEG, aspect, NEAR_VC, FAR_VC)
    cx, half, bottom, top = FRUSTUM_WINDOW
    return "glFrustum", (cx - half * aspect, cx + half * aspect, bottom, top, NEAR_VC, FAR_VC)


def projection_mat(state: SceneState, aspect: float) -> np.ndarray:
    """M_VC,clip (4×4) of that call, from §5.5.1 (orthogonal) and §5.5.2 (perspective)."""
    name, args = projection_call(state, aspect)
    build = {"glOrtho": pl.ortho, "gluPerspective": pl.symmetric_frustum,
             "glFrustum": pl.frustum}[name]
    return build(*(float(a) for a in args))


def view_mat(eye_wc) -> np.ndarray:
    """gluLookAt(eye, origin, up=(0,1,0)): rows u, v, n of R, times T(-eye) (4×4)."""
    return pl.look_at(tuple(float(c) for c in eye_wc))


def project_dc(state: SceneState, points_wc, width: int, height: int) -> np.ndarray:
    """Pixel positions (column, row from the top) of world points, shape (N, 2).

    WC → VC → clip → NC (÷w) → DC with glViewport(0, 0, width, height); the row
    is counted from the top so it indexes an image read top row first.
    """
    pts = np.asarray(points_wc, dtype=float).reshape(-1, 3)
    clip = np.c_[pts, np.ones(len(pts))] @ (projection_mat(state, width / height)
                                             @ view_mat(state.eye_wc)).T
    nc = clip[:, :3] / clip[:, 3:4]
    col = (nc[:, 0] + 1) * width / 2
    row_from_bottom = (nc[:, 1] + 1) * height / 2
    return np.c_[col, height - row_from_bottom]
