"""Typeset fractions on a scanned page (``\\frac{5}{2}``) found by their bars and read as one
word ``num/den``, as a text layer gives them (:func:`.pdf_layer._fractions`).  Pure: the
reads are :mod:`.ocr`'s (:func:`.ocr._fraction_words`).

Tesseract reads a fraction as two text lines, the numerator on one and the denominator on the
next, its bar lost or read as a dash: a matrix of fractions falls apart into rows that fit
no shape.  Here the bars are found first (:func:`find_fractions`): a flat stroke of ink
(:data:`MAX_THICK` thick, :data:`BAR_MIN_INCH`–:data:`BAR_MAX_INCH` long) that touches no
other ink, with one line of glyphs just above it and one just below (each within
:data:`GAP_INCH` of it), both inside its length and as wide as it (the text's convention:
a bar is as long as the wider part, a little more) and nothing but a comma or a speck beside
them.  A minus has nothing above and below it, a table's rule is longer than what it parts,
an underline has nothing below it, an ``=``'s bars no glyph over them.  A minus left of the
bar at its height is the fraction's sign.

Each part is read on paper of its own at three heights (:data:`READ_HEIGHTS`), digits only
(:func:`part_crops`, :func:`fraction_words`); the word is sure (:data:`SURE`) only when two
reads of each part give the same digits, sure, and none gives others, no ink the sign does
not account for stands just left of the bar (a minus the sign test missed would drop the
sign: a misread) and no part holds a piece wider than a digit or a radical (:func:`_radical`:
its bar over a digit, its check mark left of it); otherwise it is a word of confidence 0,
withheld, never guessed.  A radical whose ink leaves no doubt (:func:`_radical_parts`) is
read in its place: its coefficient and radicand as parts of their own, the word ``k√r/d``.  A part tesseract left out on two of the three sheets (a lone
``1``) is read again on an image of its own (:func:`lone_parts`); a digit the blur broke
by a light row is joined again.  Before tesseract reads the page and its
matrices each fraction is replaced by a stand-in, a ring the size of a digit
(:func:`stand_in`): the rows of a matrix and a tuple's commas and brackets read as they would
around a number, and :func:`take_stand_ins` puts the fraction back in the stand-in's word.
The lines with fractions outside a matrix are read again as a block
(:func:`fraction_lines`: the page layout drops them).  The word's box is centred on the bar
(a row's middle), from its top part's top to its bottom part's bottom.

Pixels of the page image throughout (grey, paper 255, at about 300 dpi).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, replace

import numpy as np
from PIL import Image, ImageDraw

from .model import Box, Word
from .ocr_labels import DARK, glyph_runs, run_box

#: A fraction bar or a minus is this thick at most (px: TeX's 0.4 pt rule, blurred by a scan,
#: is 2–4, its blurred edges included).
MAX_THICK = 6
#: A bar's length, inches: a single digit's width at 7 pt (\tfrac), up to six digits at 12 pt.
BAR_MIN_INCH, BAR_MAX_INCH = 0.03, 0.6
#: The parts stand within this of the bar (inches: TeX leaves 1–3 pt in a
#: text's fraction, up to 4 in a displayed one).
GAP_INCH = 0.08
#: A part is at most this tall (inches: a 14 pt digit), at least :data:`MIN_PART_INCH`.
MAX_PART_INCH, MIN_PART_INCH = 0.16, 0.03
#: Ink beside a part closer than this × its height belongs to something else: not a fraction.
CLEAR = 0.45
#: Ink beside a part no larger than this × its height either way is a comma, a point or a speck.
SMALL = 0.4
#: A part may overhang its bar by this many pixels (blur), the bar its wider part by this × its
#: height (TeX adds some 1 pt each side).
OVERHANG, BAR_MARGIN = 3, 0.8
#: The parts' digits are one size: the taller part at most this × the other's height.
LEVEL = 1.1
#: A piece of a part wider than this × the part's height is no digit (as
#: :data:`.ocr.DIGIT_WIDTH`).
DIGIT_WIDTH = 0.9
#: A radical's check mark reaches at least this × the part's height left of its radicand.
RADICAL_LEAD = 0.3
#: The sign: a flat stroke whose right end is within this × the parts' height left of the bar.
SIGN_REACH = 0.9
#: A minus is at least this × the parts' height long (TeX's: 0.9 × a digit's height).
SIGN_MIN = 0.3
#: A line with a fraction reaches this × the fraction's part height above and below its bar
#: (a tuple's parentheses and other entries, the label's letters).
LINE_REACH = 0.9
#: Each part is read scaled to these heights (px; tesseract reads digits best some 30–45 high).
READ_HEIGHTS = (32, 40, 48)
#: The confidence of a fraction whose reads agree: as sure as a sure OCR word.
SURE = 0.95
_DIGITS = re.compile(r"\d+")


@dataclass(frozen=True)
class Fraction:
    """One fraction's pieces (px, ends exclusive): bar, parts and sign as (x0, top, x1, bottom);
    ``sign`` None without a minus; ``stray`` when ink no sign accounts for stands left of it, a
    part holds a piece wider than a digit (a radical) or may have lost a stroke: the fraction
    is then never sure."""

    bar: tuple[int, int, int, int]
    numerator: tuple[int, int, int, int]
    denominator: tuple[int, int, int, int]
    sign: tuple[int, int, int, int] | None
    stray: bool
    #: a numerator ``k√r`` (:func:`_radical_parts`): the boxes of its coefficient (None: 1)
    #: and its radicand, read in its place
    radical: tuple[tuple | None, tuple] | None = None

    @property
    def parts(self) -> list[tuple[int, int, int, int]]:
        """The boxes read, in order: the numerator (or its coefficient and radicand), the
        denominator."""
        if self.radical is None:
            return [self.numerator, self.denominator]
        coefficient, radicand = self.radical
        return [coefficient] * (coefficient is not None) + [radicand, self.denominator]

    @property
    def digit_height(self) -> int:
        """The height of its digits (px): its taller part's, its radicand's with a radical
        (whose sign reaches above and below them)."""
        return max(p[3] - p[1] for p in self.parts[-2:])

    @property
    def box(self) -> tuple[int, int, int, int]:
        """The whole fraction, centred on the bar: (x0, top, x1, bottom)."""
        parts = [self.bar, self.numerator, self.denominator] + ([self.sign] if self.sign else [])
        middle = (self.bar[1] + self.bar[3]) / 2
        half = max(middle - self.numerator[1], self.denominator[3] - middle)
        return (min(p[0] for p in parts), int(middle - half),
                max(p[2] for p in parts), int(np.ceil(middle + half)))


def _flat_strokes(dark: np.ndarray, shortest: int, longest: int) -> list[tuple]:
    """Pieces of ink at most :data:`MAX_THICK` high, ``shortest``–``longest`` long, that touch
    no other ink (a pixel above and below, two at the ends): (x0, top, x1, bottom).

    The rows' runs of ink that long, stacked where they overlap, make a stroke; the rows above
    and below it with ink over its length are its blurred edges (a scan breaks them into
    pieces), up to :data:`MAX_THICK` in all."""
    starts = dark.copy()
    starts[:, 1:] &= ~dark[:, :-1]
    lasts = dark.copy()
    lasts[:, :-1] &= ~dark[:, 1:]
    rows, firsts = np.nonzero(starts)
    ends = np.nonzero(lasts)[1] + 1
    keep = (ends - firsts >= shortest) & (ends - firsts <= longest)
    # [x0, top, x1, bottom] by the row after their last
    open_strokes: dict[int, list[list[int]]] = {}
    strokes = []
    for y, a, b in zip(rows[keep].tolist(), firsts[keep].tolist(), ends[keep].tolist()):
        for s in open_strokes.get(y, []):
            if s[0] < b and a < s[2]:
                open_strokes[y].remove(s)
                s[0], s[2], s[3] = min(s[0], a), max(s[2], b), y + 1
                break
        else:
            s = [a, y, b, y + 1]
            strokes.append(s)
        open_strokes.setdefault(y + 1, []).append(s)
    height, width = dark.shape
    out = []
    for x0, top, x1, bottom in strokes:
        while top > 0 and dark[top - 1, x0:x1].any() and bottom - top <= MAX_THICK:
            top -= 1
        while bottom < height and dark[bottom, x0:x1].any() and bottom - top <= MAX_THICK:
            bottom += 1
        if bottom - top > MAX_THICK or top < 2 or bottom > height - 2 or x0 < 2 \
                or x1 > width - 2:
            continue  # a digit's or letter's stroke goes on up or down
        ring = dark[top - 1:bottom + 1, x0 - 2:x1 + 2].sum() - dark[top:bottom, x0:x1].sum()
        if ring <= 2:  # a pixel or two of blur at its ends at most: it stands alone
            out.append((x0, top, x1, bottom))
    return out


def _part(dark: np.ndarray, bar: tuple, above: bool, dpi: float, height: int | None = None,
          tallest: float = MAX_PART_INCH) -> tuple | None:
    """The glyphs right above (or below) ``bar`` as one box (x0, top, x1, bottom, odd,
    joined), when they are one line of glyphs within the bar's length with nothing beside
    them (``odd``: one of them wider than a digit, or a radical, :func:`_radical`); else None.

    The part's rows are found by the ink over the bar: past the gap to the next blank row,
    and on past a light row or two with ink again after it (``joined``: a digit's own stroke,
    a 3's or 7's top, that the scan's blur left apart).  Given its ``height`` (the other
    part's), it ends at the row of least ink within :data:`OVERHANG` rows of that height
    instead: the digit of a matrix's next row stacked over or under it touches it through a
    blurred row or two.  A part is at most ``tallest`` inches high."""
    x0, top, x1, bottom = bar
    reach, gap = int((tallest + GAP_INCH) * dpi), int(GAP_INCH * dpi)
    # a row's gap: the bar's blurred edge is no part
    rows = range(top - 2, max(-1, top - 2 - reach), -1) if above else \
        range(bottom + 1, min(dark.shape[0], bottom + 1 + reach))
    ink = dark[:, max(0, x0 - OVERHANG):x1 + OVERHANG][list(rows)].sum(axis=1)
    inked = np.nonzero(ink > 1)[0]
    if not inked.size or inked[0] > gap:
        return None
    start = int(inked[0])
    blank = np.nonzero(ink[start:] == 0)[0]
    whole = start + int(blank[0]) if blank.size else len(ink)  # to the first blank row
    joined = False
    if height is None:
        if not blank.size:
            return None  # taller than a part: a line of text
        end = whole
        while (ink[end + 1:end + 3] > 1).any():  # more ink a light row or two past it
            again = end + 1 + int(np.argmax(ink[end + 1:end + 3] > 1))
            blank = np.nonzero(ink[again:] == 0)[0]
            if not blank.size:
                return None
            end, joined = again + int(blank[0]), True
    else:
        lo, hi = start + height - OVERHANG, min(len(ink), start + height + OVERHANG + 1)
        if lo >= hi:
            return None
        end = lo + int(np.argmin(ink[lo:hi]))
    y0, y1 = sorted((rows[start], rows[end - 1]))
    y1 += 1
    w0, w1 = sorted((rows[start], rows[whole - 1]))
    if not MIN_PART_INCH * dpi <= y1 - y0 <= tallest * dpi:
        return None
    c0 = max(0, x0 - reach)
    pieces = [run_box(r) for r in glyph_runs(dark[y0:y1, c0:x1 + reach])]
    pieces = [(p[2] + c0, p[0] + y0, p[3] + c0, p[1] + y0) for p in pieces]  # (x0, top, x1, bot)
    near = [p for p in pieces if p[0] < x1 and p[2] > x0]
    if not near:
        return None  # the ink over the bar's ends belongs to its neighbours
    box = (min(p[0] for p in near), y0, max(p[2] for p in near), y1)
    if box[0] < x0 - OVERHANG or box[2] > x1 + OVERHANG:
        return None
    # a comma after the fraction, a speck, a decimal point are small; a letter or digit is not
    tall, clear = y1 - y0, CLEAR * (y1 - y0)
    beside = [p for p in pieces if p not in near and p[0] < box[2] + clear
              and p[2] > box[0] - clear and max(p[2] - p[0], p[3] - p[1]) > SMALL * tall]
    if beside:
        return None
    # a piece wider than a digit: a radical's sign under its bar (2√5 read 429), digits
    # blurred together
    wide = any(p[2] - p[0] > DIGIT_WIDTH * tall for p in near)
    return box + (wide or _radical(dark[min(y0, w0):max(y1, w1 + 1), box[0]:box[2]], tall),
                  joined)


def _radical(dark: np.ndarray, tall: int) -> bool:
    """Whether a part's ink (its rows to the first blank one: a height cut may have left the
    radical's bar out) holds a radical: a piece whose columns hold a digit's (half the
    part's height ``tall`` or more: a blurred 5 falls apart) and that reaches higher, its
    bar over the digit, and further left, its check mark (:data:`RADICAL_LEAD` × the height
    or more) — ``9√5``: the ``5`` under the bar, read ``95`` when the sign's stroke is left
    out.  (A blurred digit's pieces share its edges.)"""
    pieces = [run_box(r) for r in glyph_runs(dark)]  # (top, bottom, x0, x1)
    return any(p is not q and q[1] - q[0] >= tall / 2 and p[0] < q[0] < p[1]
               and p[2] + RADICAL_LEAD * tall <= q[2] and q[3] <= p[3]
               for p in pieces for q in pieces)


#: A radical read in its place: its check mark reaches this many × the radicand's height
#: left of it (TeX's: 1.1–1.2), its left tick this × that height high at most (a digit
#: touching it would be as high as the radicand).
CHECK_WIDTH, TICK = (0.8, 1.4), 0.75
#: A numerator with a radical is at most this high (inches: its sign reaches some 1.5 × a
#: digit's height, above and below the digits).
RADICAL_INCH = 0.24
#: The digits of one number stand closer than this × their height; the radical's bar ends
#: as close past its radicand.
GAP_IN_NUMBER = 0.35


def _radical_parts(dark: np.ndarray, num: tuple | None, den: tuple | None
                   ) -> tuple[tuple | None, tuple] | None:
    """A numerator ``k√r`` over a plain denominator, as the boxes (x0, top, x1, bottom) of
    its coefficient (None when it has none: ``√5``) and its radicand; None when the parts
    are anything else, or anything about them is in doubt.

    The numerator (as found before any cut to the denominator's height) is one radical's
    sign — a piece reaching the part's top, its bar over the radicand's digits, its check
    mark :data:`CHECK_WIDTH` × their height left of them, its left tick no higher than
    :data:`TICK` × that, its bar ending just past them — the radicand under its bar, the
    coefficient's digits left of it, each piece as high as a digit and no wider, the digits
    of each close together (:data:`GAP_IN_NUMBER`: none hides in the sign), and nothing else; the denominator is as
    high as the radicand (within :data:`LEVEL`) and holds no odd piece."""
    if num is None or den is None or den[4] or den[5] or num[5]:
        return None
    x0, top, x1, bottom = num[:4]
    window = dark[top:bottom, x0:x1]
    pieces = [run_box(r) for r in glyph_runs(window)]  # (top, bottom, x0, x1)
    sign = max(pieces, key=lambda p: (p[1] - p[0]) * (p[3] - p[2]))
    under = [p for p in pieces if p is not sign and sign[2] < p[2] and p[3] <= sign[3]]
    left = [p for p in pieces if p[3] <= sign[2]]
    if sign[0] != 0 or not under or len(under) + len(left) + 1 != len(pieces):
        return None
    radicand = _around(under)
    high = radicand[3] - radicand[1]
    tick = np.nonzero(window[:, sign[2]:sign[2] + max(1, int(0.3 * high))].any(axis=1))[0]
    if radicand[1] <= sign[0] or sign[1] < radicand[3] or \
            not CHECK_WIDTH[0] * high <= radicand[0] - sign[2] <= CHECK_WIDTH[1] * high or \
            tick[-1] - tick[0] + 1 > TICK * high or \
            max(high, den[3] - den[1]) > LEVEL * min(high, den[3] - den[1]):
        return None
    coefficient = None
    if left:
        coefficient = _around(left)
        if not high / LEVEL <= coefficient[3] - coefficient[1] <= LEVEL * high:
            return None
    if any(p[3] - p[2] > DIGIT_WIDTH * high for p in under + left) or \
            sign[3] - radicand[2] > GAP_IN_NUMBER * high or \
            any(_gaps(group, GAP_IN_NUMBER * high) for group in (under, left)):
        return None  # a digit may have run into the sign's bar, or hide between others
    return tuple(None if b is None else (b[0] + x0, b[1] + top, b[2] + x0, b[3] + top)
                 for b in (coefficient, radicand))


def _around(pieces: list[tuple]) -> tuple[int, int, int, int]:
    """The box (x0, top, x1, bottom) round pieces (top, bottom, x0, x1)."""
    return (min(p[2] for p in pieces), min(p[0] for p in pieces),
            max(p[3] for p in pieces), max(p[1] for p in pieces))


def _gaps(pieces: list[tuple], widest: float) -> bool:
    """Whether two pieces (top, bottom, x0, x1) next to each other leave a gap wider than
    ``widest`` between them."""
    spans = sorted(p[2:] for p in pieces)
    return any(b[0] - a[1] > widest for a, b in zip(spans, spans[1:]))


def _sign(dark: np.ndarray, strokes: list[tuple], bar: tuple, left: int, tall: int
          ) -> tuple[tuple | None, bool]:
    """The minus left of a fraction (a flat stroke at the bar's height ending within
    :data:`SIGN_REACH` × ``tall`` of ``left``), and whether another horizontal stroke of ink
    stands there (a minus the test missed: blurred into a speck, broken)."""
    middle = (bar[1] + bar[3]) / 2
    reach = int(SIGN_REACH * tall)
    clear = int(CLEAR * tall)  # a minus has no ink over or under it (another fraction's bar)
    signs = [s for s in strokes if left - reach <= s[2] < left and s[2] - s[0] >= SIGN_MIN * tall
             and abs((s[1] + s[3]) / 2 - middle) <= 0.2 * tall
             and not dark[max(0, s[1] - clear):s[3] + clear, s[0]:s[2]].sum()
             - dark[s[1]:s[3], s[0]:s[2]].sum()]
    sign = max(signs, key=lambda s: s[2]) if signs else None
    x0 = max(0, left - reach)
    window = dark[max(0, int(middle - 0.25 * tall)):int(middle + 0.25 * tall) + 1, x0:left].copy()
    if sign is not None:
        window[:, max(0, sign[0] - 2 - x0):sign[2] + 2 - x0] = False
    return sign, _longest_run(window) >= SIGN_MIN * tall


def _longest_run(mask: np.ndarray) -> int:
    """The longest horizontal run of ``mask`` (0: none)."""
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), np.int8)
    padded[:, 1:-1] = mask
    edges = np.diff(padded, axis=1)
    lengths = np.nonzero(edges == -1)[1] - np.nonzero(edges == 1)[1]
    return int(lengths.max()) if lengths.size else 0


def find_fractions(grey: np.ndarray, dpi: float) -> list[Fraction]:
    """Every fraction on the page image ``grey``: a bar with its two parts (see the module)."""
    dark = grey < DARK
    strokes = _flat_strokes(dark, int(BAR_MIN_INCH * dpi), int(BAR_MAX_INCH * dpi))
    found = []
    for bar in strokes:
        num, den = first = _part(dark, bar, True, dpi), _part(dark, bar, False, dpi)
        if num is None and den is None:
            continue
        high = _part(dark, bar, True, dpi, tallest=RADICAL_INCH) if num is None or num[4] \
            else None  # a radical's sign reaches above the digits
        radical = _radical_parts(dark, high, den)
        if radical is not None:  # read in its place: its sign as any fraction's
            num = high
            digit = radical[1][3] - radical[1][1]
            widest = max(num[2], den[2]) - min(num[0], den[0])
            if widest - OVERHANG <= bar[2] - bar[0] <= widest + BAR_MARGIN * digit:
                sign, stray = _sign(dark, strokes, bar, min(bar[0], num[0], den[0]), digit)
                found.append(Fraction(bar, num[:4], den[:4], sign, stray, radical))
            continue
        high, low = (p[3] - p[1] if p else 0 for p in (num, den))
        # a stacked row's digit touches one part (or the minus beside that digit): that part
        # cut to the other's height
        if num and (den is None or low > LEVEL * high):
            den = _part(dark, bar, False, dpi, high)
        elif den and (num is None or high > LEVEL * low):
            num = _part(dark, bar, True, dpi, low)
        if num is None or den is None:
            continue
        tall = max(num[3] - num[1], den[3] - den[1])
        widest = max(num[2], den[2]) - min(num[0], den[0])
        if not widest - OVERHANG <= bar[2] - bar[0] <= widest + BAR_MARGIN * tall:
            continue  # a rule between two cells of a table, longer than what it divides
        sign, stray = _sign(dark, strokes, bar, min(bar[0], num[0], den[0]), tall)
        # a part joined past a light row is a digit's stroke when that makes it as tall as the
        # other part; else it may be a stroke of something else, or one lost.  A part odd
        # before its cut to the other's height stays so: a radical reaches above the digits.
        heights = sorted((num[3] - num[1], den[3] - den[1]))
        odd = any(p is not None and (p[4] or p[5] and heights[1] > LEVEL * heights[0])
                  for p in first + (num, den))
        found.append(Fraction(bar, num[:4], den[:4], sign, stray or odd))
    return found


def stand_in(grey: np.ndarray, fractions: list[Fraction]) -> np.ndarray:
    """``grey`` with every fraction painted white (two pixels round its box: the blur) and a
    ring the size of a digit drawn on its bar, where its middle was: a zero to tesseract.

    A matrix row or a tuple with holes where its fractions stood falls apart for tesseract
    (its page layout drops ``(1,   ,   , 1)`` as noise, or reads letters there); with a digit
    in each hole it reads the row as any other, its brackets, commas and other numbers, and
    :func:`take_stand_ins` puts the fractions back in its words."""
    img = Image.fromarray(grey.copy())
    draw = ImageDraw.Draw(img)
    for f in fractions:
        x0, top, x1, bottom = f.box
        draw.rectangle((x0 - 2, top - 2, x1 + 1, bottom + 1), fill=255)
        tall = f.digit_height
        cx, cy = (x0 + x1) / 2, (f.bar[1] + f.bar[3]) / 2
        draw.ellipse((cx - 0.3 * tall, cy - 0.5 * tall, cx + 0.3 * tall, cy + 0.5 * tall),
                     outline=0, width=max(2, round(tall / 10)))
    return np.asarray(img)


def fraction_lines(fractions: list[Fraction], regions) -> list[tuple[int, int]]:
    """The rows (top, bottom) of the lines that hold fractions outside the matrices
    (``regions``: (x0, top, x1, bottom)), :data:`LINE_REACH` × a part's height round each
    bar, overlapping ones joined.

    Tesseract's page layout drops a tuple of fractions even with its stand-ins (a line
    ``P₁ᴺᶜ = (0, 0, 0, 1)`` set far from any other): these lines are read again as a block."""
    bands = []
    for f in fractions:
        x0, top, x1, bottom = f.box
        if any(r[0] <= (x0 + x1) / 2 <= r[2] and r[1] <= (top + bottom) / 2 <= r[3]
               for r in regions):
            continue
        middle = (f.bar[1] + f.bar[3]) / 2
        reach = LINE_REACH * f.digit_height
        bands.append((max(0, int(middle - reach)), int(middle + reach)))
    joined: list[tuple[int, int]] = []
    for top, bottom in sorted(bands):
        if joined and top <= joined[-1][1]:
            joined[-1] = (joined[-1][0], max(joined[-1][1], bottom))
        else:
            joined.append((top, bottom))
    return joined


#: A stand-in as tesseract reads it: its ring (a zero, an O, a ``Q``, a ``©``, ``O0``),
#: brackets round it, a separator after it.
_STAND_IN = re.compile(r"([(\[]*)(?:[0Oo]{1,2}|[Q\u00a9])([)\]]*)([,;.]?)")


#: What may stand glued to a stand-in: a number with its brackets and separator, or one mark
#: (``))`` is a misread ``1)``: the tuple would lose its last entry).
_BESIDE = re.compile(r"[(\[]?[-\u2212]?\d[\d.]*[)\]]?[,;]?|[()\[\],;]")


def _pieces(text: str) -> list[str]:
    """A word over stand-ins cut at its separators.  A word without a comma or semicolon
    whose stand-ins end in points (``0.0.0.1)``: a tuple's commas all read small) is cut
    after each point that follows a stand-in, when two or more do and none is left after
    them: a fraction has no decimal point (one alone may be a number's, ``0.5``, beside a
    stand-in tesseract lost, and so may one after them)."""
    pieces = [p for p in re.findall(r"[^,;]*[,;]?", text) if p]
    if len(pieces) > 1 or "." not in text:
        return pieces
    out, rest = [], text
    while rest:
        m = _STAND_IN.match(rest)
        if not m or m.group(3) != ".":
            if "." in rest:  # a point in what follows: a number's (0.5 set between them)
                return pieces
            out.append(rest)
            break
        out.append(m.group())
        rest = rest[m.end():]
    return out if len(out) - (not _STAND_IN.fullmatch(out[-1])) >= 2 else pieces


def take_stand_ins(words: list[Word], fractions: list[Word]) -> tuple[list[Word], list[Word]]:
    """``words`` read on a page with :func:`stand_in` s without the stand-ins, and the
    fractions (``fractions``, as :func:`fraction_words` made them) with the brackets and
    separators read round their stand-ins (``(0,`` → ``(−5/2,``).

    Tesseract glues a stand-in to what follows it in a tuple (``0,1)``, ``0,0`` for two
    fractions): a word over fractions is cut at its separators (:func:`_pieces`), each
    piece that is a stand-in taken by the fraction under it, in turn, the others kept as
    words between the fractions.  A word whose stand-ins do not match the fractions under
    it one for one is dropped and its fractions made doubtful: a stand-in's zero never stays
    a number.  A word without a stand-in whose box reaches over a fraction that another
    word's stand-in takes (``(1,`` beside ``0,``: tesseract's box of a comma runs on) is an
    ordinary word beside it."""
    found = {id(f): f for f in fractions}
    plans = []  # per word: the fractions under it, its pieces, the stand-in pieces' places
    for w in words:
        # the fractions whose stand-in (a ring on the box's middle) the word covers
        over = sorted((f for f in fractions if w.box.x0 < _middle_x(f) < w.box.x1
                       and f.box.top < (w.box.top + w.box.bottom) / 2 < f.box.bottom),
                      key=lambda f: f.box.x0)
        pieces = _pieces(w.text)
        plans.append((w, over, pieces, [k for k, p in enumerate(pieces)
                                         if _STAND_IN.fullmatch(p)]))
    taken = {id(f) for _, over, _, ins in plans if ins and len(ins) == len(over) for f in over}
    out = []
    for w, over, pieces, ins in plans:
        if not ins and over and all(id(f) in taken for f in over):
            over = []
        if not over:
            out.append(w)
            continue
        others = [p for k, p in enumerate(pieces) if k not in ins]
        if len(ins) != len(over) or any(found[id(f)] is not f for f in over) or \
                not all(_BESIDE.fullmatch(p) for p in others):
            for f in over:
                found[id(f)] = replace(found[id(f)], confidence=0.0)
            continue
        edges = [w.box.x0] + [x for f in over for x in (f.box.x0, f.box.x1)] + [w.box.x1]
        for k, p in enumerate(pieces):
            done = sum(i < k for i in ins)  # stand-ins before this piece
            if k in ins:
                f = over[done]
                opening, closing, mark = _STAND_IN.fullmatch(p).groups()
                # a fraction has no decimal point: a point after it is a comma read small
                found[id(f)] = Word(f.box, opening + f.text + closing + mark.replace(".", ","),
                                    f.confidence, f.source)
            else:  # between the fractions it stands between
                x0, x1 = edges[2 * done], edges[2 * done + 1]
                out.append(Word(Box(w.box.page, x0, w.box.top, max(x0, x1), w.box.bottom), p,
                                w.confidence, w.source))
    return out, list(found.values())


def _middle_x(w: Word) -> float:
    return (w.box.x0 + w.box.x1) / 2


def _crop(grey: np.ndarray, box: tuple, height: int) -> Image.Image:
    """A part's ink alone (the bar and a touching digit's blur left out), on paper a few
    pixels wide round it, scaled so its glyphs are ``height`` high."""
    x0, top, x1, bottom = box
    pad = 6
    img = Image.new("L", (x1 - x0 + 2 * pad, bottom - top + 2 * pad), 255)
    img.paste(Image.fromarray(grey[top:bottom, x0:x1]), (pad, pad))
    factor = height / max(1, bottom - top)
    return img.resize((max(1, round(img.width * factor)), max(1, round(img.height * factor))),
                      Image.LANCZOS)


def part_crops(grey: np.ndarray, fractions: list[Fraction]) -> list[Image.Image]:
    """Every fraction's parts (:attr:`Fraction.parts`), scaled to each of
    :data:`READ_HEIGHTS` in turn: [h₀: num₀, den₀, num₁, den₁ …, h₁: num₀ …]."""
    return [_crop(grey, part, h) for h in READ_HEIGHTS for f in fractions for part in f.parts]


def lone_parts(fractions: list[Fraction], reads: list[list[Word]]) -> list[int]:
    """The parts (numbered as :func:`part_crops` gives them at one height) in which fewer
    than two of their reads on the stacked sheets (as :func:`fraction_words` gets them)
    found anything: tesseract drops a lone digit among many now and then (the ``4`` of
    ``4/5`` read at one height of three), and one read alone never makes a fraction sure.
    They are read again, each part on an image of its own (not a stray fraction's: never
    sure)."""
    owners = [f for f in fractions for _ in f.parts]
    n = len(owners)
    return [i for i in range(n) if not owners[i].stray
            and sum(bool(reads[s * n + i]) for s in range(len(READ_HEIGHTS))) < 2]


def fraction_words(fractions: list[Fraction], reads: list[list[Word]], page: int,
                   scale: float, sure: float) -> list[Word]:
    """Each fraction as a word ``−num/den`` (``scale``: points per pixel), from the words read
    on each of its :func:`part_crops` (digits only).  A part is the digits at least two of its
    reads give, each of their words read at ``sure`` or more, when no read gives other ones
    (a read that finds nothing — tesseract drops a lone digit now and then — says nothing);
    the fraction is confident when both parts are and no stray ink stands where its sign
    would; else its confidence is 0."""
    texts = ["".join(w.text for w in sorted(ws, key=lambda w: w.box.x0)) for ws in reads]
    confident = [bool(ws) and min(w.confidence for w in ws) >= sure for ws in reads]
    n = sum(len(f.parts) for f in fractions)
    out, first = [], 0
    for f in fractions:
        parts, agreed = [], not f.stray
        for j in range(len(f.parts)):
            mine = [s * n + first + j for s in range(len(READ_HEIGHTS))]
            said = [i for i in mine if texts[i]]
            parts.append(texts[said[0]] if said else "")
            agreed = agreed and len(said) >= 2 and all(
                texts[i] == parts[-1] and confident[i] for i in said) and \
                bool(_DIGITS.fullmatch(parts[-1]))
        first += len(f.parts)
        if f.radical is not None:  # [coefficient,] radicand, denominator
            parts = ["\u221a".join(parts[:-1]) if f.radical[0] else "\u221a" + parts[0],
                     parts[-1]]
        x0, top, x1, bottom = f.box
        out.append(Word(Box(page, x0 * scale, top * scale, x1 * scale, bottom * scale),
                        ("\u2212" if f.sign else "") + "/".join(parts), SURE if agreed else 0.0,
                        "ocr"))
    return out
