"""Small hand-made reports for the reading tests: LaTeX bodies typeset by pdflatex.

``typeset(folder, {name: body})`` compiles every body (a LaTeX document body) into
``folder/name.pdf`` with the real pdflatex, once; tests share the PDFs through a
session fixture.  ``bmatrix(rows)`` and ``tuple_tex(values)`` write the LaTeX of
a matrix and a point from number texts, so a test states its numbers once.
"""
from __future__ import annotations

import subprocess
from pathlib import Path

PREAMBLE = r"""\documentclass[11pt,a4paper]{article}
\usepackage[utf8]{inputenc}\usepackage[T1]{fontenc}\usepackage{lmodern}
\usepackage{amsmath,booktabs}\usepackage[margin=2.3cm]{geometry}
\setlength{\parindent}{0pt}\pagestyle{empty}
\begin{document}
"""


def tex_number(text: str) -> str:
    """A number text as LaTeX maths: ``-`` a minus, ``0,5`` a decimal comma, ``a/b`` a fraction."""
    sign = "-" if text.startswith("-") else ""
    body = text.lstrip("-")
    if "/" in body:
        num, den = body.split("/")
        return rf"{sign}\frac{{{num}}}{{{den}}}"
    return sign + body.replace(",", "{,}")


def bmatrix(rows, env: str = "bmatrix") -> str:
    return (rf"\begin{{{env}}}" + r" \\ ".join(" & ".join(tex_number(v) for v in row)
                                             for row in rows) + rf"\end{{{env}}}")


def tuple_tex(values, sep: str = ", ") -> str:
    return "(" + sep.join(tex_number(v) for v in values) + ")"


def pdflatex(tex: Path) -> Path:
    """``tex`` typeset by pdflatex (no shell escape) beside it; the PDF's path."""
    done = subprocess.run(["pdflatex", "-no-shell-escape", "-interaction=nonstopmode",
                           "-halt-on-error", tex.name], cwd=tex.parent, capture_output=True,
                          timeout=120)
    assert done.returncode == 0, done.stdout.decode(errors="replace")[-2000:]
    return tex.with_suffix(".pdf")


def typeset(folder: Path, bodies: dict) -> dict:
    """name → PDF path, every body typeset by pdflatex (no shell escape)."""
    out = {}
    for name, body in bodies.items():
        tex = folder / f"{name}.tex"
        tex.write_text(PREAMBLE + body + "\n\\end{document}\n", encoding="utf-8")
        out[name] = pdflatex(tex)
    return out
