"""One student's whole Deel 1 exercise in one convention: :func:`solve` → :class:`Solution`.

Pure: it takes a :class:`~viewcalc.table.Student` and returns numbers
(exact sympy values for the worked solution, floats for bulk output), built
from :mod:`viewcalc.pipeline`'s functions and a convention of
:mod:`viewcalc.conventions`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .conventions import CONVENTIONS, Note, ViewRotation
from .pipeline import (dehomogenise, is_exact, normalisation_scaling, normalisation_translation,
                       perspective, product, to_float, transform, translation, vec, view_matrix,
                       viewport_matrix)
from .table import Student

@dataclass(frozen=True)
class Violation:
    """An NC coordinate outside [-1, 1]: ``axis`` x/y/z, its ``value`` and the ``bound`` broken."""

    axis: str
    value: object
    bound: int


@dataclass
class PointResult:
    """One point through the pipeline.  ``pc``, ``nc``, ``dc`` are ``None`` without projection."""

    name: str
    wc: np.ndarray
    vc: np.ndarray
    pc_h: np.ndarray
    pc: np.ndarray | None
    nc: np.ndarray | None
    dc: np.ndarray | None
    violations: tuple = ()

    @property
    def projected(self) -> bool:
        return self.pc is not None

    @property
    def inside(self) -> bool:
        return self.projected and not self.violations


@dataclass
class Solution:
    """A student's worked exercise in one convention; exact or float entries throughout."""

    student: Student
    convention: str
    exact: bool
    view: ViewRotation
    s_z: object
    t_z: object
    matrices: dict
    points: dict
    closest: str
    notes: list = field(default_factory=list)
    verification: object = None  # filled in by viewcalc.referee when it has checked

    @property
    def plane(self) -> str:
        return self.student.plane


def student_parameters(student: Student, exact: bool) -> dict:
    """The student's numbers (the table's ``Fraction``) as sympy rationals or as floats."""
    if exact:
        import sympy as sp  # here: the float solves (the grader's) need no sympy
        conv = sp.Rational
    else:
        conv = to_float
    return {
        "camera": tuple(conv(c) for c in student.camera),
        "window": tuple(conv(getattr(student, k)) for k in ("xwmin", "xwmax", "ywmin", "ywmax")),
        "near": conv(student.near), "far": conv(student.far),
        "b": conv(student.b), "h": conv(student.h),
        "points": {k: vec([conv(c) for c in p]) for k, p in student.points.items()},
    }


def _tolerance(value) -> float:
    return 0 if is_exact(value) else 1e-12 * max(1.0, abs(value))


def violations(nc: np.ndarray) -> tuple:
    """The NC coordinates outside the cube ``[-1, 1]³`` (view volume after normalisation)."""
    out = []
    for axis, value in zip("xyz", nc[:3]):
        if abs(float(value)) < 1 - 1e-9:  # well inside: no need for sympy's slower exact test
            continue
        if value < -1 - _tolerance(value):
            out.append(Violation(axis, value, -1))
        elif value > 1 + _tolerance(value):
            out.append(Violation(axis, value, 1))
    return tuple(out)


def run_point(name: str, wc, view_mat, vc_pc, pc_nc, nc_dc) -> PointResult:
    """WC → VC → PC_h → PC → NC → DC for one point (§5.3's pipeline)."""
    vc = transform(view_mat, wc)
    pc_h = transform(vc_pc, vc)
    pc = dehomogenise(pc_h)
    if pc is None:
        return PointResult(name, wc, vc, pc_h, None, None, None)
    nc = transform(pc_nc, pc)
    dc = transform(nc_dc, nc)
    return PointResult(name, wc, vc, pc_h, pc, nc, dc, violations(nc))


def closest_point(points: dict) -> str:
    """``'P1'``, ``'P2'`` or ``'equal'``: the smaller NC z is closer to the camera.

    A point without projection cannot be judged on NC z; the other one is named.
    """
    p1, p2 = points["P1"], points["P2"]
    if not p1.projected or not p2.projected:
        return "P1" if p1.projected else "P2" if p2.projected else "equal"
    z1, z2 = p1.nc[2], p2.nc[2]
    f1, f2 = float(z1), float(z2)
    if abs(f1 - f2) > 1e-9:  # far apart: floats decide (sympy's exact test is slow)
        return "P1" if f1 < f2 else "P2"
    if abs(z1 - z2) <= _tolerance(z1):
        return "equal"
    return "P1" if z1 < z2 else "P2"


def solve(student: Student, convention: str = "opengl", exact: bool = True) -> Solution:
    """The whole Deel 1 exercise for ``student`` in ``convention`` (see CONVENTIONS.md)."""
    conv = CONVENTIONS[convention]
    par = student_parameters(student, exact)
    view = conv.view_rotation(par["camera"], student.plane)
    s_z, t_z = conv.depth(par["near"], par["far"])
    vc_pc = perspective(conv.projection_d(par["near"]), s_z, t_z)
    t_n = normalisation_translation(*par["window"])
    s_n = normalisation_scaling(*par["window"])
    pc_nc = product(s_n, t_n)
    view_mat = view_matrix(view.R, par["camera"])
    matrices = {
        "T": translation(*(-c for c in par["camera"])),
        "R": view.R,
        "WC_VC": view_mat,
        "VC_PC": vc_pc,
        "T_n": t_n,
        "S_n": s_n,
        "PC_NC": pc_nc,
        "VC_NC": product(pc_nc, vc_pc),
        "NC_DC": viewport_matrix(par["b"], par["h"]),
    }
    points = {name: run_point(name, wc, view_mat, vc_pc, pc_nc, matrices["NC_DC"])
              for name, wc in par["points"].items()}
    notes = list(view.notes) + conv.notes(student.plane)
    for p in points.values():
        if not p.projected:
            notes.append(Note("no_projection", {"point": p.name}))
    return Solution(student=student, convention=convention, exact=exact, view=view,
                    s_z=s_z, t_z=t_z, matrices=matrices, points=points,
                    closest=closest_point(points), notes=notes)
