"""`viewcalc wheel` with absurd options: refused with the limit named, exit 2, nothing written;
the largest size the GL context draws still works; no display → exit 3. Real processes."""
import os
import subprocess
import sys

import pytest

from viewcalc.wheel.run import MAX_CABINS, MAX_PIXELS, MAX_TIME_S


def wheel(tmp_path, *argv, env=None):
    png = tmp_path / "w.png"
    done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel", "--offscreen", str(png),
                           *argv], capture_output=True, text=True, timeout=120,
                          env=env or os.environ)
    return done, png


@pytest.mark.parametrize("size,limit", [
    ("99999999999999999999x1", str(MAX_PIXELS)), ("4294967297x1", str(MAX_PIXELS)),
    ("100000x100000", str(MAX_PIXELS)), ("50000x1", "16384"), ("20000x400", "16384"),
    ("1x16385", "16384"), ("0x5", None), ("-3x5", None), ("axb", None), ("800x600x2", None),
    ("٨٠٠x600", None)])
def test_absurd_sizes_are_refused_with_the_limit(tmp_path, size, limit):
    done, png = wheel(tmp_path, "--size", size)
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr and "--size" in done.stderr
    if limit:
        assert limit in done.stderr, done.stderr
    assert not png.exists() and not list(tmp_path.iterdir())


def test_the_largest_size_is_drawn(tmp_path):
    done, png = wheel(tmp_path, "--size", "16384x2")
    assert done.returncode == 0, done.stderr
    from PIL import Image

    assert Image.open(png).size == (16384, 2)


@pytest.mark.parametrize("argv,what", [
    (("-z", "2147483648"), str(MAX_CABINS)), (("-z", "0"), str(MAX_CABINS)),
    (("-z", "-1"), str(MAX_CABINS)), (("--time", "inf"), "--time"), (("--time", "nan"), "--time"),
    (("--time", "1e308", "--keys", "G g"), f"{MAX_TIME_S:g}"), (("--time", "-1"), "--time")])
def test_absurd_cabins_and_times_are_refused(tmp_path, argv, what):
    done, png = wheel(tmp_path, *argv)
    assert done.returncode == 2, done.stderr
    assert what in done.stderr and "Traceback" not in done.stderr
    assert not png.exists()


@pytest.mark.parametrize("display", [None, ":64999"])
def test_window_without_a_display_exits_3(display):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    if display:
        env["DISPLAY"] = display
    done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel"], capture_output=True,
                          text=True, timeout=60, env=env)
    assert done.returncode == 3, done.stderr
    assert "DISPLAY" in done.stderr and "--offscreen" in done.stderr
    assert "Traceback" not in done.stderr
