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
from dataclasses import dataclass

from .model import Box, Page, Word

_NUMBER = re.compile(r"[-−–+]?(?:\d+(?:[.,]\d+)?(?:[eE][-+]?\d+)?|\d*√\d+(?:[.,]\d+)?)"
                     r"(?:/\d*√?\d+)?")
_OPEN = "([{"
_CLOSE = ")]}"
_BRACKET_PIECES = set("[]()|{}⎡⎢⎣⎤⎥⎦⎛⎜⎝⎞⎟⎠⎧⎨⎩⎫⎬⎭⎪‖")


def is_delimiter(text: str) -> bool:
    """A bracket or a piece of a big one (TeX's private-use glyphs) and nothing else.

    numpy's ``array([[`` counts as one: it opens the matrix as ``[[`` does.
    """
    text = text[len("array("):] if text.startswith("array(") else text
    return bool(text) and all(c in _BRACKET_PIECES or 0xE000 <= ord(c) <= 0xF8FF for c in text)


@dataclass(frozen=True)
class Token:
    """A word as the layout sees it: its numbers (texts as printed) and its brackets."""

    word: Word
    numbers: tuple[str, ...]   # () for a text word
    opens: bool = False        # starts with ( [ {
    closes: bool = False       # ends with ) ] }
    separator: bool = False    # ends with , or ;

    @property
    def box(self) -> Box:
        return self.word.box

    @property
    def text(self) -> str:
        return self.word.text


def token(word: Word) -> Token:
    """Classify one word: a number word (one or two numbers) or text."""
    text = word.text.strip()
    core = text[len("array("):] if text.startswith("array(") else text  # numpy's repr
    opens = bool(core) and core[0] in _OPEN
    core = core.lstrip(_OPEN)
    core = core[1:] if core[:1] in (",", ";") and core[1:2].isdigit() | (core[1:2] in "-−") \
        else core  # Word's equations set the separator before the number: ",−3"
    separator = core.endswith((",", ";"))
    core = core.rstrip(",;")
    if core.endswith((").", "].")):  # a sentence ends after the tuple
        core = core[:-1]
    closes = bool(core) and core[-1] in _CLOSE
    core = core.rstrip(_CLOSE + ",;")
    if core.endswith(".") and core[:-1].lstrip("-−").isdigit():
        core = core[:-1]  # numpy prints 1. for 1.0
    if _NUMBER.fullmatch(core):
        return Token(word, (core,), opens, closes, separator)
    # "1,0.5571": two numbers when a comma stands beside a decimal point
    parts = core.split(",")
    if len(parts) == 2 and "." in core and all(_NUMBER.fullmatch(p) for p in parts):
        return Token(word, tuple(parts), opens, closes, separator)
    return Token(word, (), opens, closes, separator)


@dataclass(frozen=True)
class Line:
    """Words of one line, left to right."""

    tokens: tuple[Token, ...]

    @property
    def box(self) -> Box:
        return Box.around(t.box for t in self.tokens)

    @property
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
    # a displayed fraction is tall: it joins the line nearest its middle that it spans
    centres = [_centre(g) for g in groups]
    for t in tall:
        c = (t.box.top + t.box.bottom) / 2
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

    ``(`` before a number opens it; ``,`` ``;`` ``)`` after one end it; a lone
    ``−`` right before a number (closer than half the text height) is its sign.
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
                            prev.separator or "," in t.text or ";" in t.text)
        elif prev is not None and t.numbers and not prev.numbers and prev.text and \
                re.fullmatch(r"(array\()?[(\[]*[−-]?", prev.text) and \
                (near or prev.text[-1] in _OPEN and t.box.x0 - prev.box.x1 < 1.5 * height):
            sign = "-" if prev.text[-1] in "−-" else ""
            numbers = (sign + t.numbers[0],) + t.numbers[1:] if sign else t.numbers
            out[-1] = Token(_joined(prev.word, t.word), numbers,
                            any(c in _OPEN for c in prev.text) or t.opens, t.closes, t.separator)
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

    @property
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
        if not t.numbers:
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
    obstacles = brackets  # not a table's vertical rules: they stand between a row's cells
    out, loose = [], []   # loose: (line index, run) candidates for grids
    opened: dict[int, list] = {}   # line index → runs that open a bracket and do not close it
    for i, line in enumerate(lines):
        for run in _runs(line, obstacles):
            if run[0].opens and not run[-1].closes:
                opened.setdefault(i, []).append(run)
                continue
            if run[-1].closes and not run[0].opens:
                # a tuple wrapped in a table cell: its start on the line above, left-aligned
                start = next((r for r in opened.get(i - 1, ())
                              if abs(r[0].box.x0 - run[0].box.x0) < 4), None)
                if start is not None and run[0].box.top - start[0].box.bottom < \
                        start[0].box.bottom - start[0].box.top:
                    opened[i - 1].remove(start)
                    run = start + run
                else:
                    loose.append((i, run))  # numpy's last row "0. 1.]]", or a broken piece
                    continue
            nums = tuple(n for t in run for n in t.numbers)
            if run[0].opens and run[-1].closes and len(nums) >= 2 and \
                    (all(t.separator for t in run[:-1]) or len(run) == 1):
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


def _line_of(run, i: int) -> int:
    """A wrapped tuple belongs to the line it starts on."""
    return i - 1 if run[0].box.bottom < run[-1].box.top else i


def bracket_columns(page: Page) -> list[Box]:
    """Tall brackets: pieces stacked in one column (same right edge: numpy's ``[[`` over `` [``)
    joined into one box.

    A TeX bracket piece (a private-use glyph) is drawn about one size below
    its font box, so its box is lengthened by that much.
    """
    pieces = sorted((w for w in page.words if is_delimiter(w.text)),
                    key=lambda w: (round(w.box.x1), w.box.top))
    out: list[Box] = []
    for w in pieces:
        b, size = w.box, w.box.bottom - w.box.top
        foot = b.bottom + (size if 0xE000 <= ord(w.text[0]) <= 0xF8FF else 0)
        last = out[-1] if out else None
        if last and abs(last.x1 - b.x1) < 0.6 and b.top <= last.bottom + 0.5 * size:
            out[-1] = Box(b.page, min(last.x0, b.x0), last.top, max(last.x1, b.x1),
                          max(last.bottom, foot))
        else:
            out.append(Box(b.page, b.x0, b.top, b.x1, foot))
    return out


def _bracket_left(run: list[Token], brackets) -> Box | None:
    """The nearest bracket column left of a run that spans its row."""
    first = run[0].box
    mid = (first.top + first.bottom) / 2
    near = [b for b in brackets if b.x1 <= first.x0 + 1 and b.top <= mid <= b.bottom]
    return max(near, key=lambda b: b.x1) if near else None


def _overlap(a: Box, b: Box) -> float:
    return min(a.x1, b.x1) - max(a.x0, b.x0)


def _aligned(upper: list[Token], lower: list[Token]) -> bool:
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
    by_line: dict[int, list[list[Token]]] = {}
    for i, run in loose:
        by_line.setdefault(i, []).append(run)
    used: set[int] = set()
    out = []
    for i, run in loose:
        if id(run) in used:
            continue
        block, idx = [run], [i]
        used.add(id(run))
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
            if len(below) != 1 or not _aligned(block[-1], below[0]):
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
            out.append(Structure("grid", rows, tuple(t for r in block for t in r), tuple(idx)))
    return out


def _crosses(line: Line, run: list[Token]) -> bool:
    """A line with words under a grid's columns (text between two rows ends the grid)."""
    box = Box.around(t.box for t in run)
    return any(_overlap(t.box, box) > 0 for t in line.tokens)
