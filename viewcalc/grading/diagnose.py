"""Named mistakes: what each classic slip produces, so a wrong answer can be recognised.

Each predictor takes the right answers (per convention, the chosen one first)
and the student's own values, and returns what the mistake gives, per item.
A wrong item whose given value equals a prediction gets that mistake's name::

    forgot_divide         PC = PC_h (no division by h), or NC = PC_NC·PC_h        (§5.5.2)
    viewport_homogeneous  DC = NC_DC·(PC_NC·PC_h) or NC_DC·PC_h: viewport before the division
    tr_order              M = T·R instead of R·T                                   (§5.4)
    transposed            a matrix written column by column (as glGetDoublev returns it)
    degrees_radians       R with cos θ, sin θ of θ in the wrong unit: cos(θ°) in radian
                          mode, or cos(θ rad) in degree mode                       (§5.4)
    closest_inverted      the other point named: the larger NC z taken as closer

and, from the value itself: ``coarse_rounding`` (right to 1–3 significant
digits only) and ``single_entry`` (one entry off, a typo).  Pure.
"""
from __future__ import annotations

import math

import numpy as np

from . import items as it
from .compare import Tolerance, close, coarsely_rounded, shaped_expected, wrong_cells

#: The mistakes recognised from a predicted value, in the order they are tried.
PREDICTED = ("forgot_divide", "viewport_homogeneous", "tr_order", "transposed",
             "degrees_radians", "closest_inverted")
#: Mistakes read from the given value alone; they earn partial credit (see :mod:`.score`).
VALUE_MISTAKES = ("coarse_rounding", "single_entry")
#: Remarks on the whole submission (``copied``: :mod:`.copies`).
SUBMISSION_REMARKS = ("mixed_conventions", "yz_literal_near", "copied")
ALL = PREDICTED + VALUE_MISTAKES + SUBMISSION_REMARKS


def rotation_form(plane: str, convention: str, cos: float, sin: float) -> np.ndarray:
    """4×4 ``R`` of §5.4's special case for ``plane`` in ``convention``, for any ``cos``, ``sin``::

        xy: [[0, 0, -1], [-sin, cos, 0], [-cos, -sin, 0]]     (cursus, kijkrichting)
        xz: [[cos, 0, -sin], [0, 1, 0], [-sin, 0, -cos]]      (cursus, kijkrichting)
        yz: [[1, 0, 0], [0, cos, -sin], [0, sin, cos]]         (cursus, opengl)

    the third row negated otherwise (n towards the camera in ``opengl``, along
    the viewing direction in ``kijkrichting``).  At the true θ this is the
    engine's ``R`` for positive camera coordinates (tested).
    """
    c, s = cos, sin
    rows = {"xy": [[0, 0, -1], [-s, c, 0], [-c, -s, 0]],
            "xz": [[c, 0, -s], [0, 1, 0], [-s, 0, -c]],
            "yz": [[1, 0, 0], [0, c, -s], [0, s, c]]}[plane]
    flip = {"cursus": False, "opengl": plane != "yz", "kijkrichting": plane == "yz"}[convention]
    if flip:
        rows[2] = [-v for v in rows[2]]
    out = np.eye(4)
    out[:3, :3] = rows
    return out


def wrong_unit_angles(theta_radians: float) -> dict:
    """The two unit mix-ups: θ in degrees fed to radian-mode cos/sin, θ in radians to degree
    mode."""
    degrees = math.degrees(theta_radians)
    return {"degrees_as_radians": degrees, "radians_as_degrees": math.radians(theta_radians)}


def predictions(plane: str, theta_radians: float, expected: dict, own: dict) -> dict:
    """item → list of ``(code, value, params)`` that the named mistakes produce.

    ``expected``: convention → its right values (chosen convention first), each with
    ``"P1.WC"``/``"P2.WC"``; ``own``: the student's lifted values (:mod:`.followthrough`).
    """
    out: dict = {}

    def add(item, code, value, **params):
        if value is not None:
            out.setdefault(item, []).append((code, value, params))

    chosen = next(iter(expected.values()))
    for p in it.POINTS:
        pc_hs = [chosen[f"{p}.PC_h"]] + ([own[f"{p}.PC_h"]] if f"{p}.PC_h" in own else [])
        for pc_h in pc_hs:
            add(f"{p}.PC", "forgot_divide", pc_h)
            add(f"{p}.NC", "forgot_divide", chosen["PC_NC"] @ pc_h)
            add(f"{p}.DC", "viewport_homogeneous", chosen["NC_DC"] @ (chosen["PC_NC"] @ pc_h))
            add(f"{p}.DC", "viewport_homogeneous", chosen["NC_DC"] @ pc_h)
    for conv, exp in expected.items():
        add("WC_VC", "tr_order", exp["T"] @ exp["R"])
        for p in it.POINTS:
            add(f"{p}.VC", "tr_order", exp["T"] @ exp["R"] @ exp[f"{p}.WC"])
        for m in it.MATRICES:
            if not close(exp[m], exp[m].T):
                add(m, "transposed", exp[m].T)
        for p in it.POINTS:
            add(f"{p}.VC", "transposed", exp["WC_VC"].T @ exp[f"{p}.WC"])
        for mix, angle in wrong_unit_angles(theta_radians).items():
            R = rotation_form(plane, conv, math.cos(angle), math.sin(angle))
            view_mat = R @ exp["T"]
            add("R", "degrees_radians", R, mix=mix)
            add("WC_VC", "degrees_radians", view_mat, mix=mix)
            for p in it.POINTS:
                add(f"{p}.VC", "degrees_radians", view_mat @ exp[f"{p}.WC"], mix=mix)
    if own.get("T") is not None and own.get("R") is not None:
        add("WC_VC", "tr_order", own["T"] @ own["R"])
    other = {"P1": "P2", "P2": "P1"}.get(chosen["closest"])
    add("closest", "closest_inverted", other)
    return out


def named_mistake(item: str, given, predicted: list, tol: Tolerance):
    """The first ``(code, params)`` among ``predicted`` that ``given`` matches, else ``None``."""
    for code, value, params in predicted:
        expected = shaped_expected(item, given, value)
        if expected is None:
            continue
        if isinstance(expected, str):
            if given == expected:
                return code, params
        elif not wrong_cells(item, given, expected, tol).any():
            return code, params
    return None


def value_mistake(item: str, given, references: list, tol: Tolerance):
    """``coarse_rounding`` or ``single_entry`` against any of ``references`` (4×4 / 4-vectors)."""
    if isinstance(given, str) or given.size < 3:
        return None
    for full in references:
        expected = shaped_expected(item, given, full)
        if expected is not None and coarsely_rounded(item, given, expected, tol):
            return "coarse_rounding", {}
    for full in references:
        expected = shaped_expected(item, given, full)
        if expected is None:
            continue
        bad = wrong_cells(item, given, expected, tol)
        if bad.sum() == 1:
            where = tuple(int(i) for i in np.argwhere(bad)[0])
            return "single_entry", {"cell": where, "expected": float(expected[where]),
                                    "given": float(given[where])}
    return None


def cube_outside(nc) -> bool:
    """NC (4-vector) outside the cube [-1, 1]³ (beyond rounding)."""
    return nc is not None and bool(np.any(np.abs(nc[:3]) > 1 + 1e-9))

