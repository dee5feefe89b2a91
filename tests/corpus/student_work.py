"""What one student computes and prints: the engine's answer, run through the student's own
chain of steps, with the named mistakes of :mod:`viewcalc.grading.diagnose` made on purpose.

``work(student, convention, mistakes)`` gives item → float value (4×4 matrices, 4-vectors,
``closest`` a string), the numbers the student *has*; :func:`number_text` turns one number
into the text the student *prints* (2–6 decimals, a decimal comma, exact forms).  The points
always follow the student's own matrices (VC = M·WC, PC_h = M_VC,PC·VC, …), as on paper, so a
mistake early on carries through.  Pure.

Mistake codes (as the grader names them)::

    forgot_divide         PC = PC_h, and NC, DC computed from it
    viewport_homogeneous  DC = M_NC,DC·(M_PC,NC·PC_h)
    tr_order              M_WC,VC = T·R
    transposed            M_VC,NC written column by column (the chain uses the right one)
    single_entry          one entry of M_VC,PC mistyped (the chain uses the right one)
    degrees_radians       cos θ, sin θ of θ in degrees fed to radian mode (§5.4's R)
    closest_inverted      the other point named closest
    coarse_rounding       every number to 1 decimal
    mixed_conventions     R and M_WC,VC of another convention (one with another R)
"""
from __future__ import annotations

import math

import numpy as np

from viewcalc.grading.diagnose import rotation_form
from viewcalc.conventions import CONVENTIONS
from viewcalc.solution import solve

MISTAKES = ("forgot_divide", "viewport_homogeneous", "tr_order", "transposed", "single_entry",
            "degrees_radians", "closest_inverted", "coarse_rounding", "mixed_conventions")
MATRICES = ("T", "R", "WC_VC", "VC_PC", "T_n", "S_n", "PC_NC", "VC_NC", "NC_DC")
STAGES = ("VC", "PC_h", "PC", "NC", "DC")


def _floats(m) -> np.ndarray:
    out = np.asarray(m, dtype=float)
    return np.where(np.abs(out) < 1e-12, 0.0, out)


def work(student, convention: str, mistakes=()) -> dict:
    """item → value as this student computes it (float arrays; ``closest`` a string)."""
    unknown = set(mistakes) - set(MISTAKES)
    if unknown:
        raise ValueError(f"unknown mistakes {sorted(unknown)}")
    sol = solve(student, convention, exact=False)
    m = {k: _floats(v) for k, v in sol.matrices.items()}
    if "mixed_conventions" in mistakes:
        # R of the first other convention whose R differs (for a yz camera cursus's R is
        # OpenGL's: taking it would be the consistent cursus reading, no mix)
        for other in CONVENTIONS:
            view = solve(student, other, exact=False)
            if not np.allclose(_floats(view.matrices["R"]), m["R"]):
                break
        m["R"], m["WC_VC"] = _floats(view.matrices["R"]), _floats(view.matrices["WC_VC"])
    if "degrees_radians" in mistakes:
        theta = sol.view.theta
        angle = math.degrees(theta.radians)  # θ in degrees, fed to cos/sin in radian mode
        m["R"] = _floats(rotation_form(student.plane, convention, math.cos(angle),
                                       math.sin(angle)))
        m["WC_VC"] = m["R"] @ m["T"]
    if "tr_order" in mistakes:
        m["WC_VC"] = m["T"] @ m["R"]
    out = dict(m)
    for name, wc in student.points.items():
        wc = np.asarray([float(c) for c in wc])
        vc = m["WC_VC"] @ wc
        pc_h = m["VC_PC"] @ vc
        if abs(pc_h[3]) < 1e-12:
            continue  # no projection: the student prints only VC and PC_h
        pc = pc_h.copy() if "forgot_divide" in mistakes else pc_h / pc_h[3]
        nc = m["PC_NC"] @ pc
        dc = m["NC_DC"] @ (m["PC_NC"] @ pc_h if "viewport_homogeneous" in mistakes else nc)
        for st, v in zip(STAGES, (vc, pc_h, pc, nc, dc)):
            out[f"{name}.{st}"] = _floats(v)
    z1, z2 = out["P1.NC"][2], out["P2.NC"][2]
    closest = "P1" if z1 < z2 else "P2"
    if "closest_inverted" in mistakes:
        closest = {"P1": "P2", "P2": "P1"}[closest]
    out["closest"] = closest
    # Slips made while writing down: the chain above used the right matrices.
    if "transposed" in mistakes:
        out["VC_NC"] = out["VC_NC"].T.copy()
    if "single_entry" in mistakes:
        out["VC_PC"] = out["VC_PC"].copy()
        out["VC_PC"][0, 0] += 1.0
    return out


def number_text(x: float, decimals: int, *, comma: bool = False, keep_zeros: bool = True,
                minus: str = "-") -> str:
    """One number as a student prints it: an integer plainly (``"1"``, ``"-5"``), else to
    ``decimals`` decimals (``"0.4472"``; ``keep_zeros=False``: ``"0.5"`` not ``"0.5000"``)."""
    if abs(x - round(x)) < 1e-9:
        text = str(int(round(x)))
    else:
        text = f"{x:.{decimals}f}"
        if not keep_zeros:
            text = text.rstrip("0").rstrip(".")
        if float(text) == 0:
            text = "0"
    if comma:
        text = text.replace(".", ",")
    return text.replace("-", minus) if text.startswith("-") else text


def reduced(item: str, value, size: int):
    """The part of a 4×4 matrix / 4-vector a student prints in ``size`` (3×3 R is the
    upper-left block, 3×3 M_NC,DC §3.3's rows and columns x, y, w; a short vector its first
    components)."""
    value = np.asarray(value)
    if value.ndim == 2 and size == 3:
        keep = [0, 1, 3] if item == "NC_DC" else [0, 1, 2]
        return value[np.ix_(keep, keep)]
    if value.ndim == 1:
        return value[:size]
    return value
