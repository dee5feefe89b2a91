"""Runs pdflatex on one ``.tex`` file, locked down, and hands back the PDF or the error.

One run per document (the templates need no second pass: no references, no
page totals).  pdflatex runs

- with ``-no-shell-escape`` (``\\write18`` runs nothing) and ``-no-mktex=pk`` (a font
  without its Type 1 outlines is an error, never a bitmap without text),
- with ``openin_any=p`` and ``openout_any=p`` (kpathsea's paranoid mode: no
  absolute paths, no ``..``, no dot files, for reading as for writing), and
  ``TEXMFOUTPUT`` removed so that no other directory is opened up,
- in the directory of the ``.tex`` file, which the caller makes a fresh temporary one,
- with a timeout, stdin closed and ``-interaction=nonstopmode -halt-on-error``,
- with ``SOURCE_DATE_EPOCH`` fixed (the templates also omit dates and the trailer
  ID), so that running twice gives byte-identical PDFs,
- optionally from a format (``-fmt``, :mod:`.formats`): the same settings, the
  preamble already read,
- in a process group of its own, so that :func:`stop` (an interrupted run) ends it
  and anything it started.

A broken TeX installation is a :class:`LatexMissing`, raised once, not a failure
per document: pdflatex missing or not executable, a package or font of the
preamble not installed, an output that is no PDF.  :func:`publish` then moves the
PDF into place atomically (``os.replace`` from a temporary file in the target
directory): a reader never sees half a PDF.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from .. import files

TIMEOUT = 60.0
#: Lines of the log shown after each ``!`` error line.
CONTEXT_LINES = 6
ENGINE = "pdflatex"
INSTALL_HINT = ("installeer TeX Live (install TeX Live): apt-get install "
                "texlive-latex-recommended texlive-lang-european texlive-lang-cyrillic "
                "texlive-lang-greek texlive-fonts-recommended lmodern cm-super")
#: The Debian package of each file the templates' preamble needs beyond the LaTeX base.
PACKAGE_OF = {"lmodern.sty": "lmodern", "t2aenc.def": "texlive-lang-cyrillic",
              "lgrenc.def": "texlive-lang-greek", "dutch.ldf": "texlive-lang-european"}
FONT_HINT = "apt-get install cm-super texlive-lang-cyrillic texlive-lang-greek"
#: Input files LaTeX may miss that are part of TeX Live, never of a document.
_COMPONENT_FILE = re.compile(r"^! LaTeX Error: File `([^']+\.(?:sty|cls|def|fd|cfg|ldf))' "
                             r"not found\.")
_MISSING_FONT = re.compile(r"^! Font (\S+)=\S+ not loadable: Metric \(TFM\) file not found"
                           r"|^!pdfTeX error: .*Font (\S+) at \d+ not found")


class LatexMissing(RuntimeError):
    """pdflatex cannot make documents here (missing, broken, or lacking a package)."""


class Stopped(RuntimeError):
    """The run was stopped (:func:`stop`) before or while pdflatex ran."""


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


def command(tex_name: str, fmt: Path | None = None) -> list[str]:
    """The pdflatex command line for ``tex_name`` in the current directory (from ``fmt``).

    With a format, ``-progname`` keeps kpathsea's program name pdflatex (it would take the
    format's path: other search paths, and the recorder's file put beside the format).
    """
    start = [f"-progname={ENGINE}", f"-fmt={fmt}"] if fmt is not None else []
    return [ENGINE, *start, "-no-shell-escape", "-no-mktex=pk", "-interaction=nonstopmode",
            "-halt-on-error", "-recorder", tex_name]


def environment() -> dict:
    """The environment pdflatex runs in (paranoid file access, fixed dates)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("TEXMF")}
    env.update(openin_any="p", openout_any="p", SOURCE_DATE_EPOCH="0", FORCE_SOURCE_DATE="1")
    return env


# ---------------------------------------------------------------- processes
_running: set = set()
_running_lock = threading.Lock()
_stopping = threading.Event()


def stop() -> None:
    """End every pdflatex this process runs, and refuse to start more (an interrupted run)."""
    _stopping.set()
    with _running_lock:
        for proc in _running:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass


def cannot_run(program: str, exc: OSError) -> LatexMissing:
    """The error for a TeX program that cannot start (not found, not executable)."""
    return LatexMissing(f"{program} kan niet starten (cannot run): {exc.strerror}; "
                        f"{INSTALL_HINT}")


def run(args: list, cwd: Path, timeout: float) -> int | None:
    """``args`` in ``cwd`` with pdflatex's environment; its exit status, None on a timeout.

    Raises :class:`LatexMissing` when the program cannot be started, :class:`Stopped`
    after :func:`stop`.
    """
    if _stopping.is_set():
        raise Stopped("gestopt (stopped)")
    try:
        with _running_lock:
            proc = subprocess.Popen(args, cwd=cwd, env=environment(), stdin=subprocess.DEVNULL,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                    start_new_session=True)
            _running.add(proc)
    except OSError as exc:  # not found, not executable, not a program
        raise cannot_run(args[0], exc) from exc
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        return None
    finally:
        with _running_lock:
            _running.discard(proc)
        if _stopping.is_set():
            raise Stopped("gestopt (stopped)")


# ---------------------------------------------------------------- one document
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


def missing_component(log_lines) -> LatexMissing | None:
    """The error for a log that failed on a file or font of TeX Live itself, else None."""
    for line in log_lines:
        found = _COMPONENT_FILE.match(line) or _MISSING_FONT.match(line)
        if found:
            name = next(g for g in found.groups() if g)
            package = PACKAGE_OF.get(name)
            hint = (f"apt-get install {package}" if package else
                    FONT_HINT if found.re is _MISSING_FONT else INSTALL_HINT)
            return LatexMissing(f"TeX Live mist {name} (TeX Live lacks {name}); {hint}")
    return None


def _recorded_inputs(fls: Path) -> tuple:
    if not fls.exists():
        return ()
    text = fls.read_text(errors="replace")
    return tuple(sorted({line[6:] for line in text.splitlines() if line.startswith("INPUT ")}))


def is_pdf(path: Path) -> bool:
    """The file starts as a PDF does (``%PDF-``): a broken pdflatex may exit 0 without one."""
    with open(path, "rb") as f:
        return f.read(5) == b"%PDF-"


def compile_tex(tex: Path, timeout: float = TIMEOUT, fmt: Path | None = None) -> LatexResult:
    """pdflatex ``tex`` once, in its own directory (from the format ``fmt`` if given); the PDF
    stays beside it.  Raises :class:`LatexMissing` for a broken TeX, not a broken document."""
    started = time.perf_counter()
    status = run(command(tex.name, fmt), tex.parent, timeout)
    seconds = time.perf_counter() - started
    log_path = tex.with_suffix(".log")
    log = log_path.read_text(errors="replace") if log_path.exists() else ""
    files_read = _recorded_inputs(tex.with_suffix(".fls"))
    pdf = tex.with_suffix(".pdf")
    if status is None:
        return LatexResult(None, (f"{ENGINE}: timeout na {timeout:g} s",) + error_lines(log),
                           files_read, seconds)
    if status != 0 or not pdf.exists():
        lines = error_lines(log)
        missing = missing_component(lines)
        if missing is not None:
            raise missing
        return LatexResult(None, lines, files_read, seconds)
    if not is_pdf(pdf):
        raise LatexMissing(f"{ENGINE} schreef geen PDF (wrote no PDF) voor {tex.name}; "
                           f"{INSTALL_HINT}")
    return LatexResult(pdf, (), files_read, seconds)


def publish(pdf: Path, target: Path) -> None:
    """Copy ``pdf`` to ``target`` atomically (:func:`viewcalc.files.write_atomic`: never onto
    a link or a device; a full disk is an :class:`~viewcalc.files.OutputError`)."""
    files.write_atomic(target, Path(pdf).read_bytes())
