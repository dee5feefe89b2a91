"""Material properties (§6.1): the assignment's menu table, as data (pure).

Each material is ambient, diffuse and specular RGBA for ``glMaterialfv``; the
shininess is the scene's own (keys e/E).  Values exactly as in the table of
"Deel 2", point 6 (menu).
"""
from __future__ import annotations

from dataclasses import dataclass

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Material:
    ambient: RGBA
    diffuse: RGBA
    specular: RGBA


def _m(a, d, s) -> Material:
    return Material((*a, 1.0), (*d, 1.0), (*s, 1.0))


# part -> choice -> material; the first choice of each part is not the default,
# DEFAULTS says which one is (grijs, brons, geel: point 6 of the assignment).
MATERIALS: dict[str, dict[str, Material]] = {
    "kuipje": {
        "grijs": _m((0.22, 0.22, 0.22), (0.33, 0.33, 0.33), (0.11, 0.11, 0.11)),
        "witachtig": _m((0.66, 0.66, 0.66), (0.77, 0.77, 0.77), (0.55, 0.55, 0.55)),
    },
    "stangen": {
        "chroom": _m((0.46, 0.58, 0.35), (0.23, 0.29, 0.17), (0.69, 0.87, 0.52)),
        "brons": _m((0.21, 0.13, 0.10), (0.39, 0.27, 0.17), (0.71, 0.43, 0.18)),
    },
    "dak": {
        "geel": _m((0.65, 0.55, 0.15), (0.75, 0.45, 0.15), (0.85, 0.35, 0.15)),
        "lila": _m((0.45, 0.15, 0.75), (0.55, 0.15, 0.65), (0.35, 0.15, 0.85)),
    },
}

# which SceneState field holds the choice for each part
PART_FIELDS = {"kuipje": "tub_material", "stangen": "bar_material", "dak": "roof_material"}

# not in the table: the ground under the wheel
GROUND = _m((0.50, 0.42, 0.30), (0.55, 0.50, 0.42), (0.05, 0.05, 0.05))

GLASS_ALPHA = 0.3  # the discs with `f`: 30 % disc, 70 % what lies behind (§7.1.2)


def glass(material: Material, alpha: float = GLASS_ALPHA) -> Material:
    """The same material, partly transparent: α on every component (§7.1.2)."""
    return Material(*(c[:3] + (alpha,)
                      for c in (material.ambient, material.diffuse, material.specular)))


def menu_items() -> list[tuple[int, str, str]]:
    """``(menu id, part, choice)`` for the right-button menu: ids 1, 2, … in table order."""
    items = []
    for part, choices in MATERIALS.items():
        for choice in choices:
            items.append((len(items) + 1, part, choice))
    return items
