"""GLU's NURBS tessellator turned into plain vertices, for display lists (§8.5.3).

In its default mode (``GLU_NURBS_RENDERER``) GLU draws a NURBS surface with GL
evaluators: ``glMap2f`` and ``glEvalMesh2`` for every Bézier patch.  Compiled into
a display list those stay evaluator commands, which Mesa evaluates again at every
``glCallList``.  In ``GLU_NURBS_TESSELLATOR`` mode GLU evaluates the surface
itself and hands each primitive to callbacks; :class:`NurbsTessellator` keeps
them, and :meth:`NurbsTessellator.flush` draws them with ``glBegin``/
``glTexCoord2f``/``glNormal3f``/``glVertex3f``/``glEnd``, so a display list compiled
around ``gluBeginSurface`` … ``gluEndSurface``, ``flush()`` records the evaluated
vertices once.  The flush joins GLU's many short strips into one primitive (quad
strips into GL_QUADS, triangle strips and fans into GL_TRIANGLES, same vertices and
winding): llvmpipe's cost per frame grows with the number of primitives.  So that
surfaces placed by different matrices join too, :meth:`NurbsTessellator.place` gives
the matrix that the vertices (and, as GL does, the normals) are taken through.

What SGI's libGLU (Mesa's libGLU 9.0) delivers in this mode, per vertex and in
this order: the texture coordinate (from a ``GL_MAP2_TEXTURE_COORD_2`` surface),
the normal n = (∂P/∂u × ∂P/∂v)/|…| — computed because a normal callback is
registered, as ``GL_AUTO_NORMAL`` does for evaluators; no ``GL_MAP2_NORMAL``
needed — and the vertex, in quad strips.  ``GLU_DISPLAY_MODE`` has no effect in
this mode (GLU sets ``glPolygonMode`` only when it draws itself), so an outline
is the caller's ``glPolygonMode(GL_LINE)``.
"""
from __future__ import annotations

from collections import Counter

import numpy as np
import OpenGL.GL as gl
import OpenGL.GLU as glu

from .transforms import apply, apply_normals


def draw_vertices(kind: int, st: np.ndarray, normal: np.ndarray, position: np.ndarray) -> None:
    """One primitive ``kind`` of vertices with their (s, t) and normals, shapes (N, 2), (N, 3),
    (N, 3), in immediate mode (inside glNewList: the list keeps them)."""
    gl.glBegin(kind)
    for tc, n, p in zip(st.tolist(), normal.tolist(), position.tolist()):
        gl.glTexCoord2f(*tc)
        gl.glNormal3f(*n)
        gl.glVertex3f(*p)
    gl.glEnd()


class NurbsTessellator:
    """A GLU NURBS object in tessellator mode whose primitives :meth:`flush` draws.

    Sampling is in parameter space (``GLU_DOMAIN_DISTANCE``: ``u_step``, ``v_step``
    points per unit of u and v), so the tessellation does not depend on the
    matrices current while a display list is compiled.  ``calls`` counts GLU's
    callbacks by kind ("begin", "texcoord", "normal", "vertex", "end"): they
    happen inside ``gluEndSurface`` only.
    """

    def __init__(self, u_step: float, v_step: float):
        self.nurb = glu.gluNewNurbsRenderer()
        self.calls: Counter[str] = Counter()
        self._errors: list[int] = []
        self._joined: dict[int, list] = {gl.GL_QUADS: [], gl.GL_TRIANGLES: []}
        self._others: list[tuple[int, list]] = []
        self._primitive, self._vertices = None, []
        self._st, self._n = (0.0, 0.0), (0.0, 0.0, 1.0)
        self._matrix = None
        glu.gluNurbsProperty(self.nurb, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
        glu.gluNurbsProperty(self.nurb, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
        glu.gluNurbsProperty(self.nurb, glu.GLU_U_STEP, u_step)
        glu.gluNurbsProperty(self.nurb, glu.GLU_V_STEP, v_step)
        for which, callback in ((glu.GLU_NURBS_BEGIN, self._begin),
                                (glu.GLU_NURBS_TEXTURE_COORD, self._texcoord),
                                (glu.GLU_NURBS_NORMAL, self._normal),
                                (glu.GLU_NURBS_VERTEX, self._vertex),
                                (glu.GLU_NURBS_END, self._end),
                                (glu.GLU_NURBS_ERROR, self._errors.append)):
            glu.gluNurbsCallback(self.nurb, which, callback)

    def _begin(self, primitive: int) -> None:
        self.calls["begin"] += 1
        self._primitive, self._vertices = primitive, []

    def _texcoord(self, st) -> None:
        # PyOpenGL passes a bare float pointer here (GLU does not say how many)
        self.calls["texcoord"] += 1
        self._st = (st[0], st[1])

    def _normal(self, n) -> None:
        self.calls["normal"] += 1
        self._n = (n[0], n[1], n[2])

    def _vertex(self, p) -> None:
        self.calls["vertex"] += 1
        self._vertices.append((self._st, self._n, (p[0], p[1], p[2])))

    def place(self, m: np.ndarray) -> None:
        """The 4×4 matrix (object → the list's frame) for the vertices GLU delivers next."""
        self._matrix = m

    def _end(self) -> None:
        self.calls["end"] += 1
        kind = self._primitive
        st, n, p = (np.array(c, dtype=float) for c in zip(*self._vertices))
        if self._matrix is not None:
            n, p = apply_normals(self._matrix, n), apply(self._matrix, p)
        v = list(zip(st, n, p))
        if kind == gl.GL_QUAD_STRIP:      # quad k: 2k, 2k+1, 2k+3, 2k+2
            self._joined[gl.GL_QUADS] += [v[i] for k in range(0, len(v) - 3, 2)
                                           for i in (k, k + 1, k + 3, k + 2)]
        elif kind == gl.GL_TRIANGLE_STRIP:  # every other triangle turned to keep the winding
            self._joined[gl.GL_TRIANGLES] += [v[i] for k in range(len(v) - 2)
                                               for i in ((k, k + 1, k + 2) if k % 2 == 0
                                                         else (k + 1, k, k + 2))]
        elif kind == gl.GL_TRIANGLE_FAN:
            self._joined[gl.GL_TRIANGLES] += [v[i] for k in range(1, len(v) - 1)
                                               for i in (0, k, k + 1)]
        else:
            self._others.append((kind, v))

    def flush(self) -> None:
        """Draw what GLU delivered since the last flush: the quads as one primitive, the
        triangles as one, anything else as it came."""
        for kind, vertices in [*self._joined.items(), *self._others]:
            if vertices:
                draw_vertices(kind, *(np.array(c) for c in zip(*vertices)))
        self._joined = {gl.GL_QUADS: [], gl.GL_TRIANGLES: []}
        self._others = []

    def check(self) -> None:
        """Raise if GLU reported an error for the surfaces so far (callbacks cannot raise)."""
        if self._errors:
            codes = ", ".join(glu.gluErrorString(code).decode() for code in self._errors)
            self._errors.clear()
            raise RuntimeError(f"GLU NURBS: {codes}")

    def delete(self) -> None:
        glu.gluDeleteNurbsRenderer(self.nurb)
