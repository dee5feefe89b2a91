"""What a label names, from its words alone: a matrix item, a point, a stage.  Pure.

A label is normalised once (:func:`symbol_key`): Unicode folded, case
folded, arrows and the words "to"/"naar" made commas, then only letters and
digits kept.  So ``M_{WC→VC}``, ``MW C,V C`` (pdftotext's split subscripts),
``Mwc,vc`` and ``M_WC,VC`` all become ``mwcvc``.  The tables below are the
data; ``tests/test_reading_labels.py`` holds the styles they were made for.
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

#: normalised symbol → matrix item (the assignment's names and the ones students use)
MATRIX_SYMBOLS = {
    "t": "T", "mt": "T", "ttrans": "T",
    "r": "R", "mr": "R", "mrot": "R",
    "m": "WC_VC", "mwcvc": "WC_VC", "wcvc": "WC_VC", "mview": "WC_VC",
    "mvcpc": "VC_PC", "vcpc": "VC_PC", "mp": "VC_PC", "mper": "VC_PC", "mpersp": "VC_PC",
    "mproj": "VC_PC",
    "tn": "T_n", "tnorm": "T_n", "tnc": "T_n",
    "sn": "S_n", "snorm": "S_n", "snc": "S_n",
    "mpcnc": "PC_NC", "pcnc": "PC_NC", "mnorm": "PC_NC", "mn": "PC_NC",
    "mvcnc": "VC_NC", "vcnc": "VC_NC",
    "mncdc": "NC_DC", "ncdc": "NC_DC", "mvp": "NC_DC", "mviewport": "NC_DC", "mdc": "NC_DC",
    # the product itself as the label (Octave's ">> Sn*Tn*Mp" above "ans =")
    "rt": "WC_VC", "sntn": "PC_NC", "sntnmp": "VC_NC", "sntnmvcpc": "VC_NC",
    "mpcncmp": "VC_NC", "mpcncmvcpc": "VC_NC",
}

#: stage symbols (after :func:`symbol_key`) → stage.  OCR reads the script ``h`` of a scanned
#: ``P_1^{PC_h}`` as ``l`` or ``t`` (``P2PCl=``, ``P2PCt=``: its ascender, the bowl lost); no
#: stage is spelt so, and a letter attached to ``PC`` is never a stray mark (a table's rule is
#: read ``|``, which the key drops).
STAGE_SYMBOLS = {"vc": "VC", "pch": "PC_h", "pchom": "PC_h", "pcl": "PC_h", "pct": "PC_h",
                 "pc": "PC", "nc": "NC", "dc": "DC", "wc": "WC"}

#: words (casefolded, accents dropped) that name a stage, checked in this order
STAGE_WORDS = (
    (("homoge",), "PC_h"),
    (("viewcoordinat",), "VC"), (("view", "coordinat"), "VC"), (("oogcoordinat",), "VC"),
    (("camera", "coordinat"), "VC"),
    (("genormaliseerd",), "NC"), (("normalised",), "NC"), (("normalized",), "NC"),
    (("normalisatiecoordinat",), "NC"),
    (("projectiecoordinat",), "PC"), (("projection", "coordinat"), "PC"),
    (("geprojecteerd",), "PC"), (("projected",), "PC"),
    (("displaycoordinat",), "DC"), (("display", "coordinat"), "DC"),
    (("device", "coordinat"), "DC"), (("schermcoordinat",), "DC"),
    (("screen", "coordinat"), "DC"), (("pixelcoordinat",), "DC"),
)

#: How OCR spells a point's number 1 in a label (``P1VC`` read ``PIVC``, ``P1iDC``; its flag
#: and stem read as two strokes: ``PiIVC``; a sans serif 1's flag read as a 4 before it:
#: ``P41``): strokes only, never a 2's curve, and no point is numbered 4 or 11.
OCR_ONE = ("1i", "i1", "1l", "l1", "ii", "41", "i", "l")
_ONE = "|".join(OCR_ONE)
_STAGE = "|".join(sorted(STAGE_SYMBOLS, key=len, reverse=True))
_POINT_STAGE = re.compile(rf"^(?:p([12]|{_ONE}))?({_STAGE})(?:p([12]|{_ONE}))?$")
#: a point alone, or glued to the ``in`` of ``P1 in DC`` (OCR: ``Pí-in DC``)
_POINT = re.compile(rf"^(?:p|punt|point)([12]|{_ONE})(?:in)?$")


#: Letters OCR reads for another in a scanned label's italic scripts (``M_{WC,VC}`` read
#: ``MWCVG``); no symbol holds the first, so the fold never turns one symbol into another.
OCR_LETTERS = {"g": "c"}
_OCR_FOLD = str.maketrans(OCR_LETTERS)
#: words with such a letter that are data, not symbols (place._DATA)
_WORDS = {"origin", "oorsprong"}
#: Letters OCR adds to a scanned script (``M_{WC,VC}`` read ``MWU CV C``: the italic ``W``'s
#: right arm read again as a ``U``), after the letter they come from; no symbol holds a
#: ``u``, so dropping it hides no letter of a symbol.
_OCR_EXTRA = re.compile(r"(?<=w)u")
#: A letter OCR reads for another that some symbols hold (``M_{PC,NC}`` read ``Mpene``,
#: ``nede`` for ``ncdc``; but ``mview``): tried only on a label that as read names nothing,
#: and for a point's stage only beside the point (``Pive`` for ``P1vc``; a lone ``de`` is Dutch).
OCR_LETTERS_AGAIN = str.maketrans({"e": "c"})


#: Digits OCR reads for a subscript's arrow (``M_{VC→NC}`` read ``MVC3NC``: the arrow's head
#: is a ``3``'s two curves); only between two stages' letters, where no symbol holds a digit.
OCR_ARROWS = "3"
_STAGE_PAIR = "|".join(s for s in STAGE_SYMBOLS if len(s) == 2)
_OCR_ARROW = re.compile(rf"(?<={_STAGE_PAIR})[{OCR_ARROWS}](?={_STAGE_PAIR})")


#: Marks OCR reads for a subscript's arrow (``M_{NC→DC}`` read ``MNC+DC``, ``MPC-+NC``,
#: ``MVC>NC``: the head alone, or the shaft and head), and a mark between a point's ``P`` and
#: its number (``P?2nc`` for ``P_2^{nc}``: the script's ink beside the ``2``).  They stand
#: where no symbol holds a letter or digit — between two stages' letters, or between ``P`` and
#: a ``1``/``2`` — so they hide none, and the label names what its letters name.
_OCR_MARKS = re.compile(rf"(?<={_STAGE_PAIR})-?[+>](?={_STAGE_PAIR})|(?<=\bp)[^\w\s](?=[12])",
                        re.IGNORECASE)


def without_ocr_marks(text: str) -> str:
    """``text`` without the marks OCR reads for an arrow or beside a point's number
    (:data:`_OCR_MARKS`); any other mark in a label stays a doubt."""
    return _OCR_MARKS.sub("", text)


def symbol_key(text: str) -> str:
    """``M_{WC→VC}`` → ``mwcvc``: folded, arrows out, letters and digits only; OCR's
    misread letters (:data:`OCR_LETTERS`), added ones (:data:`_OCR_EXTRA`) and arrows
    (:data:`OCR_ARROWS`) set right."""
    text = _fold(text)
    text = re.sub(r"→|->|⟶|\bto\b|\bnaar\b", ",", text)
    key = re.sub(r"[^0-9a-z]", "", text)
    if key in _WORDS:
        return key
    return _OCR_ARROW.sub("", _OCR_EXTRA.sub("", key.translate(_OCR_FOLD)))


def _fold(text: str) -> str:
    text = unicodedata.normalize("NFKD", text.casefold())
    return "".join(c for c in text if not unicodedata.combining(c))


@dataclass(frozen=True)
class Meaning:
    """What a label names: a matrix ``item``, or a ``point`` and/or a ``stage``."""

    item: str | None = None
    point: str | None = None
    stage: str | None = None
    points: tuple[str, ...] = ()   # every point named, in order ("P1 en P2")

    @property
    def empty(self) -> bool:
        return not (self.item or self.point or self.stage)


def meaning(text: str) -> Meaning:
    """The meaning of a label text (the words before its ``=`` or ``:``)."""
    text = text.strip().rstrip("=:").strip()
    if not text:
        return Meaning()
    words = _without_echo(text.split())
    item = _matrix(" ".join(words))
    if item:
        return Meaning(item=item)
    # the symbol at the end (``viewmatrix M_WC,VC``), or its subscript's two stages set apart
    # there when OCR lost the M (``viewmatrix WC VC``; not a header of stages ``VC PC NC DC``)
    for n in (1, 2):
        tail, before = words[-n:], words[:-n]
        if before and (n == 1 or all(symbol_key(w) in STAGE_SYMBOLS for w in tail) and
                       not any(symbol_key(w) in STAGE_SYMBOLS for w in before)):
            item = _matrix("".join(tail))
            if item and not _names_point(before):
                return Meaning(item=item)
    return _point_stage(words)


def _matrix(text: str) -> str | None:
    """The matrix item ``text`` spells, as read or with :data:`OCR_LETTERS_AGAIN` set right."""
    key = symbol_key(text)
    return MATRIX_SYMBOLS.get(key) or MATRIX_SYMBOLS.get(key.translate(OCR_LETTERS_AGAIN))


def _without_echo(words: list[str]) -> list[str]:
    """``words`` without a last word that repeats the end of the one before: a label's script
    read twice, set on the line in its zone and left beside it by the page pass (``Tn n``,
    ``Mvene NC`` for ``M_{VC,NC}``)."""
    if len(words) < 2:
        return words
    last = symbol_key(words[-1])
    before = symbol_key(words[-2])
    if last and not last.isdigit() and len(before) > len(last) and any(
            b.endswith(last) for b in (before, before.translate(OCR_LETTERS_AGAIN))):
        return words[:-1]
    return words


def _names_point(words) -> bool:
    return any(_POINT_STAGE.match(symbol_key(w)) or _POINT.match(symbol_key(w)) for w in words)


def _point_number(text: str | None) -> str | None:
    return "1" if text in OCR_ONE else text


#: A stage glued to a bracket that closes what never opened (a results table's header
#: ``PC_h`` read ``PC),``): the trace of a script OCR did not read, so the stage may be
#: another (``PC`` or ``PC_h``) — such a label names nothing.
_LOST_SCRIPT = re.compile(r"(?:wc|vc|pc|nc|dc)\)", re.IGNORECASE)


def _point_stage(words) -> Meaning:
    text = " ".join(words)
    if _LOST_SCRIPT.search(text) and text.count(")") > text.count("("):
        return Meaning()
    points, stages = [], []
    keys = [symbol_key(w) for w in words]
    for i, key in enumerate(keys):
        m = _POINT_STAGE.match(key)
        if not m and not _POINT.match(key):
            m = _POINT_STAGE.match(key.translate(OCR_LETTERS_AGAIN))
            m = m if m and (m.group(1) or m.group(3)) else None
        if m and key:
            p = _point_number(m.group(1) or m.group(3))
            if p:
                points.append(f"P{p}")
            stages.append(STAGE_SYMBOLS[m.group(2)])
            continue
        m = _POINT.match(key)
        if m:
            points.append(f"P{_point_number(m.group(1))}")
        elif key in ("punt", "point") and i + 1 < len(keys) and keys[i + 1] in ("1", "2"):
            points.append(f"P{keys[i + 1]}")
    whole = _POINT_STAGE.match("".join(keys))
    if not stages and whole:  # "P Ch": a subscript set apart
        stages.append(STAGE_SYMBOLS[whole.group(2)])
        points += [f"P{_point_number(p)}" for p in (whole.group(1), whole.group(3)) if p]
    folded = " ".join(_fold(w) for w in words)
    if stages == ["PC"] and any(n in folded for n in ("homoge", "(h)", "voor de deling")):
        stages = ["PC_h"]  # "PC (homogeen)"
    if not stages:
        for needles, stage in STAGE_WORDS:
            if all(n in folded for n in needles):
                stages.append(stage)
                break
    distinct_points = tuple(dict.fromkeys(points))
    distinct_stages = set(stages)
    if len(distinct_stages) > 1:
        return Meaning()
    stage = stages[0] if stages else None
    point = distinct_points[0] if len(distinct_points) == 1 else None
    return Meaning(point=point, stage=stage, points=distinct_points)


_CLOSEST = re.compile(r"dichtst|dichtbij|closest|nearest|closer|dichter", re.IGNORECASE)
_EQUAL = re.compile(r"even\s*ver|even\s*dicht|gelijk|equal|same distance|both", re.IGNORECASE)


_NAMED = re.compile(r"(?<![a-z0-9])p_?\{?([12])\b")
#: on an OCR'd page a point's 1 as OCR spells it (:data:`OCR_ONE`: ``Pl ligt het dichtst``)
_NAMED_OCR = re.compile(rf"(?<![a-z0-9])p_?\{{?({_ONE}|[12])\b")


def closest_claim(text: str, ocr: bool = False) -> str | None:
    """``"P1"``/``"P2"``/``"equal"`` when a sentence says which point is closest, else None.

    ``ocr``: the sentence is OCR's, whose ``Pl``/``PI`` is ``P1`` (as in a label, never a 2);
    a typed sentence names a point by its digit only (``pi`` may be π there)."""
    if not _CLOSEST.search(text):
        return None
    named = {_point_number(n) for n in (_NAMED_OCR if ocr else _NAMED).findall(_fold(text))}
    if _EQUAL.search(text) and len(named) != 1:
        return "equal"
    return f"P{named.pop()}" if len(named) == 1 else None
