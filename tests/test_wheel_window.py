"""The real GLUT window of `viewcalc wheel` on a virtual screen (Xvfb), driven with xdotool."""
import io
import os
import shutil
import subprocess
import sys
import time
from contextlib import contextmanager

import numpy as np
import pytest

TOOLS = ("Xvfb", "xdotool", "import")


@pytest.fixture(scope="module")
def display():
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if missing:
        pytest.skip(f"missing {missing}: apt-get install xvfb xdotool imagemagick")
    read, write = os.pipe()
    # -displayfd: Xvfb picks a free display number itself and writes it to the pipe
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "640x480x24",
                             "-nolisten", "tcp"], pass_fds=(write,), stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as fh:
        number = fh.readline().strip()
    assert number, "Xvfb did not start"
    yield f":{number}"
    xvfb.terminate()
    xvfb.wait(10)


def x(display, *argv, check=True):
    return subprocess.run(argv, env=dict(os.environ, DISPLAY=display), capture_output=True,
                          timeout=30, check=check)


def start(display, *argv):
    proc = subprocess.Popen([sys.executable, "-m", "viewcalc", "wheel", "--size", "320x240",
                             "--verbose", *argv], env=dict(os.environ, DISPLAY=display),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    found = x(display, "xdotool", "search", "--sync", "--name", "^reuzenrad$", check=False)
    assert found.returncode == 0, proc.stderr.read() if proc.poll() is not None else "no window"
    window = found.stdout.split()[0].decode()
    end = time.monotonic() + 30         # the first frame: slow on a loaded machine
    while time.monotonic() < end:
        img = screenshot(display, window)
        if (img != img[0, 0]).any(-1).mean() > 0.2:
            return proc, window
        time.sleep(0.3)
    raise AssertionError("the window drew no picture")


@contextmanager
def running(display, *argv):
    """The window of ``viewcalc wheel *argv``: (process, window id); killed if still running."""
    proc, window = start(display, *argv)
    try:
        yield proc, window
    finally:
        if proc.poll() is None:
            proc.kill()


def quit_with(display, window, proc, *names):
    """Press the keys (the last one quits) and wait for the end: (stdout, stderr)."""
    keys(display, window, *names)
    return proc.communicate(timeout=20)


def screenshot(display, window):
    from PIL import Image

    png = x(display, "import", "-window", window, "png:-").stdout
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def keys(display, window, *names):
    for name in names:
        x(display, "xdotool", "key", "--window", window, name, check=False)  # the last may close it
        time.sleep(0.15)


def wait_for_change(display, window, before, timeout=5.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        now = screenshot(display, window)
        if now.shape == before.shape and (np.abs(now - before).sum(-1) > 30).sum() > 200:
            return now
        time.sleep(0.2)
    raise AssertionError("the window did not change")


def test_window_draws_takes_keys_and_quits_with_q(display):
    with running(display, "-z5") as (proc, window):
        time.sleep(1.0)
        first = screenshot(display, window)
        assert first.shape[0] >= 230 and first.shape[1] >= 310  # 320×240, less a border pixel
        sky = (first == first[0, 0]).all(-1)
        assert 0.1 < sky.mean() < 0.9, "sky and a wheel on its ground"
        keys(display, window, "t")          # textures: the ground changes
        textured = wait_for_change(display, window, first)
        keys(display, window, "g")          # the wheel turns: the picture keeps changing
        wait_for_change(display, window, textured)
        out, err = quit_with(display, window, proc, "a", "f", "n", "q")
    assert proc.returncode == 0, err
    lines = out.splitlines()
    assert lines[:4] == ["t: texturen op kuipjes, daken en grond aan/uit",
                         "g: het rad draait aan/uit",
                         "a: lichtbron 0 (ambient, wit) aan",
                         "f: de schijven worden glas (doorzichtig) aan/uit"]
    assert lines[-2:] == ["q: stoppen", "einde"]


def cpu_seconds(pid):
    """User + system CPU time of a process, all its threads (llvmpipe's too), from /proc."""
    with open(f"/proc/{pid}/stat") as fh:
        fields = fh.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def cpu_during(pid, seconds):
    start = cpu_seconds(pid)
    time.sleep(seconds)
    return cpu_seconds(pid) - start


def test_a_still_window_costs_no_cpu_a_turning_one_does(display):
    with running(display, "--size", "480x360") as (proc, window):
        time.sleep(1.5)                     # mapped and drawn
        still = screenshot(display, window)
        idle = cpu_during(proc.pid, 3.0)
        assert (screenshot(display, window) == still).all()
        keys(display, window, "g")          # the wheel turns: frames, CPU
        busy = cpu_during(proc.pid, 2.0)
        keys(display, window, "g")          # and stops: no timer left
        time.sleep(0.5)
        idle_again = cpu_during(proc.pid, 3.0)
        quit_with(display, window, proc, "q")
    assert proc.returncode == 0
    assert idle <= 0.03 and idle_again <= 0.03, (idle, idle_again)  # a tick or two at most
    assert busy > 0.3 and busy > 20 * max(idle, idle_again, 0.01), (busy, idle)


def test_right_button_opens_the_material_menu(display):
    with running(display) as (proc, window):
        time.sleep(1.0)
        x(display, "xdotool", "mousemove", "--window", window, "40", "30")
        before = screenshot(display, "root")
        x(display, "xdotool", "mousedown", "3")
        # the pop-up (three submenus: kuipje, stangen, dak) opens below and right of the pointer;
        # a loaded machine takes a second or more to map it
        end, shown = time.monotonic() + 10, 0.0
        while time.monotonic() < end and shown <= 0.3:
            time.sleep(0.2)
            shown = (np.abs(screenshot(display, "root") - before).sum(-1)[30:100, 40:120]
                     > 60).mean()
        x(display, "xdotool", "mouseup", "3")
        time.sleep(0.5)
        assert shown > 0.3
        quit_with(display, window, proc, "q")
    assert proc.returncode == 0


def test_escape_quits(display):
    with running(display, "--projection", "f", "--lang", "en", "--fps") as (proc, window):
        time.sleep(4.5)                     # --fps reports every 2 s of turning
        out, err = quit_with(display, window, proc, "Escape")
    assert proc.returncode == 0, err
    assert "Esc: quit" in out and out.rstrip().endswith("end")
    # the rate itself depends on the machine and its load: bench_wheel.py measures it
    fps = [float(line.split()[1]) for line in out.splitlines() if line.startswith("fps:")]
    assert fps and all(f > 0 for f in fps)
