"""The ``cursus`` and ``kijkrichting`` readings against ``opengl``: pure functions.

Two things per student (CONVENTIONS.md, "Convention cursus"):

- :func:`relation_checks`: the relations that must hold, as checks —
  ``kijkrichting`` (every plane): ``R = diag(1,1,−1)·R_gluLookAt``, VC z and PC_h
  negated, PC, NC and DC equal to OpenGL's; ``cursus`` with an xy or xz camera
  (positive coordinates): det R = −1 and the same; ``cursus`` with a yz camera:
  R is gluLookAt's (so VC equals OpenGL's), PC_h's x and y are negated and every
  point in front of the camera gets NC z > 1.  These hold between two float64
  pipelines (:data:`ENGINE_TOLERANCE`).  Where GL has the number too (the
  modelview for gluLookAt's R, the feedback vertex for OpenGL's DC) the other
  convention is also held against GL (checks ``cursus GL``, ``kijkrichting GL``).
  A camera with a negative coordinate breaks §5.4's special cases (the engine's
  ``cursus_quadrant`` note): no cursus relation is claimed then.
- :func:`departure`: every matrix entry and point coordinate by which a convention
  parts from OpenGL (negated or different), with the engine's notes saying why.
"""
from __future__ import annotations

import numpy as np

from .compare import deviation, tolerance_of, window_deviation
from ..conventions import Note
from .verdict import CheckResult, Departure, Difference

#: Two float64 pipelines of a dozen operations agree far better than this.
ENGINE_TOLERANCE = 1e-9
AXES = ("x", "y", "z", "h")
FLIP_Z = np.array([1.0, 1.0, -1.0, 1.0])


def _f(values) -> np.ndarray:
    return np.asarray(values, dtype=float)


def _equal(label: str, other, opengl) -> tuple:
    return (label, deviation(_f(other), _f(opengl)))


def _same_projection(name: str, p_other, p_gl) -> list:
    if not (p_gl.projected and p_other.projected):
        # h = 0 exactly in one, a float rounding of 0 in the other: both must be clipped
        return [(f"{name} h = 0: outside in both", 0.0 if not (p_gl.inside or p_other.inside)
                 else 1.0)]
    return [_equal(f"{name} PC, NC, DC = OpenGL",
                   np.concatenate([_f(p_other.pc), _f(p_other.nc), _f(p_other.dc)]),
                   np.concatenate([_f(p_gl.pc), _f(p_gl.nc), _f(p_gl.dc)]))]


def _left_handed(sol, sol_gl, label_r: str, r_expected) -> list:
    """The relations of a reading with n along the viewing direction (det R = −1)."""
    out = [_equal(label_r, sol.matrices["R"], r_expected),
           ("det R = −1", abs(float(np.linalg.det(_f(sol.matrices["R"])[:3, :3])) + 1))]
    for name, p in sol.points.items():
        q = sol_gl.points[name]
        out.append(_equal(f"{name} VC = (x, y, −z) OpenGL", p.vc, _f(q.vc) * FLIP_Z))
        out.append(_equal(f"{name} PC_h = −PC_h OpenGL", p.pc_h, -_f(q.pc_h)))
        out += _same_projection(name, p, q)
    return out


def _cursus_yz(sol, sol_gl) -> list:
    out = [_equal("R = R gluLookAt", sol.matrices["R"], sol_gl.matrices["R"])]
    for name, p in sol.points.items():
        q = sol_gl.points[name]
        out.append(_equal(f"{name} VC = VC OpenGL", p.vc, q.vc))
        out.append(_equal(f"{name} PC_h (x, y, h) = (−x, −y, h) OpenGL",
                          _f(p.pc_h)[[0, 1, 3]], _f(q.pc_h)[[0, 1, 3]] * [-1, -1, 1]))
        if float(p.vc[2]) < 0 and p.projected:  # in front of the camera
            out.append((f"{name} NC z > 1", max(0.0, 1.0 - float(p.nc[2]))))
    return out


def _against_gl(sol, reading, with_modelview: bool) -> list:
    """``sol``'s numbers that GL computes too: the modelview (when ``sol`` claims gluLookAt's
    R) and the DC of every point GL did not clip (when ``sol`` claims OpenGL's DC)."""
    out = []
    if with_modelview:
        out.append(("M_WC,VC = GL modelview", deviation(reading.modelview, sol.matrices["WC_VC"])))
    else:
        b, h = sol.student.b, sol.student.h
        for name, p in sol.points.items():
            vertex = reading.feedback.get(name)
            if vertex is not None and p.projected:
                out.append((f"{name} DC = GL feedback", window_deviation(vertex, p.dc, b, h)))
    return out


def _check(name: str, assertions: list, tol: float) -> CheckResult:
    failed = [label for label, dev in assertions if not dev <= tol]
    return CheckResult(name, max(dev for _, dev in assertions), not failed, tol,
                       {"relations": [label for label, _ in assertions], "failed": failed})


def relation_checks(solutions: dict, reading=None) -> list:
    """Checks of ``cursus`` and ``kijkrichting`` against ``opengl`` (named after the
    convention) and against GL's ``reading`` where GL has the number (``… GL``)."""
    sol_gl, cursus, kijk = (solutions[c] for c in ("opengl", "cursus", "kijkrichting"))
    r_flipped = np.diag(FLIP_Z) @ _f(sol_gl.matrices["R"])
    claims = [(kijk, _left_handed(kijk, sol_gl, "R = diag(1, 1, −1)·R gluLookAt", r_flipped),
               False)]
    if not any(n.code == "cursus_quadrant" for n in cursus.notes):
        if cursus.plane == "yz":
            claims.append((cursus, _cursus_yz(cursus, sol_gl), True))
        else:
            claims.append((cursus, _left_handed(cursus, sol_gl,
                                                "R = diag(1, 1, −1)·R gluLookAt", r_flipped),
                           False))
    checks = []
    for sol, assertions, yz in claims:
        checks.append(_check(sol.convention, assertions, ENGINE_TOLERANCE))
        gl_assertions = _against_gl(sol, reading, yz) if reading is not None else []
        if gl_assertions:
            checks.append(_check(f"{sol.convention} GL", gl_assertions,
                                 tolerance_of(sol.student)))
    return checks


def _entries(names, other: list, opengl: list) -> tuple:
    """The entries (named by ``names``) where ``other`` parts from ``opengl``: negated, or
    differs."""
    out = []
    for at, o, g in zip(names, other, opengl):
        scale = ENGINE_TOLERANCE * max(1.0, abs(g))
        if abs(o - g) > scale:
            out.append({"at": at, "relation": "negated" if abs(o + g) <= scale else "differs",
                        "opengl": g, "other": o})
    return tuple(out)


def _difference(item: str, other, opengl, names) -> Difference | None:
    if other is None or opengl is None:
        if other is None and opengl is None:
            return None
        return Difference(item, ({"at": "", "relation": "differs",
                                  "opengl": None if opengl is None else _f(opengl).tolist(),
                                  "other": None if other is None else _f(other).tolist()},))
    # plain floats (tolist): numpy's scalars cost more than the test on them
    entries = _entries(names, _f(other).ravel().tolist(), _f(opengl).ravel().tolist())
    return Difference(item, entries) if entries else None


def plain_note(note: Note) -> Note:
    """A note with JSON-ready parameters (sympy numbers become floats)."""
    return Note(note.code, {k: v if isinstance(v, (str, int, float)) else float(v)
                            for k, v in note.params.items()})


MATRIX_ENTRIES = tuple(f"({i},{j})" for i in range(1, 5) for j in range(1, 5))


def departure(sol, sol_gl) -> Departure:
    """Where ``sol`` (cursus or kijkrichting) parts from ``sol_gl`` (opengl), and why."""
    found = [_difference(key, sol.matrices[key], sol_gl.matrices[key], MATRIX_ENTRIES)
             for key in sol_gl.matrices]
    for name, p in sol.points.items():
        q = sol_gl.points[name]
        for attr, label in (("vc", "VC"), ("pc_h", "PC_h"), ("pc", "PC"), ("nc", "NC"),
                            ("dc", "DC")):
            found.append(_difference(f"{name}.{label}", getattr(p, attr), getattr(q, attr), AXES))
        if p.inside != q.inside:
            found.append(Difference(f"{name}.inside", ({"at": "inside", "relation": "differs",
                                                        "opengl": q.inside,
                                                        "other": p.inside},)))
    notes = tuple(plain_note(n) for n in sol.notes if n.code != "no_projection")
    return Departure(sol.convention, tuple(d for d in found if d is not None), notes)
