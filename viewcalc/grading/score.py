"""Scores: a weight per item and the share of it each verdict earns.

Default weights (25 points), following the assignment's four questions and the points::

    T 1, R 2, WC_VC 2          1. view transformation
    VC_PC 2                    2. perspective projection
    T_n 1, S_n 1, PC_NC 1, VC_NC 1    3. normalisation
    NC_DC 2                    4. viewport
    per point: VC 1, PC_h 1, PC 1, NC 1, DC 1
    closest 2

Shares: ``correct`` 1, ``follow_through`` 1, ``missing`` 0, ``wrong`` 0 except
a wrong item whose only fault is a named value mistake: ``single_entry`` ½,
``coarse_rounding`` ½.  A weights file (YAML or JSON, read with the same bounds
as a submission) overrides any of these::

    items: {R: 3, NC: 2, P1.DC: 0.5}    # an item, or a stage for both points
    partial: {follow_through: 0.75, single_entry: 0.5, coarse_rounding: 0.25}
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import items as it
from .numbers_text import NumberError, parse_number
from .safe_load import LoadError, load_document

DEFAULT_ITEMS = {"T": 1, "R": 2, "WC_VC": 2, "VC_PC": 2, "T_n": 1, "S_n": 1, "PC_NC": 1,
                 "VC_NC": 1, "NC_DC": 2} | {i: 1 for i in it.POINT_ITEMS} | {"closest": 2}
DEFAULT_PARTIAL = {"follow_through": 1.0, "single_entry": 0.5, "coarse_rounding": 0.5}


@dataclass(frozen=True)
class Weights:
    items: dict = field(default_factory=lambda: dict(DEFAULT_ITEMS))
    partial: dict = field(default_factory=lambda: dict(DEFAULT_PARTIAL))

    @property
    def total(self) -> float:
        return float(sum(self.items.values()))


def credit(verdict: str, mistakes, weights: Weights) -> float:
    """The share (0…1) of an item's weight that ``verdict`` (with its ``mistakes``) earns."""
    if verdict == "correct":
        return 1.0
    if verdict == "follow_through":
        return weights.partial["follow_through"]
    if verdict == "wrong":
        return max((weights.partial[m] for m in mistakes if m in weights.partial
                    and m != "follow_through"), default=0.0)
    return 0.0


class WeightsError(ValueError):
    pass


def _value(raw, where: str) -> float:
    try:
        value = parse_number(raw)
    except NumberError as exc:
        raise WeightsError(f"{where}: {exc}") from None
    if value < 0:
        raise WeightsError(f"{where}: negatief gewicht (negative weight) {value}")
    return value


def parse_weights(data, source: str) -> Weights:
    """A weights mapping (see the module text) over the defaults; errors name file and key."""
    if data is None:
        return Weights()
    if not isinstance(data, dict) or set(data) - {"items", "partial"}:
        raise WeightsError(f"{source}: verwacht de sleutels 'items' en/of 'partial' "
                           "(expected the keys 'items' and/or 'partial')")
    for section in ("items", "partial"):
        if not isinstance(data.get(section) or {}, dict):
            raise WeightsError(f"{source}, {section}: verwacht sleutel: waarde-paren "
                               "(expected key: value pairs)")
    items, partial = dict(DEFAULT_ITEMS), dict(DEFAULT_PARTIAL)
    for key, raw in (data.get("items") or {}).items():
        where = f"{source}, items.{key}"
        if key in it.STAGES:
            for p in it.POINTS:
                items[f"{p}.{key}"] = _value(raw, where)
        elif (item := it.canonical_item(key)) is not None:
            items[item] = _value(raw, where)
        else:
            raise WeightsError(f"{where}: onbekend item (unknown item)")
    for key, raw in (data.get("partial") or {}).items():
        where = f"{source}, partial.{key}"
        if key not in DEFAULT_PARTIAL:
            raise WeightsError(f"{where}: onbekend; kies uit (unknown; choose from) "
                               f"{', '.join(DEFAULT_PARTIAL)}")
        value = _value(raw, where)
        if value > 1:
            raise WeightsError(f"{where}: een deel ligt tussen 0 en 1 (a share lies in 0…1)")
        partial[key] = value
    return Weights(items, partial)


def read_weights(path: Path) -> Weights:
    try:
        return parse_weights(load_document(Path(path)), str(path))
    except LoadError as exc:
        raise WeightsError(str(exc)) from exc
