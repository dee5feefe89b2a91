"""What makes a row of a class table a good exercise (issue 11): the ranges and the checks.

The assignment's own table (the bundled ``students.csv``, 2018-19) sets the kind of numbers:
cameras on the integer grid 2…5 in exactly one coordinate plane, window bounds in halves
(``xwmin`` −2.5…−1, ``xwmax`` 2…4.5, ``ywmin`` −2.5…−0.5, ``ywmax`` 1…3.5), ``near`` 1…4 in
halves, ``far`` 11…15, viewports of 300, 400 or 500 pixels a side. Measured on that table: 6 xy,
9 xz and 9 yz cameras; all 48 points inside the view volume; κ 1.17…1.73.

A row passes :func:`problems` when (CONVENTIONS.md, the referee's :mod:`~viewcalc.referee.compare`)

- the camera lies in exactly one coordinate plane, off the axes, ``far > near``;
- each point lies at least :data:`MIN_DEPTH` in front of or behind the camera's plane (h);
- no NC coordinate lies within :data:`DECIDABLE` of a face of the cube: the student, rounding
  to 4 digits, can tell inside from outside (GL's own float32 doubt is far smaller);
- no DC x or y lies within 1/256 pixel (llvmpipe's snapping) plus the referee's tolerance of a
  pixel edge: GL may light either pixel, the student cannot know which;
- P1's and P2's NC z differ by at least :data:`DECIDABLE` (unless ties are allowed): "which
  point is closest" has an answer (2018-19's student 13, Lerner, has an exact tie);
- glFrustum's conditioning κ (the referee's :func:`~viewcalc.referee.compare.frustum_condition`)
  is at most :data:`MAX_KAPPA`.

Pure float arithmetic with numpy (``opengl`` convention, the formulas of §5.4–§5.5.3); the rows
written are checked again by the table reader and against real OpenGL by the referee.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import pipeline
from ..referee.compare import PIXEL_EDGE, TOLERANCE, frustum_condition
from ..table import DEFAULT_P1, DEFAULT_P2

PLANES = ("xy", "xz", "yz")
#: The axis that is zero for each plane.
ZERO_AXIS = {"xy": 2, "xz": 1, "yz": 0}

CAMERA_GRID = (2, 3, 4, 5)
VIEWPORT_SIZES = (300, 400, 500)
XWMIN = (-2.5, -2.0, -1.5, -1.0)
XWMAX = (2.0, 2.5, 3.0, 3.5, 4.0, 4.5)
YWMIN = (-2.5, -2.0, -1.5, -1.0, -0.5)
YWMAX = (1.0, 1.5, 2.0, 2.5, 3.0, 3.5)
NEAR = (1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0)
FAR = (11.0, 12.0, 13.0, 14.0, 15.0)

#: Margin that a student rounding to 4 significant digits can see (NC units).
DECIDABLE = 0.005
#: Least distance of a point from the camera's plane, |h| = |z_VC| (world units).
MIN_DEPTH = 0.5
MAX_KAPPA = 2.0


@dataclass(frozen=True)
class Row:
    """One student's numbers (floats; halves and integers are exact in binary)."""

    b: int
    h: int
    camera: tuple
    window: tuple  # xwmin, xwmax, ywmin, ywmax
    near: float
    far: float
    plane: str
    p1: tuple | None = None  # None: the assignment's points (a table of another year may differ)
    p2: tuple | None = None

    @property
    def points(self) -> dict:
        return {"P1": np.array(self.p1 or DEFAULT_P1, dtype=float),
                "P2": np.array(self.p2 or DEFAULT_P2[self.plane], dtype=float)}

    @property
    def kappa(self) -> float:
        return frustum_condition(self.window, self.near, self.far)

    def key(self) -> tuple:
        """The row's numbers: two rows with the same key are the same exercise."""
        return (self.b, self.h, *self.camera, *self.window, self.near, self.far,
                *(c for p in self.points.values() for c in p))


@dataclass(frozen=True)
class Evaluation:
    """A row worked out in floats: per point VC, NC, DC (None without projection), the
    matrices, and whether each point is inside the view volume."""

    matrices: tuple
    vc: dict
    nc: dict
    dc: dict

    def inside(self, point: str) -> bool:
        nc = self.nc[point]
        return nc is not None and bool(np.all(np.abs(nc[:3]) <= 1))

    def answers_key(self) -> tuple:
        """Every answer to 4 significant digits, as a student writes it down."""
        values = [*(m.ravel() for m in self.matrices)]
        for p in ("P1", "P2"):
            values += [self.vc[p], *(v for v in (self.nc[p], self.dc[p]) if v is not None)]
        flat = np.concatenate(values)
        return tuple(f"{x:.4g}" for x in np.where(np.abs(flat) < 1e-9, 0.0, flat))


def evaluate(row: Row) -> Evaluation:
    """The ``opengl`` pipeline for ``row`` in floats, with :mod:`viewcalc.pipeline`'s own
    functions: gluLookAt, glFrustum's two factors, glViewport (§5.4–§5.5.3)."""
    wc_vc = pipeline.view_matrix(pipeline.rotation_from_basis(
        *pipeline.look_at_basis(row.camera)), row.camera)
    vc_pc = pipeline.perspective(row.near, *pipeline.depth_opengl(row.near, row.far))
    pc_nc = (pipeline.normalisation_scaling(*row.window)
             @ pipeline.normalisation_translation(*row.window))
    nc_dc = pipeline.viewport_matrix(row.b, row.h)
    vc, nc, dc = {}, {}, {}
    for name, wc in row.points.items():
        vc[name] = wc_vc @ wc
        pc = pipeline.dehomogenise(vc_pc @ vc[name])
        nc[name] = None if pc is None else pc_nc @ pc
        dc[name] = None if pc is None else nc_dc @ nc[name]
    return Evaluation((wc_vc, vc_pc, pc_nc, nc_dc), vc, nc, dc)


def _near_pixel_edge(coord: float, size: int, tol: float) -> bool:
    return abs(coord - round(coord)) <= PIXEL_EDGE + tol * size


def problems(row: Row, evaluation: Evaluation, allow_ties: bool = False) -> list[str]:
    """Codes of the rules ``row`` breaks (empty: a good exercise); see the module text."""
    out = []
    zeros = [i for i, x in enumerate(row.camera) if x == 0]
    if zeros != [ZERO_AXIS[row.plane]]:
        out.append("camera_plane")
    if not row.far > row.near > 0:
        out.append("near_far")
    kappa = row.kappa
    if kappa > MAX_KAPPA:
        out.append("kappa")
    tol = TOLERANCE * kappa
    for name in ("P1", "P2"):
        nc, dc = evaluation.nc[name], evaluation.dc[name]
        if abs(evaluation.vc[name][2]) < MIN_DEPTH or nc is None:
            out.append("depth")
            continue
        if np.any(np.abs(np.abs(nc[:3]) - 1) < DECIDABLE):
            out.append("face")
        if _near_pixel_edge(dc[0], row.b, tol) or _near_pixel_edge(dc[1], row.h, tol):
            out.append("pixel_edge")
    z = [evaluation.nc[p] for p in ("P1", "P2")]
    if not allow_ties and all(v is not None for v in z) and abs(z[0][2] - z[1][2]) < DECIDABLE:
        out.append("tie")
    return out


def row_of_student(student) -> Row:
    """A class table's :class:`~viewcalc.table.Student` as a float :class:`Row` (for --avoid)."""
    window = tuple(float(getattr(student, k)) for k in ("xwmin", "xwmax", "ywmin", "ywmax"))
    return Row(student.b, student.h, tuple(float(c) for c in student.camera), window,
               float(student.near), float(student.far), student.plane,
               tuple(float(c) for c in student.p1), tuple(float(c) for c in student.p2))


def number_text(x: float) -> str:
    """As the assignment's table writes its numbers: ``5.0``, ``-2.5``."""
    return f"{x:.1f}" if math.isclose(x * 2, round(x * 2)) else repr(x)
