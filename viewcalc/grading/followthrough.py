"""Follow-through (error carried forward): what a stage should be, given the student's own
earlier work.

A stage that is wrong only because an earlier stage was wrong still earns its
credit when it equals the right transformation applied to the student's own
earlier values, or the student's own matrix applied (§5.3's pipeline)::

    WC_VC = R·T          VC = WC_VC·WC        PC_h = VC_PC·VC     PC = PC_h / h
    PC_NC = S_n·T_n      NC = PC_NC·PC   or   NC = (VC_NC·VC) / h
    VC_NC = PC_NC·VC_PC  DC = NC_DC·NC        closest: the point with the smaller NC z

:func:`candidates` lists, for one item, each such value with what it was
computed from (``"VC_PC·VC*"``: the right ``VC_PC`` times the student's ``VC``).
A candidate always uses at least one of the student's own values, and is
dropped when one of them is trivial (all zeros, an identity matrix): carrying
nothing forward earns nothing.  Pure.
"""
from __future__ import annotations

import numpy as np

from ..pipeline import dehomogenise
from . import items as it
from .compare import is_trivial

#: stage → (left factor, right factor, divide by h afterwards)
_PRODUCTS = {
    "WC_VC": [("R", "T", False)],
    "PC_NC": [("S_n", "T_n", False)],
    "VC_NC": [("PC_NC", "VC_PC", False)],
    "VC": [("WC_VC", "WC", False)],
    "PC_h": [("VC_PC", "VC", False)],
    "NC": [("PC_NC", "PC", False), ("VC_NC", "VC", True)],
    "DC": [("NC_DC", "NC", False)],
}


def own_values(given: dict, expected: dict) -> dict:
    """The student's values as 4×4 matrices and homogeneous 4-vectors, ready to compute with.

    A product matrix the student left out but whose factors they gave is
    their product (``WC_VC = R·T`` from their ``R`` and ``T``).
    """
    own = {}
    for key, value in given.items():
        if isinstance(value, np.ndarray):
            lifted = (it.lift_matrix(key, value, expected[key]) if value.ndim == 2
                      else it.lift_point(value))
            if lifted is not None:
                own[key] = lifted
    for product, (left, right, _) in (("WC_VC", _PRODUCTS["WC_VC"][0]),
                                      ("PC_NC", _PRODUCTS["PC_NC"][0]),
                                      ("VC_NC", _PRODUCTS["VC_NC"][0])):
        if product not in own and left in own and right in own:
            own[product] = own[left] @ own[right]
    return own


def _key(name: str, point: str | None) -> str:
    return f"{point}.{name}" if point and name in it.STAGES + ("WC",) else name


def candidates(item: str, own: dict, expected: dict) -> list[tuple[str, np.ndarray]]:
    """``(basis, value)`` for ``item`` from the student's ``own`` values (:func:`own_values`).

    ``expected`` holds the right values of the chosen convention, and the WC
    points as ``"P1.WC"``, ``"P2.WC"``.  ``basis`` marks the student's own values with ``*``.
    """
    point, st = item.split(".") if "." in item else (None, item)
    out = []
    for left, right, divide in _PRODUCTS.get(st, ()):
        lk, rk = _key(left, point), _key(right, point)
        for mine_left, mine_right in ((False, True), (True, True), (True, False)):
            lv = own.get(lk) if mine_left else expected[lk]
            rv = own.get(rk) if mine_right else expected[rk]
            if lv is None or rv is None or (mine_left and is_trivial(lv)) or \
                    (mine_right and is_trivial(rv)):
                continue
            value = lv @ rv
            if divide:
                value = dehomogenise(value)
                if value is None:
                    continue
            basis = f"{left}{'*' if mine_left else ''}·{right}{'*' if mine_right else ''}"
            out.append((f"({basis})/h" if divide else basis, value))
    if st == "PC":
        pc_h = own.get(_key("PC_h", point))
        if pc_h is not None and not is_trivial(pc_h) and (pc := dehomogenise(pc_h)) is not None:
            out.append(("PC_h*/h", pc))
    return out


def closest_from(own: dict, tolerance: float) -> str | None:
    """The conclusion the student's own NC z values lead to, ``None`` without both."""
    nc1, nc2 = own.get("P1.NC"), own.get("P2.NC")
    if nc1 is None or nc2 is None or is_trivial(nc1) or is_trivial(nc2):
        return None
    z1, z2 = nc1[2], nc2[2]
    if abs(z1 - z2) <= tolerance:
        return "equal"
    return "P1" if z1 < z2 else "P2"
