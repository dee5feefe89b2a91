"""Number structures from the words' geometry alone: lines, tuples, grids.  Pure.

- A **line** is a set of words whose vertical centres agree (within a third of
  the text height).
- A **number word** is a word that, bracket and separator characters
  stripped, reads as one number (``−0.5145``, ``0,4472``, ``24/11``,
  ``2√5/5``, numpy's ``1.``); a word ``1,0.5571`` is two.
- A **tuple** is ``( a, b, … )`` on one line: numbers between an opening and a
  closing bracket, nothing else.
- A **grid** is a block of rows on successive lines, each row a run of number
  words with nothing between them (no text, no bracket piece, no rule), all
  rows with the same count and their columns overlapping in x.  Side-by-side
  blocks are separate grids because a bracket, a word or a rule stands between
  them.  One-column grids are column vectors.

Nothing here knows what a number means; :mod:`.place` names the structures.
"""
from __future__ import annotations

import re
import statistics
from dataclasses import dataclass, replace
from functools import cached_property

from .model import Box, Page, Word

_NUMBER = re.compile(r"[-−–+]?(?:\d+(?:[.,]\d+)?(?:[eE][-+]?\d+)?|\d*√\d+(?:[.,]\d+)?)"
                     r"(?:/\d*√?\d+)?")
_OPEN = "([{"
_CLOSE = ")]}"
_BRACKET_PIECES = set("[]()|{}⎡⎢⎣⎤⎥⎦⎛⎜⎝⎞⎟⎠⎧⎨⎩⎫⎬⎭⎪‖")


def is_delimiter(text: str) -> bool:
    """A bracket or a piece of a big one (TeX's private-use glyphs) and nothing else.

    numpy's ``array([[`` counts as one: it opens the matrix as ``[[`` does; so does
    ``array(`` alone (OCR reads ``array( [[``).
    """
    text = (text[len("array("):] or "(") if text.startswith("array(") else text
    return bool(text) and all(c in _BRACKET_PIECES or 0xE000 <= ord(c) <= 0xF8FF for c in text)


@dataclass(frozen=True)
class Token:
    """A word as the layout sees it: its numbers (texts as printed) and its brackets."""

    word: Word
    numbers: tuple[str, ...]   # () for a text word
    opens: bool = False        # starts with ( [ {
    closes: bool = False       # ends with ) ] }
    separator: bool = False    # ends with , or ;
    led: bool = False          # starts with , or ; (Word's equations set it before the number)
    glued: bool = False        # numbers written together by a tab stop: "00.928477-0.371391"

    @property
    def box(self) -> Box:
        return self.word.box

    @property
    def text(self) -> str:
        return self.word.text


def token(word: Word) -> Token:
    """Classify one word: a number word (one or two numbers) or text."""
    text = word.text.strip()
    if _PROMPT.fullmatch(text):
        return Token(word, ())
    core = text[len("array("):] if text.startswith("array(") else text  # numpy's repr
    opens = bool(core) and core[0] in _OPEN
    core = core.lstrip(_OPEN)
    led = core[:1] in (",", ";") and core[1:2].isdigit() | (core[1:2] in "-−")  # ",−3"
    core = core[1:] if led else core
    separator = core.endswith((",", ";"))
    core = core.rstrip(",;")
    if core.endswith((").", "].")):  # a sentence ends after the tuple
        core = core[:-1]
    closes = bool(core) and core[-1] in _CLOSE
    core = core.rstrip(_CLOSE + ",;")
    if core.endswith(".") and core[:-1].lstrip("-−").isdigit():
        core = core[:-1]  # numpy prints 1. for 1.0
    if _number(core):
        return Token(word, (core,), opens, closes, separator, led)
    # "1,0.5571", "−3,2.040,−3.600": numbers and commas, the decimal marks being points
    parts = core.split(",")
    if len(parts) >= 2 and "." in core and all(_number(p) for p in parts):
        return Token(word, tuple(parts), opens, closes, separator, led)
    glued = bool(_GLUED.fullmatch(core)) and \
        (core.count(".") > 1 or bool(re.search(r"\d[-−]", core)) or _padded(core))
    return Token(word, (), opens, closes, separator, led, glued)


def _number(text: str) -> bool:
    return bool(_NUMBER.fullmatch(text)) and not _padded(text)


def _padded(text: str) -> bool:
    """``00.500000``: no one prints a leading 0 before a digit; a 0 and a pushed-on 0.500000."""
    return bool(re.match(r"[-−–+]?0\d", text))


_GLUED = re.compile(r"[-−]?\d[\d.−-]*\d")
#: IPython's prompt number, ``[3]`` or ``[3]:`` (OCR reads ``Out[3]:`` as ``Out [3]``): no answer.
_PROMPT = re.compile(r"\[\d+\]:?")
_PLAIN = re.compile(r"[-−]?(?:0|[1-9]\d*)(?:\.\d+)?")


def split_glued(run: list[Token], upper: list[Token]) -> list[Token] | None:
    """``run`` with its one glued word split so that every piece stands in its column of
    ``upper`` (a whole row of the same block), when exactly one split does; else ``None``
    (never a guess).

    A piece's place is estimated from the word's box and the usual widths of its
    characters (a digit 1, a point 0.5, a hyphen 0.67) — an OCR'd word's box holds only its
    ink, short of the advances by a side bearing at each end; it fits its column when its right
    edge falls in that column's slot of a right-aligned table (after the column before,
    up to this one's end), or its left edge in the slot of a left-aligned one.

    When none or several fit so, an entry too wide for its tab stop pushed the rest along:
    on right-aligned stops, a split fits whose every piece ends at its stop or, pushed
    by the piece before it, past it — never short of it (``0|0.928477|-0.371391``; the
    word's first piece at its stop unless the word touches the entry before it).  Again
    only when exactly one split does.
    """
    glued = [k for k, t in enumerate(run) if t.glued]
    if len(glued) != 1 or len(upper) <= len(run):
        return None
    k, g = glued[0], run[glued[0]]
    text = g.text.strip(_OPEN + _CLOSE + ",;")
    units = [_WIDTH.get(c, 1.0) for c in text]
    # OCR's box holds the ink, a text layer's the glyphs' advances: the ink lacks the first
    # glyph's left and the last one's right side bearing, and so does each piece's ink
    bearing = _BEARING if g.word.source == "ocr" else 0.0
    scale = (g.box.x1 - g.box.x0) / (sum(units) - 2 * bearing)
    advance = [g.box.x0 + scale * (sum(units[:n]) - bearing) for n in range(len(text) + 1)]
    ends = [a - scale * bearing for a in advance]     # a piece's ink ending at cut n
    starts = [a + scale * bearing for a in advance]   # a piece's ink starting at cut n
    tol = 0.5 * scale
    touches = k > 0 and g.box.x0 - run[k - 1].box.x1 < tol
    fits, pushed = [], []
    for cuts in _cut_positions(len(text), len(upper) - len(run) + 1):
        bounds = (0,) + cuts + (len(text),)
        parts = [text[a:b] for a, b in zip(bounds, bounds[1:])]
        if not all(_PLAIN.fullmatch(p) for p in parts):
            continue
        cols = range(k, k + len(parts))
        right = all((c == 0 or upper[c - 1].box.x1 < ends[b]) and ends[b] <= upper[c].box.x1
                    + tol for c, b in zip(cols, bounds[1:]))
        left = all(upper[c].box.x0 - tol <= starts[a] and
                   (c + 1 == len(upper) or starts[a] < upper[c + 1].box.x0)
                   for c, a in zip(cols, bounds))
        if right or left:
            fits.append(parts)
        # a piece ending short of its stop would have stood at it, a gap before it: its own
        # word (the estimate's error is within 0.15 of a digit for the usual fonts)
        if all(upper[c].box.x1 - 0.3 * tol <= ends[b] and
               (ends[b] <= upper[c].box.x1 + tol or c > k or touches)
               for c, b in zip(cols, bounds[1:])):
            pushed.append(parts)
    chosen = fits if len(fits) == 1 else pushed if len(pushed) == 1 else None
    if chosen is None:
        return None
    split, start = [], 0
    for piece in chosen[0]:  # each piece its own word, boxed where its characters stand
        end = start + len(piece)
        box = Box(g.box.page, starts[start], g.box.top, ends[end], g.box.bottom)
        split.append(Token(Word(box, piece, g.word.confidence, g.word.source), (piece,)))
        start = end
    return run[:k] + split + run[k + 1:]


_WIDTH = {".": 0.5, ",": 0.5, "-": 0.67}
#: a digit's side bearing, in digit widths: "0" of Helvetica/Arial 37/556, of Times 24/500,
#: of DejaVu Sans 66/636 (the fonts' metrics)
_BEARING = 0.07


def _cut_positions(length: int, pieces: int):
    """Every way to cut a text of ``length`` characters into ``pieces`` non-empty parts."""
    from itertools import combinations
    return combinations(range(1, length), pieces - 1)


@dataclass(frozen=True)
class Line:
    """Words of one line, left to right."""

    tokens: tuple[Token, ...]

    @cached_property  # asked for thousands of times a page (the dataclass is frozen: it stays)
    def box(self) -> Box:
        return Box.around(t.box for t in self.tokens)

    @cached_property
    def centre(self) -> float:
        return (self.box.top + self.box.bottom) / 2


def lines_of(page: Page) -> list[Line]:
    """The page's words (bracket pieces left out) grouped into lines by vertical centre."""
    words = [w for w in page.words if not is_delimiter(w.text)]
    if not words:
        return []
    height = statistics.median(w.box.bottom - w.box.top for w in words)
    # brackets of the text's own height (numpy's "[[", a tuple's ")" set apart) are words
    # too; tall ones and TeX's pieces are only borders (bracket_columns)
    tokens = [token(w) for w in page.words if not is_delimiter(w.text) or
              w.text.isascii() and w.box.bottom - w.box.top <= 1.4 * height]
    tol = 0.34 * height
    tall = [t for t in tokens if t.box.bottom - t.box.top > 1.4 * height]
    tokens = sorted((t for t in tokens if t.box.bottom - t.box.top <= 1.4 * height),
                    key=lambda t: (t.box.top + t.box.bottom) / 2)
    groups: list[list[Token]] = []
    for t in tokens:
        c = (t.box.top + t.box.bottom) / 2
        if groups and abs(c - _centre(groups[-1])) <= tol:
            groups[-1].append(t)
        else:
            groups.append([t])
    # a displayed fraction is tall: it joins the line nearest its middle that it spans; a
    # radical without a bar (−2√5) hangs above its digits, which stand on its bottom line
    centres = [_centre(g) for g in groups]
    for t in tall:
        c = t.box.bottom - height / 2 if "√" in t.text and "/" not in t.text else \
            (t.box.top + t.box.bottom) / 2
        spanned = [k for k, gc in enumerate(centres) if t.box.top < gc < t.box.bottom]
        if spanned:
            groups[min(spanned, key=lambda k: abs(centres[k] - c))].append(t)
        else:
            groups.append([t])
            centres.append(c)
    groups.sort(key=_centre)
    return [Line(tuple(_glue(sorted(g, key=lambda t: t.box.x0)))) for g in groups]


def _glue(tokens: list[Token]) -> list[Token]:
    """Lone brackets, separators and signs (TeX sets them apart from a fraction) join their number.

    ``(`` before a number opens it (so does ``{``, OCR's reading of numpy's ``[``); ``,`` ``;``
    ``)`` after one end it; a lone ``−`` right before a number (closer than half the text
    height) is its sign.
    """
    out: list[Token] = []
    for t in tokens:
        prev = out[-1] if out else None
        height = t.box.bottom - t.box.top
        near = prev is not None and t.box.x0 - prev.box.x1 < 0.5 * height
        if prev is not None and prev.numbers and t.text and \
                all(c in _CLOSE + ",;." for c in t.text) and t.text != ".":
            out[-1] = Token(_joined(prev.word, t.word), prev.numbers, prev.opens,
                            prev.closes or ")" in t.text or "]" in t.text,
                            prev.separator or "," in t.text or ";" in t.text, prev.led)
        elif prev is not None and t.numbers and not prev.numbers and prev.text and \
                re.fullmatch(r"(array\()?[(\[{]*[−-]?", prev.text) and \
                (near or prev.text[-1] in _OPEN and t.box.x0 - prev.box.x1 < 1.5 * height):
            sign = prev.text[-1] if prev.text[-1] in "−-" else ""  # as printed
            numbers = (sign + t.numbers[0],) + t.numbers[1:] if sign else t.numbers
            out[-1] = Token(_joined(prev.word, t.word), numbers,
                            any(c in _OPEN for c in prev.text) or t.opens, t.closes, t.separator,
                            t.led)
        else:
            out.append(t)
    return out


def _joined(a: Word, b: Word) -> Word:
    return Word(Box.around((a.box, b.box)), a.text + b.text, min(a.confidence, b.confidence),
                a.source)


def _centre(group) -> float:
    return statistics.fmean((t.box.top + t.box.bottom) / 2 for t in group)


@dataclass(frozen=True)
class Structure:
    """A tuple (one row, bracketed) or a grid (rows × columns) of number texts, and its words."""

    kind: str                          # "tuple" or "grid"
    rows: tuple[tuple[str, ...], ...]
    tokens: tuple[Token, ...]
    lines: tuple[int, ...]             # indices of its lines on the page
    glued: bool = False                # a row of glued numbers no split fits borders it

    @cached_property  # as Line.box
    def box(self) -> Box:
        return Box.around(t.box for t in self.tokens)

    @property
    def shape(self) -> tuple[int, int]:
        return len(self.rows), len(self.rows[0])


def _blocked(a: Token, b: Token, obstacles) -> bool:
    """Something (a word, a bracket piece, a vertical rule) stands between a and b on their row."""
    top, bottom = min(a.box.top, b.box.top), max(a.box.bottom, b.box.bottom)
    for o in obstacles:
        if a.box.x1 - 0.5 < (o.x0 + o.x1) / 2 < b.box.x0 + 0.5 and o.top < bottom - 1 and \
                o.bottom > top + 1:
            return True
    return False


def _runs(line: Line, obstacles) -> list[list[Token]]:
    """Maximal runs of number words on a line with nothing between neighbours."""
    runs, run = [], []
    for t in line.tokens:
        if not t.numbers and not t.glued:
            if run:
                runs.append(run)
            run = []
            continue
        if run and (run[-1].closes or t.opens or _blocked(run[-1], t, obstacles)):
            runs.append(run)
            run = []
        run.append(t)
    if run:
        runs.append(run)
    return runs


def structures(page: Page, lines: list[Line]) -> list[Structure]:
    """Every tuple and grid of one page, top to bottom."""
    brackets = bracket_columns(page)
    if page.ocr:
        brackets = [b for b in brackets if not _rule_read_as_bar(page, b, brackets)]
    obstacles = brackets  # not a table's vertical rules: they stand between a row's cells
    out, loose = [], []   # loose: (line index, run) candidates for grids
    opened: dict[int, list] = {}   # line index → runs that open a bracket and do not close it
    for i, line in enumerate(lines):
        for run in _cell_pieces(_runs(line, obstacles), opened.get(i - 1, ())):
            if run[0].opens and not run[-1].closes:
                opened.setdefault(i, []).append(run)
                continue
            if run[-1].closes and not run[0].opens:
                # a tuple wrapped: its start on the line above
                start = next((r for r in opened.get(i - 1, ())
                              if abs(r[0].box.x0 - run[0].box.x0) < 4 or
                              r[-1] is lines[i - 1].tokens[-1] and run[0] is line.tokens[0]),
                             None)  # a table cell's second line, or a sentence's next line
                if start is not None and _cell_ends(start, lines[i - 1]) and \
                        run[0].box.top - start[0].box.bottom < \
                        start[0].box.bottom - start[0].box.top:
                    opened[i - 1].remove(start)
                    run = start + run
                else:
                    loose.append((i, run))  # numpy's last row "0. 1.]]", or a broken piece
                    continue
            nums = tuple(n for t in run for n in t.numbers)
            if run[0].opens and run[-1].closes and len(nums) >= 2 and \
                    all(a.separator or b.led for a, b in zip(run, run[1:])):
                out.append(Structure("tuple", (nums,), tuple(run), (_line_of(run, i),)))
                if run[0].text.removeprefix("array(").startswith("["):
                    loose.append((i, run))  # or a row of numpy's [[…], […]]
            else:
                loose.append((i, run))
    loose += [(i, run) for i, runs in opened.items() for run in runs]
    loose.sort(key=lambda r: (r[0], r[1][0].box.x0))
    grids = [g for g in _grids(lines, loose, brackets)
             if g.shape[0] > 1 or not any(t.tokens == g.tokens for t in out)]
    in_grid = {id(t) for g in grids if g.shape[0] > 1 for t in g.tokens}
    out = [t for t in out if id(t.tokens[0]) not in in_grid] + grids
    out.sort(key=lambda s: (s.box.top, s.box.x0))
    return out


def _cell_pieces(runs, starts) -> list[list[Token]]:
    """``runs`` of a line under wrapped tuples (``starts``: the line above's runs that open a
    bracket and do not close it), each cut before a word under the start of another one when
    the number before it ends its tuple (no separator after it): OCR lost the ``)`` of a
    table cell's ``… 3,1305`` and its word runs on into the next cell's ``4,4721)``."""
    if len(starts) < 2:
        return runs
    out = []
    for run in runs:
        piece = []
        for t in run:
            if piece and not run[0].opens and not piece[-1].separator and \
                    any(abs(t.box.x0 - r[0].box.x0) < 4 and r[0].box.x0 > run[0].box.x0 + 4
                        for r in starts):
                out.append(piece[:-1] + [replace(piece[-1], closes=True)])
                piece = []
            piece.append(t)
        out.append(piece)
    return out


def _cell_ends(start, line: Line) -> bool:
    """The start of a wrapped tuple ends its line, or the next cell's tuple follows it: words
    between (OCR's ``(661,8761; | 435 6594`` with a number unread) are its own, lost."""
    after = [t for t in line.tokens if t.box.x0 >= start[-1].box.x1 - 0.5]
    return not after or after[0].opens


def _line_of(run, i: int) -> int:
    """A wrapped tuple belongs to the line it starts on."""
    return i - 1 if run[0].box.bottom < run[-1].box.top else i


def bracket_columns(page: Page) -> list[Box]:
    """Tall brackets: pieces stacked in one column (same right edge: numpy's ``[[`` over `` [``)
    joined into one box.

    A TeX bracket piece (a private-use glyph) is drawn about one size below
    its font box, so its box is lengthened by that much.  A glyph more than
    twice the text's height is a whole bracket (LibreOffice Math scales one
    ``[``), never a piece of the one above it.
    """
    words = [w for w in page.words if not is_delimiter(w.text)]
    text_height = statistics.median(w.box.bottom - w.box.top for w in words) if words else 0.0
    pieces = sorted((w for w in page.words if is_delimiter(w.text)),
                    key=lambda w: (round(w.box.x1), w.box.top))
    out: list[Box] = []
    whole = False   # the last box is one glyph drawn whole
    for w in pieces:
        b, size = w.box, w.box.bottom - w.box.top
        foot = b.bottom + (size if 0xE000 <= ord(w.text[0]) <= 0xF8FF else 0)
        last = out[-1] if out else None
        piece = size <= 2 * text_height or not words
        if last and piece and not whole and abs(last.x1 - b.x1) < 0.6 and \
                b.top <= last.bottom + 0.5 * size:
            out[-1] = Box(b.page, min(last.x0, b.x0), last.top, max(last.x1, b.x1),
                          max(last.bottom, foot))
        else:
            out.append(Box(b.page, b.x0, b.top, b.x1, foot))
        whole = not piece
    return out


def _rule_read_as_bar(page: Page, bracket: Box, brackets) -> bool:
    """A lone ``|`` on an OCR'd page: a piece of a table's vertical rule OCR read as a word
    (a bracket has pieces on the rows above or below it, or is one tall glyph)."""
    bar = next((w for w in page.words if w.box == bracket), None)
    if bar is None or bar.text != "|":
        return False
    size = bracket.bottom - bracket.top
    return not any(b is not bracket and _overlap(b, bracket) > 0 and
                   b.top < bracket.bottom + 1.5 * size and b.bottom > bracket.top - 1.5 * size
                   for b in brackets)


def _bracket_left(run: list[Token], brackets) -> Box | None:
    """The nearest bracket column left of a run that spans its row."""
    first = run[0].box
    mid = (first.top + first.bottom) / 2
    near = [b for b in brackets if b.x1 <= first.x0 + 1 and b.top <= mid <= b.bottom]
    return max(near, key=lambda b: b.x1) if near else None


def _overlap(a: Box, b: Box) -> float:
    return min(a.x1, b.x1) - max(a.x0, b.x0)


def aligned(upper, lower) -> bool:
    """Same count and every column of ``lower`` under its column of ``upper`` (x overlap)."""
    if len(upper) != len(lower):
        return False
    if len(upper) == 1:
        return _overlap(upper[0].box, lower[0].box) > -1.0
    for k, (u, d) in enumerate(zip(upper, lower)):
        if _overlap(u.box, d.box) < -1.0:
            return False
        # no other column of the row above is nearer
        if any(j != k and _overlap(upper[j].box, d.box) > _overlap(u.box, d.box)
               for j in range(len(upper))):
            return False
    return True


def _grids(lines: list[Line], loose, brackets) -> list[Structure]:
    """Stack runs of successive lines into grids (same count, columns aligned, close lines)."""
    loose = _unglued(lines, loose)
    by_line: dict[int, list[list[Token]]] = {}
    for i, run in loose:
        by_line.setdefault(i, []).append(run)
    used: set[int] = set()
    out = []
    for i, run in loose:
        if id(run) in used:
            continue
        if any(t.glued for t in run):
            continue  # a glued row no split fits starts nothing
        block, idx = [run], [i]
        used.add(id(run))
        glued_stop = _glued_above(lines, by_line, i, run)
        j = i + 1
        while j < len(lines):
            below = [r for r in by_line.get(j, []) if id(r) not in used and
                     _overlap(Box.around(t.box for t in r), Box.around(t.box for t in block[-1]))
                     > 0]
            height = block[-1][0].box.bottom - block[-1][0].box.top
            gap = lines[j].centre - lines[idx[-1]].centre
            pitch = lines[idx[1]].centre - lines[idx[0]].centre if len(idx) > 1 else None
            if gap > 2.6 * height or pitch is not None and gap > 1.5 * pitch:
                break
            if not below:
                if _crosses(lines[j], block[-1]):
                    break
                j += 1
                continue
            if len(below) == 1 and any(t.glued for t in below[0]):
                glued_stop = True
                break
            row = Box.around(t.box for t in below[0])
            if pitch is None and j > idx[-1] + 1 and j + 1 < len(lines) and \
                    any(_overlap(Box.around(t.box for t in r), row) > 0
                        for r in by_line.get(j + 1, ())) and \
                    gap > 1.5 * (lines[j + 1].centre - lines[j].centre):
                break  # words between in a row's own slot (a label): rows are evenly spaced
            if len(below) != 1 or not aligned(block[-1], below[0]):
                break
            glued = below[0][0].opens or block[-1][0].opens   # numpy's "[-0.6," row
            if not glued and _bracket_left(below[0], brackets) != \
                    _bracket_left(block[-1], brackets):
                break  # the rows stand in different brackets: two matrices
            block.append(below[0])
            idx.append(j)
            used.add(id(below[0]))
            j += 1
        rows = tuple(tuple(n for t in r for n in t.numbers) for r in block)
        if len(block) == 1 and run[0].opens != run[-1].closes:
            continue  # "(1, 2" alone: a piece of a tuple broken by something unread
        if len({len(r) for r in rows}) == 1:
            out.append(Structure("grid", rows, tuple(t for r in block for t in r), tuple(idx),
                                 glued_stop))
    return out


def _unglued(lines: list[Line], loose):
    """``loose`` with each glued run split against the nearest whole row of its block: above
    it (glued rows between passed over), else below it (a matrix's first rows glued)."""
    by_line: dict[int, list[list[Token]]] = {}
    for i, run in loose:
        by_line.setdefault(i, []).append(run)
    out = []
    for i, run in loose:
        if any(t.glued for t in run):
            whole = _whole_row_near(lines, by_line, i, run, -1) or \
                _whole_row_near(lines, by_line, i, run, +1)
            run = whole and split_glued(run, whole) or run
        out.append((i, run))
    return out


def _whole_row_near(lines: list[Line], by_line, i: int, run, step: int):
    """The first row without glued words from line ``i`` on in direction ``step``, on
    successive lines of one block (close, only rows under ``run`` between); else None."""
    box = Box.around(t.box for t in run)
    height = box.bottom - box.top
    last, j = i, i + step
    while 0 <= j < len(lines) and abs(lines[j].centre - lines[last].centre) <= 2.6 * height:
        under = [r for r in by_line.get(j, ()) if _overlap(Box.around(t.box for t in r), box) > 0]
        if len(under) > 1 or not under and _crosses(lines[j], run):
            return None
        if under and not any(t.glued for t in under[0]):
            return under[0] if len(under[0]) > len(run) else None
        if under:
            last = j
        j += step
    return None


def _glued_above(lines: list[Line], by_line, i: int, run) -> bool:
    """The row just above ``run`` (within its block's spacing) is glued and had no one split."""
    box = Box.around(t.box for t in run)
    for j in range(i - 1, -1, -1):
        if lines[i].centre - lines[j].centre > 2.6 * (box.bottom - box.top):
            return False
        over = [r for r in by_line.get(j, ()) if _overlap(Box.around(t.box for t in r), box) > 0]
        if over or _crosses(lines[j], run):
            return any(t.glued for r in over for t in r)
    return False


def _crosses(line: Line, run: list[Token]) -> bool:
    """A line with words under a grid's columns (text between two rows ends the grid); not
    marks (OCR reads a row's commas, set low, as a line of their own; a table's rule as
    ``_``)."""
    box = Box.around(t.box for t in run)
    return any(_overlap(t.box, box) > 0 and not is_mark(t.text) for t in line.tokens)


def is_mark(text: str) -> bool:
    """No letter, digit or ``=``: a speck, a comma, a rule OCR read as ``_`` or ``|`` — never
    a label nor text (an ``=`` alone is the trace of one)."""
    return not any(c.isalnum() or c == "=" for c in text)
