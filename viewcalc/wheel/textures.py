"""Procedural textures (point 9, §7.3.2 "in het programma gegenereerd"), pure numpy.

Each function returns texels as a ``size × size × 4`` uint8 RGBA array (rows
= t, columns = s), size a power of two (§7.3.2: 2^m).  All three tile
seamlessly, since they are repeated with GL_REPEAT.
"""
from __future__ import annotations

import numpy as np


def cobblestones(size: int = 128, cells: int = 8, seed: int = 7) -> np.ndarray:
    """Kasseien: jittered-grid Voronoi stones with dark mortar between them.

    A texel belongs to the nearest stone centre (distances measured on the
    torus, so the pattern tiles); it is mortar where the nearest and second
    nearest centres are almost equally far.
    """
    rng = np.random.default_rng(seed)
    cell = size / cells
    gx, gy = np.meshgrid(np.arange(cells), np.arange(cells))
    centres = (np.c_[gx.ravel(), gy.ravel()] + rng.uniform(0.2, 0.8, (cells * cells, 2))) * cell
    shades = rng.uniform(0.55, 1.0, len(centres))
    tints = rng.uniform(-0.06, 0.06, len(centres))
    ys, xs = np.mgrid[0:size, 0:size] + 0.5
    dx = np.abs(xs[..., None] - centres[:, 0])
    dy = np.abs(ys[..., None] - centres[:, 1])
    dist = np.hypot(np.minimum(dx, size - dx), np.minimum(dy, size - dy))
    nearest = dist.argmin(-1)
    two = np.partition(dist, 1, axis=-1)  # the two smallest first, without a full sort
    d1, d2 = two[..., 0], two[..., 1]
    edge = np.clip((d2 - d1) / (0.18 * cell), 0.0, 1.0) ** 0.5   # 0 on the mortar line
    shade = shades[nearest] * (0.35 + 0.65 * edge)
    tint = tints[nearest]
    rgb = np.stack([0.62 + tint, np.full_like(tint, 0.58), 0.52 - tint], -1) * shade[..., None]
    return _rgba(rgb)


def tub_stripes(size: int = 64) -> np.ndarray:
    """The tub: a kermis colour palette (red, yellow, blue, white bands, §7.3.2)."""
    palette = np.array([[0.85, 0.12, 0.10], [0.98, 0.82, 0.15], [0.15, 0.35, 0.85],
                        [0.95, 0.95, 0.92]])
    t = np.arange(size)
    band = (t * len(palette) * 2 // size) % len(palette)
    rgb = np.broadcast_to(palette[band][:, None, :], (size, size, 3)).copy()
    dots = ((t[:, None] % 16 - 8) ** 2 + (t[None, :] % 16 - 8) ** 2) < 9
    rgb[dots] = (1.0, 1.0, 1.0)
    return _rgba(rgb)


def roof_tiles(size: int = 64, rows: int = 4) -> np.ndarray:
    """The roof: rows of round-ended tiles, each row offset by half a tile."""
    ys, xs = np.mgrid[0:size, 0:size] + 0.5
    tile = size / rows
    row = (ys // tile).astype(int)
    u = ((xs + (row % 2) * tile / 2) % tile) / tile - 0.5
    v = (ys % tile) / tile
    inside = (v < 0.5) | (u ** 2 + (v - 0.5) ** 2 < 0.25)     # a tile with a round lower end
    rim = np.abs(np.hypot(u, np.maximum(v - 0.5, 0.0)) - 0.5) < 0.06
    shade = np.where(inside & ~rim, 1.0 - 0.3 * v, 0.45)
    rgb = np.stack([shade, shade * 0.92, shade * 0.85], -1)
    return _rgba(rgb)


def _rgba(rgb: np.ndarray) -> np.ndarray:
    out = np.empty(rgb.shape[:2] + (4,), dtype=np.uint8)
    out[..., :3] = np.clip(np.round(rgb * 255), 0, 255)
    out[..., 3] = 255
    return out
