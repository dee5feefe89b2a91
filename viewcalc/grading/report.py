"""A grade in words and tables: feedback Markdown and LaTeX, the JSON object, the class CSV row.

Pure: each function turns a :class:`~viewcalc.grading.grade.Grade` into text or
a dict; writing files and running LaTeX is :mod:`.batch`'s job.  Numbers are
shown to 4 significant digits (:func:`viewcalc.exact.decimal`); wrong entries of
a matrix or vector are marked (bold in Markdown, red in the PDF).  Every text
that comes from a student or a file goes through the sheets' LaTeX
``escape`` in the PDF.
"""
from __future__ import annotations

import re

import numpy as np

from .. import exact
from ..neutralise import markdown as md
from . import items as it
from .compare import shaped_expected
from .texts import CONVENTION_NAMES, MISTAKES, UNIT_MIXES, label, verdict

JSON_VERSION = 1


def _num(v) -> str:
    return exact.decimal(float(v))


def points_text(x: float) -> str:
    return f"{x:g}"


def student_label(student) -> str:
    return f"{student.nr} {student.naam}"


# ---------------------------------------------------------------- JSON
def _plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


def shown_expected(r):
    """The expected value in the given's shape (3×3 NC_DC, a 3-vector) when one was given."""
    if r.given is not None:
        part = shaped_expected(r.item, r.given, r.expected)
        if part is not None:
            return part
    return r.expected


def diagnosis_text(d, lang: str) -> tuple[str, str]:
    """Title and explanation of a diagnosis, its parameters filled in."""
    title, text = MISTAKES[d.code][lang]
    params = dict(d.params)
    if d.code == "single_entry":
        cell = params["cell"]
        where = (label("cell", lang, row=cell[0] + 1, col=cell[1] + 1) if len(cell) == 2
                 else label("component", lang, i=cell[0] + 1))
        params = {"where": where, "given": _num(params["given"]),
                  "expected": _num(params["expected"])}
    elif d.code == "degrees_radians":
        params = {"mix": UNIT_MIXES[params["mix"]][lang]}
    elif d.code == "mixed_conventions":
        params = {"chosen": params["chosen"], "others": ", ".join(params["others"])}
    elif d.code == "copied":
        params = {**params, "who": copied_who(params, lang)}
    return title, text.format(**params)


def copied_who(params: dict, lang: str) -> str:
    """``7 DeSmedt`` (``7 DeSmedt uit students-2018.csv`` for another year's table)."""
    who = f"{params['nr']} {params['naam']}"
    return label("other_table", lang, who=who, table=params["table"]) if params["table"] else who


def copied_text(grade, lang: str = "nl") -> str:
    """The ``kopie`` cell of the class CSV: whose numbers, how many items; empty if none."""
    d = next((d for d in grade.diagnoses if d.code == "copied"), None)
    if d is None:
        return ""
    return label("copied_from", lang, who=copied_who(d.params, lang), fit=d.params["fit"],
                 given=d.params["given"])


def grade_dict(grade, lang: str = "nl") -> dict:
    """The JSON object of one graded submission (numbers as JSON numbers, no NaN)."""
    st = grade.student
    items = []
    for r in grade.items:
        entry = {"item": r.item, "verdict": r.verdict,
                 "expected": _plain(shown_expected(r)), "given": _plain(r.given),
                 "weight": r.weight, "points": r.points}
        if r.convention not in (None, grade.convention):
            entry["convention"] = r.convention
        if r.verdict == "follow_through":
            entry["follow_through_from"] = r.basis
            entry["computed"] = _plain(shaped_expected(r.item, r.given, r.computed))
        if r.wrong_cells is not None:
            entry["wrong_cells"] = [list(map(int, ix)) for ix in np.argwhere(r.wrong_cells)]
        if r.mistakes:
            entry["mistakes"] = list(r.mistakes)
        if r.error:
            entry["error"] = r.error
        items.append(entry)
    return {
        "version": JSON_VERSION,
        "student": {"nr": st.nr, "naam": st.naam}, "source": grade.source,
        "plane": st.plane, "convention": grade.convention, "matched": grade.matched,
        "score": grade.score, "max": grade.max, "items": items,
        "diagnoses": [{"code": d.code, "items": list(d.items),
                       **dict(zip(("title", "text"), diagnosis_text(d, lang)))}
                      for d in grade.diagnoses],
        "problems": [{"field": p.field, "message": p.message} for p in grade.problems],
        "duplicates": list(grade.duplicates),
    }


# ---------------------------------------------------------------- class CSV
def class_header() -> list[str]:
    return ["nr", "naam", "score", "max", *it.ITEMS, "conventie", "opmerking", "kopie"]


def class_row(grade, lang: str = "nl") -> list[str]:
    """``nr, naam, score, max``, the points per item, the convention, the problems and the
    copied-numbers flag."""
    remarks = "; ".join(f"{p.field}: {p.message}" for p in grade.problems)
    return [str(grade.student.nr), grade.student.naam, points_text(grade.score),
            points_text(grade.max),
            *(points_text(r.points) for r in grade.items), grade.convention, remarks,
            copied_text(grade, lang)]


def error_row(nr: str, naam: str, message: str, lang: str = "nl") -> list[str]:
    """The row of a submission that could not be graded: it says why."""
    return [nr, naam, "", "", *([""] * len(it.ITEMS)), "",
            label("error_row", lang, message=message), ""]


# ---------------------------------------------------------------- Markdown
def _md_value(value, cells=None) -> str:
    if value is None:
        return "—"
    if isinstance(value, str):
        return md(value)
    marks = cells if cells is not None else np.zeros(value.shape, dtype=bool)
    fmt = lambda v, bad: f"**{_num(v)}**" if bad else _num(v)  # noqa: E731
    if value.ndim == 1:
        return "(" + ", ".join(fmt(v, b) for v, b in zip(value, marks)) + ")"
    return "[" + "; ".join(", ".join(fmt(v, b) for v, b in zip(row, mrow))
                           for row, mrow in zip(value, marks)) + "]"


def remark(r, chosen: str, lang: str) -> str:
    parts = []
    if r.convention not in (None, chosen):
        parts.append(f"{label('convention_of', lang)} {r.convention}")
    if r.verdict == "follow_through":
        parts.append(label("follow_through", lang, basis=_basis(r.basis)))
    if r.wrong_cells is not None and r.wrong_cells.any() and r.given.ndim == 2:
        cells = ", ".join(f"({i + 1},{j + 1})" for i, j in np.argwhere(r.wrong_cells))
        parts.append(label("wrong_cells", lang, cells=cells))
    parts += [MISTAKES[m][lang][0] for m in r.mistakes]
    if r.error:
        parts.append(r.error)
    return "; ".join(parts)


def _basis(basis: str) -> str:
    """``"(VC_NC·VC*)/h"`` → ``"VC"``: the student's own values a follow-through value used."""
    return ", ".join(re.findall(r"([A-Za-z0-9_]+)\*", basis)) or basis


def markdown(grade, lang: str = "nl") -> str:
    """The feedback for one student: score, every item, named mistakes, unreadable fields.

    Every text from outside (the name, the file name, a field's name, what was written in
    it) goes through :func:`viewcalc.neutralise.markdown`: it shows as typed and forges no
    heading, table cell, link or HTML tag.
    """
    st = grade.student
    out = [f"# {label('title', lang, student=md(student_label(st)))}", "",
           f"**{label('score', lang, score=points_text(grade.score), max=points_text(grade.max))}"
           "**  ",
           label("convention", lang, convention=CONVENTION_NAMES[grade.convention][lang]) + "  ",
           label("source", lang, source=md(grade.source)), "",
           f"## {label('items', lang)}", "",
           f"| {label('item', lang)} | {label('verdict', lang)} | {label('points', lang)} | "
           f"{label('given', lang)} | {label('expected', lang)} | |",
           "|---|---|---|---|---|---|"]
    for r in grade.items:
        show = r.verdict in ("wrong", "follow_through")
        given = _md_value(r.given, r.wrong_cells) if show else ""
        expected = _md_value(shown_expected(r)) if r.verdict in ("wrong", "missing") else ""
        out.append(f"| {r.item} | {verdict(r.verdict, lang)} | {points_text(r.points)}/"
                   f"{points_text(r.weight)} | {given} | {expected} | "
                   f"{md(remark(r, grade.convention, lang))} |")
    out += ["", f"## {label('mistakes', lang)}", ""]
    if not grade.diagnoses:
        out.append(label("no_mistakes", lang))
    for d in grade.diagnoses:
        title, text = diagnosis_text(d, lang)
        out.append(f"- **{title}** ({label('items_affected', lang, items=', '.join(d.items))}): "
                   f"{text}")
    if grade.problems:
        out += ["", f"## {label('problems', lang)}", ""]
        out += [f"- {md(p.field)}: {md(p.message)}" for p in grade.problems]
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- LaTeX
def escape(text: str) -> str:
    """:func:`viewcalc.latex.escape`, imported on first use (pylatexenc): JSON and Markdown
    feedback never load it."""
    from .. import latex as tex  # as tex: latex() below is the feedback document

    return tex.escape(text)


def tex_value(value, cells=None) -> str:
    if value is None:
        return "---"
    if isinstance(value, str):
        return escape(value)
    marks = cells if cells is not None else np.zeros(value.shape, dtype=bool)
    fmt = lambda v, bad: (r"\textcolor{red}{\mathbf{%s}}" if bad else "%s") % _num(v)  # noqa
    if value.ndim == 1:
        return "$(" + ", ".join(fmt(v, b) for v, b in zip(value, marks)) + ")$"
    rows = [" & ".join(fmt(v, b) for v, b in zip(row, mrow)) for row, mrow in zip(value, marks)]
    return r"$\begin{bmatrix}" + r" \\ ".join(rows) + r"\end{bmatrix}$"


def latex_preamble(lang: str = "nl") -> list[str]:
    """The feedback document's lines up to ``\\begin{document}`` (exclusive): the common
    preamble of every viewcalc document (:func:`viewcalc.latex.preamble`) and the margins."""
    from .. import latex as tex  # on first use: JSON and Markdown need no LaTeX

    return [tex.preamble(lang), r"\geometry{margin=18mm}"]


def latex(grade, lang: str = "nl") -> str:
    """A LaTeX document of the feedback (same content as :func:`markdown`)."""
    return "\n".join(latex_preamble(lang) + [r"\begin{document}"] + latex_body(grade, lang)
                     + [r"\end{document}"]) + "\n"


def latex_body(grade, lang: str = "nl") -> list[str]:
    """The feedback's lines inside the document: score, the items' table, mistakes, problems."""
    st = grade.student
    lines = [rf"\section*{{{escape(label('title', lang, student=student_label(st)))}}}",
             r"\textbf{" + escape(label("score", lang, score=points_text(grade.score),
                                        max=points_text(grade.max))) + r"}\\",
             escape(label("convention", lang,
                          convention=CONVENTION_NAMES[grade.convention][lang])) + r"\\",
             escape(label("source", lang, source=grade.source)),
             rf"\subsection*{{{escape(label('items', lang))}}}",
             r"{\small\begin{longtable}{@{}l l r >{\raggedright\arraybackslash}p{0.42\linewidth}"
             r" >{\raggedright\arraybackslash}p{0.22\linewidth}@{}}",
             r"\toprule",
             " & ".join(escape(label(k, lang)) for k in ("item", "verdict", "points", "given",
                                                         "expected")) + r" \\ \midrule",
             r"\endhead"]
    for r in grade.items:
        show = r.verdict in ("wrong", "follow_through")
        given = tex_value(r.given, r.wrong_cells) if show else ""
        note = remark(r, grade.convention, lang)
        if note:
            given = (given + r"\newline " if given else "") + r"\emph{" + escape(note) + "}"
        expected = tex_value(shown_expected(r)) if r.verdict in ("wrong", "missing") else ""
        lines.append(rf"\texttt{{{escape(r.item)}}} & {escape(verdict(r.verdict, lang))} & "
                     rf"{points_text(r.points)}/{points_text(r.weight)} & {given} & {expected} \\")
    lines += [r"\bottomrule", r"\end{longtable}}",
              rf"\subsection*{{{escape(label('mistakes', lang))}}}"]
    if not grade.diagnoses:
        lines.append(escape(label("no_mistakes", lang)))
    else:
        lines.append(r"\begin{itemize}")
        for d in grade.diagnoses:
            title, text = diagnosis_text(d, lang)
            affected = label("items_affected", lang, items=", ".join(d.items))
            lines.append(rf"\item \textbf{{{escape(title)}}} ({escape(affected)}): {escape(text)}")
        lines.append(r"\end{itemize}")
    if grade.problems:
        lines += [rf"\subsection*{{{escape(label('problems', lang))}}}", r"\begin{itemize}"]
        lines += [rf"\item \texttt{{{escape(p.field)}}}: {escape(p.message)}"
                  for p in grade.problems]
        lines.append(r"\end{itemize}")
    return lines
