"""Broken machines: a zero-byte or wrong libOSMesa, a broken libGLU.  `verify`, `sheets` and
`wheel` find out at start-up and exit 3 with the apt line, writing nothing.

The system's own libraries are replaced for one process only: each command runs in a mount
namespace of its own (``unshare -m``, as root — CI runs as root) with the broken file bound
over the real one; a LD_LIBRARY_PATH cannot do that, since PyOpenGL falls back to the
system's library by its full soname.
"""
import _ctypes
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

LIBDIR = Path("/usr/lib") / (sysconfig.get_config_var("MULTIARCH") or "x86_64-linux-gnu")
OSMESA = Path(os.path.realpath(LIBDIR / "libOSMesa.so.8"))
GLU = Path(os.path.realpath(LIBDIR / "libGLU.so.1"))
APT = "apt-get install libosmesa6 libglu1-mesa"


@pytest.fixture(scope="module")
def broken(tmp_path_factory):
    """``{name: (library, replacement)}``: a zero-byte file and a real shared library that
    is something else (Python's _ctypes)."""
    if shutil.which("unshare") is None or os.geteuid() != 0:
        pytest.skip("needs root and unshare (util-linux) for a private mount namespace")
    assert OSMESA.is_file() and GLU.is_file(), (OSMESA, GLU)
    root = tmp_path_factory.mktemp("libs")
    empty = root / "empty.so"
    empty.write_bytes(b"")
    wrong = root / "wrong.so"
    wrong.write_bytes(Path(_ctypes.__file__).read_bytes())
    return {"zero-byte OSMesa": (OSMESA, empty), "wrong OSMesa": (OSMESA, wrong),
            "zero-byte GLU": (GLU, empty), "wrong GLU": (GLU, wrong)}


def run_broken(library: Path, replacement: Path, *argv, cwd):
    script = 'mount --bind "$1" "$2" && shift 2 && exec "$@"'
    return subprocess.run(["unshare", "-m", "--propagation", "private", "sh", "-c", script,
                           "sh", str(replacement), str(library), sys.executable, "-m",
                           "viewcalc", *argv], capture_output=True, text=True, timeout=180,
                          cwd=cwd)


CASES = ["zero-byte OSMesa", "wrong OSMesa", "zero-byte GLU", "wrong GLU"]


@pytest.mark.parametrize("case", CASES)
def test_verify_exits_3_never_a_disagreement(broken, tmp_path, case):
    done = run_broken(*broken[case], "verify", "--student", "1", cwd=tmp_path)
    assert done.returncode == 3, (done.returncode, done.stdout[-500:], done.stderr[-500:])
    assert APT in done.stderr and "Traceback" not in done.stderr
    assert done.stdout == ""


@pytest.mark.parametrize("case", CASES)
def test_sheets_exit_3_and_write_nothing(broken, tmp_path, case):
    out = tmp_path / "out"
    done = run_broken(*broken[case], "sheets", "--student", "1", "--out", str(out),
                      cwd=tmp_path)
    assert done.returncode == 3, (done.returncode, done.stderr[-800:])
    assert APT in done.stderr and "Traceback" not in done.stderr
    assert not out.exists() or list(out.iterdir()) == []  # no answer key first


@pytest.mark.parametrize("case", CASES)
def test_wheel_exits_3_and_writes_no_png(broken, tmp_path, case):
    png = tmp_path / "w.png"
    done = run_broken(*broken[case], "wheel", "--offscreen", str(png), "--size", "32x32",
                      cwd=tmp_path)
    assert done.returncode == 3, (done.returncode, done.stderr[-800:])
    assert APT in done.stderr and "Traceback" not in done.stderr
    assert not png.exists()


def test_the_system_libraries_are_untouched(broken):
    """The bind mounts lived in the namespaces only."""
    assert OSMESA.stat().st_size > 1_000_000 and GLU.stat().st_size > 100_000
