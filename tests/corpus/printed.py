"""The numbers one report prints, as texts: item → rows of texts / texts / ``"P1"``.

This is both what a style typesets and the report's truth (reading-shared.md: ``items`` holds
exactly the numbers the report prints, as printed).  Styles whose numbers a real tool prints
(Octave, numpy) take their truth from the tool's output instead.  Pure.
"""
from __future__ import annotations

import re

import numpy as np

from student_work import MATRICES, STAGES, number_text, reduced
from viewcalc import exact

#: The exact forms a student writes as a fraction: ``-3/8``, ``5√34/34``, ``√41`` (else decimals).
SIMPLE_EXACT = re.compile(r"-?(\d+|\d*√\d+)(/\d+)?")
#: Every item a report may print, in the assignment's order.
ORDER = MATRICES + tuple(f"{p}.{s}" for p in ("P1", "P2") for s in STAGES) + ("closest",)


def printed_items(values: dict, spec: dict, exact_values: dict | None = None) -> dict:
    """item → printed texts for the items ``spec["items"]`` (default: all the student has).

    ``spec`` options: ``decimals`` (2–6), ``comma`` (decimal comma), ``minus`` (``"−"``),
    ``keep_zeros``, ``r3`` (3×3 R), ``vp3`` (3×3 M_NC,DC), ``dc2`` (DC as (x, y)),
    ``point_size`` (3 or 4 components), ``exact`` (short exact forms such as ``5√34/34``
    from ``exact_values``, the rest to ``decimals``).
    """
    wanted = spec.get("items") or [i for i in ORDER if i in values]
    decimals = 1 if "coarse_rounding" in spec.get("mistakes", ()) else spec.get("decimals", 4)

    def text(item, index, x):
        if spec.get("exact") and exact_values is not None and item in exact_values:
            e = exact_values[item][index]
            if exact.is_short(e):
                shown = exact.text(e).replace("·", "")
                if SIMPLE_EXACT.fullmatch(shown):
                    return shown
        return number_text(float(x), decimals, comma=spec.get("comma", False),
                           keep_zeros=spec.get("keep_zeros", True), minus=spec.get("minus", "-"))

    out = {}
    for item in wanted:
        if item not in values:
            continue
        v = values[item]
        if item == "closest":
            out[item] = v
            continue
        size = 4
        if item == "R" and spec.get("r3") or item == "NC_DC" and spec.get("vp3"):
            size = 3
        elif item.endswith(".DC") and spec.get("dc2"):
            size = 2
        elif "." in item:
            size = spec.get("point_size", 4)
        v = reduced(item, v, size)
        idx = np.ndindex(v.shape)
        flat = [text(item, i, v[i]) for i in idx]
        if v.ndim == 2:
            n = v.shape[1]
            out[item] = [flat[r * n:(r + 1) * n] for r in range(v.shape[0])]
        else:
            out[item] = flat
    return out


def exact_items(student, convention: str) -> dict:
    """item → exact sympy array (matrices and points) for styles that print ``\\frac``, ``√``."""
    from viewcalc.solution import solve
    sol = solve(student, convention, exact=True)
    out = dict(sol.matrices)
    for name, p in sol.points.items():
        for st, v in zip(STAGES, (p.vc, p.pc_h, p.pc, p.nc, p.dc)):
            if v is not None:
                out[f"{name}.{st}"] = v
    return out
