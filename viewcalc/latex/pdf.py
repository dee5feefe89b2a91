"""A document's LaTeX source in, its PDF published: from the preamble's format where it can.

:func:`compile_pdf` is what every document uses (sheets, the answer key, the
grader's feedback); :func:`compile_all` runs many at once and stops at the first
:class:`~.runner.LatexMissing` (one message for a broken TeX, not one per document).
"""
from __future__ import annotations

import os
import shutil
import sys
import threading
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import replace
from pathlib import Path

from . import formats, runner, workdirs

_said = threading.Event()


def _say_plain(reason: str) -> None:
    """One line per process: why the documents run without the format."""
    if not _said.is_set():
        _said.set()
        print(f"viewcalc: LaTeX zonder format, gewone runs (without a format, plain runs): "
              f"{reason}", file=sys.stderr)


def compile_pdf(tex: str, target: Path, workdir: Path | None = None,
                timeout: float = runner.TIMEOUT, ready=None,
                inputs: dict | None = None) -> runner.LatexResult:
    """``tex`` typeset into ``target`` (moved there atomically); ``result.pdf`` is ``target``.

    ``workdir``: the fresh directory pdflatex runs in, holding the files the document
    includes (pictures); by default a temporary one, made and removed here.  A document
    with the preamble's :data:`~.formats.MARKER` line starts from its format.  Raises
    :class:`~.runner.LatexMissing`; a document that fails has its log lines in the result.
    ``ready``: called before the PDF is published; it raises when the run cannot be whole.
    ``inputs``: name → file, copied into the working directory first (a report the
    document includes); one that cannot be read fails the document.
    """
    target = Path(target)
    if workdir is None:
        with workdirs.fresh("latex") as work:
            return compile_pdf(tex, target, Path(work), timeout, ready, inputs)
    for name, source in (inputs or {}).items():
        try:
            shutil.copyfile(source, Path(workdir) / name)
        except OSError as exc:  # a report gone since it was read: this document fails
            return runner.LatexResult(None, (f"{source}: {exc.strerror or exc}",), (), 0.0)
    parts = formats.split(tex)
    fmt = None
    if parts is not None:
        try:
            fmt = formats.format_for(parts[0], timeout)
        except formats.NoFormat as exc:
            _say_plain(str(exc))
    path = Path(workdir) / f"{target.stem}.tex"
    path.write_text(parts[1] if fmt is not None else tex, encoding="utf-8")
    result = runner.compile_tex(path, timeout, fmt)
    if not result.ok:
        return result
    if ready is not None:
        ready()
    runner.publish(result.pdf, target)
    return replace(result, pdf=target)


def compile_all(documents, jobs: int | None = None) -> list[runner.LatexResult]:
    """:func:`compile_pdf` for each ``(tex, target)`` or ``(tex, target, inputs)``, ``jobs``
    at a time (default: the cores); the results in order.  The first :class:`~.runner.LatexMissing` cancels the
    rest and is raised."""
    documents = list(documents)
    with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
        futures = {pool.submit(compile_pdf, doc[0], doc[1],
                               inputs=doc[2] if len(doc) > 2 else None): i
                   for i, doc in enumerate(documents)}
        results = [None] * len(documents)
        try:
            for future in as_completed(futures):
                results[futures[future]] = future.result()
        except BaseException:
            for future in futures:
                future.cancel()
            raise
    return results
