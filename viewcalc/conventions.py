"""The three readings of the exercise, as a small registry (see CONVENTIONS.md).

- ``opengl``: what real OpenGL computes — ``gluLookAt`` (n from the origin
  towards the camera, right-handed VC) and ``glFrustum``.
- ``cursus``: the syllabus literally — §5.4's special cases with θ from
  ``tan θ``, and §5.5.2's ``M_p`` with ``-near`` on the diagonal.
- ``kijkrichting``: n along the viewing direction for every plane,
  ``R = diag(1,1,-1)·R_opengl``, with the syllabus's ``M_p``.

A convention only says how to build ``R`` and the perspective matrix; the
rest of the pipeline is shared.  Where a convention breaks down it says so in
:class:`Note` s, which :mod:`viewcalc.i18n` puts into words.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

from . import pipeline as pl


@dataclass(frozen=True)
class Note:
    """A remark on a solution: a message ``code`` (see ``i18n.NOTES``) and its parameters."""

    code: str
    params: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Theta:
    """θ of §5.4's special cases: ``tan θ = ratio`` (``formula`` says which coordinates).

    ``cos = 1/√(1 + tan²θ)`` and ``sin = tan θ · cos θ`` belong to the principal
    value θ = arctan(ratio) in (-90°, 90°), as a student computes them.
    """

    formula: str  # "y/x", "x/z" or "y/z"
    ratio: object
    radians: float
    sin: object
    cos: object

    @property
    def degrees(self) -> float:
        return math.degrees(self.radians)


@dataclass(frozen=True)
class ViewRotation:
    """``R`` (4×4) with its rows ``u``, ``v``, ``n``, θ, and any notes on how it was made."""

    R: object
    u: tuple
    v: tuple
    n: tuple
    theta: Theta
    notes: tuple = ()


#: tan θ per plane (§5.4): which camera coordinates (numerator, denominator).
THETA_AXES = {"xy": (1, 0), "xz": (0, 2), "yz": (1, 2)}
AXIS_NAMES = "xyz"


def theta_of(camera, plane: str) -> Theta:
    """θ as a student computes it: the principal value ``arctan(ratio)``, in (-90°, 90°)."""
    num, den = THETA_AXES[plane]
    ratio = pl.simplify(camera[num] / camera[den])
    cos = pl.simplify(1 / pl.sqrt(1 + ratio ** 2))
    return Theta(f"{AXIS_NAMES[num]}/{AXIS_NAMES[den]}", ratio, math.atan(float(ratio)),
                 pl.simplify(ratio * cos), cos)


def _flip_n(R):
    """``diag(1, 1, -1, 1) · R``: the third row (n) reversed, pointing where the camera looks."""
    out = R.copy()
    out[2, :3] = -out[2, :3]
    return out


def _rows(R) -> tuple:
    return tuple(tuple(R[i, :3]) for i in range(3))


def rotation_opengl(camera, plane: str) -> ViewRotation:
    """``R`` of ``gluLookAt(camera, 0, (0,1,0))``: rows u, v, n with n = C/|C| (§5.4, §5.6.2)."""
    u, v, n = pl.look_at_basis(camera)
    return ViewRotation(pl.rotation_from_basis(u, v, n), u, v, n, theta_of(camera, plane))


def rotation_kijkrichting(camera, plane: str) -> ViewRotation:
    """``R = diag(1,1,-1)·R_opengl``: n along the viewing direction, a left-handed VC (det −1)."""
    R = _flip_n(rotation_opengl(camera, plane).R)
    u, v, n = _rows(R)
    return ViewRotation(R, u, v, n, theta_of(camera, plane))


def rotation_cursus(camera, plane: str) -> ViewRotation:
    """§5.4's special cases, literally, with θ's ``sin`` and ``cos`` from :func:`theta_of`::

        xy, tan θ = y/x:  [[0, 0, -1], [-sin θ, cos θ, 0], [-cos θ, -sin θ, 0]]
        xz, tan θ = x/z:  [[cos θ, 0, -sin θ], [0, 1, 0], [-sin θ, 0, -cos θ]]
        yz, tan θ = y/z:  [[1, 0, 0], [0, cos θ, -sin θ], [0, sin θ, cos θ]]

    A student who takes θ = arctan(ratio) gets a θ in (-90°, 90°): with a
    negative coordinate in the denominator cos θ has the wrong sign and the
    camera no longer looks at the origin.  That case is computed as written
    and flagged with the note ``cursus_quadrant``.
    """
    theta = theta_of(camera, plane)
    sin, cos = theta.sin, theta.cos
    rows = {
        "xy": [[0, 0, -1], [-sin, cos, 0], [-cos, -sin, 0]],
        "xz": [[cos, 0, -sin], [0, 1, 0], [-sin, 0, -cos]],
        "yz": [[1, 0, 0], [0, cos, -sin], [0, sin, cos]],
    }[plane]
    R = pl.mat([r + [0] for r in rows] + [[0, 0, 0, 1]])
    # What the syllabus means: its own n-direction convention with the right quadrant.
    intended = rotation_opengl(camera, plane).R
    if plane != "yz":
        intended = _flip_n(intended)
    notes = ()
    if any(_differs(a, b) for a, b in zip(R.flat, intended.flat)):
        den = THETA_AXES[plane][1]
        notes = (Note("cursus_quadrant", {"formula": theta.formula,
                                          "axis": AXIS_NAMES[den],
                                          "value": camera[den]}),)
    u, v, n = _rows(R)
    return ViewRotation(R, u, v, n, theta, notes)


def _differs(a, b) -> bool:
    if pl.is_exact(a) or pl.is_exact(b):
        return pl.simplify(a - b) != 0  # canonical for sums of rational multiples of √k
    return abs(a - b) > 1e-12


@dataclass(frozen=True)
class Convention:
    """How one reading builds ``R`` and ``M_VC,PC``; the rest of the pipeline is shared.

    ``projection_d(near)`` is the diagonal entry ``d`` of ``M_p``; ``depth``
    gives ``(s_z, t_z)``; ``notes(plane)`` are the remarks that always apply.
    ``formulas`` hold the same in words, for the worked solution.
    """

    name: str
    view_rotation: Callable
    projection_d: Callable
    depth: Callable
    formulas: dict
    plane_notes: dict = field(default_factory=dict)

    def notes(self, plane: str) -> list:
        return [Note(code) for code in self.plane_notes.get(plane, ())]


_OPENGL_FORMULAS = {"d": "near", "s_z": "-(far+near)/(far-near)",
                    "t_z": "-2·far·near/(far-near)", "n": "C/|C|"}
_CURSUS_FORMULAS = {"d": "-near", "s_z": "(near+far)/(near-far)",
                    "t_z": "-2·near·far/(near-far)"}

CONVENTIONS = {
    "opengl": Convention("opengl", rotation_opengl, lambda near: near, pl.depth_opengl,
                         _OPENGL_FORMULAS),
    "cursus": Convention(
        "cursus", rotation_cursus, lambda near: -near, pl.depth_cursus,
        dict(_CURSUS_FORMULAS, n="§5.4"),
        plane_notes={"xy": ("cursus_left_handed",), "xz": ("cursus_left_handed",),
                     "yz": ("cursus_yz_mismatch",)}),
    "kijkrichting": Convention(
        "kijkrichting", rotation_kijkrichting, lambda near: -near, pl.depth_cursus,
        dict(_CURSUS_FORMULAS, n="-C/|C|"),
        plane_notes={p: ("kijkrichting",) for p in ("xy", "xz", "yz")}),
}
