"""viewcalc's temporary directories: fresh ones for each run, and the leftovers of killed runs.

Every temporary directory viewcalc makes is named ``viewcalc-…`` in the system's
temporary directory.  A run that is killed (SIGKILL, a power cut) cannot remove its
own; :func:`sweep` removes those of earlier runs: only viewcalc's, only this user's,
only those untouched for an hour (a run takes seconds to minutes).
"""
from __future__ import annotations

import os
import shutil
import stat
import tempfile
import time
from pathlib import Path

PREFIX = "viewcalc-"
STALE_SECONDS = 3600


def fresh(name: str) -> tempfile.TemporaryDirectory:
    """A new private temporary directory ``viewcalc-<name>…``, removed when the block ends."""
    return tempfile.TemporaryDirectory(prefix=f"{PREFIX}{name}-")


def sweep(directory: Path | None = None, pattern: str = f"{PREFIX}*",
          older_than: float = STALE_SECONDS) -> list[Path]:
    """Remove this user's directories ``pattern`` in ``directory`` (default: the system's
    temporary directory) untouched for ``older_than`` seconds; returns those removed."""
    directory = Path(directory or tempfile.gettempdir())
    now, removed = time.time(), []
    for entry in directory.glob(pattern):
        try:
            st = entry.lstat()
        except OSError:
            continue
        if (stat.S_ISDIR(st.st_mode) and st.st_uid == os.geteuid()
                and now - st.st_mtime > older_than):
            shutil.rmtree(entry, ignore_errors=True)
            removed.append(entry)
    return removed
