"""What goes on a sheet and into the answer key: pure data for the templates.

:func:`sheet_context` turns one :class:`~viewcalc.solution.Solution` (exact)
into the variables of ``templates/latex/sheet.tex.j2``; :func:`key_context`
does the same for the answer key.  Numbers stay numbers: the templates format
them with :mod:`viewcalc.latex.filters`.  Texts stay plain: the templates
escape them.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .. import i18n
from .. import pipeline as pl
from ..latex import BABEL
from . import geometry
from .words import COURSE, SCHOOL, YEAR, say

#: Where each of the engine's remarks belongs on the sheet.
NOTE_STEP = {"cursus_left_handed": "view", "cursus_quadrant": "view", "kijkrichting": "view",
             "cursus_yz_mismatch": "projection", "no_projection": "points"}
#: Largest side of a picture on paper, in millimetres.
PICTURE_MM = {"camera": 84.0, "overview": 88.0, "volume": 62.0}
#: Offset of a label's text from its point, in millimetres.
LABEL_OFFSET_MM = 1.6


@dataclass(frozen=True)
class PlacedLabel:
    """A label in picture units (pixels): ring at ``(x, y)``, text at ``(tx, ty)`` anchored
    ``pos``."""

    text: str
    colour: str
    x: float
    y: float
    tx: float
    ty: float
    pos: str  # \makebox position: bl, br, tl, tr
    ring: bool


def _cos_sin(ratio) -> tuple:
    """``cos θ = 1/√(1 + tan²θ)`` and ``sin θ = tan θ · cos θ`` as a student computes them."""
    cos = pl.simplify(1 / pl.sqrt(1 + ratio ** 2))
    return cos, pl.simplify(ratio * cos)


def _place(labels, width: int, height: int, unit_mm: float, rings: bool) -> list:
    offset = LABEL_OFFSET_MM / unit_mm
    placed = []
    for lab in labels:
        if not lab.shown:
            continue
        right = lab.x > 0.85 * width
        top = lab.y > 0.92 * height
        tx = lab.x - offset if right else lab.x + offset
        ty = lab.y - offset if top else lab.y + offset
        pos = ("t" if top else "b") + ("r" if right else "l")
        colour = lab.text if lab.text in geometry.POINT_COLOURS else f"axis{lab.text}" \
            if lab.text in "xyz" else "black"
        placed.append(PlacedLabel(lab.text, colour, lab.x, lab.y, tx, ty, pos,
                                  rings and lab.text in geometry.POINT_COLOURS))
    return placed


def _picture(name: str, width: int, height: int, labels, rings: bool) -> dict:
    unit_mm = PICTURE_MM[name] / max(width, height)
    return {"file": f"{name}.png", "width": width, "height": height,
            "unit_mm": f"{unit_mm:.5f}", "labels": _place(labels, width, height, unit_mm, rings),
            "ring": 14 if rings else 0}


def pictures(solution) -> dict:
    """The three pictures with their labels (see :mod:`viewcalc.sheets.geometry`)."""
    st = solution.student
    out = {"camera": _picture("camera", st.b, st.h, geometry.camera_labels(solution), True)}
    for name, spec in geometry.OVERVIEWS.items():
        ov = geometry.overview_picture(st, spec["whole"], spec["size"])
        labels = geometry.overview_labels(ov)
        if spec["whole"]:  # small: the camera only, the rest would crowd together
            labels = [lab for lab in labels if lab.text == "C"]
        out[name] = _picture(name, ov.width, ov.height, labels, False)
    out["missing"] = [p.name for p in solution.points.values() if not p.inside]
    return out


def notes_by_step(solution, lang: str) -> dict:
    """The engine's remarks in words, grouped by the step they belong to."""
    out = {"view": [], "projection": [], "points": []}
    for note in solution.notes:
        out[NOTE_STEP[note.code]].append(i18n.note_text(note, lang))
    return out


def verdict(point, lang: str) -> str:
    """Inside, outside (which bound), or no projection, in words."""
    if not point.projected:
        return i18n.label("no_projection", lang)
    if point.inside:
        return i18n.label("inside", lang)
    from .. import exact

    what = ", ".join(f"{v.axis}_NC = {exact.text(v.value)} {'<' if v.bound < 0 else '>'} "
                     f"{v.bound}" for v in point.violations)
    return i18n.label("outside", lang, what=what)


def _common(lang: str) -> dict:
    return {"lang": lang, "babel": BABEL[lang], "say": say(lang), "course": COURSE,
            "school": SCHOOL, "year": YEAR, "colours": geometry.POINT_COLOURS}


def stamp(verification, lang: str) -> dict:
    """The referee's verdict (:class:`viewcalc.referee.Verification`) for the sheet's stamp."""
    return {"text": verification.stamp(lang), "ok": verification.ok,
            "renderer": verification.renderer}


def sheet_context(solution, lang: str = "nl", verification=None) -> dict:
    """The variables of ``sheet.tex.j2`` for one solution (exact entries).

    ``verification`` is the referee's verdict for this student (``viewcalc verify``).
    """
    st = solution.student
    ratio = solution.view.theta.ratio
    cos, sin = _cos_sin(ratio)
    return {
        **_common(lang),
        "st": st, "sol": solution, "m": solution.matrices,
        "conv": solution.convention,
        "theta": solution.view.theta, "cos": cos, "sin": sin,
        "C_norm": pl.simplify(pl.sqrt(sum(sp.sympify(c) ** 2 for c in st.camera))),
        "notes": notes_by_step(solution, lang),
        "points": [{"p": p, "verdict": verdict(p, lang)} for p in solution.points.values()],
        "pictures": pictures(solution),
        "verification": stamp(verification, lang),
    }


def key_context(solutions, lang: str = "nl") -> dict:
    """The variables of ``key.tex.j2``: one row per student."""
    conventions = sorted({s.convention for s in solutions})
    return {
        **_common(lang),
        "convention": ", ".join(conventions),
        "rows": [{"st": s.student, "sol": s, "m": s.matrices,
                  "points": [{"p": p, "verdict": verdict(p, lang)} for p in s.points.values()]}
                 for s in solutions],
    }
