"""The sheets' pictures, drawn by real OpenGL (OSMesa): ``python -m viewcalc.sheets.gl_pictures``.

A process of its own, because PyOpenGL fixes its platform at the first import
(the caller may have imported another one).  One process draws every student:
it reads a JSON list of jobs (:func:`viewcalc.sheets.geometry.job`) on stdin,
first runs the referee's probes (:func:`viewcalc.referee.probes_of`) and prints
their readings as one JSON line (the sheets' verification stamp), then writes
``camera.png``, ``overview.png`` and ``volume.png`` into each job's directory and
prints the job's ``nr`` on stdout as soon as that student is done, so that
LaTeX can start on that sheet.  One process for both saves a Python and
PyOpenGL start-up.  Exit status 3: no OpenGL context (message on stderr).

Only numbers come in; the labels are LaTeX's business (:mod:`.geometry`).
"""
from __future__ import annotations

import gc
import json
import os
import sys

NO_CONTEXT = 3
AXIS_COLOURS = ((0.8, 0.1, 0.1), (0.05, 0.55, 0.1), (0.1, 0.2, 0.85))


class Painter:
    """One OSMesa context for every picture of the run (and for the referee's probes).

    Made before the work is known: :meth:`fit` then sizes its buffer to the largest
    picture; each picture is drawn into the bottom-left ``width × height`` of it
    (``glViewport``) and read from there, so that the buffer is never reallocated.
    """

    def __init__(self):
        from ..glcontext import OffscreenContext

        self.ctx = OffscreenContext(1, 1)
        from OpenGL import GL, GLU

        from ..wheel.scene import Kermis  # imports OpenGL: only once the context exists
        from ..wheel.state import SceneState

        self.GL, self.GLU = GL, GLU
        self.size = (1, 1)
        # lights a, b, c (white ambient, green-blue diffuse, red specular): a well-lit wheel;
        # glass discs (key f), so that spokes and cabins show from every side; the tubs and
        # roofs half as finely evaluated as in the window (a cabin is some 20 pixels wide)
        self.kermis = Kermis(detail=0.5)
        self.scene_state = SceneState(lights=(True, True, True, False), glass=True)
        GL.glClearColor(1.0, 1.0, 1.0, 1.0)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
        GL.glEnable(GL.GL_LINE_SMOOTH)
        GL.glEnable(GL.GL_POINT_SMOOTH)
        # the wheel's list, and one draw of it (llvmpipe compiles its shaders at the first
        # draw), while the caller is still importing sympy: 0.04 s off the first picture
        self._scene()
        GL.glFinish()

    def fit(self, width: int, height: int) -> None:
        """A buffer for pictures up to ``width × height``."""
        import numpy as np

        self.ctx.resize(width, height)
        self._rgb = np.empty(width * height * 3, dtype=np.uint8)  # glReadPixels' rows

    # ------------------------------------------------------------ frame
    def _begin(self, width: int, height: int) -> None:
        GL = self.GL
        self.size = (width, height)
        GL.glViewport(0, 0, width, height)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)

    def _camera_matrices(self, frustum, eye, target) -> None:
        GL, GLU = self.GL, self.GLU
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        frustum()
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GLU.gluLookAt(*eye, *target, 0.0, 1.0, 0.0)

    def _save(self, path: str) -> None:
        from .png import png_bytes

        GL = self.GL
        width, height = self.size
        # RGB rows read by GL: 4× cheaper than dropping alpha from the RGBA buffer in numpy
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        rgb = self._rgb[:width * height * 3].reshape(height, width, 3)
        GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, rgb)
        # no temporary file: LaTeX reads it only after this student's nr is printed
        with open(path, "wb") as f:
            f.write(png_bytes(rgb[::-1]))  # row 0 is the bottom row (window y): flip for PNG

    # ------------------------------------------------------------ pieces
    def _axes(self, length: float) -> None:
        GL = self.GL
        GL.glLineWidth(2.0)
        GL.glBegin(GL.GL_LINES)
        for i, colour in enumerate(AXIS_COLOURS):
            end = [0.0, 0.0, 0.0]
            end[i] = length
            GL.glColor3f(*colour)
            GL.glVertex3f(0.0, 0.0, 0.0)
            GL.glVertex3f(*end)
        GL.glEnd()

    def _scene(self) -> None:
        """The Ferris wheel of Deel 2 (issue 6), in WC; it leaves every GL state as it was.

        The wheel stands in the xy-plane: turned 45° about the y-axis (its axle towards
        (1, 0, 1)), no camera of the exercise (always in a coordinate plane) sees it edge-on.
        A wheel that looks elliptic is the student's own distortion: a clipping window
        whose aspect differs from the viewport's b/h.
        """
        GL = self.GL
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glPushMatrix()
        GL.glRotatef(45.0, 0.0, 1.0, 0.0)
        GL.glCallList(self.kermis.static_list(self.scene_state))  # the wheel stands still
        GL.glPopMatrix()

    def _points(self, points: dict, colours: dict, size: float) -> None:
        """The points on top of everything (no depth test): a dark rim, then the colour."""
        GL = self.GL
        GL.glDisable(GL.GL_DEPTH_TEST)
        for extra, rim in ((3.0, True), (0.0, False)):
            GL.glPointSize(size + extra)
            GL.glBegin(GL.GL_POINTS)
            for name, p in points.items():
                GL.glColor3f(*((0.1, 0.1, 0.1) if rim else colours[name]))
                GL.glVertex3f(*p)
            GL.glEnd()
        GL.glEnable(GL.GL_DEPTH_TEST)

    # ------------------------------------------------------------ pictures
    def camera(self, pic: dict, colours: dict, path: str) -> None:
        """ "Wat de camera ziet": the student's gluLookAt and glFrustum at b × h."""
        GL = self.GL
        self._begin(pic["width"], pic["height"])
        self._camera_matrices(lambda: GL.glFrustum(*pic["window"], pic["near"], pic["far"]),
                              pic["eye"], (0.0, 0.0, 0.0))
        self._axes(pic["axis_length"])
        self._scene()
        self._points(pic["points"], colours, 8.0)
        self._save(path)

    def overview(self, ov: dict, colours: dict, path: str) -> None:
        """ "Overzicht": axes, scene, the student's camera, its frustum near → far, P1, P2."""
        GL, GLU = self.GL, self.GLU
        self._begin(ov["width"], ov["height"])
        self._camera_matrices(
            lambda: GLU.gluPerspective(ov["fovy"], ov["width"] / ov["height"], ov["near"],
                                       ov["far"]),
            ov["eye"], ov["target"])
        self._axes(ov["axis_length"])
        if not ov["whole"]:  # in the whole view volume the wheel is a speck: leave it out
            self._scene()
        corners, cam = ov["frustum"], ov["camera"]
        near, far = corners[:4], corners[4:]
        GL.glDepthMask(GL.GL_FALSE)  # translucent faces must not hide what lies behind
        GL.glColor4f(0.95, 0.6, 0.1, 0.28)
        GL.glBegin(GL.GL_QUADS)
        for c in near:
            GL.glVertex3f(*c)
        GL.glEnd()
        GL.glColor4f(0.95, 0.6, 0.1, 0.07)
        GL.glBegin(GL.GL_QUADS)
        for i in range(4):  # the four side faces
            for c in (near[i], near[(i + 1) % 4], far[(i + 1) % 4], far[i]):
                GL.glVertex3f(*c)
        GL.glEnd()
        GL.glDepthMask(GL.GL_TRUE)
        GL.glLineWidth(1.5)
        GL.glColor3f(0.85, 0.45, 0.0)
        for rect in (near, far):
            GL.glBegin(GL.GL_LINE_LOOP)
            for c in rect:
                GL.glVertex3f(*c)
            GL.glEnd()
        GL.glBegin(GL.GL_LINES)
        for a, b in zip(near, far):
            GL.glVertex3f(*a)
            GL.glVertex3f(*b)
        GL.glEnd()
        GL.glLineWidth(1.0)
        GL.glEnable(GL.GL_LINE_STIPPLE)
        GL.glLineStipple(2, 0x5555)
        GL.glColor3f(0.4, 0.4, 0.4)
        GL.glBegin(GL.GL_LINES)
        for c in near:  # the apex of the view pyramid: the camera
            GL.glVertex3f(*cam)
            GL.glVertex3f(*c)
        GL.glEnd()
        GL.glDisable(GL.GL_LINE_STIPPLE)
        GL.glLineWidth(2.0)  # the viewing direction: camera → origin
        GL.glColor3f(0.1, 0.1, 0.1)
        GL.glBegin(GL.GL_LINES)
        GL.glVertex3f(*cam)
        GL.glVertex3f(0.0, 0.0, 0.0)
        GL.glEnd()
        GL.glLineWidth(1.0)
        GL.glBegin(GL.GL_LINES)  # projection rays: camera → point
        for name, p in ov["points"].items():
            GL.glColor3f(*colours[name])
            GL.glVertex3f(*cam)
            GL.glVertex3f(*p)
        GL.glEnd()
        self._points({"C": cam, **ov["points"]}, {"C": (0.1, 0.1, 0.1), **colours}, 8.0)
        self._save(path)


def main() -> int:
    from ..glcontext import ContextError
    from ..referee.glrun import run_probes
    from ..referee.probe import Probe

    try:  # OpenGL, the context and the wheel's display lists while the caller reads its table
        painter = Painter()
    except ContextError as exc:
        print(exc, file=sys.stderr)
        return NO_CONTEXT
    request = json.load(sys.stdin)
    colours = {k: tuple(v) for k, v in request["colours"].items()}
    jobs = request["jobs"]
    readings = run_probes([Probe.from_dict(d) for d in request["probes"]], painter.ctx)
    print(json.dumps(readings.to_dict()), flush=True)
    pictures = [pic for job in jobs for pic in (job["camera"], *job["overviews"].values())]
    painter.fit(max(p["width"] for p in pictures), max(p["height"] for p in pictures))
    for job in jobs:
        painter.camera(job["camera"], colours, os.path.join(job["dir"], "camera.png"))
        for name, ov in job["overviews"].items():
            painter.overview(ov, colours, os.path.join(job["dir"], f"{name}.png"))
        print(job["nr"], flush=True)
    return 0


if __name__ == "__main__":
    gc.disable()  # a process of a second: the collector's passes cost 0.04 s for 500 objects
    code = main()
    sys.stdout.flush()
    os._exit(code)  # without tearing down numpy and PyOpenGL: the CPU is LaTeX's by now
