"""The user's private cache directory (``$XDG_CACHE_HOME/viewcalc``, else ``~/.cache/viewcalc``).

What is kept there runs: jinja2's compiled templates are Python code, a TeX format
is TeX code that every document starts from.  So a cache is used only where no one
else can have put a file: no one else can write in the directories above it (or
they are sticky, as ``/tmp``), every directory from ``viewcalc`` down is a real directory
(no symlink) owned by this user with no access for group or others (mode 0700), and
a file is read only when it is a regular file owned by this user that group and
others cannot write.  Otherwise :class:`UnsafeCache` says why and the caller runs
without the cache.
"""
from __future__ import annotations

import os
import stat
from pathlib import Path


class UnsafeCache(OSError):
    """No private cache directory here; the message says why."""


def _base() -> Path:
    base = os.environ.get("XDG_CACHE_HOME", "")
    # the XDG spec: a relative path is invalid and ignored
    return Path(base) if os.path.isabs(base) else Path.home() / ".cache"


def _check_dir(path: Path) -> None:
    st = os.lstat(path)
    if not stat.S_ISDIR(st.st_mode):
        raise UnsafeCache(f"{path}: geen map (not a directory)")
    if st.st_uid != os.geteuid():
        raise UnsafeCache(f"{path}: van een andere gebruiker (owned by uid {st.st_uid})")
    if st.st_mode & 0o077 and not st.st_mode & 0o022:
        # readable by others but writable by no one else (an older viewcalc made it so):
        # nothing in it can be another's, so it is made private and used
        os.chmod(path, 0o700)
    elif st.st_mode & 0o077:
        raise UnsafeCache(f"{path}: anderen kunnen erin schrijven, mode "
                          f"{stat.S_IMODE(st.st_mode):04o} (others can write in it)")


def _check_ancestors(path: Path) -> None:
    """No one else can rename or swap the directories above the cache (its path is safe):
    each is this user's or root's, and others cannot write in it unless it is sticky
    (``/tmp``)."""
    for directory in (path, *path.parents):
        st = os.stat(directory)
        if st.st_uid not in (0, os.geteuid()):
            raise UnsafeCache(f"{directory}: van een andere gebruiker (owned by uid "
                              f"{st.st_uid})")
        if st.st_mode & 0o022 and not st.st_mode & stat.S_ISVTX:
            raise UnsafeCache(f"{directory}: anderen kunnen erin schrijven, mode "
                              f"{stat.S_IMODE(st.st_mode):04o} (others can write in it)")


def private_dir(name: str) -> Path:
    """``<cache>/viewcalc/<name>``, made (mode 0700) where missing, checked where present.

    Raises :class:`UnsafeCache` (an ``OSError``) when it cannot be made or is not private.
    """
    try:
        root = _base() / "viewcalc"
    except RuntimeError as exc:  # Path.home() finds no home directory
        raise UnsafeCache(f"geen cachemap (no cache directory): {exc}") from exc
    root.parent.mkdir(parents=True, exist_ok=True)
    _check_ancestors(root.parent.resolve())
    path = root
    for part in (None, name):
        if part is not None:
            path = path / part
        try:
            path.mkdir(mode=0o700)
        except FileExistsError:
            pass
        _check_dir(path)
    return path


def trusted(st: os.stat_result) -> bool:
    """A file's status (``os.fstat`` of an open file) fit to be loaded from the cache."""
    return (stat.S_ISREG(st.st_mode) and st.st_uid == os.geteuid()
            and not st.st_mode & 0o022)


def open_trusted(path: Path):
    """``path`` opened for reading in binary mode when it is :func:`trusted`, else None.

    Opened without following a symlink, then checked on the open file (no race
    between the check and the read).
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW)
    except OSError:
        return None
    if not trusted(os.fstat(fd)):
        os.close(fd)
        return None
    return os.fdopen(fd, "rb")
