"""GLU's NURBS tessellator turned into plain vertices, for display lists (§8.5.3).

In its default mode (``GLU_NURBS_RENDERER``) GLU draws a NURBS surface with GL
evaluators: ``glMap2f`` and ``glEvalMesh2`` for every Bézier patch.  Compiled into
a display list those stay evaluator commands, which Mesa evaluates again at every
``glCallList``.  In ``GLU_NURBS_TESSELLATOR`` mode GLU evaluates the surface
itself and hands each primitive to callbacks; the callbacks of
:class:`NurbsTessellator` issue ``glBegin``/``glTexCoord2f``/``glNormal3fv``/
``glVertex3fv``/``glEnd``, so a display list compiled around ``gluBeginSurface`` …
``gluEndSurface`` records the evaluated vertices once.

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

import OpenGL.GL as gl
import OpenGL.GLU as glu


class NurbsTessellator:
    """A GLU NURBS object in tessellator mode whose callbacks draw in immediate mode.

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
        gl.glBegin(primitive)

    def _texcoord(self, st) -> None:
        # PyOpenGL passes a bare float pointer here (GLU does not say how many)
        self.calls["texcoord"] += 1
        gl.glTexCoord2f(st[0], st[1])

    def _normal(self, n) -> None:
        self.calls["normal"] += 1
        gl.glNormal3fv(n)

    def _vertex(self, p) -> None:
        self.calls["vertex"] += 1
        gl.glVertex3fv(p)

    def _end(self) -> None:
        self.calls["end"] += 1
        gl.glEnd()

    def check(self) -> None:
        """Raise if GLU reported an error for the surfaces so far (callbacks cannot raise)."""
        if self._errors:
            codes = ", ".join(glu.gluErrorString(code).decode() for code in self._errors)
            self._errors.clear()
            raise RuntimeError(f"GLU NURBS: {codes}")

    def delete(self) -> None:
        glu.gluDeleteNurbsRenderer(self.nurb)
