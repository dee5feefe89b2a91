"""Items from the structures of :mod:`.layout` and the labels of :mod:`.labels`.  Pure.

Where a structure's label is looked for, in this order:

1. **left of it**, on the lines its rows span (``T =``, ``P1VC = (…)``, numpy's
   ``T = [[1. 0. …``), back to the nearest structure on its left;
   a **product chain** ``M = R·T = (…)(…) = (…)``: structures joined only by
   ``=``, ``·``, ``×`` are one chain whose result (the structure after the last
   ``=``) takes the label before the first ``=``; the factors are not items;
2. on the **line above** it (Writer, Word, Octave's ``T =``, ``Diagonal Matrix``
   skipped), within about two lines;
3. for a tuple whose label names only a stage or only a point: the **column
   header** above it (a results table, rows stages × columns points or the
   other way round; over rows whose numbers OCR garbled), else the heading
   ``Punt P1`` it stands under (at a page's top: the last one before).

Octave splits wide matrices (``Columns 1 through 3:`` … ``Column 4:``); the
pieces are joined before labelling.  What a structure *is* comes only from
its label, its shape and these positions — never from its numbers.  An item
read twice with different numbers, a label with the wrong shape, a product
without a result: nothing is guessed, it is listed as :class:`~.model.Unplaced`.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from ..grading import items as it
from ..grading.numbers_text import NumberError, parse_number
from .labels import Meaning, closest_claim, meaning, symbol_key
from .layout import Line, Structure, aligned, is_mark, lines_of, structures
from .model import Box, Page, Reading, ReportReading, Unplaced

_OPERATORS = {"=", "·", "×", "*", "⋅", "∗", "x"}
_OCTAVE_COLUMNS = re.compile(r"^columns?\s+(\d+)(?:\s+(?:through|and|to|tot|en)\s+(\d+))?:?$",
                             re.IGNORECASE)
_CAPTION = re.compile(r"^(?:tabel|table|figuur|figure|fig\.)\s*\d+\s*[:.]", re.IGNORECASE)
_SKIP_ABOVE = re.compile(r"^(diagonal matrix|ans\s*=|out\s*\[\s*\d+\s*\]\s*:?)$", re.IGNORECASE)
#: labels of numbers that are data, not answers (never listed as unplaced)
_DATA = {"c", "camera", "up", "upvector", "wc", "p1", "p2", "p1wc", "p2wc", "window",
         "oorsprong", "origin", "vector"}


@dataclass
class _Candidate:
    item: str
    values: tuple
    box: Box
    label_box: Box | None
    evidence: str
    words: tuple
    label_words: tuple = ()


def read_pages(source: str, pages) -> ReportReading:
    """Every item the pages show, with its page, box and evidence; the rest as unplaced."""
    pages = tuple(pages)
    candidates: list[_Candidate] = []
    unplaced: list[Unplaced] = []
    carried = None   # a labelled grid cut off by the end of its page
    heading = None   # the point of the last heading so far (``Punt P2``): it heads a page's top
    for page in pages:
        carried, heading = _read_page(page, candidates, unplaced, carried, heading)
    if carried is not None and carried[0] is not None:  # no page after it to continue on
        unplaced.append(Unplaced(carried[0].box, _text(carried[0]), carried[4]))
    readings, clashes = _resolve(candidates)
    return ReportReading(source, pages, tuple(readings), tuple(unplaced + clashes))


# ---------------------------------------------------------------- one page
def _read_page(page: Page, out: list, unplaced: list, carried, heading: str | None):
    """Read one page into ``out``/``unplaced``; returns a grid its end cut off (or None) and
    the point of its last heading (else ``heading``, the one before it).

    ``carried`` is such a grid of the page before, with its meaning and label: when this
    page begins with an unlabelled grid of the same columns that completes it, the two are
    one matrix (a table broken by a page break).
    """
    lines = lines_of(page)
    found = [s for s in structures(page, lines)  # "Columns 1 through 3:" holds no answer
             if not _OCTAVE_COLUMNS.match(_line_text(lines[s.lines[0]]))]
    in_structure = {id(t.word) for s in found for t in s.tokens}
    headings = [(float("-inf"), heading)] * (heading is not None) + _headings(lines, in_structure)
    found = _join_octave_columns(found, lines, in_structure)
    left = {id(s): _left_of(s, found, lines, in_structure) for s in found}
    factors, labels = _chains(found, left)
    captions = _captions(lines, found)
    if carried is not None and carried[0] is None:  # a label ended the page before
        first = _first_grid(found, lines)
        if first is not None and not left[id(first)][1] and \
                not _above(first, lines, in_structure, captions):
            labels[id(first)] = (carried[2], carried[3])
        carried = None
    if carried is not None:
        first = _first_grid(found, lines)
        if first is not None and _continues(carried[0], first, carried[1]) and \
                not left[id(first)][1] and not _above(first, lines, in_structure, captions):
            s0, m, tokens, where, _ = carried
            rows = s0.rows + first.rows
            words = tuple(t.word for t in s0.tokens + first.tokens)
            item, values = (m.item, rows) if m.item else \
                (f"{m.point}.{m.stage}", tuple(r[0] for r in rows))
            out.append(_Candidate(item, values, s0.box, Box.around(t.box for t in tokens)
                                  if tokens else None,
                                  f"{where}: {_label_text(tokens)}, vervolg op pagina "
                                  f"{page.number + 1} (continued on the next page)", words))
            factors.add(id(first))
        else:
            unplaced.append(Unplaced(carried[0].box, _text(carried[0]), carried[4]))
    cut = None
    for s in found:
        if id(s) in factors:
            continue
        cut = _place(s, found if page.ocr else (), lines, left, labels, captions, headings,
                     in_structure, out, unplaced, last=s is _last_grid(found, lines)) or cut
    in_rows = {i for s in found for i in s.lines}
    for i, line in enumerate(lines):
        text = _line_text(line)
        if i not in in_rows and _glued_row(line):
            unplaced.append(Unplaced(line.box, text, f"{_GLUED_NL} ({_GLUED_EN})"))
        claim = closest_claim(text, page.ocr)
        if claim:
            out.append(_Candidate("closest", (claim,), line.box, line.box,
                                  f"zin (sentence): {text[:60]}",
                                  tuple(t.word for t in line.tokens)))
    return cut or _dangling_label(lines, found, in_structure), \
        headings[-1][1] if headings else None


_GLUED_NL = "aan elkaar geplakte getallen, niet eenduidig te splitsen"
_GLUED_EN = "numbers glued together, no single split"


def _glued_row(line: Line) -> bool:
    """A row of numbers with glued ones among them (that no split fitted: else it is a grid's)."""
    return any(t.glued for t in line.tokens) and all(t.numbers or t.glued for t in line.tokens)


def _marks_only(tokens) -> bool:
    """Words without a letter, a digit or an ``=``: a table's rule OCR read ``|``, a speck read
    ``,`` — no label (an ``=`` alone is the trace of one)."""
    return bool(tokens) and all(is_mark(t.text) for t in tokens)


def _dangling_label(lines, found, in_structure):
    """``(None, meaning, tokens, …)`` when the page ends with an item's label and no numbers."""
    body = [ln for ln in lines if not (len(ln.tokens) == 1 and ln.tokens[0].text.isdigit())]
    if not body or any(id(t.word) in in_structure for t in body[-1].tokens):
        return None
    tokens = list(body[-1].tokens)
    m = meaning(_label_text(tokens))
    labelled = tokens[-1].text.endswith(("=", ":")) or tokens[0].text in (">>>", ">>", "In")
    if not (m.item or m.point and m.stage) or not labelled:
        return None
    if any(s.box.top > body[-1].box.bottom for s in found if not _page_number(s, lines)):
        return None
    return None, m, tokens, "vorige pagina (previous page)", ""


def _first_grid(found, lines):
    found = [s for s in found if not _page_number(s, lines)]
    grids = [s for s in found if s.kind == "grid"]
    if not grids:
        return None
    first = min(grids, key=lambda s: s.box.top)
    return first if all(s.box.top >= first.box.top for s in found) else None


def _page_number(s: Structure, lines) -> bool:
    """A lone integer on its line (a page number, a header's page count)."""
    return s.shape == (1, 1) and s.rows[0][0].isdigit() and len(lines[s.lines[0]].tokens) == 1


def _last_grid(found, lines):
    """The page's last structure when it is a grid with only a page number below it."""
    found = [s for s in found if not _page_number(s, lines)]
    if not found:
        return None
    last = max(found, key=lambda s: s.box.bottom)
    below = [ln for ln in lines if ln.box.top > last.box.bottom]
    if any(len(ln.tokens) > 1 or not ln.tokens[0].text.isdigit() for ln in below):
        return None
    return last


def _continues(head: Structure, tail: Structure, m: Meaning) -> bool:
    """``tail`` completes ``head``: same columns, at the same places, rows adding up."""
    n = len(head.rows) + len(tail.rows)
    fits = n == head.shape[1] and n in it.MATRIX_SIZES[m.item] if m.item else \
        head.shape[1] == 1 and n in it.VECTOR_LENGTHS[m.stage]
    if tail.shape[1] != head.shape[1] or not fits:
        return False
    return aligned(list(head.tokens[-head.shape[1]:]), list(tail.tokens[:tail.shape[1]]))


def _line_text(line: Line) -> str:
    return " ".join(t.text for t in line.tokens)


def _headings(lines: list[Line], in_structure) -> list[tuple[float, str | None]]:
    """(centre, point) of heading lines that name one point only: ``Punt P1``, ``Point 2``."""
    out = []
    for line in lines:
        if any(id(t.word) in in_structure for t in line.tokens) or len(line.tokens) > 3:
            continue
        m = meaning(" ".join(t.text for t in line.tokens))
        if m.point and not m.stage and not m.item and \
                line.tokens[0].text.casefold() in ("punt", "point", "p1", "p2"):
            out.append((line.centre, m.point))
    return out


def _captions(lines: list[Line], found) -> dict:
    """Captions (``Tabel 3: viewmatrix M_WC,VC = R·T``) → the nearest structure above or below.

    Returns ``id(structure)`` → the caption's label words (after ``Tabel 3:``, before any
    ``=``), and ``id(line)`` → ``None`` for every caption line (no one else's label).
    """
    out: dict = {}
    for line in lines:
        text = " ".join(t.text for t in line.tokens)
        m = _CAPTION.match(text)
        if not m:
            continue
        out[id(line)] = None
        box = line.box
        height = box.bottom - box.top
        gaps = []
        for s in found:
            if min(s.box.x1, box.x1) - max(s.box.x0, box.x0) <= 0:
                continue
            gap = box.top - s.box.bottom if s.box.bottom <= box.top + 1 else \
                s.box.top - box.bottom if s.box.top >= box.bottom - 1 else None
            if gap is not None and gap <= 3 * height:
                gaps.append((gap, s))
        gaps.sort(key=lambda g: g[0])
        if gaps and (len(gaps) == 1 or gaps[1][0] - gaps[0][0] > 0.5 * height):
            number = next(k for k, t in enumerate(line.tokens)
                          if _CAPTION.match(" ".join(x.text for x in line.tokens[:k + 1])))
            out[id(gaps[0][1])] = _before_first_equals(line.tokens[number + 1:])
    return out


def _vertical_overlap(a: Box, b: Box) -> float:
    return min(a.bottom, b.bottom) - max(a.top, b.top)


def _left_of(s: Structure, found, lines, in_structure):
    """(structure just left of ``s`` on its band or None, the words between, left to right:
    after the last number between, when a word follows it).

    A tuple wrapped onto the next line is labelled where it begins.
    """
    box = s.box if s.kind == "grid" else Box.around(
        t.box for t in s.tokens if t.box.top < s.tokens[0].box.bottom)
    height = min(box.bottom - box.top, 12.0)
    neighbours = [o for o in found if o is not s and o.box.x1 <= box.x0 + 0.5 and
                  _vertical_overlap(o.box, box) > 0.5 * min(height, o.box.bottom - o.box.top)]
    near = max(neighbours, key=lambda o: o.box.x1) if neighbours else None
    limit = near.box.x1 if near else -1.0
    tokens = [t for line in lines if box.top - 1 <= line.centre <= box.bottom + 1
              for t in line.tokens if id(t.word) not in in_structure
              and limit - 0.5 <= t.box.x0 and t.box.x1 <= box.x0 + 0.5]
    tokens.sort(key=lambda t: t.box.x0)
    # numbers between (a tuple OCR broke): a label before them that names an item is theirs;
    # a table's row label (a stage, its point in the column's header) is the whole row's
    cut = max((k + 1 for k, t in enumerate(tokens) if t.numbers or t.glued), default=0)
    if cut and not any(c.isalpha() for t in tokens[cut:] for c in t.text):
        m = meaning(_label_text(tokens))
        return near, [] if m.item or m.point and m.stage else tokens
    return near, tokens[cut:]


def _chains(found, left):
    """Factors of product chains (not items) and each chain result's (label tokens, evidence)."""
    factors, labels = set(), {}
    for s in found:
        near, tokens = left[id(s)]
        if s.kind != "grid" or near is None or near.kind != "grid" or \
                not all(t.text in _OPERATORS for t in tokens):
            continue
        members = [s]
        while True:
            near_left, between = left[id(members[-1])]
            if near_left is None or near_left.kind != "grid" or \
                    not all(t.text in _OPERATORS for t in between):
                break
            members.append(near_left)
        head_tokens = left[id(members[-1])][1]
        if any(left[id(o)][0] is s for o in found):  # not the right end of its chain
            continue
        joins = [any(t.text == "=" for t in left[id(m)][1]) for m in members[:-1]]
        factors.update(id(m) for m in members[1:])
        if any(joins):
            labels[id(s)] = (_before_first_equals(head_tokens), "keten (product chain)")
        else:  # juxtaposed matrices, no result: not an item
            factors.add(id(s))
    return factors, labels


def _before_first_equals(tokens):
    """The tokens up to the first ``=``: a word of their own, or the end of one (OCR's
    ``MWC VC= R-T =``: the label is ``MWC VC``)."""
    out = []
    for t in tokens:
        if t.text == "=":
            break
        out.append(t)
        if t.text.endswith("="):
            break
    return out


def _label_text(tokens) -> str:
    return " ".join(t.text for t in tokens)


def _above(s: Structure, lines, in_structure, captions):
    """The label tokens on the nearest line above ``s`` (Octave's header lines skipped).

    Another structure's caption ends the search.
    """
    box = s.box
    height = s.tokens[0].box.bottom - s.tokens[0].box.top
    above = sorted((ln for ln in lines if ln.box.bottom <= box.top + 1), key=lambda ln: -ln.centre)
    edge = box.top
    for line in above[:4]:
        if edge - line.box.bottom > 2.8 * height or id(line) in captions:
            return []
        edge = line.box.top
        if any(id(t.word) in in_structure for t in line.tokens):
            return []  # a row of numbers above: a table's row, not a label
        if _glued_row(line):
            continue  # the grid's first row, glued, no one split: the label is above it
        tokens = [t for t in line.tokens if t.box.x0 < box.x1 and t.box.x1 > box.x0 - 120]
        if not tokens or _marks_only(tokens):
            continue
        text = _label_text(tokens)
        if _SKIP_ABOVE.match(text) or _OCTAVE_COLUMNS.match(text):
            continue
        return tokens
    return []


def _column_header(s: Structure, label, lines, in_structure, garbled) -> tuple[list, Meaning]:
    """The words heading ``s``'s column and what they name: on the nearest line above with
    words over its x-range that is no other row of the table (words that name nothing there
    may still head a stage by the pipeline's order on an OCR'd page, ``garbled`` its
    structures: :func:`_stage_by_order`); else over the label's and its own range (``P1``
    above ``VC: (…)`` in side-by-side columns).

    Another row: numbers of a structure over the range, or a stage named where ``label``
    stands (``VC`` above ``PC (homogeen)``: the row before, whose numbers OCR garbled)."""
    spans = [s.box]
    if label and -1 <= s.box.x0 - label[-1].box.x1 < 2 * (s.box.bottom - s.box.top):
        spans.append(Box.around([s.box] + [t.box for t in label]))
    above = sorted((ln for ln in lines if ln.box.bottom <= s.box.top + 1),
                   key=lambda ln: -ln.centre)
    for box in spans:
        for line in above[:8]:
            over = [t for t in line.tokens if box.x0 <= (t.box.x0 + t.box.x1) / 2 <= box.x1]
            if not over:
                continue
            if any(id(t.word) in in_structure for t in line.tokens
                   if min(t.box.x1, box.x1) > max(t.box.x0, box.x0)) or \
                    _row_label(line, label):
                continue  # another row of the same table
            m = meaning(_label_text(over))
            if m.point or m.stage:
                return over, m
            stage = _stage_by_order(s, line, garbled) if garbled and box is s.box else None
            if stage:
                return over, Meaning(stage=stage)
            break  # text above that heads nothing: try the wider range
    return [], Meaning()


def _row(s: Structure, found) -> list[Structure]:
    """The tuples on ``s``'s first line, left to right."""
    return sorted((o for o in found if o.kind == "tuple" and o.lines[0] == s.lines[0]),
                  key=lambda o: o.box.x0)


def _point_by_order(s: Structure, found, left) -> str | None:
    """The point of ``s``'s row in a results table when OCR garbled the row's label (``ra``
    for P1): the table has two rows of tuples, column under column, the other row's label
    names one point alone, and the assignment's order puts this row there (P1 above P2,
    P2 below P1); ``s`` takes the row's label (no words of its own between it and the
    row's first tuple).  The columns must still name the stage (:func:`_column_header`)."""
    row = _row(s, found)
    first = s
    while left[id(first)][0] is not None and not left[id(first)][1]:
        first = left[id(first)][0]
    if first is not row[0] or not meaning(_label_text(left[id(first)][1])).empty:
        return None
    others = {id(o): _row(o, found) for o in found if o.kind == "tuple" and o not in row}
    rows = [r for r in others.values() if len(r) == len(row) and all(
        min(a.box.x1, b.box.x1) > max(a.box.x0, b.box.x0) for a, b in zip(r, row))]
    if len({id(r[0]) for r in rows}) != 1:
        return None
    other = rows[0]
    m = meaning(_label_text(left[id(other[0])][1]))
    if m.item or m.stage or len(m.points) != 1:
        return None
    above = s.box.top < other[0].box.top
    return {("P2", True): "P1", ("P1", False): "P2"}.get((m.point, above))


#: The stages in the pipeline's order (a point in WC is the exercise's data, before them).
_PIPELINE = ("WC",) + it.STAGES


def _stage_by_order(s: Structure, header: Line, found) -> str | None:
    """The stage heading ``s``'s column when OCR garbled its header word (``PC),`` for PC_h,
    ``Inc`` for PC in ``VC PC), Inc NC DC``), from the header's other words alone: every
    tuple of ``s``'s row under a header word of its own, the stages the other words name in
    the pipeline's order, and between the two named nearest either side of ``s`` as many
    words as stages lie between those two in the pipeline — each word then is the next
    stage.  A word naming a point or a matrix, stages out of order, a count that does not
    fit, or no named stage on one side: None (never a guess at a table's end)."""
    row = _row(s, found)
    words = sorted(header.tokens, key=lambda t: t.box.x0)
    if len(row) < 3 or len(words) != len(row) or not all(
            o.box.x0 <= (t.box.x0 + t.box.x1) / 2 <= o.box.x1 for t, o in zip(words, row)):
        return None
    named = []
    for k, t in enumerate(words):
        m = meaning(t.text)
        if m.item or m.point:
            return None
        if m.stage:
            named.append((k, _PIPELINE.index(m.stage)))
    if any(b[1] <= a[1] for a, b in zip(named, named[1:])):
        return None
    k = row.index(s)
    before = [n for n in named if n[0] < k]
    after = [n for n in named if n[0] > k]
    if not before or not after or after[0][0] - before[-1][0] != after[0][1] - before[-1][1]:
        return None
    return _PIPELINE[before[-1][1] + k - before[-1][0]]


def _row_label(line: Line, label) -> bool:
    """``line`` names a stage alone where ``label`` (a row label) stands."""
    if not label:
        return False
    x0, x1 = label[0].box.x0, max(t.box.x1 for t in label)
    at = [t for t in line.tokens if t.box.x0 < x1 and t.box.x1 > x0]
    m = meaning(_label_text(at)) if at else Meaning()
    return bool(m.stage) and not m.point and not m.item


def _point_of_heading(s: Structure, headings) -> str | None:
    before = [p for centre, p in headings if centre < s.box.top]
    return before[-1] if before else None


def _place(s, garbled, lines, left, chain_labels, captions, headings, in_structure, out,
           unplaced, last=False):
    """Place ``s`` (an item into ``out``, else into ``unplaced``); ``garbled``: the page's
    structures when OCR may have garbled its labels (an OCR'd page, whose results tables are
    read by order: :func:`_point_by_order`, :func:`_stage_by_order`), else empty."""
    near, tokens = left[id(s)]
    tokens = [] if _marks_only(tokens) else tokens
    where, apart = "links (left)", False
    if id(s) in chain_labels:
        tokens, where = chain_labels[id(s)]
    elif not tokens and captions.get(id(s)):
        tokens, where = captions[id(s)], "bijschrift (caption)"
    elif near is not None and not tokens and s.kind == "tuple":
        # a second tuple on a table row: the row's label is that of its first tuple
        first = near
        while left[id(first)][0] is not None and not left[id(first)][1]:
            first = left[id(first)][0]
        tokens, where = left[id(first)][1], "tabelrij (table row)"
    else:
        tokens = _before_first_equals(tokens) if tokens and tokens[-1].text == "=" and \
            sum(t.text == "=" for t in tokens) > 1 else tokens
    m = meaning(_label_text(tokens)) if tokens else Meaning()
    if m.empty and garbled and s.kind == "tuple" and (point := _point_by_order(s, garbled, left)):
        m, where = Meaning(point=point), "tabelrij (table row)"
    if m.empty and id(s) not in captions:
        above = _above(s, lines, in_structure, captions)
        if above:
            tokens, where = above, "erboven (above)"
            m = meaning(_label_text(above))
    if not m.item and (m.point is None) != (m.stage is None) and len(m.points) < 2:
        header, h = _column_header(s, tokens, lines, in_structure, garbled)
        if (h.point is None) != (h.stage is None) and not h.item and \
                (h.point is None) != (m.point is None):
            m = Meaning(point=m.point or h.point, stage=m.stage or h.stage)
            tokens, where = list(tokens) + list(header), "tabel (table: row and column)"
            apart = True
        elif m.stage and not m.point and _point_of_heading(s, headings):
            m = Meaning(point=_point_of_heading(s, headings), stage=m.stage)
            where += ", onder kop (under heading)"
    if not m.item and not (m.point and m.stage) and \
            not _worth_listing(s, _label_text(left[id(s)][1])):
        return  # the exercise's data (camera C, up-vector, P1 in WC)
    label = _label_text(tokens)
    label_box = Box.around(t.box for t in tokens) if tokens else None
    label_words = tuple(t.word for t in tokens) if apart else ()
    words = tuple(t.word for t in s.tokens)
    evidence = f"{where}: {label}" if label else where
    if m.item:
        n = s.shape[0]
        why = f"{label}: vorm {s.shape[0]}×{s.shape[1]} past niet (shape does not fit {m.item})"
        if s.glued:
            why += f"; ernaast {_GLUED_NL} (next to it {_GLUED_EN})"
        if s.kind == "grid" and s.shape[0] == s.shape[1] and n in it.MATRIX_SIZES[m.item]:
            out.append(_Candidate(m.item, s.rows, s.box, label_box, evidence, words))
        elif last and s.shape[0] < s.shape[1] and (s.kind == "grid" or s.tokens[0].text.removeprefix(
                "array(").startswith("[")):  # numpy's first row "[[0.4, 0., 0., 0.],"
            return s, m, tokens, where, why  # perhaps continued on the next page
        else:
            unplaced.append(Unplaced(s.box, _text(s), why))
        return None
    if m.point and m.stage and m.stage != "WC":
        values = _vector(s, lines)
        if values is not None and len(values) in it.VECTOR_LENGTHS[m.stage]:
            out.append(_Candidate(f"{m.point}.{m.stage}", values, s.box, label_box, evidence,
                                  words, label_words))
        elif last and s.kind == "grid" and s.shape[1] == 1:
            return s, m, tokens, where, f"{label}: {s.shape[0]} getal(len), de pagina eindigt " \
                "(the page ends)"
        else:
            unplaced.append(Unplaced(s.box, _text(s), f"{label}: geen punt van 2-4 getallen "
                                     "(not a point of 2-4 numbers)"))
        return
    if _worth_listing(s, label):
        why = f"label '{label}' onbekend (unknown label)" if label else "geen label (no label)"
        unplaced.append(Unplaced(s.box, _text(s), why))


def _vector(s: Structure, lines):
    """A point's numbers: a tuple, a column, or a bare row with nothing after it on its line."""
    if s.kind == "tuple":
        return s.rows[0]
    if s.shape[0] == 1:
        line = lines[s.lines[0]]
        after = [t for t in line.tokens if t.box.x0 >= s.box.x1 - 0.5]
        return s.rows[0] if not after else None
    if s.shape[1] == 1:
        return tuple(r[0] for r in s.rows)
    return None


def _text(s: Structure) -> str:
    return " ; ".join(" ".join(r) for r in s.rows)


def _worth_listing(s: Structure, label: str) -> bool:
    """Grids of 3+ rows and tuples of 3-4 numbers that are not the exercise's data."""
    named = label.split("=")[0].split()
    if any(symbol_key(w) in _DATA for w in named[-1:] + [w for w in named if len(w) > 3]):
        return False
    rows, cols = s.shape
    return rows >= 3 and cols >= 3 or s.kind == "tuple" and cols in (3, 4) and bool(label)


def _join_octave_columns(found, lines, in_structure):
    """Octave's ``Columns 1 through 3:`` … ``Column 4:`` pieces joined into one grid."""
    out, pending = [], None
    for s in found:
        header = _header_line_text(s, lines)
        m = _OCTAVE_COLUMNS.match(header) if header else None
        if m and int(m.group(1)) == 1 or not m:
            if pending:
                out.append(pending)
            pending = s if m else None
            if not m:
                out.append(s)
            continue
        if pending and s.kind == pending.kind == "grid" and s.shape[0] == pending.shape[0]:
            pending = Structure("grid", tuple(a + b for a, b in zip(pending.rows, s.rows)),
                                pending.tokens + s.tokens, pending.lines)
        else:
            out.append(s)
    if pending:
        out.append(pending)
    return out


def _header_line_text(s: Structure, lines) -> str:
    above = [ln for ln in lines if ln.box.bottom <= s.box.top + 1]
    if not above:
        return ""
    line = max(above, key=lambda ln: ln.centre)
    height = s.tokens[0].box.bottom - s.tokens[0].box.top
    if s.box.top - line.box.bottom > 2.8 * height:
        return ""
    return " ".join(t.text for t in line.tokens)


# ---------------------------------------------------------------- all pages
def _resolve(candidates):
    """One reading per item; an item read twice with different numbers is not read."""
    by_item: dict[str, list[_Candidate]] = {}
    for c in candidates:
        by_item.setdefault(c.item, []).append(c)
    readings, clashes = [], []
    for item in it.ITEMS:
        found = by_item.get(item, [])
        if not found:
            continue
        if len({_same_key(c.values) for c in found}) == 1:
            c = found[0]
            readings.append(Reading(item, c.values, c.box, c.label_box, c.evidence, c.words,
                                    c.label_words))
        else:
            for c in found:
                clashes.append(Unplaced(c.box, " ; ".join(map(str, c.values)),
                                        f"{item} staat er {len(found)} keer, verschillend "
                                        f"({item} appears {len(found)} times, different)"))
    return readings, clashes


def _same_key(values) -> tuple:
    def one(v):
        try:
            return round(parse_number(v), 9)
        except (NumberError, TypeError):
            return v
    return tuple(tuple(one(x) for x in v) if isinstance(v, tuple) else one(v) for v in values)
