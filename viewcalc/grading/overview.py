"""The class overview after grading (``klasoverzicht``): what the class got right and wrong.

:func:`class_overview` turns the :class:`~.batch.Outcome` s of a ``viewcalc grade`` run into
plain, JSON-ready numbers (the ``klasoverzicht.json``):

- ``scores``: mean, median, lowest, highest, and a histogram in bins of one point
  (``[k, k+1)``, the last bin closed);
- ``items``: per item how many reports had it right, right by follow-through, wrong, missing
  (the response analysis STACK, Numbas and PrairieLearn show per question);
- ``mistakes``: the named mistakes (:data:`.texts.MISTAKES`) by the number of students who made
  them, with the items where they were seen;
- ``groups``: the same per camera plane (xy, xz, yz) and per convention recognised (each with
  its own histogram, on the same bins);
- ``flagged``: students whose numbers belong to another row (``copied``, :mod:`.copies`) or who
  mixed conventions (``mixed_conventions``); ``not_graded``: what could not be graded, and why.

:func:`markdown` is the ``klasoverzicht.md``; the PDF (plots and LaTeX) is :mod:`.overview_pdf`.
Pure.
"""
from __future__ import annotations

import statistics
from collections import Counter

from ..neutralise import markdown as md
from . import items as it
from .overview_words import word
from .report import copied_who
from .texts import MISTAKES, verdict

VERDICTS = ("correct", "follow_through", "wrong", "missing")
PLANES = ("xy", "xz", "yz")
CONVENTIONS = ("opengl", "cursus", "kijkrichting")
#: Diagnoses that flag a student rather than name a mistake in the work.
FLAGS = ("copied", "mixed_conventions")
JSON_VERSION = 1


def _item_counts(grades) -> dict:
    counts = {item: dict.fromkeys(VERDICTS, 0) for item in it.ITEMS}
    for g in grades:
        for r in g.items:
            counts[r.item][r.verdict] += 1
    return counts


def _mistakes(grades) -> list:
    students, where = Counter(), {}
    for g in grades:
        for d in g.diagnoses:
            if d.code in FLAGS:
                continue
            students[d.code] += 1
            where.setdefault(d.code, Counter()).update(d.items)
    return [{"code": code, "students": k, "items": dict(where[code].most_common())}
            for code, k in sorted(students.items(), key=lambda kv: (-kv[1], kv[0]))]


def _summary(grades, top: float) -> dict:
    scores = [g.score for g in grades]
    return {"n": len(grades), "histogram": histogram(scores, top),
            "mean": statistics.fmean(scores) if scores else None,
            "median": statistics.median(scores) if scores else None,
            "min": min(scores, default=None), "max": max(scores, default=None),
            "items": _item_counts(grades), "mistakes": _mistakes(grades)}


def histogram(scores, top: float) -> dict:
    """Bins of one point from 0 to ``top``: ``[k, k+1)``, the last bin also holds ``top``."""
    bins = max(1, int(top + 0.999999))
    counts = [0] * bins
    for s in scores:
        counts[min(bins - 1, max(0, int(s)))] += 1
    return {"edges": list(range(bins + 1)), "counts": counts}


def _flags(g) -> list:
    return [{"code": d.code, "items": list(d.items), "params": dict(d.params)}
            for d in g.diagnoses if d.code in FLAGS]


def class_overview(outcomes) -> dict:
    """The overview's numbers (see the module text) for a list of :class:`~.batch.Outcome`."""
    grades = [o.grade for o in outcomes if o.grade is not None]
    top = max((g.max for g in grades), default=0.0)
    out = {"version": JSON_VERSION, "graded": len(grades), "max": top,
           "scores": {k: v for k, v in _summary(grades, top).items()
                      if k not in ("items", "mistakes")},
           "items": _item_counts(grades), "mistakes": _mistakes(grades),
           "groups": {"plane": {p: _summary([g for g in grades if g.student.plane == p], top)
                                for p in PLANES},
                      "convention": {c: _summary([g for g in grades if g.convention == c], top)
                                     for c in CONVENTIONS}},
           "flagged": [{"nr": g.student.nr, "naam": g.student.naam, "source": g.source,
                        "score": g.score, "flags": _flags(g)} for g in grades if _flags(g)],
           "not_graded": [{"source": o.source, "error": o.error} for o in outcomes
                          if o.grade is None]}
    return out


# ---------------------------------------------------------------- words
def _points(x: float) -> str:
    return f"{x:g}"


def right_share(counts: dict) -> float | None:
    """Right or follow-through, of all reports counted for an item."""
    total = sum(counts.values())
    return None if not total else (counts["correct"] + counts["follow_through"]) / total


def flag_text(flag: dict, lang: str) -> str:
    p = flag["params"]
    if flag["code"] == "copied":
        return word("copied_flag", lang, who=copied_who(p, lang), fit=p["fit"],
                    given=p["given"], own=p["own"])
    return word("mixed_flag", lang, chosen=p["chosen"], others=", ".join(p["others"]),
                items=", ".join(flag["items"]))


def mistake_title(code: str, lang: str) -> str:
    return MISTAKES[code][lang][0]


def summary_line(data: dict, lang: str) -> str:
    s = data["scores"]
    errors = word("errors", lang, k=len(data["not_graded"])) if data["not_graded"] else ""
    if not data["graded"]:
        return word("summary", lang, n=0, errors=errors, mean="—", max=_points(data["max"]),
                    median="—", low="—", high="—")
    return word("summary", lang, n=data["graded"], errors=errors, mean=f"{s['mean']:.1f}",
                max=_points(data["max"]), median=_points(s["median"]), low=_points(s["min"]),
                high=_points(s["max"]))


def group_columns(data: dict, lang: str) -> list:
    """``(heading, summary)`` for all reports, each plane and each convention that occurs."""
    cols = [(word("all", lang), {"n": data["graded"], "items": data["items"],
                                 "mean": data["scores"]["mean"]})]
    cols += [(word("plane", lang, plane=p), g) for p, g in data["groups"]["plane"].items()
             if g["n"]]
    cols += [(c, g) for c, g in data["groups"]["convention"].items() if g["n"]]
    return cols


def _pct(x) -> str:
    return "—" if x is None else f"{100 * x:.0f} %"


def markdown(data: dict, lang: str = "nl") -> str:
    out = [f"# {word('title', lang)}", "", summary_line(data, lang), "",
           f"## {word('histogram', lang)}", "",
           f"| {word('score_axis', lang)} | {word('students_axis', lang)} |", "|---|---|"]
    counts = data["scores"]["histogram"]["counts"]
    used = [k for k, c in enumerate(counts) if c]
    for k in range(used[0], used[-1] + 1) if used else ():  # from the lowest score to the top
        out.append(f"| {k}–{k + 1} | {counts[k]} |")
    out += ["", f"## {word('items', lang)}", "",
            "| item | " + " | ".join(verdict(v, lang) for v in VERDICTS) + " |",
            "|---|" + "---|" * len(VERDICTS)]
    for item, counts in data["items"].items():
        out.append(f"| {item} | " + " | ".join(str(counts[v]) for v in VERDICTS) + " |")
    cols = group_columns(data, lang)
    out += ["", f"## {word('groups', lang)}", "",
            "| item | " + " | ".join(h for h, _ in cols) + " |", "|---|" + "---|" * len(cols),
            f"| {word('group_n', lang)} | " + " | ".join(str(g["n"]) for _, g in cols) + " |",
            f"| {word('group_mean', lang)} | "
            + " | ".join("—" if g["mean"] is None else f"{g['mean']:.1f}" for _, g in cols)
            + " |"]
    for item in it.ITEMS:
        out.append(f"| {item} | " + " | ".join(_pct(right_share(g["items"][item]))
                                               for _, g in cols) + " |")
    out += ["", f"## {word('mistakes', lang)}", ""]
    if not data["mistakes"]:
        out.append(word("no_mistakes", lang))
    else:
        out += [f"| {word('mistake', lang)} | {word('students', lang)} | "
                + " | ".join(h for h, _ in cols[1:]) + f" | {word('most_in', lang)} |",
                "|---|---|" + "---|" * (len(cols) - 1) + "---|"]
        for m in data["mistakes"]:
            per_group = [next((x["students"] for x in g["mistakes"] if x["code"] == m["code"]), 0)
                         for _, g in cols[1:]]
            top = ", ".join(list(m["items"])[:3])
            out.append(f"| {mistake_title(m['code'], lang)} | {m['students']} | "
                       + " | ".join(map(str, per_group)) + f" | {top} |")
    out += ["", f"## {word('flagged', lang)}", ""]
    if not data["flagged"]:
        out.append(word("no_flagged", lang))
    for f in data["flagged"]:
        for flag in f["flags"]:
            out.append(f"- **{f['nr']} {md(f['naam'])}**: {md(flag_text(flag, lang))}")
    if data["not_graded"]:
        out += ["", f"## {word('not_graded', lang)}", ""]
        out += [f"- {md(e['error'])}" for e in data["not_graded"]]
    return "\n".join(out) + "\n"

