"""Writing output files safely: into place whole or not at all, never onto what is not a file.

:func:`write_atomic` writes to a temporary file beside the target and moves it into
place with ``os.replace``: a reader sees the old file or the new one, never half of
one, and a full disk (ENOSPC) or an interrupted run leaves no trace.  Before that,
:func:`check_target` refuses a target that is a symbolic link (``/dev/stdout`` is
one, and root would replace it) or anything but a regular file (a device, a FIFO, a
directory); :func:`out_dir` makes an output directory, refusing a path that is a file;
:func:`file_stem` names a student's files.  Every refusal is an :class:`OutputError` naming the path (exit status 2).
"""
from __future__ import annotations

import os
import re
import stat
import tempfile
import unicodedata
from pathlib import Path


class OutputError(OSError):
    """An output path that cannot or must not be written; ``str(e)`` names it."""

    def __init__(self, path, message: str):
        self.path, self.message = str(path), message
        super().__init__(f"{path}: {message}")

    def __str__(self) -> str:
        return f"{self.path}: {self.message}"


# read once, at import: os.umask can only be read by setting it, and a thread writing a
# file meanwhile would get umask 0 (a world-writable file)
_UMASK = os.umask(0)
os.umask(_UMASK)


def check_target(path) -> None:
    """Refuses ``path`` when it exists as a symbolic link or as anything but a regular file."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return
    except OSError as exc:
        raise OutputError(path, exc.strerror or str(exc)) from None
    if stat.S_ISLNK(mode):
        raise OutputError(path, "een symbolische koppeling; niet vervangen "
                                "(a symbolic link; not replaced)")
    if stat.S_ISDIR(mode):
        raise OutputError(path, "een map, geen bestand (a directory, not a file)")
    if not stat.S_ISREG(mode):
        raise OutputError(path, "geen gewoon bestand (apparaat, FIFO…); niet vervangen "
                                "(not a regular file; not replaced)")


def out_dir(path) -> Path:
    """The output directory ``path``, made with its parents when missing; refused when it
    (or a parent) is a file, or when it cannot be made."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputError(path, "geen map maar een bestand (not a directory but a file)")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(path, f"kan de map niet maken (cannot make the directory): "
                                f"{exc.strerror or exc}") from None
    return path


def write_atomic(path, data: bytes) -> None:
    """``data`` into ``path`` whole or not at all (mode 0666 less the umask, as ``open``)."""
    path = Path(path)
    check_target(path)
    out_dir(path.parent)
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name[:200]}.", suffix=".part")
        with os.fdopen(fd, "wb") as out:
            out.write(data)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; output is for sharing
        os.replace(tmp, path)
    except BaseException as exc:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(exc, OSError):  # ENOSPC, EROFS, EACCES, …
            raise OutputError(path, f"kan niet schrijven (cannot write): "
                                    f"{exc.strerror or exc}") from None
        raise


def file_stem(nr: int, naam: str) -> str:
    """``01-Beuselinck``: the number, zero-padded, and the name as a safe file name.

    Accents are dropped (``Çelik`` → ``Celik``), anything but letters, digits,
    ``.``, ``_`` and ``-`` is removed (and ``..`` becomes ``.``), at most 40 characters; the PDF
    shows the real name.
    """
    ascii_name = unicodedata.normalize("NFKD", naam).encode("ascii", "ignore").decode()
    safe = re.sub(r"[^A-Za-z0-9._-]+", "", ascii_name.replace(" ", "_"))
    safe = re.sub(r"\.{2,}", ".", safe).strip("._-")[:40]
    return f"{nr:02d}-{safe}" if safe else f"{nr:02d}"
