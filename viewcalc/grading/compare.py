"""Is a given number right?  Tolerances that fit how students round, entry by entry.

An entry ``g`` matches the expected ``e`` when ``|g − e| ≤ max(relative·|e|, absolute)``;
DC x and y (pixels) match within ``pixels``.  Defaults: 1e-3 relative, 5e-4
absolute (4 significant digits, or 3 decimals of a small number, pass), half a
pixel.  Pure functions of arrays; the caller picks the part of the expected
value that a given value stands for (:func:`.items.reduce_to`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import items as it


@dataclass(frozen=True)
class Tolerance:
    relative: float = 1e-3
    absolute: float = 5e-4
    pixels: float = 0.5


DEFAULT_TOLERANCE = Tolerance()


def allowed(item: str, expected: np.ndarray, tol: Tolerance) -> np.ndarray:
    """The allowed deviation per entry of ``expected`` (same shape; also a stack of values
    along the leading axes, as :mod:`.copies` compares a given value with many rows at once)."""
    out = np.maximum(tol.relative * np.abs(expected), tol.absolute)
    if it.stage(item) == "DC":
        out[..., :2] = np.maximum(out[..., :2], tol.pixels)
    return out


def wrong_cells(item: str, given: np.ndarray, expected: np.ndarray, tol: Tolerance) -> np.ndarray:
    """Boolean mask of the entries of ``given`` outside tolerance of ``expected`` (same shape)."""
    return np.abs(given - expected) > allowed(item, expected, tol)


def shaped_expected(item: str, given, full):
    """``full`` reduced to ``given``'s shape, or ``None`` when the two cannot be compared."""
    if full is None or given is None:
        return None
    if isinstance(given, str) or isinstance(full, str):
        return full if isinstance(given, str) and isinstance(full, str) else None
    part = it.reduce_to(item, full, given.shape)
    return part if part.shape == given.shape else None


def matches(item: str, given, full, tol: Tolerance) -> bool:
    """``given`` equals ``full`` (4×4 / 4-vector / choice) within tolerance, in ``given``'s
    shape."""
    expected = shaped_expected(item, given, full)
    if expected is None:
        return False
    if isinstance(expected, str):
        return given == expected
    return not wrong_cells(item, given, expected, tol).any()


def close(a: np.ndarray, b: np.ndarray) -> bool:
    """``np.allclose(a, b)`` for finite arrays (atol 1e-8, rtol 1e-5), written out: allclose
    costs 30 µs a call, grading a class calls it tens of thousands of times."""
    return bool((np.abs(a - b) <= 1e-8 + 1e-5 * np.abs(b)).all())


def is_trivial(value) -> bool:
    """All zeros, or an identity matrix: a value that carries nothing forward."""
    if not isinstance(value, np.ndarray):
        return False
    if value.ndim == 2:
        return close(value, np.zeros_like(value)) or close(value, np.eye(len(value)))
    return close(value[:3], np.zeros_like(value[:3]))


def round_significant(x: float, digits: int) -> float:
    if x == 0:
        return 0.0
    return round(x, digits - 1 - math.floor(math.log10(abs(x))))


def _truncate(x: float, places: int) -> float:
    return math.trunc(x * 10 ** places) / 10 ** places


def _roundings(e: float):
    """What a student makes of ``e`` with 1–3 significant digits or 0–3 decimals (rounded or
    cut)."""
    out = {round_significant(e, d) for d in (1, 2, 3)}
    for places in (0, 1, 2, 3):
        out.update((round(e, places), _truncate(e, places)))
    if e != 0:
        out.discard(0.0)  # writing 0 for 0.13 is not rounding
    return out


def coarsely_rounded(item: str, given: np.ndarray, expected: np.ndarray, tol: Tolerance) -> bool:
    """Every entry right or a coarse rounding of the right value, and at least one coarse."""
    bad = wrong_cells(item, given, expected, tol)
    if not bad.any():
        return False
    for g, e in zip(given[bad], expected[bad]):
        if not any(abs(g - r) <= 1e-9 * max(1.0, abs(r)) for r in _roundings(float(e))):
            return False
    return True
