"""The model transformations of the scene as 4×4 matrices (pure numpy, §4.2–4.3).

These are the matrices that the ``glTranslatef``/``glRotatef``/``glScalef``
calls in :mod:`.scene` build on the modelview stack, composed here from the
same parameters with the syllabus's formulas, so that tests can say where a
control point must appear on screen.  Every matrix maps column vectors
(4×1) of the local frame to world coordinates: ``p_wc = M @ p_local``.

Chain for cabin k of wheel w (mc → wc), right-most applied first::

    M_cabin = S(radius) · T(offset_w) · R_z(α_k) · T(r_pivot, 0, 0) · R_z(-α_k) · R_z(swing)

R_z(α)·T·R_z(-α) moves the pivot round the axle but keeps the cabin upright.
"""
from __future__ import annotations

import numpy as np

# glRotate, glScale, glTranslate as 4×4 matrices: the pipeline's, the same for Deel 1 and 2
from ..pipeline import rotation as rotate
from ..pipeline import scaling as scale
from ..pipeline import translation as translate
from . import geometry as geo
from .state import SceneState, swing_angle_deg


def wheel_mat(state: SceneState, wheel: int) -> np.ndarray:
    """mc of wheel ``wheel`` → wc: S(radius)·T(offset)."""
    r = state.radius
    return scale(r, r, r) @ translate(*geo.wheel_offset_mc(wheel))


def cabin_mat(state: SceneState, wheel: int, cabin: int) -> np.ndarray:
    """The cabin's own frame (origin at its pivot, y up) → wc."""
    alpha = geo.cabin_angles_deg(state.cabins, state.wheel_angle_deg)[cabin]
    return (wheel_mat(state, wheel) @ rotate(alpha, 0, 0, 1)
            @ translate(geo.PIVOT_RADIUS_MC, 0, 0) @ rotate(-alpha, 0, 0, 1)
            @ rotate(swing_angle_deg(state), 0, 0, 1))


def tub_half_local() -> np.ndarray:
    """Unit box of the half tub → cabin frame: T(0, rim, 0)·R_y(90°)·S(w, d, l)."""
    return (translate(0, geo.TUB_RIM_Y_MC, 0) @ rotate(90, 0, 1, 0)
            @ scale(geo.TUB_HALF_WIDTH_MC, geo.TUB_DEPTH_MC, geo.TUB_HALF_LENGTH_MC))


MIRROR_X = scale(-1, 1, 1)  # the other half of the tub


def roof_quarter_local(quarter: int) -> np.ndarray:
    """Unit quadrant of quarter ``quarter`` (0…3) → cabin frame: T(0, base, 0)·R_y(90°·q)·S."""
    return (translate(0, geo.ROOF_BASE_Y_MC, 0) @ rotate(90.0 * quarter, 0, 1, 0)
            @ scale(geo.ROOF_HALF_MC, geo.ROOF_HEIGHT_MC, geo.ROOF_HALF_MC))


def apply(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Points (..., 3) through the 4×4 ``m`` (w = 1)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    h = np.c_[pts, np.ones(len(pts))] @ m.T
    return h[:, :3] / h[:, 3:4]


def apply_normals(m: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Normals (..., 3) through the 4×4 ``m`` as GL does: (M₃⁻¹)ᵀ·n, then unit length
    (GL_NORMALIZE); a zero normal stays zero."""
    n = np.asarray(normals, dtype=float).reshape(-1, 3) @ np.linalg.inv(m[:3, :3])
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def control_points_wc(state: SceneState) -> dict[str, np.ndarray]:
    """World coordinates of every control point drawn with key k: {"kuipje": (N,3), "dak": (M,3)}.

    The roof has control points only in the B-spline version.
    """
    tub = geo.tub_control_points()
    roof = geo.roof_control_points()
    tubs, roofs = [], []
    for w in range(state.wheels):
        for k in range(state.cabins):
            cab = cabin_mat(state, w, k)
            for half in (np.eye(4), MIRROR_X):
                tubs.append(apply(cab @ half @ tub_half_local(), tub))
            if state.roof == "bspline":
                for q in range(4):
                    roofs.append(apply(cab @ roof_quarter_local(q), roof))
    return {"kuipje": np.concatenate(tubs),
            "dak": np.concatenate(roofs) if roofs else np.empty((0, 3))}
