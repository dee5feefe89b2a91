"""A scanned label made legible for OCR: sub- and superscripts set full size on its line.  Pure.

Tesseract reads ``M_{VC,PC}`` at 300 dpi as ``M,``, ``T_n`` as ``Tr`` and
``P_1^{NC}`` as ``PNC`` (the point's number lost): scripts are some 20 px
high and stand off the line.  Upscaling the crop does not help; setting the
scripts on the line does.  :func:`flatten` cuts a label into its glyphs
(connected pieces of ink), finds the letters' band (cap height and baseline),
takes every glyph that hangs below the baseline and starts low as a subscript
and every glyph that rises above the caps and ends high as a superscript,
scales them up by 1/:data:`SCRIPT_SIZE` and sets them after their letter —
first the subscript, then the superscript, as the label is spoken and as the
label table spells it: ``P_1^{NC}`` → ``P1NC``, ``M_{VC,PC}`` → ``MVC,PC``,
``P_1^{PC_h}`` → ``P1PCh`` (a script's own script, once more).

:func:`label_zone` finds the label itself: left of an ``=`` (or of a
matrix's opening bracket), the ink on the ``=``'s band walked back from it —
over the gap before the ``=`` and on to the first gap wider than a letter's
spacing inside a symbol, so that a sentence before ``M =`` stays the page
pass's.  Pixels of the page image throughout (grey, paper 255).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from PIL import Image

#: Sub- and superscripts are set this much smaller than the text (TeX: 7/10, 8/11; Word 0.65).
SCRIPT_SIZE = 0.72
#: Grey below this is ink for cutting glyphs apart (a blurred hairline joins at 200).
DARK = 160
#: Grey below this belongs to the glyph it touches (its blurred edge).
LIGHT = 200
#: Gaps, × the cap height: before the ``=`` (a thick math space and more), and inside a
#: symbol (between a letter and its scripts, the letters of ``VC``; a word space is wider).
GAP_BEFORE_EQUALS = 1.6
GAP_IN_SYMBOL = 0.45
#: A label symbol is at most this × the cap height wide.
MAX_WIDTH = 10.0
#: A subscript's comma: a piece of ink under this × the text height either way, hanging at
#: most :data:`COMMA_DROP` × the text height below the label's band, between its letters.
COMMA, COMMA_DROP = 0.3, 0.4
#: A piece of ink this × the text height tall or taller is no letter of a label: a table's
#: rules (one piece with the frame round every cell), a box round the text.
MAX_HEIGHT = 2.0


@dataclass
class _Glyph:
    ident: int
    top: int
    bottom: int
    x0: int
    x1: int
    kind: str = "base"
    letter: int = 0   # the piece of ink it belongs to on the lighter threshold (a whole letter)

    @property
    def height(self) -> int:
        return self.bottom - self.top


def glyph_runs(mask: np.ndarray) -> list[list[tuple[int, int, int]]]:
    """The 8-connected pieces of ``mask``, each as its runs (row, first column, end column)."""
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), np.int8)
    padded[:, 1:-1] = mask
    edges = np.diff(padded, axis=1)
    # one nonzero for the whole mask, not one a row (a page reads some 700 small crops)
    rows, starts = np.nonzero(edges == 1)  # row-major: the runs in reading order
    runs = list(zip(rows.tolist(), starts.tolist(), np.nonzero(edges == -1)[1].tolist()))
    parent = list(range(len(runs)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    previous, current, row = [], [], -1
    for k, (y, start, end) in enumerate(runs):
        if y != row:
            previous, current, row = (current if y == row + 1 else []), [], y
        for p_start, p_end, p in previous:  # 8-connected: touching diagonally joins
            if p_start <= end and p_end >= start:
                a, b = find(k), find(p)
                if a != b:
                    parent[a] = b
        current.append((start, end, k))
    pieces: dict[int, list] = {}
    for k, run in enumerate(runs):
        pieces.setdefault(find(k), []).append(run)
    return list(pieces.values())


def run_box(runs) -> tuple[int, int, int, int]:
    """A piece's (top, bottom, x0, x1) from its runs (:func:`glyph_runs`), ends exclusive."""
    rows = [r[0] for r in runs]
    return min(rows), max(rows) + 1, min(r[1] for r in runs), max(r[2] for r in runs)


def _glyphs(grey: np.ndarray, band: tuple[int, int] | None, specks: bool = False
            ) -> tuple[list[_Glyph], np.ndarray]:
    """The glyphs touching the rows ``band`` and the image labelled by glyph (0: none), the
    glyphs grown over their light blurred edges.  Without ``specks``, dots under a fifth of
    the tallest glyph are left out (dust; a comma in a subscript, which no label needs)."""
    pieces = glyph_runs(grey < DARK)
    boxes = []
    for runs in pieces:
        box = run_box(runs)
        if band is None or box[0] < band[1] and box[1] > band[0]:
            boxes.append((box, runs))
    if not boxes:
        return [], np.zeros(grey.shape, np.int32)
    tallest = max(b[1] - b[0] for b, _ in boxes)
    letters = np.zeros(grey.shape, np.int32)
    for k, runs in enumerate(glyph_runs(grey < LIGHT), 1):
        for y, start, end in runs:
            letters[y, start:end] = k
    labels = np.zeros(grey.shape, np.int32)
    glyphs = []
    for (top, bottom, x0, x1), runs in boxes:
        if not specks and max(bottom - top, x1 - x0) < 0.2 * tallest:
            continue
        glyph = _Glyph(len(glyphs) + 1, top, bottom, x0, x1,
                       letter=int(letters[runs[0][0], runs[0][1]]))
        for y, start, end in runs:
            labels[y, start:end] = glyph.ident
        glyphs.append(glyph)
    light = grey < LIGHT
    for _ in range(3):
        for shift in ((0, 1), (0, -1), (1, 0), (-1, 0)):
            grown = np.roll(labels, shift, axis=(0, 1))
            take = (labels == 0) & light & (grown > 0)
            labels[take] = grown[take]
    return glyphs, labels


def _letter_band(glyphs: list[_Glyph]) -> tuple[float, float]:
    """(cap top, baseline) of the line: the median of its tall glyphs (≥ 0.8 × the tallest)."""
    tallest = max(g.height for g in glyphs)
    tall = [g for g in glyphs if g.height >= 0.8 * tallest]
    return float(np.median([g.top for g in tall])), float(np.median([g.bottom for g in tall]))


def _whole_letters(glyphs: list[_Glyph], cap: float) -> None:
    """The blur cuts a thin letter into pieces (an N's diagonal, a C's serif) on the dark
    threshold; the pieces that join on the light one are one letter and take the kind of
    its big pieces when they agree — else (a letter touching its superscript) each small
    piece goes with the nearest big one."""
    by_letter: dict[int, list[_Glyph]] = {}
    for g in glyphs:
        by_letter.setdefault(g.letter, []).append(g)
    for members in by_letter.values():
        big = [g for g in members if g.height >= 0.4 * cap]
        if not big or len(members) == 1:
            continue
        kinds = {g.kind for g in big}
        for g in members:
            if len(kinds) == 1:
                g.kind = big[0].kind
            elif g not in big:
                g.kind = min(big, key=lambda o: abs(o.x0 + o.x1 - g.x0 - g.x1)).kind


def _paint(grey: np.ndarray, labels: np.ndarray, glyphs: list[_Glyph],
           scale: float = 1.0) -> tuple[Image.Image, int]:
    """The glyphs alone on white (scaled), and the row their box began on."""
    top, bottom = min(g.top for g in glyphs), max(g.bottom for g in glyphs)
    x0, x1 = min(g.x0 for g in glyphs), max(g.x1 for g in glyphs)
    top, x0 = max(0, top - 2), max(0, x0 - 2)
    window = grey[top:bottom + 2, x0:x1 + 2]
    keep = np.isin(labels[top:bottom + 2, x0:x1 + 2], [g.ident for g in glyphs])
    img = Image.fromarray(np.where(keep, window, 255).astype(np.uint8))
    if scale != 1.0:
        img = img.resize((max(1, round(img.width * scale)), max(1, round(img.height * scale))),
                         Image.LANCZOS)
    return img, top


def _ink_only(img: Image.Image) -> Image.Image:
    """``img`` cropped to its ink (grey below :data:`LIGHT`)."""
    rows, cols = np.nonzero(np.asarray(img) < LIGHT)
    if not len(rows):
        return img
    return img.crop((int(cols.min()), int(rows.min()), int(cols.max()) + 1, int(rows.max()) + 1))


def flatten(grey: np.ndarray, band: tuple[int, int] | None = None, depth: int = 1
            ) -> tuple[Image.Image, list[tuple[int, int, int, int]]] | None:
    """The label in ``grey`` (only glyphs touching the rows ``band``) with its scripts set on
    the line, and its parts: (x0, x1 in the flat image, x0, x1 in ``grey``).  None: no ink.

    ``depth``: how many levels of scripts within scripts are set on the line as well.
    """
    glyphs, labels = _glyphs(grey, band)
    if not glyphs:
        return None
    cap_top, baseline = _letter_band(glyphs)
    cap = max(baseline - cap_top, 1.0)
    for g in glyphs:
        if g.height < 0.2 * cap and g.x1 - g.x0 > 2 * g.height:
            continue  # a bar: the "="'s, a minus — on the line
        if g.bottom > baseline + 0.12 * cap and g.top > cap_top + 0.3 * cap:
            g.kind = "sub"
        elif g.bottom < baseline - 0.3 * cap and (g.top < cap_top - 0.12 * cap
                                                  or g.height > 0.3 * cap):
            g.kind = "sup"  # rises above the caps, or floats high (a script's own script)
    _whole_letters(glyphs, cap)
    # a script's comma (P_{1,VC}) names nothing, and OCR reads "1," as "ly" or "U"
    glyphs = [g for g in glyphs if g.kind == "base" or g.height >= 0.38 * cap
              or g.x1 - g.x0 >= 0.2 * cap]
    glyphs.sort(key=lambda g: g.x0)
    groups: list[tuple[str, list[_Glyph]]] = []   # letters, and the scripts after them
    for g in glyphs:
        kind = "base" if g.kind == "base" else "script"
        if groups and groups[-1][0] == kind:
            groups[-1][1].append(g)
        else:
            groups.append((kind, [g]))
    placed = []   # (image, its top relative to the cap top, x0, x1 in grey)
    for kind, members in groups:
        if kind == "base":
            img, top = _paint(grey, labels, members)
            placed.append((img, top - cap_top, members))
            continue
        for script in ("sub", "sup"):
            part = [g for g in members if g.kind == script]
            if not part:
                continue
            img, _ = _paint(grey, labels, part)
            inner = flatten(np.asarray(img), None, depth - 1) if depth > 0 else None
            img = _ink_only(inner[0] if inner else img)
            img = img.resize((max(1, round(img.width / SCRIPT_SIZE)),
                              max(1, round(img.height / SCRIPT_SIZE))), Image.LANCZOS)
            placed.append((img, baseline - cap_top - img.height, part))  # on the baseline
    gap = max(2, int(0.12 * cap))
    top = min(p[1] for p in placed)
    height = int(max(p[1] + p[0].height for p in placed) - top) + 2 * gap
    flat = Image.new("L", (sum(p[0].width for p in placed) + gap * (len(placed) + 1), height),
                     255)
    parts, x = [], gap
    for img, dy, members in placed:
        flat.paste(img, (x, int(dy - top) + gap))
        parts.append((x, x + img.width, min(g.x0 for g in members), max(g.x1 for g in members)))
        x += img.width + gap
    return flat, parts


def label_zone(grey: np.ndarray, right: int, middle: int, text_height: float
               ) -> tuple[int, int, int, int] | None:
    """The box (x0, top, x1, bottom) of the label symbol ending at column ``right`` (an ``=``'s
    right edge, or a bracket's left edge) on the band of row ``middle``; None when no ink.

    ``text_height``: the page's usual word height (px).  Walking left from ``right``: the
    ``=`` itself, a gap of at most :data:`GAP_BEFORE_EQUALS` caps, the symbol with gaps of
    at most :data:`GAP_IN_SYMBOL` caps, at most :data:`MAX_WIDTH` caps wide; no piece of
    ink :data:`MAX_HEIGHT` text heights tall (a table's rule before a cell is no label).
    """
    cap = 0.75 * text_height
    top = max(0, int(middle - 1.4 * text_height))
    bottom = min(grey.shape[0], int(middle + 1.4 * text_height))
    x0 = max(0, int(right - (MAX_WIDTH + 4) * cap))
    window = grey[top:bottom, x0:right]
    if window.size == 0:
        return None
    band = (int(middle - 0.4 * text_height) - top, int(middle + 0.4 * text_height) - top)
    # a subscript's comma bridges its gap (M_{PC, NC}), hanging below the band as it may
    low = (band[0], band[1] + int(COMMA_DROP * text_height))
    found = [g for g in _glyphs(window, low, specks=True)[0] if g.height < MAX_HEIGHT * text_height]
    glyphs = [g for g in found if g.top < band[1]]
    if not glyphs:
        return None
    glyphs += [g for g in found if g.top >= band[1] and max(g.height, g.x1 - g.x0) <
               COMMA * text_height and min(o.x0 for o in glyphs) < g.x0 < max(o.x1 for o in glyphs)]
    # the label's own letters measure its gaps (the page's words are mostly lower case)
    cap = min(max(max(g.height for g in glyphs), 0.5 * text_height), 1.5 * text_height)
    columns = np.zeros(window.shape[1], bool)
    for g in glyphs:
        columns[g.x0:g.x1] = True
    ink = np.nonzero(columns)[0]
    if not len(ink) or right - x0 - ink[-1] > GAP_BEFORE_EQUALS * cap:
        return None
    # the clusters of ink columns from the right: the "=" (or the label itself), then more
    clusters, end = [], ink[-1]
    for a, b in zip(ink[::-1][1:], ink[::-1][:-1]):
        if b - a > 1:
            clusters.append((b, end))
            end = a
    clusters.append((ink[0], end))
    start = clusters[0][0]
    for k, (c0, c1) in enumerate(clusters[1:]):
        limit = GAP_BEFORE_EQUALS if k == 0 else GAP_IN_SYMBOL
        if start - c1 > limit * cap or clusters[0][1] - c0 > MAX_WIDTH * cap:
            break
        start = c0
    kept = [g for g in glyphs if g.x0 >= start]
    return (x0 + start, top + min(g.top for g in kept), x0 + clusters[0][1] + 1,
            top + max(g.bottom for g in kept))
