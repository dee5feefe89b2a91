"""The answer form a student fills in (YAML with comments), and the class sheet a teacher types.

:func:`form_text` writes every item, empty (``null``) or filled with the
values of a draft, with comments that explain the format in the chosen
language.  The text reads back with :func:`.submission.parse_form` (tested).
:func:`class_sheet_text` is the same for a whole class: a CSV with ``nr``,
``naam`` and one empty column per item.  Pure: text in, text out.
"""
from __future__ import annotations

import csv
import io
import json
import re

from .. import exact
from . import items as it
from .texts import label

_HEAD = {
    "nl": """\
# viewcalc — antwoordformulier Project Computergrafieken, Deel 1
# Student {nr} {naam}: camera ({camera}) in het {plane}-vlak, viewport {b} × {h},
#   venster xw {xwmin} … {xwmax}, yw {ywmin} … {ywmax}, near {near}, far {far}.
#
# Vul in wat je berekend hebt; laat 'null' staan wat je niet hebt.
# Getallen mogen zo: 0.5571   "0,5571" (komma: tussen aanhalingstekens)   5/34
#   sqrt(34)   "5√34/34"   -2*sqrt(29)/29   1.2e-3
# Matrices rij per rij: [[1, 0, 0, 0], [0, 1, 0, -2], [0, 0, 1, -5], [0, 0, 0, 1]]
#   R mag 3×3 zijn, NC_DC ook de 3×3-vorm van §3.3 ([[b/2, 0, b/2], [0, h/2, h/2], [0, 0, 1]]).
# Punten als lijst: [x, y, z, 1] of [x, y, z]; PC_h met zijn h: [x_h, y_h, z_h, h]; DC mag [x, y].
# closest: P1, P2 of equal (het punt met de kleinste NC z ligt het dichtst bij de camera).
""",
    "en": """\
# viewcalc — answer form, Project Computergrafieken, part 1
# Student {nr} {naam}: camera ({camera}) in the {plane}-plane, viewport {b} × {h},
#   window xw {xwmin} … {xwmax}, yw {ywmin} … {ywmax}, near {near}, far {far}.
#
# Fill in what you computed; leave 'null' where you have nothing.
# Numbers may be written: 0.5571   "0,5571" (a comma: in quotes)   5/34
#   sqrt(34)   "5√34/34"   -2*sqrt(29)/29   1.2e-3
# Matrices row by row: [[1, 0, 0, 0], [0, 1, 0, -2], [0, 0, 1, -5], [0, 0, 0, 1]]
#   R may be 3×3, NC_DC also §3.3's 3×3 form ([[b/2, 0, b/2], [0, h/2, h/2], [0, 0, 1]]).
# Points as a list: [x, y, z, 1] or [x, y, z]; PC_h with its h: [x_h, y_h, z_h, h]; \
DC may be [x, y].
# closest: P1, P2 or equal (the point with the smaller NC z is closest to the camera).
""",
}

_COMMENTS = {
    "T": ("translatie T (4×4)", "translation T (4×4)"),
    "R": ("rotatie R (4×4 of 3×3)", "rotation R (4×4 or 3×3)"),
    "WC_VC": ("M_WC,VC = R·T", "M_WC,VC = R·T"),
    "VC_PC": ("perspectiefprojectie M_VC,PC", "perspective projection M_VC,PC"),
    "T_n": ("normalisatie: translatie", "normalisation: translation"),
    "S_n": ("normalisatie: schaling", "normalisation: scaling"),
    "PC_NC": ("M_PC,NC = S_n·T_n", "M_PC,NC = S_n·T_n"),
    "VC_NC": ("M_VC,NC = M_PC,NC·M_VC,PC", "M_VC,NC = M_PC,NC·M_VC,PC"),
    "NC_DC": ("viewport M_NC,DC (4×4 of 3×3)", "viewport M_NC,DC (4×4 or 3×3)"),
    "VC": ("viewcoördinaten", "view coordinates"),
    "PC_h": ("homogene projectiecoördinaten (vóór de deling door h)",
             "homogeneous projection coordinates (before dividing by h)"),
    "PC": ("projectiecoördinaten (na de deling)", "projection coordinates (after the division)"),
    "NC": ("genormaliseerde coördinaten", "normalised coordinates"),
    "DC": ("displaycoördinaten", "display coordinates"),
    "closest": ("P1, P2 of equal", "P1, P2 or equal"),
}
_LANG_INDEX = {"nl": 0, "en": 1}
_PLAIN_NUMBER = re.compile(r"-?\d+(\.\d+)?([eE][-+]?\d+)?")


def _scalar(raw) -> str:
    """One number for YAML: plain when YAML reads it as a number, else quoted."""
    text = raw if isinstance(raw, str) else repr(float(raw))
    return text if _PLAIN_NUMBER.fullmatch(text) else json.dumps(text, ensure_ascii=False)


def _flow(raw) -> str:
    if raw is None:
        return "null"
    if isinstance(raw, list):
        return "[" + ", ".join(_flow(v) for v in raw) + "]"
    return _scalar(raw)


def _header(student, lang: str) -> str:
    num = exact.decimal
    return _HEAD[lang].format(
        nr=student.nr, naam=student.naam, camera=", ".join(num(c) for c in student.camera),
        plane=student.plane, b=student.b, h=student.h,
        xwmin=num(student.xwmin), xwmax=num(student.xwmax), ywmin=num(student.ywmin),
        ywmax=num(student.ywmax), near=num(student.near), far=num(student.far))


def form_text(student, lang: str = "nl", values: dict | None = None,
              not_found: list | None = None, where: dict | None = None,
              unplaced: list | None = None) -> str:
    """The YAML form for ``student``; ``values`` (item → raw lists/strings) fills a draft.

    ``not_found`` (a draft's missing items) is listed in a comment at the top;
    ``where`` (item → text: page, box, evidence) is added to each item's
    comment, and ``unplaced`` (texts: what the reader saw but could not place)
    is listed at the end, so the teacher can check and correct a draft.
    """
    values, where = values or {}, where or {}
    k = _LANG_INDEX[lang]
    out = [_header(student, lang)]
    if not_found is not None:
        note = (label("not_found", lang, items=", ".join(not_found)) if not_found
                else label("all_found", lang))
        out.append(f"# {note}\n")

    def comment(item, text):
        return f"{text}; {where[item]}" if item in where else text

    out.append(f"student: {student.nr}   # {student.naam}\n")
    out.append("matrices:\n")
    for m in it.MATRICES:
        out.append(f"  {m}: {_flow(values.get(m))}   # {comment(m, _COMMENTS[m][k])}\n")
    out.append("points:\n")
    for p in it.POINTS:
        out.append(f"  {p}:   # WC = ({', '.join(exact.decimal(c) for c in student.points[p])})\n")
        for s in it.STAGES:
            item = f"{p}.{s}"
            out.append(f"    {s}: {_flow(values.get(item))}   # {comment(item, _COMMENTS[s][k])}\n")
    out.append(f"closest: {_flow(values.get('closest'))}   "
               f"# {comment('closest', _COMMENTS['closest'][k])}\n")
    if unplaced:
        out.append(f"# {label('unplaced', lang)}\n")
        out.extend(f"#   {' '.join(text.split())}\n" for text in unplaced)
    return "".join(out)


def class_sheet_text(students) -> str:
    """A class sheet to type into: ``nr,naam`` filled in, one empty column per item."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["nr", "naam", *it.ITEMS])
    for st in students:
        writer.writerow([st.nr, st.naam, *([""] * len(it.ITEMS))])
    return buf.getvalue()
