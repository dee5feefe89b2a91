"""LaTeX for every viewcalc document: templates, escaping, a locked-down pdflatex, a format.

The API (everything else in the package is internal):

- :func:`compile_pdf` ``(tex, target, workdir=None, timeout=TIMEOUT) -> LatexResult``:
  typeset a document's source into ``target`` (atomically), in a fresh directory,
  locked down (:mod:`.runner`); a document whose preamble is :func:`preamble`
  starts from that preamble's cached format (:mod:`.formats`).
  :func:`compile_all` ``(documents, jobs=None)``: many ``(tex, target)`` at once.
- :class:`LatexMissing`: TeX cannot make documents here (pdflatex missing or broken,
  a package of the preamble not installed); raised once, the CLI exits 3 with the
  apt line it carries.
- :func:`preamble` ``(lang) -> str``: the common preamble (``templates/latex/preamble.tex.j2``);
  a document adds its own settings (``\\geometry{…}``, footers), then ``\\begin{document}``.
- :func:`escape` ``(text) -> str``: any text from outside (a name, a file name, a
  submitted string) as LaTeX that prints it literally, in every alphabet
  (:mod:`.filters`; Cyrillic and Greek set, other scripts as ``⟨U+…⟩``); needs
  :func:`preamble`'s fonts.
- :func:`render` ``(template, context) -> str``: ``templates/latex/<template>``
  filled in (:mod:`.templates`: LaTeX-safe delimiters, cached compiled templates).
- :func:`stop`: end every pdflatex of this process (an interrupted run).

``escape``, ``render`` and ``preamble`` are imported on first use: pylatexenc,
sympy and jinja2 cost a run that only compiles.
"""
from __future__ import annotations

#: babel's name of each language viewcalc speaks.
BABEL = {"nl": "dutch", "en": "english"}

from .pdf import compile_all, compile_pdf  # noqa: E402
from .runner import TIMEOUT, LatexMissing, LatexResult, stop  # noqa: E402

__all__ = ["BABEL", "TIMEOUT", "LatexMissing", "LatexResult", "compile_all", "compile_pdf",
           "escape", "preamble", "render", "stop"]


def __getattr__(name: str):
    if name == "escape":
        from .filters import escape

        return escape
    if name in ("render", "preamble"):
        from . import templates

        return getattr(templates, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
