"""The documents' common preamble, read once: a TeX format in the user's cache.

Every viewcalc document starts with the same preamble (``templates/latex/preamble.tex.j2``:
fonts, babel, amsmath, …) up to a line :data:`MARKER`; reading it is more than half of
a sheet's pdflatex run.  So it is dumped once into a format
(``pdflatex -ini -jobname=<key> "&pdflatex" preamble.tex`` ending in ``\\dump``) and each
document starts from that format with only what follows the marker.  In a plain
run the marker is ``\\relax``: the same ``.tex`` compiles either way, to the same
text and pages.

- **Key**: the format's file name is a hash of pdftex's version line (pdfTeX and
  TeX Live versions), the path, size and time of the base format ``pdflatex.fmt``
  (rebuilt by every TeX Live update) and the preamble's text.
- **Stored uncompressed**: pdftex writes formats gzip-compressed and inflating some
  19 MB costs each run 0.1 CPU-s; zlib reads an uncompressed file as it is.
- **Safe**: built in a fresh directory beside it with the runner's locked-down
  settings, moved into place with ``os.replace`` (two runs at once each get a whole
  format), used only from a private cache (:mod:`.cache`).
- **Fallback**: where the cache is not private, the format cannot be made or TeX
  is odd, :func:`format_for` raises :class:`NoFormat` with the reason and the
  caller runs plain pdflatex.
"""
from __future__ import annotations

import gzip
import hashlib
import os
import shutil
import subprocess
import tempfile
import threading
from functools import lru_cache
from pathlib import Path

from . import cache, runner, workdirs

#: The line that ends the part of a document kept in the format (``\\relax`` elsewhere).
MARKER = r"\csname endofdump\endcsname"


class NoFormat(Exception):
    """No format for this preamble; the message says why (the run is plain)."""


def split(tex: str) -> tuple[str, str] | None:
    """``(preamble, rest)`` of a document at its :data:`MARKER` line, or None without one.

    The preamble without its leading blank lines (template comments leave them): the
    same preamble gives the same format whatever document it heads.
    """
    head, sep, rest = tex.partition("\n" + MARKER + "\n")
    return (head.lstrip() + "\n", rest) if sep else None


@lru_cache(maxsize=1)
def _tex_identity() -> str | NoFormat:
    """pdftex's version line and the base format's path, size and time (one string), or
    why there is none (kept too: asked once per process).  Raises
    :class:`~.runner.LatexMissing` when pdflatex cannot run at all."""
    try:
        version = subprocess.run([runner.ENGINE, "--version"], capture_output=True, text=True,
                                 env=runner.environment(), timeout=runner.TIMEOUT)
    except OSError as exc:
        raise runner.cannot_run(runner.ENGINE, exc) from exc
    except subprocess.TimeoutExpired as exc:
        return NoFormat(f"{runner.ENGINE} --version: {exc}")
    try:
        base = subprocess.run(["kpsewhich", "-engine=pdftex", "pdflatex.fmt"],
                              capture_output=True, text=True, env=runner.environment(),
                              timeout=runner.TIMEOUT).stdout.strip()
        st = os.stat(base) if base else None
    except (OSError, subprocess.TimeoutExpired) as exc:
        return NoFormat(f"pdflatex.fmt niet gevonden (not found): {exc}")
    first = version.stdout.partition("\n")[0]
    if not first.startswith("pdfTeX") or st is None:
        return NoFormat(f"{runner.ENGINE} --version: {first!r}, pdflatex.fmt: {base!r}")
    return f"{first}\n{base} {st.st_size} {st.st_mtime_ns}"


_locks: dict = {}
_locks_lock = threading.Lock()
_failed: dict = {}


def _lock_for(key: str) -> threading.Lock:
    with _locks_lock:
        return _locks.setdefault(key, threading.Lock())


def format_for(preamble: str, timeout: float = runner.TIMEOUT) -> Path:
    """The format of ``preamble`` (everything before the marker), built if missing.

    Thread-safe: one build per preamble and process.  Raises :class:`NoFormat`, or
    :class:`~.runner.LatexMissing` when the preamble needs what TeX Live lacks.
    """
    try:
        directory = cache.private_dir("formats")
    except OSError as exc:
        raise NoFormat(f"geen privé cache (no private cache): {exc}") from exc
    identity = _tex_identity()
    if isinstance(identity, NoFormat):
        raise identity
    key = hashlib.sha256(f"{identity}\n{preamble}".encode()).hexdigest()[:24]
    path = directory / f"{key}.fmt"
    with _lock_for(key):
        if key in _failed:  # one failed build per process, not one per document
            raise _failed[key]
        f = cache.open_trusted(path)
        if f is not None:
            f.close()
            return path
        if path.exists() or path.is_symlink():
            raise NoFormat(f"{path}: niet van deze gebruiker (not this user's)")
        workdirs.sweep(directory, ".build-*")
        try:
            _build(preamble, key, path, timeout)
        except NoFormat as exc:
            _failed[key] = exc
            raise
    return path


def _build(preamble: str, key: str, path: Path, timeout: float) -> None:
    work = Path(tempfile.mkdtemp(dir=path.parent, prefix=".build-"))
    try:
        (work / f"{key}.tex").write_text(preamble + "\\dump\n", encoding="utf-8")
        status = runner.run([runner.ENGINE, "-ini", f"-jobname={key}", "-no-shell-escape",
                             "-interaction=nonstopmode", "-halt-on-error", "&pdflatex",
                             f"{key}.tex"], work, timeout)
        log_path = work / f"{key}.log"
        log = log_path.read_text(errors="replace") if log_path.exists() else ""
        dumped = work / f"{key}.fmt"
        if status != 0 or not dumped.exists():
            lines = runner.error_lines(log)
            missing = runner.missing_component(lines)
            if missing is not None:
                raise missing
            why = "timeout" if status is None else (lines[0] if lines else f"exit {status}")
            raise NoFormat(f"format niet gemaakt (format not made): {why}")
        data = dumped.read_bytes()
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError) as exc:  # pdftex writes gzip; anything else is odd
            raise NoFormat(f"format onleesbaar (format unreadable): {exc}") from exc
        raw = work / "raw.fmt"
        raw.write_bytes(data)
        os.chmod(raw, 0o600)
        os.replace(raw, path)
    finally:
        shutil.rmtree(work, ignore_errors=True)

