"""What is graded: the items of Deel 1, their names, shapes and the engine's answer for each.

Item names are the paths of the answer form and the columns of a class sheet:
the matrices ``T``, ``R``, ``WC_VC`` (``M = R·T``), ``VC_PC``, ``T_n``, ``S_n``,
``PC_NC``, ``VC_NC``, ``NC_DC``; per point ``P1.VC``, ``P1.PC_h``, ``P1.PC``,
``P1.NC``, ``P1.DC`` (and P2); and ``closest``.  Pure: no files.
"""
from __future__ import annotations

import re

import numpy as np

from ..report_json import MATRIX_KEYS

MATRICES = MATRIX_KEYS
STAGES = ("VC", "PC_h", "PC", "NC", "DC")
POINTS = ("P1", "P2")
POINT_ITEMS = tuple(f"{p}.{s}" for p in POINTS for s in STAGES)
ITEMS = MATRICES + POINT_ITEMS + ("closest",)

#: Accepted sizes: ``R`` may be the 3×3 rotation, ``NC_DC`` the syllabus's 3×3 form (§3.3).
MATRIX_SIZES = {m: (4,) for m in MATRICES} | {"R": (3, 4), "NC_DC": (3, 4)}
#: Accepted lengths: 3 or 4 components (homogeneous 1 added), DC also just (x, y).
VECTOR_LENGTHS = {s: (3, 4) for s in STAGES} | {"DC": (2, 3, 4)}

#: Other names people use for an item (compared after :func:`normal_key`).
ALIASES = {"m": "WC_VC", "mwcvc": "WC_VC", "mp": "VC_PC", "mvcpc": "VC_PC",
           "mpcnc": "PC_NC", "mvcnc": "VC_NC", "mncdc": "NC_DC",
           "dichtst": "closest", "dichtste": "closest", "dichtstbij": "closest"}


def normal_key(key: str) -> str:
    """Case and punctuation dropped: ``"P1.PC_h"``, ``"p1 pch"`` and ``"P1_PCh"`` → ``"p1pch"``."""
    return re.sub(r"[^0-9a-z]", "", str(key).casefold())


_BY_KEY = {normal_key(i): i for i in ITEMS} | ALIASES


def canonical_item(key: str) -> str | None:
    """The item named by ``key`` (``"p1.nc"`` → ``"P1.NC"``), ``None`` when unknown."""
    return _BY_KEY.get(normal_key(key))


def kind(item: str) -> str:
    """``'matrix'``, ``'vector'`` or ``'choice'`` (closest)."""
    return "choice" if item == "closest" else "vector" if "." in item else "matrix"


def stage(item: str) -> str:
    """``'NC'`` for ``'P1.NC'``; the item itself for a matrix."""
    return item.split(".", 1)[1] if "." in item else item


def expected_values(sol) -> dict:
    """The engine's answer per item for one float :class:`~viewcalc.solution.Solution`.

    Matrices 4×4, vectors of 4 (``None`` for a point without projection), ``closest`` a string.
    Float noise (``-2.2e-16`` where the exact value is 0) is set to 0.
    """
    out = {m: _snap(sol.matrices[m]) for m in MATRICES}
    for name, p in sol.points.items():
        for st, value in zip(STAGES, (p.vc, p.pc_h, p.pc, p.nc, p.dc)):
            out[f"{name}.{st}"] = None if value is None else _snap(value)
    out["closest"] = sol.closest
    return out


def _snap(values) -> np.ndarray:
    out = np.asarray(values, dtype=float)
    return np.where(np.abs(out) < 1e-12, 0.0, out)


def reduce_to(item: str, full, shape: tuple):
    """The part of a 4×4 matrix or 4-vector that a given value of ``shape`` stands for.

    3×3 ``R`` is the upper-left block; 3×3 ``NC_DC`` is §3.3's ``[[b/2,0,b/2],[0,h/2,h/2],[0,0,1]]``
    (rows and columns x, y, w); a vector of k components is the first k.
    """
    if full is None or isinstance(full, str):
        return full
    if full.ndim == 2 and shape == (3, 3):
        keep = [0, 1, 3] if item == "NC_DC" else [0, 1, 2]
        return full[np.ix_(keep, keep)]
    if full.ndim == 1:
        return full[:shape[0]]
    return full


def lift_matrix(item: str, given, reference):
    """A given matrix as 4×4 for computing with it; 3×3 ``NC_DC`` keeps ``reference``'s depth
    row."""
    if given.shape == (4, 4):
        return given
    out = np.array(reference, dtype=float) if item == "NC_DC" else np.eye(4)
    keep = [0, 1, 3] if item == "NC_DC" else [0, 1, 2]
    out[np.ix_(keep, keep)] = given
    return out


def lift_point(given):
    """A given 3-vector as homogeneous ``(x, y, z, 1)``; ``None`` for a 2-vector."""
    if given is None or len(given) < 3:
        return None
    return given if len(given) == 4 else np.append(given, 1.0)
