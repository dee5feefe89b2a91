"""The viewing pipeline WC → VC → PC → NC → DC (syllabus §3.3, §5.4, §5.5), as pure functions.

Every function takes numbers and returns a new matrix or vector, nothing else:
no files, no tables, no GL.  The numbers may be exact (sympy ``Rational``,
``sqrt(34)``) or floats; the same formulas serve both, so the worked solution
(exact, shown to the student) and the bulk numbers (floats, JSON for 1000
students) can never drift apart.  Matrices are ``numpy`` arrays (``dtype=object``
when exact), row-major as written on paper, acting on column vectors:
``p_vc = view_mat @ p_wc``.

:mod:`viewcalc.solution` runs one student's whole exercise with these.
"""
from __future__ import annotations

import math
import sys

import numpy as np



# ---------------------------------------------------------------- scalars
# sympy is imported where exact numbers are made (the table, the exact paths below), not
# here: float callers (the wheel, the GL worker) are spared its 0.2 s import.
def is_exact(value) -> bool:
    if isinstance(value, (float, int)):  # the float paths' entries, without the look-up
        return False
    sympy = sys.modules.get("sympy")  # no sympy imported: no sympy value exists
    return sympy is not None and isinstance(value, sympy.Basic)


def to_float(value) -> float:
    """``float(value)``; an exact rational as ``p / q``: the same correctly rounded double as
    sympy's ``float``, without its 30 µs through mpmath (a table's every number, per solve)."""
    if is_exact(value) and value.is_Rational:
        return value.p / value.q
    return float(value)


def sqrt(value):
    """√value, exact for sympy numbers, float otherwise."""
    if is_exact(value):
        import sympy as sp
        return sp.sqrt(value)
    return math.sqrt(value)


def simplify(value):
    """Bring an exact value to a canonical short form (rationalised denominator, expanded).

    sympy already rationalises ``5/sqrt(34)``; only a sum in a denominator (after the
    perspective divide, ``1/(a + b·√k)``) needs ``radsimp``, which is slow: skip it otherwise.
    Without a sum below the top (``3 - 5·√34/34`` is one already), there is nothing to
    distribute or rationalise and ``expand`` would return the value as it is: skip it too
    (19 calls in 20 of a class's solutions).
    """
    if not is_exact(value) or value.is_Rational:
        return value
    import sympy as sp
    inner = list(sp.preorder_traversal(value))[1:]
    if not any(node.is_Add for node in inner):
        return value
    if any(p.is_Pow and p.exp.is_negative and p.base.is_Add for p in inner):
        value = sp.radsimp(value)
    return sp.expand(value)


#: Entry types that are never exact (the float paths'), told apart without a call per entry
_PLAIN = {float, int, np.float64}


def mat(rows) -> np.ndarray:
    """A matrix from rows: ``dtype=object`` when any entry is exact, else float."""
    flat = [v for row in rows for v in row]
    exact = not set(map(type, flat)) <= _PLAIN and any(is_exact(v) for v in flat)
    if exact:
        import sympy as sp
        return np.array([[sp.sympify(v) for v in row] for row in rows], dtype=object)
    return np.array(rows, dtype=float)


def vec(values) -> np.ndarray:
    return mat([values])[0]


def transform(matrix: np.ndarray, point: np.ndarray) -> np.ndarray:
    """``matrix @ point`` for a column vector, entries simplified when exact."""
    out = matrix @ point
    return np.array([simplify(v) for v in out], dtype=object) if out.dtype == object else out


def dehomogenise(p_h: np.ndarray) -> np.ndarray | None:
    """``(x_h/h, y_h/h, z_h/h, 1)`` (§5.5.2 "gedehomogeniseerde P_h"); ``None`` when h = 0.

    In floats, an h that is zero but for rounding (|h| ≤ 1e-12 of the point's
    size) counts as zero too: dividing by it would print 1e16 for "no projection".
    """
    h = p_h[3]
    scale = 0 if is_exact(h) else 1e-12 * max(1.0, *(abs(c) for c in p_h[:3]))
    if abs(h) <= scale:
        return None
    return np.array([simplify(c / h) for c in p_h[:3]] + [p_h[3] / h],
                    dtype=object if p_h.dtype == object else float)


# ---------------------------------------------------------------- building blocks
def translation(tx, ty, tz) -> np.ndarray:
    """4×4 ``[[1,0,0,tx],[0,1,0,ty],[0,0,1,tz],[0,0,0,1]]`` (§4.2.1)."""
    return mat([[1, 0, 0, tx], [0, 1, 0, ty], [0, 0, 1, tz], [0, 0, 0, 1]])


def scaling(sx, sy, sz) -> np.ndarray:
    """4×4 ``diag(sx, sy, sz, 1)`` (§4.2.2)."""
    return mat([[sx, 0, 0, 0], [0, sy, 0, 0], [0, 0, sz, 0], [0, 0, 0, 1]])


def rotation(angle_deg, x, y, z) -> np.ndarray:
    """4×4 of ``glRotate(angle, x, y, z)``: right-handed about the axis (§4.2.3), floats.

    Rodrigues' formula ``R = cos θ·I + sin θ·[a]× + (1 - cos θ)·a aᵀ`` with a the unit axis.
    """
    a = np.array([x, y, z], dtype=float)
    a /= np.linalg.norm(a)
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    skew = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    out = np.eye(4)
    out[:3, :3] = c * np.eye(3) + s * skew + (1 - c) * np.outer(a, a)
    return out


def cross(a, b) -> tuple:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalise(a) -> tuple:
    length = sqrt(sum(c * c for c in a))
    return tuple(simplify(c / length) for c in a)


def look_at_basis(camera, up=(0, 1, 0)) -> tuple:
    """``(u, v, n)`` of ``gluLookAt(camera, origin, up)`` (§5.6.2).

    ``n = C/|C|`` points from the origin (looked at) towards the camera,
    ``u = (up × n)/|up × n|``, ``v = n × u``.
    """
    n = normalise(camera)
    u = normalise(cross(up, n))
    v = tuple(simplify(c) for c in cross(n, u))
    return u, v, n


def rotation_from_basis(u, v, n) -> np.ndarray:
    """4×4 ``R`` with rows ``u, v, n`` (§5.4)."""
    return mat([list(u) + [0], list(v) + [0], list(n) + [0], [0, 0, 0, 1]])


def view_matrix(rotation: np.ndarray, camera) -> np.ndarray:
    """``M_WC,VC = R · T`` with ``T = translation(-camera)`` (§5.4)."""
    return product(rotation, translation(*(-c for c in camera)))


def look_at(eye, target=(0, 0, 0), up=(0, 1, 0)) -> np.ndarray:
    """4×4 of ``gluLookAt(eye, target, up)`` (§5.6.2): ``R·T`` with n along ``eye - target``."""
    u, v, n = look_at_basis(tuple(e - t for e, t in zip(eye, target)), up)
    return view_matrix(rotation_from_basis(u, v, n), eye)


def depth_opengl(near, far) -> tuple:
    """``(s_z, t_z) = (-(far+near)/(far-near), -2·far·near/(far-near))`` (glFrustum)."""
    return (simplify(-(far + near) / (far - near)), simplify(-2 * far * near / (far - near)))


def depth_cursus(near, far) -> tuple:
    """``(s_z, t_z) = ((near+far)/(near-far), -2·near·far/(near-far))``, boxed in §5.5.2."""
    return (simplify((near + far) / (near - far)), simplify(-2 * near * far / (near - far)))


def perspective(d, s_z, t_z) -> np.ndarray:
    """4×4 ``M_VC,PC = [[d,0,0,0],[0,d,0,0],[0,0,s_z,t_z],[0,0,-1,0]]`` (§5.5.2 ``M_p``).

    The syllabus writes ``d = -near``; OpenGL's glFrustum amounts to ``d = near``.
    """
    return mat([[d, 0, 0, 0], [0, d, 0, 0], [0, 0, s_z, t_z], [0, 0, -1, 0]])


def normalisation_translation(xwmin, xwmax, ywmin, ywmax) -> np.ndarray:
    """``T_n = translate(-(xwmax+xwmin)/2, -(ywmax+ywmin)/2, 0)`` (§5.5.2, "eerst een
    translatie")."""
    return translation(-(xwmax + xwmin) / 2, -(ywmax + ywmin) / 2, 0)


def normalisation_scaling(xwmin, xwmax, ywmin, ywmax) -> np.ndarray:
    """``S_n = scale(2/(xwmax-xwmin), 2/(ywmax-ywmin), 1)`` (§5.5.2, "en dan een schaling")."""
    return scaling(2 / (xwmax - xwmin), 2 / (ywmax - ywmin), 1)


def frustum(left, right, bottom, top, near, far) -> np.ndarray:
    """The matrix ``glFrustum`` multiplies onto the projection stack (OpenGL 2.1 spec §2.11.2)::

        [[2n/(r-l), 0, (r+l)/(r-l), 0], [0, 2n/(t-b), (t+b)/(t-b), 0],
         [0, 0, -(f+n)/(f-n), -2fn/(f-n)], [0, 0, -1, 0]]
    """
    return mat([[2 * near / (right - left), 0, (right + left) / (right - left), 0],
                [0, 2 * near / (top - bottom), (top + bottom) / (top - bottom), 0],
                [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
                [0, 0, -1, 0]])


def symmetric_frustum(fovy_deg, aspect, near, far) -> np.ndarray:
    """4×4 of ``gluPerspective(fovy, aspect, near, far)`` (§5.6.1): the symmetric special case
    of :func:`frustum`, ``top = near·tan(fovy/2)``, ``right = aspect·top``; floats."""
    top = near * math.tan(math.radians(fovy_deg) / 2)
    return frustum(-aspect * top, aspect * top, -top, top, near, far)


def ortho(left, right, bottom, top, near, far) -> np.ndarray:
    """4×4 of ``glOrtho`` (§5.5.1, §5.6.1): ``s = 2/(max-min)``, ``t = -(max+min)/(max-min)``
    per axis, with z from ``-near`` … ``-far`` onto -1 … +1::

        [[2/(r-l), 0, 0, -(r+l)/(r-l)], [0, 2/(t-b), 0, -(t+b)/(t-b)],
         [0, 0, -2/(f-n), -(f+n)/(f-n)], [0, 0, 0, 1]]
    """
    return mat([[2 / (right - left), 0, 0, -(right + left) / (right - left)],
                [0, 2 / (top - bottom), 0, -(top + bottom) / (top - bottom)],
                [0, 0, -2 / (far - near), -(far + near) / (far - near)],
                [0, 0, 0, 1]])


def viewport_matrix(width, height, x0=0, y0=0, depth_near=0, depth_far=1) -> np.ndarray:
    """4×4 ``M_NC,DC`` of ``glViewport(x0, y0, width, height)`` and ``glDepthRange`` (§5.5.3)::

        [[b/2, 0, 0, x0 + b/2], [0, h/2, 0, y0 + h/2],
         [0, 0, (f-n)/2, (f+n)/2], [0, 0, 0, 1]]

    With the default depth range ``(0, 1)``, DC z is the depth-buffer value.
    """
    half = 0.5
    if is_exact(width):
        import sympy as sp
        half = sp.Rational(1, 2)
    return mat([[width * half, 0, 0, x0 + width * half],
                [0, height * half, 0, y0 + height * half],
                [0, 0, (depth_far - depth_near) * half, (depth_far + depth_near) * half],
                [0, 0, 0, 1]])


def ortho2d(left, right, bottom, top) -> np.ndarray:
    """3×3 WC → NC of ``gluOrtho2D`` (§3.3): scale ``2/(r-l), 2/(t-b)`` after centring."""
    return mat([[2 / (right - left), 0, -(right + left) / (right - left)],
                [0, 2 / (top - bottom), -(top + bottom) / (top - bottom)],
                [0, 0, 1]])


def viewport2d(x0, y0, width, height) -> np.ndarray:
    """3×3 NC → DC of ``glViewport`` in 2D (§3.3): ``x_d = x0 + b/2·(x_n + 1)``."""
    import sympy as sp
    half_w, half_h = sp.Rational(width, 2), sp.Rational(height, 2)
    return mat([[half_w, 0, x0 + half_w], [0, half_h, y0 + half_h], [0, 0, 1]])


def product(*matrices) -> np.ndarray:
    out = matrices[0]
    for m in matrices[1:]:
        out = out @ m
    if out.dtype == object:
        out = np.array([[simplify(v) for v in row] for row in out], dtype=object)
    return out


def clip_plane(p1, p2, p3) -> tuple:
    """``(A, B, C, D)`` of the plane through three points, as ``glClipPlane`` takes it (§2.5).

    Normal ``(A, B, C) = (P2 - P1) × (P3 - P1)``; ``D`` from P1 lying in the plane.
    The kept half-space is ``Ax + By + Cz + D ≥ 0``.
    """
    a = tuple(q - p for p, q in zip(p1, p2))
    b = tuple(q - p for p, q in zip(p1, p3))
    normal = cross(a, b)
    return (*normal, -sum(n * c for n, c in zip(normal, p1)))
