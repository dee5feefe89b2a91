"""A Bézier surface evaluated on a grid, as GL's evaluators do it (§8.5.1–8.5.2), pure numpy.

``glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, m+1, 0, 1, 3(m+1), n+1, points)`` with
``glMapGrid2f(nu, 0, 1, nv, 0, 1)`` and ``GL_AUTO_NORMAL`` makes ``glEvalMesh2`` draw,
at u_i = i/nu, v_j = j/nv,

    P(u, v) = Σ_j Σ_i B_j^n(v) B_i^m(u) P_ji,      B_i^m(t) = C(m, i) t^i (1 - t)^(m-i),
    N(u, v) = ∂P/∂u × ∂P/∂v,                      ∂B_i^m/∂t = m (B_{i-1}^{m-1} - B_i^{m-1}),

with texture coordinates from a bilinear GL_MAP2_TEXTURE_COORD_2 map: (s, t) = (u, v).
:func:`surface_grid` computes those vertices once, so a display list can hold them
instead of the evaluator commands (which Mesa evaluates again at every frame).
"""
from __future__ import annotations

from math import comb

import numpy as np


def bernstein(degree: int, t: np.ndarray) -> np.ndarray:
    """B_i^degree(t) for every t and i: shape (len(t), degree + 1)."""
    t = np.asarray(t, dtype=float)[:, None]
    i = np.arange(degree + 1)
    coefficients = np.array([comb(degree, k) for k in i], dtype=float)
    return coefficients * t ** i * (1 - t) ** (degree - i)


def bernstein_derivative(degree: int, t: np.ndarray) -> np.ndarray:
    """d/dt B_i^degree(t) = degree·(B_{i-1}^{degree-1} - B_i^{degree-1}), shape (len(t),
    degree + 1)."""
    lower = np.zeros((len(t), degree + 2))
    lower[:, 1:-1] = bernstein(degree - 1, t)
    return degree * (lower[:, :-1] - lower[:, 1:])


def surface_grid(points_vu: np.ndarray, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray,
                                                                  np.ndarray]:
    """Vertices, normals and (s, t) of the surface on the nu × nv grid.

    ``points_vu``: control points [v][u][xyz] (u the inner index, as glMap2f reads them with
    ustride 3).  Returns three arrays indexed [j][i] (j = 0…nv, i = 0…nu): positions and
    unit normals (nv+1, nu+1, 3), texture coordinates (nv+1, nu+1, 2).
    """
    points = np.asarray(points_vu, dtype=float)
    u, v = np.linspace(0.0, 1.0, nu + 1), np.linspace(0.0, 1.0, nv + 1)
    bu, bv = bernstein(points.shape[1] - 1, u), bernstein(points.shape[0] - 1, v)
    du, dv = (bernstein_derivative(points.shape[1] - 1, u),
              bernstein_derivative(points.shape[0] - 1, v))
    position = np.einsum("vj,ui,jik->vuk", bv, bu, points)
    normal = np.cross(np.einsum("vj,ui,jik->vuk", bv, du, points),
                      np.einsum("vj,ui,jik->vuk", dv, bu, points))
    length = np.linalg.norm(normal, axis=-1, keepdims=True)
    normal = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    st = np.stack(np.meshgrid(u, v), axis=-1)
    return position, normal, st
