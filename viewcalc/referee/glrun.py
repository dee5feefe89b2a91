"""Runs :class:`~viewcalc.referee.probe.Probe` s on a real OpenGL context; the only referee
module that touches GL.  It returns plain numbers (:class:`~viewcalc.referee.probe.Reading`)
and judges nothing: :mod:`viewcalc.referee.compare` does that.

Per probe, on one reused :class:`~viewcalc.glcontext.OffscreenContext`:

1. ``gluLookAt(x,y,z, 0,0,0, 0,1,0)`` → ``GL_MODELVIEW_MATRIX`` (§5.4, §5.6.2);
2. ``glFrustum(xwmin,xwmax,ywmin,ywmax,near,far)`` → ``GL_PROJECTION_MATRIX`` (§5.5.2);
3. ``glViewport(0,0,b,h)`` → ``GL_VIEWPORT`` and ``GL_DEPTH_RANGE`` (§5.5.3);
4. P1, P2 as ``GL_POINTS`` in ``GL_FEEDBACK`` mode (``GL_3D``): window x, y and depth,
   or nothing when GL clips the point; a ``glPassThrough(i)`` marker before each
   point says which vertex is whose;
5. the points as pixels (size 1, no smoothing, depth test ``GL_ALWAYS`` so the depth
   is written), each in a colour of its own, into a cleared ``b × h`` colour buffer;
   every lit pixel is found by scanning the whole colour buffer, its colour says
   whose it is, and its depth is read back.  A point that lit nothing while a point
   drawn after it lit something may have been covered: it is drawn again alone.  The
   depth buffer is not cleared (half of llvmpipe's work per point): with
   ``GL_ALWAYS`` every fragment writes its depth, and only pixels lit now are read.

``glGetDoublev`` returns column-major arrays: they are transposed here, so a
reading is row-major like the engine's matrices.
"""
from __future__ import annotations

import ctypes

import numpy as np

from ..glcontext import OffscreenContext
from .probe import Lit, Probe, Reading, Readings

# the feedback buffer holds, per point, a pass-through token + value and a point token + x, y, z
_FLOATS_PER_POINT = 6


class GLRunner:
    """One context for a whole table; :meth:`run` one probe at a time.

    On a context of its own, or on the caller's ``ctx`` (the sheets' pictures): then
    :meth:`close` gives back the GL state as it found it, and the context stays open.
    """

    def __init__(self, ctx: OffscreenContext | None = None) -> None:
        self._own = ctx is None
        self._ctx = OffscreenContext(1, 1) if self._own else ctx
        from OpenGL import GL, GLU
        from OpenGL.raw.GL.VERSION import GL_1_0  # the wrapped glRenderMode is broken in 3.1.10

        self._GL, self._GLU, self._raw = GL, GLU, GL_1_0
        GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
        GL.glPointSize(1.0)
        GL.glDisable(GL.GL_POINT_SMOOTH)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(GL.GL_ALWAYS)  # the test passes always; enabled so that depth is written
        # a pixel gets the colour given and nothing else (the sheets' painter blends, the wheel
        # lights and textures): the colour says which point lit it
        for cap in (GL.GL_BLEND, GL.GL_LIGHTING, GL.GL_TEXTURE_2D, GL.GL_FOG, GL.GL_ALPHA_TEST,
                    GL.GL_STENCIL_TEST, GL.GL_COLOR_LOGIC_OP, GL.GL_DITHER):
            GL.glDisable(cap)

    @property
    def renderer(self) -> str:
        return self._ctx.renderer

    @property
    def version(self) -> str:
        return self._ctx.version

    def close(self) -> None:
        if self._own:
            self._ctx.close()
        else:
            self._GL.glPopAttrib()

    def reading(self, probe: Probe) -> Reading:
        """:meth:`run`, or a :class:`Reading` with ``error`` set when GL fails on this probe
        (one student's failure must not spoil the others)."""
        try:
            return self.run(probe)
        except Exception as exc:
            return Reading(nr=probe.nr, error=f"{type(exc).__name__}: {exc}")

    def run(self, probe: Probe) -> Reading:
        """All of OpenGL's numbers for one probe (see the module docstring)."""
        GL = self._GL
        self._ctx.resize(probe.b, probe.h)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glFrustum(*probe.window, probe.near, probe.far)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        self._GLU.gluLookAt(*probe.camera, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        GL.glViewport(0, 0, probe.b, probe.h)
        return Reading(
            nr=probe.nr,
            modelview=self._matrix(GL.GL_MODELVIEW_MATRIX),
            projection=self._matrix(GL.GL_PROJECTION_MATRIX),
            viewport=tuple(int(v) for v in GL.glGetIntegerv(GL.GL_VIEWPORT)),
            depth_range=tuple(float(v) for v in GL.glGetDoublev(GL.GL_DEPTH_RANGE)),
            feedback=self._feedback(probe.points),
            pixels=self._pixels(probe.points),
        )

    def _matrix(self, which) -> list:
        column_major = np.asarray(self._GL.glGetDoublev(which), dtype=float).reshape(4, 4)
        return column_major.T.tolist()

    def _feedback(self, points: dict) -> dict:
        GL, raw = self._GL, self._raw
        names = list(points)
        size = _FLOATS_PER_POINT * len(names)
        buffer = (ctypes.c_float * size)()
        raw.glFeedbackBuffer(size, GL.GL_3D, buffer)
        raw.glRenderMode(GL.GL_FEEDBACK)
        try:
            for i, name in enumerate(names):
                raw.glPassThrough(float(i))
                self._point(points[name])
        finally:  # GL must stop writing into `buffer` before it is freed, even on an error
            count = raw.glRenderMode(GL.GL_RENDER)
        return _parse_feedback(list(buffer[:count]), names,
                               int(GL.GL_PASS_THROUGH_TOKEN), int(GL.GL_POINT_TOKEN))

    def _point(self, wc) -> None:
        """One homogeneous WC point as ``GL_POINTS``."""
        GL = self._GL
        GL.glBegin(GL.GL_POINTS)
        try:
            GL.glVertex4d(*wc)
        finally:
            GL.glEnd()

    def _pixels(self, points: dict) -> dict:
        """``{name: [Lit]}``: every pixel each point lights in a cleared buffer."""
        lit = self._lit(points)
        names = list(points)
        for i, name in enumerate(names):
            if not lit[name] and any(lit[later] for later in names[i + 1:]):
                lit.update(self._lit({name: points[name]}))
        return lit

    def _lit(self, points: dict) -> dict:
        """The points drawn into a cleared colour buffer, the i-th in red ``i + 1``; the pixels
        found per point, with the depth buffer there."""
        GL = self._GL
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        names = list(points)
        for i, name in enumerate(names):
            GL.glColor4ub(i + 1, 0, 0, 255)
            self._point(points[name])
        GL.glFinish()
        # OSMesa renders into this array; row 0 is the bottom row, like window y (a mask:
        # numpy finds the non-zero entries of a bool array six times faster)
        rgba = self._ctx.pixels.view(np.uint32).ravel()
        found = np.flatnonzero(rgba != 0)
        width = self._ctx.width
        out = {name: [] for name in names}
        for index, colour in zip(found.tolist(), rgba[found].tolist()):
            x, y = index % width, index // width
            depth = GL.glReadPixels(x, y, 1, 1, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT)
            out[names[(colour & 0xFF) - 1]].append(Lit(x, y, float(np.asarray(depth).flat[0])))
        return out


def _parse_feedback(values: list, names: list, pass_token: int, point_token: int) -> dict:
    """``{name: (x_w, y_w, z_w) or None}`` from a ``GL_3D`` feedback buffer's floats."""
    out = {name: None for name in names}
    current, i = None, 0
    while i < len(values):
        token = int(values[i])
        if token == pass_token:
            current = names[int(values[i + 1])]
            i += 2
        elif token == point_token:
            out[current] = tuple(values[i + 1:i + 4])
            i += 4
        else:
            raise RuntimeError(f"unexpected feedback token {token:#x}")
    return out


def run_probes(probes: list, ctx: OffscreenContext | None = None) -> Readings:
    """Every probe on one context (``ctx``, or one of its own), in this process
    (PyOpenGL's platform becomes OSMesa).

    A probe on which GL fails gets a :class:`Reading` with ``error`` set; the
    others go on.  Raises :class:`~viewcalc.glcontext.ContextError` when no
    context can be made.
    """
    runner = GLRunner(ctx)
    try:
        return Readings(runner.renderer, runner.version, [runner.reading(p) for p in probes])
    finally:
        runner.close()
