"""Test helpers for grading: a student's right answers from the engine, and a consistent pipeline.

``pipeline_from`` recomputes every later stage from the values given, as a
careful student who made one early slip would — written here independently
of viewcalc.grading (plain numpy, the formulas of §5.3–§5.5).
"""
import numpy as np

from viewcalc.solution import solve
from viewcalc.table import read_table

STAGES = ("VC", "PC_h", "PC", "NC", "DC")
MATRICES = ("T", "R", "WC_VC", "VC_PC", "T_n", "S_n", "PC_NC", "VC_NC", "NC_DC")


def student(nr: int):
    return next(s for s in read_table().students if s.nr == nr)


def right_values(st, convention: str = "opengl") -> dict:
    """item → float array / closest string, straight from the engine's solve()."""
    sol = solve(st, convention, exact=False)
    out = {m: np.array(sol.matrices[m], dtype=float) for m in MATRICES}
    for name, p in sol.points.items():
        for s, v in zip(STAGES, (p.vc, p.pc_h, p.pc, p.nc, p.dc)):
            out[f"{name}.{s}"] = np.array(v, dtype=float)
    out["closest"] = sol.closest
    return out


def wc_points(st) -> dict:
    return {name: np.array([float(c) for c in p]) for name, p in st.points.items()}


def pipeline_from(values: dict, st, start: str) -> dict:
    """``values`` with every stage after ``start`` recomputed from the values before it."""
    v = dict(values)
    order = ("WC_VC", "VC", "PC_h", "PC", "NC", "DC", "closest")
    todo = order[order.index(start) + 1:] if start in order else order
    if "WC_VC" in todo:
        v["WC_VC"] = v["R"] @ v["T"]
    for p, wc in wc_points(st).items():
        if "VC" in todo:
            v[f"{p}.VC"] = v["WC_VC"] @ wc
        if "PC_h" in todo:
            v[f"{p}.PC_h"] = v["VC_PC"] @ v[f"{p}.VC"]
        if "PC" in todo:
            v[f"{p}.PC"] = v[f"{p}.PC_h"] / v[f"{p}.PC_h"][3]
        if "NC" in todo:
            v[f"{p}.NC"] = v["PC_NC"] @ v[f"{p}.PC"]
        if "DC" in todo:
            v[f"{p}.DC"] = v["NC_DC"] @ v[f"{p}.NC"]
    if "closest" in todo:
        z1, z2 = v["P1.NC"][2], v["P2.NC"][2]
        v["closest"] = "P1" if z1 < z2 else "P2"
    return v
