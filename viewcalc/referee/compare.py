"""The engine's ``opengl`` solution against OpenGL's own numbers: pure functions.

Each check takes the engine's floats (a :class:`~viewcalc.solution.Solution`
with ``exact=False``) and a :class:`~viewcalc.referee.probe.Reading`, and
returns a :class:`~viewcalc.referee.verdict.CheckResult` with the largest
deviation.  Deviations are relative, with a floor of one unit:

- matrix entries: ``|gl − engine| / max(1, |engine|)``;
- window coordinates: ``|Δx_w| / b``, ``|Δy_w| / h`` (relative to the viewport,
  which is what a float32 error in NC becomes), depth ``|Δz_w|`` (range 0…1).

Mesa rounds its inputs to 32-bit floats (ε ≈ 6e-8), computes glFrustum and the
vertices in float32 and keeps 24 bits of depth (step 6e-8).  :data:`TOLERANCE`
= 1e-6 leaves room for a few roundings; glFrustum's differences ``r − l``,
``t − b``, ``f − n`` magnify the input rounding by :func:`frustum_condition`, so
a student's tolerance is ``TOLERANCE · κ`` (κ ≈ 1.3 for the class table).
"""
from __future__ import annotations

import math

import numpy as np

from ..pipeline import to_float
from .verdict import CheckResult

TOLERANCE = 1e-6
#: llvmpipe snaps window coordinates to 1/256 pixel (8 sub-pixel bits), rounding to the
#: nearest: a point this close to a pixel edge (plus the tolerance) may light either side.
PIXEL_EDGE = 1 / 256
#: A point whose NC lies within CLIP_EDGE · tolerance of a face of the cube [-1, 1]³
#: may be clipped by GL's float32 clip test or not.
CLIP_EDGE = 10


def frustum_condition(window, near: float, far: float) -> float:
    """``κ = max(1, (|l|+|r|)/(r−l), (|b|+|t|)/(t−b), (f+n)/(f−n))``: how much glFrustum's
    differences magnify a relative rounding of its arguments (§5.5.2's matrix)."""
    left, right, bottom, top = window
    return max(1.0, (abs(left) + abs(right)) / (right - left),
               (abs(bottom) + abs(top)) / (top - bottom), (far + near) / (far - near))


def tolerance_of(student) -> float:
    """``TOLERANCE · κ`` for one student (see :func:`frustum_condition`)."""
    window = [to_float(getattr(student, k)) for k in ("xwmin", "xwmax", "ywmin", "ywmax")]
    return TOLERANCE * frustum_condition(window, to_float(student.near), to_float(student.far))


def deviation(gl, engine) -> float:
    """``max |gl − engine| / max(1, |engine|)`` over all entries."""
    gl, engine = np.asarray(gl, dtype=float), np.asarray(engine, dtype=float)
    return float((np.abs(gl - engine) / np.maximum(1.0, np.abs(engine))).max())


def _rows(m) -> list:
    return np.asarray(m, dtype=float).tolist()


def check_matrix(name: str, gl, engine, tol: float) -> CheckResult:
    """A 4×4 matrix read from GL (row-major) against the engine's."""
    dev = deviation(gl, engine)
    return CheckResult(name, dev, dev <= tol, tol, {"gl": _rows(gl), "engine": _rows(engine)})


def viewport_from_gl(viewport, depth_range) -> np.ndarray:
    """``M_NC,DC`` as the GL spec (2.1, §2.11.1) defines it from ``GL_VIEWPORT (x0, y0, w, h)``
    and ``GL_DEPTH_RANGE (n, f)``: ``x_w = w/2·x_nc + x0 + w/2``, ``y_w = h/2·y_nc + y0 + h/2``,
    ``z_w = (f−n)/2·z_nc + (n+f)/2`` — written out here, independently of the engine."""
    x0, y0, w, h = viewport
    n, f = depth_range
    return np.array([[w / 2, 0, 0, x0 + w / 2], [0, h / 2, 0, y0 + h / 2],
                     [0, 0, (f - n) / 2, (n + f) / 2], [0, 0, 0, 1]], dtype=float)


def check_viewport(reading, engine_nc_dc, tol: float) -> CheckResult:
    gl = viewport_from_gl(reading.viewport, reading.depth_range)
    dev = deviation(gl, engine_nc_dc)
    return CheckResult("viewport", dev, dev <= tol, tol,
                       {"viewport": list(reading.viewport),
                        "depth_range": list(reading.depth_range),
                        "gl": _rows(gl), "engine": _rows(engine_nc_dc)})


def near_clip_face(point, tol: float) -> bool:
    """The engine's NC lies within ``CLIP_EDGE · tol`` of a face of the view volume: GL's
    float32 clip test may go either way."""
    return point.projected and any(abs(abs(float(c)) - 1) <= CLIP_EDGE * tol
                                   for c in point.nc[:3])


def window_deviation(gl_xyz, dc, b: int, h: int) -> float:
    """``max(|Δx_w|/b, |Δy_w|/h, |Δz_w|)``."""
    return max(abs(gl_xyz[0] - float(dc[0])) / b, abs(gl_xyz[1] - float(dc[1])) / h,
               abs(gl_xyz[2] - float(dc[2])))


def _engine_dc(point) -> list | None:
    return None if point.dc is None else [float(c) for c in point.dc[:3]]


def check_feedback(name: str, gl_vertex, point, b: int, h: int, tol: float) -> CheckResult:
    """GL's ``GL_3D`` feedback vertex against the engine's DC: present exactly when the
    engine calls the point inside (either way on a face of the cube), and then equal.
    A mismatch names its ``problem`` in the detail."""
    detail = {"gl": None if gl_vertex is None else list(gl_vertex),
              "engine": _engine_dc(point), "engine_inside": point.inside,
              "gl_clipped": gl_vertex is None}
    either = near_clip_face(point, tol)
    dev = 0.0
    if gl_vertex is None:
        if point.inside and not either:
            detail["problem"] = "clipped_in_gl"
    elif point.dc is None:
        detail["problem"] = "lit_without_projection"
    else:
        dev = window_deviation(gl_vertex, point.dc, b, h)
        if not point.inside and not either:
            detail["problem"] = "not_clipped_in_gl"
    return CheckResult(name, dev, dev <= tol and "problem" not in detail, tol, detail)


def pixel_candidates(coord: float, size: int, tol: float) -> tuple[set, bool]:
    """The pixels (columns or rows) a point at window coordinate ``coord`` may light, and
    whether lighting none is also right (a candidate lies outside ``0 … size−1``).

    GL lights pixel ``i`` for a coordinate in ``[i, i+1)``; within
    ``PIXEL_EDGE + tol·size`` of an integer ``k`` either ``k−1`` or ``k`` is right."""
    nearest = round(coord)
    if abs(coord - nearest) <= PIXEL_EDGE + tol * size:
        wanted = {nearest - 1, nearest}
    else:
        wanted = {math.floor(coord)}
    inside = {i for i in wanted if 0 <= i < size}
    return inside, inside != wanted


def _miss(pixel: int, coord: float, candidates: set, size: int) -> float:
    """0 for a candidate pixel, else how far ``coord`` lies outside ``[pixel, pixel+1)``,
    relative to ``size``."""
    if pixel in candidates:
        return 0.0
    return max(0.0, pixel - coord, coord - (pixel + 1)) / size


def check_pixel(name: str, lit: list, point, b: int, h: int, tol: float) -> CheckResult:
    """The pixels one GL_POINT lit in a ``b × h`` buffer against the engine's DC: the single
    pixel ``(⌊x_DC⌋, ⌊y_DC⌋)`` with depth ``z_DC`` when inside, none when clipped.
    The deviation is the depth's, and how far DC lies outside a wrongly lit pixel."""
    detail = {"gl": [[p.x, p.y, p.depth] for p in lit], "engine": _engine_dc(point),
              "engine_inside": point.inside}
    if point.dc is None:
        if lit:
            detail["problem"] = "lit_without_projection"
        return CheckResult(name, 0.0, not lit, tol, detail)
    x_dc, y_dc, z_dc = detail["engine"]
    xs, x_none = pixel_candidates(x_dc, b, tol)
    ys, y_none = pixel_candidates(y_dc, h, tol)
    either = near_clip_face(point, tol)
    detail["expected"] = sorted([x, y] for x in xs for y in ys) if point.inside or either else []
    dev = max((max(_miss(p.x, x_dc, xs, b), _miss(p.y, y_dc, ys, h), abs(p.depth - z_dc))
               for p in lit), default=0.0)
    if not lit:
        if point.inside and not (x_none or y_none or either):
            detail["problem"] = "no_pixel"
    elif not point.inside and not either:
        detail["problem"] = "not_clipped_in_gl"
    elif len(lit) > 1:
        detail["problem"] = "several_pixels"
    elif lit[0].x not in xs or lit[0].y not in ys:
        detail["problem"] = "wrong_pixel"
    return CheckResult(name, dev, dev <= tol and "problem" not in detail, tol, detail)


def opengl_checks(sol, reading) -> list:
    """All engine-vs-GL checks for one student's ``opengl`` solution."""
    b, h = sol.student.b, sol.student.h
    tol = tolerance_of(sol.student)
    checks = [check_matrix("modelview", reading.modelview, sol.matrices["WC_VC"], tol),
              check_matrix("projection", reading.projection, sol.matrices["VC_NC"], tol),
              check_viewport(reading, sol.matrices["NC_DC"], tol)]
    for name, point in sol.points.items():
        checks.append(check_feedback(f"feedback {name}", reading.feedback[name], point, b, h,
                                     tol))
        checks.append(check_pixel(f"pixel {name}", reading.pixels[name], point, b, h, tol))
    return checks
