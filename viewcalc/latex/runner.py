"""Runs pdflatex on one ``.tex`` file, locked down, and hands back the PDF or the error.

One run per document (the templates need no second pass: no references, no
page totals).  pdflatex runs

- with ``-no-shell-escape`` (``\\write18`` runs nothing),
- with ``openin_any=p`` and ``openout_any=p`` (kpathsea's paranoid mode: no
  absolute paths, no ``..``, no dot files, for reading as for writing), and
  ``TEXMFOUTPUT`` removed so that no other directory is opened up,
- in the directory of the ``.tex`` file, which the caller makes a fresh temporary one,
- with a timeout, stdin closed and ``-interaction=nonstopmode -halt-on-error``,
- with ``SOURCE_DATE_EPOCH`` fixed (the templates also omit dates and the trailer
  ID), so that running twice gives byte-identical PDFs.

:func:`publish` then moves the PDF into place atomically (``os.replace`` from a
temporary file in the target directory): a reader never sees half a PDF.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

TIMEOUT = 60.0
#: Lines of the log shown after each ``!`` error line.
CONTEXT_LINES = 6
ENGINE = "pdflatex"
_UMASK = os.umask(0)
os.umask(_UMASK)
INSTALL_HINT = ("installeer TeX Live: apt-get install texlive-latex-recommended "
                "texlive-lang-european texlive-fonts-recommended lmodern "
                "(install TeX Live)")


class LatexMissing(RuntimeError):
    """pdflatex is not installed."""


@dataclass(frozen=True)
class LatexResult:
    """The outcome of one run: ``pdf`` on success, else the relevant ``log_lines``.

    ``files_read`` are the files TeX opened for reading (from ``-recorder``).
    """

    pdf: Path | None
    log_lines: tuple
    files_read: tuple
    seconds: float

    @property
    def ok(self) -> bool:
        return self.pdf is not None


def command(tex_name: str) -> list[str]:
    """The pdflatex command line for ``tex_name`` in the current directory."""
    return [ENGINE, "-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error",
            "-recorder", tex_name]


def environment() -> dict:
    """The environment pdflatex runs in (paranoid file access, fixed dates)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("TEXMF")}
    env.update(openin_any="p", openout_any="p", SOURCE_DATE_EPOCH="0", FORCE_SOURCE_DATE="1")
    return env


def error_lines(log: str, context: int = CONTEXT_LINES) -> tuple:
    """The ``!`` error lines of a TeX log with the ``context`` lines after each.

    Without any ``!`` line (a crash, a timeout) the last 20 lines.
    """
    lines = log.splitlines()
    picked = []
    for i, line in enumerate(lines):
        if line.startswith("!"):
            picked.extend(lines[i:i + 1 + context])
    return tuple(picked or lines[-20:])


def _recorded_inputs(fls: Path) -> tuple:
    if not fls.exists():
        return ()
    text = fls.read_text(errors="replace")
    return tuple(sorted({line[6:] for line in text.splitlines() if line.startswith("INPUT ")}))


def compile_tex(tex: Path, timeout: float = TIMEOUT) -> LatexResult:
    """pdflatex ``tex`` once, in its own directory; the PDF stays beside it."""
    import time

    workdir = tex.parent
    started = time.perf_counter()
    try:
        done = subprocess.run(command(tex.name), cwd=workdir, env=environment(),
                              stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, timeout=timeout)
        timed_out = False
    except FileNotFoundError as exc:
        raise LatexMissing(f"{ENGINE} niet gevonden (not found); {INSTALL_HINT}") from exc
    except subprocess.TimeoutExpired:
        timed_out = True
    seconds = time.perf_counter() - started
    log_path = tex.with_suffix(".log")
    log = log_path.read_text(errors="replace") if log_path.exists() else ""
    files_read = _recorded_inputs(tex.with_suffix(".fls"))
    pdf = tex.with_suffix(".pdf")
    if timed_out:
        return LatexResult(None, (f"{ENGINE}: timeout na {timeout:g} s",) + error_lines(log),
                           files_read, seconds)
    if done.returncode != 0 or not pdf.exists():
        return LatexResult(None, error_lines(log), files_read, seconds)
    return LatexResult(pdf, (), files_read, seconds)


def publish(pdf: Path, target: Path) -> None:
    """Copy ``pdf`` to ``target`` atomically: a temporary file beside it, then os.replace."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".part")
    try:
        with os.fdopen(fd, "wb") as out, open(pdf, "rb") as src:
            shutil.copyfileobj(src, out)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; a PDF is for sharing
        os.replace(tmp, target)
    except BaseException:
        os.unlink(tmp)
        raise
