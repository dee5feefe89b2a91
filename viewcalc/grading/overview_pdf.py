"""The class overview as files: ``klasoverzicht.json``, ``.md`` and ``.pdf`` in the output folder.

The PDF (one A4 page) has two plots drawn with matplotlib (Agg, PDF figures without dates:
running twice gives the same bytes) — the score histogram (stacked by camera plane), and per
item the shares right / follow-through / wrong / missing as stacked bars — and, typeset by the
project's locked-down LaTeX runner (:mod:`viewcalc.latex`) (``templates/latex/overview.tex.j2``), the flagged students,
the named mistakes per plane and convention, and per item the share right per plane and
convention as a table coloured from red (0 %) to green (100 %). Every file is written
atomically.
"""
from __future__ import annotations

import json
import tempfile
from pathlib import Path

from .. import latex
from ..sheets.geometry import POINT_COLOURS
from . import items as it
from ..files import write_atomic
from .overview import (VERDICTS, class_overview, flag_text, group_columns, markdown,
                       mistake_title, right_share, summary_line)
from .overview_words import word
from .texts import verdict as verdict_name

NAME = "klasoverzicht"
#: right, follow-through, wrong, missing (as the annotated reports colour them)
COLOURS = {"correct": "#2e9d4a", "follow_through": "#f0a030", "wrong": "#d43d33",
           "missing": "#b8b8b8"}


PLANE_COLOURS = {"xy": "#4a78b5", "xz": "#8c6bb1", "yz": "#41a6a6"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcParams.update({"svg.hashsalt": "viewcalc", "font.size": 8,
                                "pdf.compression": 9, "axes.spines.top": False,
                                "axes.spines.right": False})
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    fig.savefig(path, format="pdf", metadata={"CreationDate": None, "ModDate": None})


def plot_histogram(data: dict, path: Path, lang: str) -> None:
    plt = _pyplot()
    hist = data["scores"]["histogram"]
    fig, ax = plt.subplots(figsize=(3.3, 1.9))
    bottom = [0] * len(hist["counts"])
    for plane, group in data["groups"]["plane"].items():  # stacked: the same per plane
        counts = group["histogram"]["counts"]
        ax.bar(hist["edges"][:-1], counts, bottom=bottom, width=1.0, align="edge",
               color=PLANE_COLOURS[plane], edgecolor="white", linewidth=0.5,
               label=word("plane", lang, plane=plane))
        bottom = [a + b for a, b in zip(bottom, counts)]
    ax.legend(loc="upper left", frameon=False, fontsize=7, handlelength=1.0)
    ax.set_xlim(0, max(1, hist["edges"][-1]))
    ax.set_xlabel(word("score_axis", lang))
    ax.set_ylabel(word("students_axis", lang))
    ax.yaxis.get_major_locator().set_params(integer=True)
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.2, top=0.96)
    _save(fig, path)
    plt.close(fig)


def plot_items(data: dict, path: Path, lang: str) -> None:
    plt = _pyplot()
    items = list(it.ITEMS)[::-1]  # the pipeline's order from the top
    fig, ax = plt.subplots(figsize=(3.5, 4.0))
    left = [0.0] * len(items)
    for verdict in VERDICTS:
        shares = [data["items"][i][verdict] / max(1, data["graded"]) for i in items]
        ax.barh(items, shares, left=left, color=COLOURS[verdict], height=0.75,
                label=verdict_name(verdict, lang))
        left = [a + b for a, b in zip(left, shares)]
    ax.set_xlim(0, 1)
    ax.xaxis.set_major_formatter(lambda x, _: f"{100 * x:.0f} %")
    ax.set_xlabel(word("share_axis", lang))
    ax.legend(ncol=2, loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False,
              fontsize=7, handlelength=1.2, columnspacing=1.0)
    fig.subplots_adjust(left=0.17, right=0.96, bottom=0.1, top=0.89)
    _save(fig, path)
    plt.close(fig)


def heat_colour(share: float | None) -> str:
    """A table cell's ``r,g,b`` for a share right: red 0, yellow ½, green 1; grey for none."""
    if share is None:
        return "0.92,0.92,0.92"
    low, mid, high = (0.93, 0.45, 0.42), (0.99, 0.88, 0.55), (0.55, 0.82, 0.56)
    a, b, t = (low, mid, share * 2) if share < 0.5 else (mid, high, share * 2 - 1)
    return ",".join(f"{x + (y - x) * t:.3f}" for x, y in zip(a, b))


def latex_context(data: dict, lang: str) -> dict:
    cols = group_columns(data, lang)
    mistakes = []
    for m in data["mistakes"]:
        per_group = [next((x["students"] for x in g["mistakes"] if x["code"] == m["code"]), 0)
                     for _, g in cols[1:]]
        mistakes.append({"title": mistake_title(m["code"], lang), "students": m["students"],
                         "groups": per_group, "where": ", ".join(list(m["items"])[:3])})
    flagged = [{"who": f"{f['nr']} {f['naam']}", "text": flag_text(flag, lang)}
               for f in data["flagged"] for flag in f["flags"]]
    heat = [{"item": item, "cells": [{"colour": heat_colour(x := right_share(g["items"][item])),
                                      "text": "---" if x is None else f"{100 * x:.0f}"}
                                     for _, g in cols]} for item in it.ITEMS]
    return {"babel": latex.BABEL[lang], "colours": POINT_COLOURS, "w": lambda k, **p: word(k, lang, **p),
            "summary": summary_line(data, lang), "mistakes": mistakes, "flagged": flagged,
            "group_heads": [h for h, _ in cols[1:]], "not_graded": data["not_graded"],
            "heat_heads": [{"head": h, "n": g["n"],
                            "mean": "---" if g["mean"] is None else f"{g['mean']:.1f}"}
                           for h, g in cols], "heat": heat}


def write_overview(outcomes, out_dir: Path, lang: str = "nl", pdf: bool = True) -> str | None:
    """``klasoverzicht.json`` and ``.md`` (and ``.pdf``) in ``out_dir``; a LaTeX error or None.

    Raises :class:`~viewcalc.latex.LatexMissing` without pdflatex (after the JSON and
    Markdown are written)."""
    data = class_overview(outcomes)
    out_dir = Path(out_dir)
    write_atomic(out_dir / f"{NAME}.json", (json.dumps(data, ensure_ascii=False, indent=1,
                                                       allow_nan=False) + "\n").encode("utf-8"))
    write_atomic(out_dir / f"{NAME}.md", markdown(data, lang).encode("utf-8"))
    if not pdf:
        return None
    with tempfile.TemporaryDirectory(prefix="viewcalc-overview-") as work:
        work = Path(work)
        plot_histogram(data, work / "histogram.pdf", lang)
        plot_items(data, work / "items.pdf", lang)
        result = latex.compile_pdf(latex.render("overview.tex.j2", latex_context(data, lang)),
                                   out_dir / f"{NAME}.pdf", work)
        if not result.ok:
            return f"{NAME}.pdf: LaTeX: " + " | ".join(result.log_lines[:8])
    return None
