"""Interrupted runs: real signals to a real ``viewcalc sheets --all`` process.

The run must stop at once with 128 + the signal, end its pdflatex children and its
GL worker, remove its temporary directories, and leave only whole PDFs; what a killed
run (SIGKILL) leaves behind the next run sweeps away.
"""
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from process_support import alive, children
from viewcalc.latex import workdirs

pytestmark = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex missing")

#: Seconds from the signal to the exit.  Measured 0.15–0.5 s on the 2-core machine with
#: a load average of 10 (the target is a second; before, 7–8 s); room here for a test run
#: beside other heavy tests on a loaded machine (3 s seen).
STOP_SECONDS = 5.0


def start(tmp_path: Path, *args: str) -> tuple:
    temp, out = tmp_path / "tmp", tmp_path / "out"
    temp.mkdir(exist_ok=True)
    env = dict(os.environ, TMPDIR=str(temp), XDG_CACHE_HOME=str(tmp_path.parent / "cache"))
    proc = subprocess.Popen([sys.executable, "-m", "viewcalc", "sheets", "--all", "--out",
                             str(out), *args], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    return proc, temp, out


def wait_for_first_pdf(proc, out: Path) -> None:
    deadline = time.monotonic() + 180
    while not list(out.glob("*.pdf")):
        assert proc.poll() is None, proc.stderr.read()
        assert time.monotonic() < deadline
        time.sleep(0.01)


def whole_pdf(path: Path) -> bool:
    data = path.read_bytes()
    return data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGHUP, signal.SIGTERM])
def test_a_stop_signal_ends_the_run_at_once_and_cleanly(tmp_path, sig):
    proc, temp, out = start(tmp_path)
    wait_for_first_pdf(proc, out)
    kids = children(proc.pid)
    assert kids  # the GL worker, pdflatex
    proc.send_signal(sig)
    sent = time.monotonic()
    _, err = proc.communicate(timeout=30)
    took = time.monotonic() - sent
    assert proc.returncode == 128 + sig, err
    assert signal.Signals(sig).name in err and "Traceback" not in err
    assert took < STOP_SECONDS, took
    # killed at once; the GL worker's teardown (its memory) may take the system a while
    deadline = time.monotonic() + 15
    while [k for k in kids if alive(k)] and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [k for k in kids if alive(k)]
    assert list(temp.iterdir()) == []  # every viewcalc-* directory removed
    pdfs = sorted(out.iterdir())
    assert 0 < len(pdfs) < 25
    assert all(p.suffix == ".pdf" and not p.name.startswith(".") for p in pdfs)  # no .part
    assert all(whole_pdf(p) for p in pdfs)


def test_what_a_killed_run_leaves_the_next_run_sweeps(tmp_path):
    proc, temp, out = start(tmp_path)
    wait_for_first_pdf(proc, out)
    proc.kill()
    proc.communicate()
    left = sorted(temp.glob("viewcalc-*"))
    assert left  # SIGKILL gives no chance to clean up
    hour_ago = time.time() - 2 * workdirs.STALE_SECONDS
    for d in left:
        os.utime(d, (hour_ago, hour_ago))
    done = subprocess.run([sys.executable, "-m", "viewcalc", "sheets", "--student", "4",
                           "--out", str(out), "--no-key"], capture_output=True, text=True,
                          env=dict(os.environ, TMPDIR=str(temp),
                                   XDG_CACHE_HOME=str(tmp_path.parent / "cache")))
    assert done.returncode == 0, done.stderr
    assert not any(d.exists() for d in left)


def test_sweep_removes_only_viewcalcs_old_directories_of_this_user(tmp_path):
    old = time.time() - 2 * workdirs.STALE_SECONDS
    made = {}
    for name in ("viewcalc-sheets-old", "viewcalc-latex-new", "other-old", "viewcalc-foreign",
                 "viewcalc-file"):
        path = tmp_path / name
        if name == "viewcalc-file":
            path.write_text("not a directory")
        else:
            path.mkdir()
            (path / "inner.tex").write_text("x")
        if name != "viewcalc-latex-new":
            os.utime(path, (old, old))
        made[name] = path
    if os.geteuid() == 0:
        os.chown(made["viewcalc-foreign"], 4242, 4242)
    else:
        shutil.rmtree(made.pop("viewcalc-foreign"))
    assert workdirs.sweep(tmp_path) == [made["viewcalc-sheets-old"]]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        n for n in made if n != "viewcalc-sheets-old")
