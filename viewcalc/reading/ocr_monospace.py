"""Printout lines in a monospace font (numpy, Octave, ``verbatim``) read per character cell.

Tesseract reads a typewriter font (cmtt, Courier, DejaVu Sans Mono) on a scan badly:
``-1.`` as ``v1.``, ``,`` as ``»``, ``0.`` as ``O.`` or ``i.``, ``]`` as ``1,``, whole rows
as garbage, often sure of it.  In a monospace font every character fills one cell of the
same width, the *pitch* ``p``, so a printout line is a row of cells at ``x0 + k·p``; that
tells where each character stands and that a blank cell is a space.

1. **Lines and pitch** (:func:`_lines`, :func:`_page_pitch`): the OCR words grouped into
   lines; on each, the glyphs are the runs of inked columns, and their centres ``c`` sit
   on one grid when ``|mean exp(2πi·c/p)|`` (the *coherence*) is near 1 at the page's
   pitch — a proportional font's glyphs scatter (coherence ≤ 0.65 on the corpus, printout
   lines ≥ 0.85).  The pitch and each line's origin are then fitted by least squares.
2. **Templates from the page** (:func:`_templates`): the words tesseract read sure
   (≥ :data:`HARVEST_CONFIDENCE`) whose inked cells are exactly as many as their
   characters give each cell's ink (grey, the line's cell window) a label.  Samples are
   aligned (a shift of up to :data:`SHIFT` px) and averaged per character; a sample that
   matches another character's mean better than its own (tesseract's ``4`` for a ``1``)
   is dropped; a character read once is kept when it is unlike every other template; a
   bracket the page gave no sample of is its partner's mirror image (:func:`_mirrored`).
   No font file: it works for any monospace font the page shows enough of.
3. **Cells** (:func:`read_by_cells`): each inked cell is the character whose template
   correlates best (normalised, best shift); it is *sure* when that correlation is at
   least :data:`MATCH` and clearly nearer than the second best (:data:`DISTANCE`).  A
   character without a template cannot be read so: that cell stays unsure.
4. **Words** (:func:`_line_words`), on a line with a bracket at an end (a numpy row;
   Octave's read well as they are): blank cells split the cells into words.  A tesseract
   word all of whose cell words read sure as printout tokens (:data:`_TOKEN`: numbers with
   their brackets and separators, ``array([-0.7,``) is replaced by them; a word with a digit
   that the sure cells contradict on a digit (:func:`_contradicts`) gets confidence 0
   (never a guess); sure cell words no kept word overlaps (a row tesseract dropped) are
   added.  Labels (``>>> M_wcvc``) are left to tesseract.

Pure numpy on the lines found; no tesseract run.
"""
from __future__ import annotations

import re
from dataclasses import replace

import numpy as np
from PIL import Image

from .model import Box, Word

#: Grey below this is a glyph's ink when the lines' glyphs are found.
INK = 128
#: A line is monospace when its glyph centres' coherence at the page's pitch is at least this.
MONO_COHERENCE = 0.8
#: ... and it has at least this many glyphs (a short line is coherent by chance).
MIN_GLYPHS = 6
#: Pitches looked for, × the median height of a printout line's words.
PITCH_RANGE = (0.3, 1.1)
#: Tesseract's words at least this sure give templates.
HARVEST_CONFIDENCE = 0.95
#: A template is the mean of at most this many samples (an Octave page has hundreds of 0s).
MAX_SAMPLES = 30
#: Largest shift (px, each way) between a cell and a template.
SHIFT = 1
#: A cell is read sure when its best correlation ``r1`` is at least MATCH and its distance
#: from that template, ``1 − r1``, at most DISTANCE × its distance from the next best's
#: (``1 − r2``): a real ``8`` fits its template at 0.96–0.98 and the ``3``'s at 0.84–0.86.
MATCH = 0.80
DISTANCE = 0.4
#: Two templates that correlate this well are one glyph under two names.
ALIKE = 0.90
#: A cell with less ink (darkness summed, in px) than this × pitch² is blank (a decimal
#: point has about 0.05).
BLANK = 0.015
#: A line is read whole when a bracket is among its first GATE inked cells (``Out[3]:
#: array([[``) or its last three.
GATE = 9
#: A confidence for a word read by its cells: sure, as tesseract's sure words.
CELL_CONFIDENCE = 0.96

#: A printout's token the cells may write: a number with its brackets and separator, or
#: brackets or a separator alone; after a call's letters (``array([-0.7``, as a text layer
#: has it: no space between).
_TOKEN = re.compile(r"(?:[A-Za-z_]+\()?(?:[\[(]*-?\d+(?:\.\d*)?[\]),;]*|[\[\]()]*[,;]?)")
#: Characters the cells compare, tesseract's minus forms as one.
_SAME = str.maketrans({"\u2212": "-"})
#: Tesseract's characters for a digit or a minus that :mod:`.ocr`'s rules mend from the ink
#: (``O.`` the zero, ``=1.`` and ``73.5`` the minus, ``—l`` the one).
_FIXED_LATER = "OoQ7=\u201c\u201d\"~lI"


def _lines(words: list[Word], scale: float) -> list[tuple[list[Word], float, float]]:
    """The words in lines (a word joins a line its height overlaps by half the smaller
    height: a low comma joins its row), each line's words left to right with its top and
    bottom in px."""
    lines: list[list] = []
    for w in sorted(words, key=lambda w: w.box.top + w.box.bottom):
        top, bottom = w.box.top / scale, w.box.bottom / scale
        for line in lines:
            shared = min(bottom, line[2]) - max(top, line[1])
            if shared > 0.5 * min(bottom - top, line[2] - line[1]):
                line[0].append(w)
                line[1], line[2] = min(line[1], top), max(line[2], bottom)
                break
        else:
            lines.append([[w], top, bottom])
    return [(sorted(ws, key=lambda w: w.box.x0), top, bottom) for ws, top, bottom in lines]


def _glyph_centres(ink: np.ndarray, x0: int, x1: int, top: int, bottom: int) -> np.ndarray:
    """The middles (px) of the runs of inked columns of ``ink[top:bottom, x0:x1]``."""
    cols = ink[max(0, top):bottom, max(0, x0):x1].any(0).astype(np.int8)
    edges = np.diff(np.r_[0, cols, 0])
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    return (starts + ends) / 2 + max(0, x0)


def _coherence(centres: np.ndarray, pitch: float) -> complex:
    return complex(np.exp(2j * np.pi * centres / pitch).mean())


def _page_pitch(glyphs: list[np.ndarray], height: float) -> float | None:
    """The pitch most lines' glyphs share: of the local maxima of the summed coherence
    (glyphs weighing) above 0.8 × the highest, the largest pitch (a half or a third of the
    pitch is as coherent; twice it is not)."""
    pitches = np.arange(PITCH_RANGE[0] * height, PITCH_RANGE[1] * height, 0.05)
    score = np.zeros(len(pitches))
    for c in glyphs:
        score += np.abs(np.exp(2j * np.pi * c[None, :] / pitches[:, None]).sum(1))
    total = sum(len(c) for c in glyphs)
    if not total or len(pitches) < 3:
        return None
    score /= total
    peaks = [k for k in range(1, len(score) - 1)
             if score[k] >= score[k - 1] and score[k] >= score[k + 1]
             and score[k] >= 0.8 * score.max()]
    return float(pitches[max(peaks)]) if peaks else None


def _fit_grid(glyphs: list[np.ndarray], pitch: float) -> tuple[float, list[float]]:
    """Least squares: one pitch and each line's origin, from its glyphs' cell numbers."""
    origins = [float(np.angle(_coherence(c, pitch)) / (2 * np.pi) * pitch) for c in glyphs]
    ks = [np.round((c - o) / pitch) for c, o in zip(glyphs, origins)]
    # centred per line, the slope of centre over cell number is the pitch
    num = sum(float(((k - k.mean()) * (c - c.mean())).sum()) for k, c in zip(ks, glyphs))
    den = sum(float(((k - k.mean()) ** 2).sum()) for k in ks)
    if den > 0:
        pitch = num / den
    origins = [float((c - k * pitch).mean()) for c, k in zip(glyphs, ks)]
    return pitch, origins


def _cell_windows(grey: np.ndarray, origin: float, pitch: float, k0: int, k1: int,
                  mid: float, height: int) -> np.ndarray:
    """Cells k0..k1 of a line: each cell's window (height + 2·SHIFT, width + 2·SHIFT) of
    the page's ``grey`` as ink (1 black, 0 paper), the cell at its centre."""
    width = int(round(pitch))
    out = np.zeros((k1 - k0, height + 2 * SHIFT, width + 2 * SHIFT), np.float32)
    top = int(round(mid - height / 2)) - SHIFT
    padded_top = max(0, -top)
    for n, k in enumerate(range(k0, k1)):
        left = int(round(origin + k * pitch - pitch / 2)) - SHIFT
        ys, xs = slice(max(0, top), top + height + 2 * SHIFT), slice(max(0, left),
                                                                     left + width + 2 * SHIFT)
        piece = (255 - grey[ys, xs].astype(np.float32)) / 255
        out[n, padded_top:padded_top + piece.shape[0],
            max(0, -left):max(0, -left) + piece.shape[1]] = piece
    return out


def _shifts(windows: np.ndarray) -> np.ndarray:
    """Every cell-sized crop of each window: (cells, shifts, pixels)."""
    n, hh, ww = windows.shape
    h, w = hh - 2 * SHIFT, ww - 2 * SHIFT
    crops = np.empty((n, (2 * SHIFT + 1) ** 2, h, w), np.float32)
    for dy in range(2 * SHIFT + 1):
        for dx in range(2 * SHIFT + 1):
            crops[:, dy * (2 * SHIFT + 1) + dx] = windows[:, dy:dy + h, dx:dx + w]
    return crops.reshape(n, -1, h * w)


def _normalised(a: np.ndarray) -> np.ndarray:
    """``a`` with each last-axis vector of mean 0 and norm 1 (a blank one stays 0), in place
    when it is a float32 array of its own."""
    a = a if a.dtype == np.float32 else a.astype(np.float32)
    a -= a.mean(-1, keepdims=True)
    norm = np.sqrt(np.einsum("...d,...d->...", a, a))[..., None]
    np.divide(a, norm, out=a, where=norm > 0)
    return a


def _body(ink: np.ndarray, x0: int, x1: int, top: int, bottom: int) -> tuple[float, float]:
    """A line's body (px): the rows from the digits' tops to the baseline, where the row's ink
    is at least a quarter of the fullest row's (brackets and commas reach further, thinly)."""
    rows = ink[max(0, top):bottom, max(0, x0):x1].sum(1)
    full = np.nonzero(rows >= 0.25 * rows.max())[0] if rows.size and rows.max() else []
    if not len(full):
        return top, bottom
    return max(0, top) + float(full[0]), max(0, top) + float(full[-1]) + 1


def _mono_lines(words: list[Word], ink: np.ndarray, scale: float):
    """The monospace lines of a page: (words, origin, first cell, last cell + 1, body top,
    body bottom) each, and the pitch (px); none when the page has no printout."""
    found = []
    for ws, top, bottom in _lines(words, scale):
        x0, x1 = int(ws[0].box.x0 / scale) - 2, int(max(w.box.x1 for w in ws) / scale) + 3
        centres = _glyph_centres(ink, x0, x1, int(top), int(bottom) + 1)
        if len(centres) >= MIN_GLYPHS:
            found.append((ws, top, bottom, x0, x1, centres))
    if not found:
        return [], 0.0
    height = float(np.median([b - t for _, t, b, *_ in found]))
    pitch = _page_pitch([f[5] for f in found], height)
    if pitch is None:
        return [], 0.0
    mono = [f for f in found if abs(_coherence(f[5], pitch)) >= MONO_COHERENCE]
    if not mono:
        return [], 0.0
    pitch, origins = _fit_grid([f[5] for f in mono], pitch)
    out = []
    for (ws, top, bottom, x0, x1, centres), origin in zip(mono, origins):
        if abs(_coherence(centres - origin, pitch)) < MONO_COHERENCE:
            continue
        ks = np.round((centres - origin) / pitch)
        body = _body(ink, x0, x1, int(top), int(bottom) + 1)
        out.append((ws, origin, int(ks.min()), int(ks.max()) + 1) + body)
    return out, pitch


def _harvest(line: list[Word], inked: np.ndarray, k0: int, scale: float, origin: float,
             pitch: float) -> list[tuple[str, int]]:
    """(character, cell index in the line's windows) for each cell of a word tesseract read
    sure whose inked cells are as many as its characters (a printout token, :data:`_TOKEN`;
    ``array(`` gives the call's letters)."""
    out = []
    for w in line:
        text = w.text.translate(_SAME)
        if w.confidence < HARVEST_CONFIDENCE or not _TOKEN.fullmatch(text):
            continue
        first = int(np.ceil((w.box.x0 / scale - origin) / pitch - 0.3))
        last = int(np.floor((w.box.x1 / scale - origin) / pitch + 0.3))
        cells = [k - k0 for k in range(first, last + 1)
                 if 0 <= k - k0 < len(inked) and inked[k - k0]]
        if len(cells) == len(text):
            out += list(zip(text, cells))
    return out


def _best(shifted: np.ndarray, templates: np.ndarray) -> np.ndarray:
    """(cells, characters): each cell's correlation with each template (normalised) at its
    best shift; the crops ``shifted`` need not be normalised: a template's mean is 0, so
    only a crop's spread (``|c − mean c|``, from its sums) divides."""
    if not len(templates):
        return np.zeros((len(shifted), 0), np.float32)
    n, shifts, pixels = shifted.shape
    flat = shifted.reshape(n * shifts, pixels)
    spread = np.einsum("ij,ij->i", flat, flat) - np.square(flat.sum(1)) / pixels
    spread = np.sqrt(np.maximum(spread, 0))[:, None]
    dots = flat @ templates.T
    fit = np.divide(dots, spread, out=np.zeros_like(dots), where=spread > 1e-6)
    return fit.reshape(n, shifts, -1).max(1)


def _templates(samples: list[tuple[str, np.ndarray]]) -> tuple[list[str], np.ndarray]:
    """The characters and their templates (normalised, flattened) from labelled cells'
    shifted crops (:func:`_shifts`): per character the mean of its samples, each at the
    shift that fits the mean best; a sample that fits another character's template better
    than its own (the own without it) is dropped, one read once is kept when it fits no
    other character's template (:data:`MATCH`), and two characters whose templates are alike (one
    glyph under two names: ``0`` and a letter O tesseract was sure of) keep neither."""
    by_char: dict[str, list[np.ndarray]] = {}
    for char, shifted in samples:
        group = by_char.setdefault(char, [])
        if len(group) < MAX_SAMPLES:
            group.append(shifted)
    middle = SHIFT * (2 * SHIFT + 1) + SHIFT  # the crop at no shift
    chars, sums, aligned = [], [], []
    for char, group in by_char.items():
        stack = _normalised(np.stack(group))  # (n, shifts, pixels)
        mean = _normalised(stack[:, middle].mean(0))
        for _ in range(2):
            pick = np.einsum("nsd,d->ns", stack, mean).argmax(1)
            crops = stack[np.arange(len(stack)), pick]
            mean = _normalised(crops.mean(0))
        chars.append(char)
        sums.append(crops.sum(0))
        aligned.append((stack, crops))
    if not chars:
        return [], np.zeros((0, 0), np.float32)
    means = _normalised(np.stack(sums))
    keep_chars, keep_sums = [], []
    for m, (stack, crops) in enumerate(aligned):
        n = len(crops)
        own = _normalised((sums[m][None, :] - crops))  # each sample's own template without it
        fit_own = np.einsum("nsd,nd->ns", stack, own).max(1)
        others = np.delete(means, m, axis=0)
        fit_other = _best(stack, others).max(1) if len(others) else np.zeros(n)
        # a character read once: kept when it is unlike every other character's template
        good = (fit_own >= fit_other) & (fit_own >= MATCH) if n > 1 else fit_other < MATCH
        if good.sum():
            keep_chars.append(chars[m])
            keep_sums.append(crops[good].sum(0))
    if not keep_chars:
        return [], np.zeros((0, 0), np.float32)
    means = _normalised(np.stack(keep_sums))
    alike = (means @ means.T) - 2 * np.eye(len(means)) >= ALIKE
    clear = ~alike.any(1)
    return [c for c, ok in zip(keep_chars, clear) if ok], means[clear]


#: Brackets that are each other's mirror image in every monospace font.
_MIRRORS = {"(": ")", ")": "(", "[": "]", "]": "["}


def _mirrored(chars: list[str], templates: np.ndarray, height: int
              ) -> tuple[list[str], np.ndarray]:
    """``chars`` and ``templates`` (each ``height`` rows), with the mirror image of a
    bracket's template for its partner when the page gave it none (numpy's closing ``]])``
    is what tesseract reads worst: ``IND)``, ``1D``)."""
    extra = [(_MIRRORS[c], t.reshape(height, -1)[:, ::-1].ravel())
             for c, t in zip(chars, templates) if c in _MIRRORS and _MIRRORS[c] not in chars]
    if not extra:
        return chars, templates
    return chars + [c for c, _ in extra], np.concatenate([templates, [t for _, t in extra]])


def _cell_words(k0: int, reads: list[str], inked: np.ndarray) -> list[tuple[int, int, str]]:
    """Runs of inked cells: (first, last + 1, text with ``?`` for an unsure cell)."""
    runs, start = [], None
    for n in range(len(inked) + 1):
        if n < len(inked) and inked[n]:
            start = n if start is None else start
        elif start is not None:
            runs.append((start, n))
            start = None
    return [(a + k0, b + k0, "".join(reads[a:b])) for a, b in runs]


def read_by_cells(words: list[Word], img: Image.Image, scale: float) -> list[Word]:
    """``words`` (a page's OCR words, boxes in points; ``scale`` points per pixel of ``img``)
    with those on its monospace lines read by their cells (see the module's text).

    Only a line with a bracket among its first :data:`GATE` or last three inked cells is
    read whole (a numpy row; Octave's rows, without brackets, read well as they are)."""
    grey = np.asarray(img)
    ink = grey < INK
    lines, pitch = _mono_lines(words, ink, scale)
    if not lines:
        return words
    height = int(round(1.6 * float(np.median([b - t for *_, t, b in lines]))))
    cells = []  # per line: its cells' windows, and which are inked
    samples: list[tuple[str, np.ndarray]] = []
    for ws, origin, k0, k1, top, bottom in lines:
        windows = _cell_windows(grey, origin, pitch, k0, k1, (top + bottom) / 2, height)
        core = windows[:, SHIFT + 1:-SHIFT - 1, SHIFT + 1:-SHIFT - 1]
        inked = core.sum((1, 2)) >= BLANK * pitch ** 2
        cells.append((windows, inked))
        found = _harvest(ws, inked, k0, scale, origin, pitch)
        if found:
            shifted = _shifts(windows[[n for _, n in found]])
            samples += [(c, shifted[m]) for m, (c, _) in enumerate(found)]
    chars, templates = _mirrored(*_templates(samples), height)
    if not chars:
        return words

    def read(windows: np.ndarray, which: np.ndarray) -> dict[int, str]:
        """The sure characters of the cells ``which``: cell → character."""
        fit = _best(_shifts(windows[which]), templates)
        order = np.sort(fit, 1)
        second = order[:, -2] if len(chars) > 1 else np.zeros(len(fit))
        sure = (order[:, -1] >= MATCH) & (1 - order[:, -1] <= DISTANCE * (1 - second))
        return {int(n): chars[int(fit[r].argmax())] for r, n in enumerate(which) if sure[r]}

    taken = {id(w) for ws, *_ in lines for w in ws}
    out = [w for w in words if id(w) not in taken]
    for (ws, origin, k0, k1, top, bottom), (windows, inked) in zip(lines, cells):
        places = np.nonzero(inked)[0]
        ends = np.r_[places[:GATE], places[-3:]] if len(places) > GATE + 3 else places
        known = read(windows, ends) if len(ends) else {}
        if not {"[", "]"} & set(known.values()):
            out += ws
            continue
        known.update(read(windows, np.setdiff1d(places, ends)) if len(places) > len(ends)
                     else {})
        reads = [known.get(n, "?") for n in range(len(inked))]
        out += _line_words(ws, [(text, _ink_box(ink, origin + (a - 0.5) * pitch,
                                                origin + (b - 0.5) * pitch, (top, bottom),
                                                height, ws[0].box.page, scale))
                                for a, b, text in _cell_words(k0, reads, inked)])
    return out


def _ink_box(ink: np.ndarray, x0: float, x1: float, body: tuple[float, float], height: int,
             page: int, scale: float) -> Box:
    """The box (points) of a cell word whose cells span ``x0``–``x1`` (px): as wide as its
    ink, from the line's ``body`` (top, baseline) to wherever its ink reaches within the
    cells' ``height`` (a lone separator's box is the line's, as a text layer has it)."""
    mid = (body[0] + body[1]) / 2
    x0, top = max(0, int(x0)), max(0, int(mid - height / 2))
    piece = ink[top:int(mid + height / 2) + 1, x0:int(x1) + 1]
    rows, cols = np.nonzero(piece.any(1))[0], np.nonzero(piece.any(0))[0]
    if not len(rows):
        return Box(page, x0 * scale, body[0] * scale, x1 * scale, body[1] * scale)
    return Box(page, (x0 + cols[0]) * scale, min(body[0], top + rows[0]) * scale,
               (x0 + cols[-1] + 1) * scale, max(body[1], top + rows[-1] + 1) * scale)


def _contradicts(cell: str, read: str) -> bool:
    """Whether a cell read sure and tesseract's character there differ on a digit: two digits,
    or a digit and a mark (not a mark the rules after make a digit or a minus of:
    :data:`_FIXED_LATER`)."""
    if cell == "?" or cell == read or not (cell.isdigit() or read.isdigit()):
        return False
    return cell.isdigit() == read.isdigit() or read not in _FIXED_LATER


def _line_words(line: list[Word], groups: list[tuple[str, Box]]) -> list[Word]:
    """A monospace line's words: tesseract's, each replaced by the cell words (text, box)
    it overlaps when all of them read sure as printout tokens; kept, but doubtful when it
    has a digit that the cells, where sure, contradict (:func:`_contradicts`); and the sure
    cell words no kept word overlaps."""
    spans = [(box.x0, box.x1) for _, box in groups]
    sure = [bool(_TOKEN.fullmatch(t)) for t, _ in groups]

    def over(w: Word, span) -> bool:
        shared = min(w.box.x1, span[1]) - max(w.box.x0, span[0])
        return shared > 0.3 * min(w.box.x1 - w.box.x0, span[1] - span[0])

    out, blocked = [], set()
    for w in line:
        mine = [g for g, span in enumerate(spans) if over(w, span)]
        if mine and all(sure[g] for g in mine):
            continue
        blocked.update(mine)
        text = w.text.translate(_SAME)
        cells = "".join(groups[g][0] for g in mine)
        if any(c.isdigit() for c in text) and len(cells) == len(text) and any(
                _contradicts(c, t) for c, t in zip(cells, text)):
            w = replace(w, confidence=0.0)
        out.append(w)
    return out + [Word(box, text, CELL_CONFIDENCE, "ocr")
                  for g, (text, box) in enumerate(groups) if sure[g] and g not in blocked]
