"""Test-wide rules.  With VIEWCALC_REQUIRE_ALL=1 (set by .ci/run) a skipped test fails:
OSMesa, TeX Live and the GLUT window under Xvfb must really run in CI."""
import _ctypes
import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tests/strategies.py and friends

REQUIRE_ALL = os.environ.get("VIEWCALC_REQUIRE_ALL") == "1"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ALL and report.skipped:
        report.outcome = "failed"
        report.longrepr = f"skipped under VIEWCALC_REQUIRE_ALL=1 (CI): {report.longrepr}"


@pytest.fixture(scope="session", autouse=True)
def session_cache(tmp_path_factory):
    """One private cache for the whole session, never the user's: the preamble's formats
    are built once for every test (and every viewcalc process the tests start)."""
    home = tmp_path_factory.mktemp("xdg-cache")
    previous = os.environ.get("XDG_CACHE_HOME")
    os.environ["XDG_CACHE_HOME"] = str(home)
    yield home
    if previous is None:
        del os.environ["XDG_CACHE_HOME"]
    else:
        os.environ["XDG_CACHE_HOME"] = previous


@pytest.fixture
def broken_osmesa_env(tmp_path):
    """An environment where a real shared library that is no OSMesa comes first on the
    loader's path (PyOpenGL tries libOSMesa.so before libOSMesa.so.8): no context."""
    lib = tmp_path / "broken-osmesa"
    lib.mkdir()
    (lib / "libOSMesa.so").write_bytes(Path(_ctypes.__file__).read_bytes())
    return dict(os.environ, LD_LIBRARY_PATH=str(lib))


@pytest.fixture
def loaded_after():
    """``loaded_after(code, names)``: which of the modules ``names`` a fresh Python process
    has imported once it ran ``code``."""
    import subprocess

    def run(code: str, names: tuple) -> set:
        probe = (f"{code}\nimport sys\n"
                 f"print(' '.join(n for n in {tuple(names)!r} if n in sys.modules))\n")
        done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                              check=True)
        return set(done.stdout.split())

    return run
