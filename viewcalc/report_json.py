"""The JSON contract of ``viewcalc solve --format json`` (CONVENTIONS.md).

Tools beyond the project read these names: add fields, never rename them.
Numbers are finite doubles; a point without projection has ``null`` for PC,
NC and DC.
"""
from __future__ import annotations

import json

from . import exact
from .i18n import note_text

MATRIX_KEYS = ("T", "R", "WC_VC", "VC_PC", "T_n", "S_n", "PC_NC", "VC_NC", "NC_DC")


def _matrix(m) -> list:
    return [[exact.to_float(v) for v in row] for row in m]


def _vector(v) -> list | None:
    return None if v is None else [exact.to_float(c) for c in v]


def point_dict(p) -> dict:
    return {
        "WC": _vector(p.wc), "VC": _vector(p.vc), "PC_h": _vector(p.pc_h),
        "PC": _vector(p.pc), "NC": _vector(p.nc), "DC": _vector(p.dc),
        "inside": p.inside,
        "violations": [{"axis": v.axis, "value": exact.to_float(v.value), "bound": v.bound}
                       for v in p.violations],
    }


def solution_dict(sol, lang: str = "nl") -> dict:
    """One student's solution as the contract's object (plus θ, u, v, n, s_z, t_z, notes)."""
    st, view = sol.student, sol.view
    out = {
        "nr": st.nr, "naam": st.naam, "convention": sol.convention, "plane": st.plane,
        "camera": [exact.to_float(c) for c in st.camera],
        "viewport": [st.b, st.h],
        "window": [exact.to_float(getattr(st, k)) for k in ("xwmin", "xwmax", "ywmin", "ywmax")],
        "near": exact.to_float(st.near), "far": exact.to_float(st.far),
        "theta": {"tan": exact.to_float(view.theta.ratio), "formula": view.theta.formula,
                  "degrees": view.theta.degrees},
        "u": _vector(view.u), "v": _vector(view.v), "n": _vector(view.n),
        "s_z": exact.to_float(sol.s_z), "t_z": exact.to_float(sol.t_z),
        "matrices": {k: _matrix(sol.matrices[k]) for k in MATRIX_KEYS},
        "points": {name: point_dict(p) for name, p in sol.points.items()},
        "closest": sol.closest,
        "notes": [{"code": n.code, "text": note_text(n, lang)} for n in sol.notes],
    }
    if sol.verification is not None and hasattr(sol.verification, "to_dict"):
        out["verification"] = sol.verification.to_dict()
    return out


def dumps(solutions, lang: str = "nl") -> str:
    return json.dumps([solution_dict(s, lang) for s in solutions], ensure_ascii=False,
                      indent=1, allow_nan=False)
