"""The one place that makes an offscreen OpenGL context (Mesa's OSMesa, llvmpipe).

PyOpenGL picks its platform at the first ``import OpenGL``: this module must be
imported before anything else touches OpenGL, and an OSMesa context cannot share
a process with a GLUT window.  Everything platform-specific lives here, so that
a move to EGL (surfaceless, llvmpipe) once Mesa drops OSMesa (25.1) touches
this file only.
"""
from __future__ import annotations

import os
import sys

_PLATFORM = "osmesa"


class ContextError(RuntimeError):
    """No OpenGL context could be made; the message says what to install."""


INSTALL_HINT = (
    "installeer Mesa's OSMesa en GLU: apt-get install libosmesa6 libglu1-mesa "
    "(install Mesa's OSMesa and GLU)"
)


#: For a GL worker process, speed: the calls are fixed (no error check after each), and
#: llvmpipe renders in the worker's own thread (the other core is the caller's)
FAST_GL = {"PYOPENGL_ERROR_CHECKING": "0", "LP_NUM_THREADS": "0"}


def worker_env() -> dict:
    """The environment for ``python -m viewcalc.…`` GL worker processes.

    OSMesa as the platform, this very viewcalc on the path (installed or not), and, unless
    the user chose otherwise, one OpenBLAS thread: numpy's default of one per core spins for
    work the 4×4 matrices never give (the same default as :func:`viewcalc.cli.run`'s).
    """
    env = {"OPENBLAS_NUM_THREADS": "1", **os.environ, "PYOPENGL_PLATFORM": _PLATFORM}
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_parent, env.get("PYTHONPATH")) if p)
    return env


def end_worker(proc, thread, streams) -> None:
    """A GL worker process ended: killed if still running, reaped, the thread feeding or
    reading it joined (if it was started), its pipes and files closed."""
    if proc.poll() is None:
        proc.kill()
    proc.wait()
    if thread is not None and thread.ident is not None:
        thread.join()
    for stream in streams:
        stream.close()


def check_glu() -> str:
    """GLU's version (``1.3``), with any context current; raises :class:`ContextError` when
    libGLU.so.1 is missing or broken: PyOpenGL would then call nothing (``gluLookAt`` leaves
    the matrix as it was, a false disagreement) or fail at the first quadric."""
    try:
        from OpenGL import GLU

        version = GLU.gluGetString(GLU.GLU_VERSION)
    except Exception as exc:
        raise ContextError(f"GLU: {exc}; {INSTALL_HINT}") from exc
    if not version:
        raise ContextError(f"libGLU.so.1 ontbreekt of is kapot (missing or broken); {INSTALL_HINT}")
    return version.decode()


def _claim_platform() -> None:
    current = os.environ.get("PYOPENGL_PLATFORM")
    if "OpenGL" in sys.modules and current != _PLATFORM:
        raise ContextError(
            "OpenGL was already imported with platform %r in this process; "
            "an OSMesa context needs its own process" % (current or "default")
        )
    os.environ["PYOPENGL_PLATFORM"] = _PLATFORM


class OffscreenContext:
    """An RGBA8 colour buffer with a 24-bit depth buffer, current on this thread.

    One context serves a whole run: :meth:`resize` points it at a buffer of a
    new size without making a new context.  Row 0 of :attr:`pixels` is the
    bottom row of the picture (GL's window convention).
    """

    def __init__(self, width: int, height: int):
        _claim_platform()
        try:
            from OpenGL import GL, arrays, osmesa
        except Exception as exc:  # the shared library is missing or broken
            raise ContextError(f"{INSTALL_HINT}: {exc}") from exc
        self._GL = GL
        self._arrays = arrays
        self._osmesa = osmesa
        try:
            self._ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        except Exception as exc:
            raise ContextError(f"{INSTALL_HINT}: {exc}") from exc
        if not self._ctx:
            raise ContextError(f"OSMesaCreateContextExt failed; {INSTALL_HINT}")
        self.width = self.height = 0
        self.resize(width, height)
        check_glu()  # every user of a context draws with GLU too (gluLookAt, quadrics)

    def resize(self, width: int, height: int) -> None:
        """Make a ``width × height`` buffer current (reusing the context)."""
        if (width, height) == (self.width, self.height):
            return
        self.pixels = self._arrays.GLubyteArray.zeros((height, width, 4))
        ok = self._osmesa.OSMesaMakeCurrent(
            self._ctx, self.pixels, self._GL.GL_UNSIGNED_BYTE, width, height
        )
        if not ok:
            raise ContextError(f"OSMesaMakeCurrent failed for {width}x{height}")
        self.width, self.height = width, height

    @property
    def max_size(self) -> tuple[int, int]:
        """The largest buffer this context draws whole: ``GL_MAX_VIEWPORT_DIMS`` and OSMesa's
        ``OSMESA_MAX_WIDTH``/``HEIGHT``, the smaller of each (16384 × 16384 on Mesa 22)."""
        gl, osmesa = self._GL, self._osmesa
        viewport = gl.glGetIntegerv(gl.GL_MAX_VIEWPORT_DIMS)
        return (min(int(viewport[0]), int(osmesa.OSMesaGetIntegerv(osmesa.OSMESA_MAX_WIDTH))),
                min(int(viewport[1]), int(osmesa.OSMesaGetIntegerv(osmesa.OSMESA_MAX_HEIGHT))))

    @property
    def renderer(self) -> str:
        """``GL_RENDERER``, e.g. ``llvmpipe (LLVM 15.0.6, 256 bits)``."""
        return self._GL.glGetString(self._GL.GL_RENDERER).decode()

    @property
    def version(self) -> str:
        """``GL_VERSION``, e.g. ``4.5 (Compatibility Profile) Mesa 22.3.6``."""
        return self._GL.glGetString(self._GL.GL_VERSION).decode()

    def read_rgba(self):
        """The colour buffer as a ``height × width × 4`` uint8 array, top row first."""
        import numpy as np

        self._GL.glFinish()
        return np.flipud(np.array(self.pixels, copy=True))

    def close(self) -> None:
        if self._ctx:
            self._osmesa.OSMesaDestroyContext(self._ctx)
            self._ctx = None

    def __enter__(self) -> "OffscreenContext":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
