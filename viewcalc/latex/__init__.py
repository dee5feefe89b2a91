"""LaTeX for every viewcalc document: templates, escaping, and a locked-down pdflatex.

The API (everything else in the package is internal):

- :func:`compile_tex` ``(tex_path, timeout=TIMEOUT) -> LatexResult``: pdflatex once on a
  ``.tex`` file in a fresh directory of its own, locked down (:mod:`.runner`);
  :func:`publish` ``(pdf, target)`` moves the PDF into place atomically.
- :class:`LatexMissing`: pdflatex is missing or cannot run (the CLI exits 3 with the
  apt line it carries).
- :func:`escape` ``(text) -> str``: any text from outside (a name, a file name, a
  submitted string) as LaTeX that prints it literally (:mod:`.filters`, with the
  other jinja2 filters for numbers, matrices and vectors).
- :func:`render` ``(template, context) -> str``: ``templates/latex/<template>``
  filled in (:mod:`.templates`: LaTeX-safe delimiters, cached compiled templates).

``escape`` and ``render`` are imported on first use: pylatexenc, sympy and jinja2
cost a run that only compiles.
"""
from __future__ import annotations

from .runner import TIMEOUT, LatexMissing, LatexResult, compile_tex, publish

__all__ = ["TIMEOUT", "LatexMissing", "LatexResult", "compile_tex", "publish", "escape",
           "render"]


def __getattr__(name: str):
    if name == "escape":
        from .filters import escape

        return escape
    if name == "render":
        from .templates import render

        return render
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
