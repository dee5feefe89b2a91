"""The kermis: every element of the Ferris wheel drawn with fixed-function OpenGL.

:class:`Kermis` compiles the surfaces once into display lists (in the GL
context that is current when it is made; each style, filled or wire, the
first time it is drawn) and :meth:`Kermis.draw_kermis` draws the whole scene
into the current context for a :class:`~.state.SceneState`.
GLU tessellates the roof while its list is compiled (:mod:`.nurbs`), so the list
holds plain vertices; so does the tub's, evaluated once by :mod:`.bezier` exactly as
``glEvalMesh2`` would; with key k (the control points) the tub is drawn by the
evaluator itself (``glMap2f``, ``glEvalMesh2``), which Mesa evaluates at every frame.
The state calls (enables, lights, materials) are display lists too, one for each value
they are drawn with, so a frame makes few of PyOpenGL's calls, each some µs.

Contract of ``draw_kermis`` (used by the answer sheets, issue 4):

- it draws with the projection, viewport and modelview the caller has
  loaded (e.g. ``glFrustum`` + ``gluLookAt`` of a student's camera): the
  modelview must hold the view transformation (WC → VC) only;
- it never clears, never touches the projection matrix or the viewport;
- it needs a depth buffer; it enables the depth test itself;
- it leaves every GL state as it found it (``glPushAttrib(GL_ALL_ATTRIB_BITS)``
  and a pushed modelview, popped at the end), the matrix mode included.

World size: the wheel is centred on the origin with radius ``state.radius``
world units (default 1.5), the ground at y = -1.55·radius; the supports
stand within x ∈ [-0.85, 0.85]·radius, z ∈ [-0.6, 0.6]·radius.
"""
from __future__ import annotations

import ctypes
import math

import numpy as np
import OpenGL.GL as gl
import OpenGL.GLU as glu
from OpenGL import platform
from OpenGL.raw.GL.VERSION.GL_1_0 import glMap2f as _glMap2f
from OpenGL.raw.GLU import gluNurbsSurface as _gluNurbsSurface

from . import geometry as geo
from . import materials as mat
from . import textures
from .lights import GLOBAL_AMBIENT, lights
from .bezier import surface_grid
from .nurbs import NurbsTessellator, draw_vertices
from .state import SceneState, swing_angle_deg
from .transforms import MIRROR_X, apply, apply_normals, roof_quarter_local, tub_half_local

TUB_GRID = (4, 8)           # glMapGrid2f: 4 steps across (u, 4 points), 8 along (v, 6 points)
NURBS_STEPS = 4.0           # GLU_U_STEP/GLU_V_STEP per unit of parameter: 4×4 quads a quarter
SLICES = 16
CONTROL_POINT_COLOURS = {"kuipje": (1.0, 0.0, 1.0), "dak": (0.0, 1.0, 1.0)}  # magenta, cyan
FOG_FRONT_FACTOR = 0.75     # exponential fog: f = 0.75 at the front wheel's centre
STILL, MOVING = "still", "moving"  # the parts of draw_kermis


def _unchecked(name: str, *argtypes):
    """GL's own entry point ``name`` from the platform's library, without PyOpenGL's wrapper
    and its glGetError after every call (1.4 instead of 3.2 µs a call here): for the
    cabins' placement, some 500 calls a frame.  An error would still show at the next
    wrapped call."""
    function = platform.PLATFORM.GL[name]  # [name]: a function object of its own
    function.argtypes, function.restype = argtypes, None
    return function


_glPushMatrix, _glPopMatrix = _unchecked("glPushMatrix"), _unchecked("glPopMatrix")
_glTranslatef = _unchecked("glTranslatef", *(ctypes.c_float,) * 3)
_glRotatef = _unchecked("glRotatef", *(ctypes.c_float,) * 4)
_glCallList = _unchecked("glCallList", ctypes.c_uint)


class Kermis:
    """Display lists, textures, quadric and NURBS objects for the wheel, in the current context.

    ``detail`` scales how finely the curved surfaces are evaluated: 1 (the window) puts
    the tub on :data:`TUB_GRID` and samples the roof :data:`NURBS_STEPS` times per unit;
    the answer sheets' pictures, where a cabin is some 20 pixels wide, use half of both.
    ``ground_half_mc``: how far the ground reaches from the wheel; the window's reaches
    past its far plane (camera.GROUND_HALF_MC), the sheets' stays around the wheel.
    """

    def __init__(self, detail: float = 1.0, ground_half_mc: float = geo.GROUND_HALF_MC):
        self.ground_half_mc = ground_half_mc
        self._quadric = glu.gluNewQuadric()
        glu.gluQuadricNormals(self._quadric, glu.GLU_SMOOTH)
        glu.gluQuadricTexture(self._quadric, gl.GL_TRUE)
        self.tub_grid = tuple(max(1, round(n * detail)) for n in TUB_GRID)
        self.roof_tessellator = NurbsTessellator(NURBS_STEPS * detail, NURBS_STEPS * detail)
        self._textures: dict[str, int] = {}
        self._lists: dict[tuple, int] = {}
        self._compile(("ground",), self.build_ground)
        self._compile(("cps", "kuipje"), self.build_control_points, "kuipje")
        self._compile(("cps", "dak"), self.build_control_points, "dak")

    # ------------------------------------------------------------ building
    def _prepare(self, state: SceneState) -> None:
        """What ``state`` draws with, made once, the first time it is needed: the surfaces'
        lists in its style (filled or wire, key l), the frame for its cabins, the lists of
        its state calls (enables, lights, materials: :meth:`_state_list`) and, with
        textures on (key t), the textures.  An answer sheet needs neither the wire lists
        nor the textures: 0.05 s less start-up.  Never called inside glNewList (that
        would be an error): :meth:`static_list` calls it before compiling."""
        wire = state.wire
        if ("axle", wire) not in self._lists:
            for name, build in (("axle", self.build_axle), ("connector", self.build_connector),
                                ("spoke", self.build_spoke), ("disc", self.build_disc),
                                ("supports", self.build_supports), ("rod", self.build_rod),
                                ("tub", self.build_tub), ("bspline", self.build_roof),
                                ("kegel", self.build_cone_roof)):
                self._compile((name, wire), build, wire)
        if state.control_points and ("tub_eval", wire) not in self._lists:
            self._compile(("tub_eval", wire), self.build_tub, wire, True)
        if state.textures and not self._textures:
            self._textures = dict(zip(("kuipje", "dak", "grond"), gl.glGenTextures(3)))
            for name, texels in (("kuipje", textures.tub_stripes()),
                                 ("dak", textures.roof_tiles()),
                                 ("grond", textures.cobblestones())):
                self._load_texture(self._textures[name], texels)
        self._frame_list(state.cabins, wire)
        self._enable_list(state)  # and the state lists: none is compiled inside another
        self._lights_list(state)
        bars = mat.MATERIALS["stangen"][state.bar_material]
        for material in (mat.GROUND, bars, mat.glass(bars),
                         mat.MATERIALS["kuipje"][state.tub_material],
                         mat.MATERIALS["dak"][state.roof_material]):
            self._material_list(material, state.shininess)

    def _compile(self, key: tuple, build, *args) -> int:
        index = gl.glGenLists(1)
        gl.glNewList(index, gl.GL_COMPILE)
        build(*args)
        gl.glEndList()
        self._lists[key] = index
        return index

    @staticmethod
    def _load_texture(name: int, texels: np.ndarray) -> None:
        """§7.3.2: bind, mipmaps with gluBuild2DMipmaps, repeat, linear filtering."""
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        height, width = texels.shape[:2]
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, width, height, gl.GL_RGBA,
                              gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(texels))
        for param in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, param, gl.GL_REPEAT)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 0)

    def _style(self, wire: bool) -> None:
        glu.gluQuadricDrawStyle(self._quadric, glu.GLU_LINE if wire else glu.GLU_FILL)

    def build_axle(self, wire: bool) -> None:
        """The central axle: a cylinder along z with a disc on each end (§2.4.3)."""
        self._style(wire)
        length = 2 * geo.AXLE_HALF_LENGTH_MC
        gl.glPushMatrix()
        gl.glTranslatef(0, 0, -geo.AXLE_HALF_LENGTH_MC)
        glu.gluCylinder(self._quadric, geo.AXLE_RADIUS_MC, geo.AXLE_RADIUS_MC, length, SLICES, 1)
        glu.gluQuadricOrientation(self._quadric, glu.GLU_INSIDE)
        glu.gluDisk(self._quadric, 0, geo.AXLE_RADIUS_MC, SLICES, 1)
        glu.gluQuadricOrientation(self._quadric, glu.GLU_OUTSIDE)
        gl.glTranslatef(0, 0, length)
        glu.gluDisk(self._quadric, 0, geo.AXLE_RADIUS_MC, SLICES, 1)
        gl.glPopMatrix()

    def build_connector(self, wire: bool) -> None:
        """A connecting cylinder between the two discs, centred on z = 0."""
        self._style(wire)
        gl.glPushMatrix()
        gl.glTranslatef(0, 0, -geo.DISC_Z_MC)
        glu.gluCylinder(self._quadric, geo.CONNECTOR_RADIUS_MC, geo.CONNECTOR_RADIUS_MC,
                        2 * geo.DISC_Z_MC, 8, 1)
        gl.glPopMatrix()

    def build_spoke(self, wire: bool) -> None:
        """A spoke along +x from the axle to the connecting cylinders (R_y(90°) turns z into x)."""
        self._style(wire)
        gl.glPushMatrix()
        gl.glRotatef(90, 0, 1, 0)
        gl.glTranslatef(0, 0, geo.AXLE_RADIUS_MC)
        glu.gluCylinder(self._quadric, geo.SPOKE_RADIUS_MC, geo.SPOKE_RADIUS_MC,
                        geo.PIVOT_RADIUS_MC - geo.AXLE_RADIUS_MC, 6, 1)
        gl.glPopMatrix()

    def build_disc(self, wire: bool) -> None:
        """One disc of the wheel in the plane z = 0, facing +z: a ring, gluDisk from the inner
        radius to 1, so the spokes, connecting cylinders and cabins behind it show."""
        self._style(wire)
        glu.gluDisk(self._quadric, geo.DISC_INNER_RADIUS_MC, 1.0, 48, 2)

    def build_supports(self, wire: bool) -> None:
        """Four slanted square beams (4-sided gluCylinder), cut by a clipping plane (§2.5).

        Each beam runs from an axle end past the ground; ``glClipPlane`` with
        (0, 1, 0, -y_ground) keeps only y ≥ y_ground, so every beam ends in a
        flat, rectangular foot on the ground.
        """
        self._style(wire)
        glu.gluQuadricNormals(self._quadric, glu.GLU_FLAT)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, np.array(geo.ground_clip_plane(), dtype=np.float64))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        for top, foot in geo.support_beams_mc():
            d = np.subtract(foot, top)
            length = float(np.linalg.norm(d))
            d /= length
            gl.glPushMatrix()
            gl.glTranslatef(*top)
            # turn the cylinder's +z onto d: about z × d by acos(d_z) = 90°
            gl.glRotatef(math.degrees(math.acos(d[2])), -d[1], d[0], 0)
            gl.glRotatef(45, 0, 0, 1)  # faces, not edges, towards the viewer
            glu.gluCylinder(self._quadric, geo.SUPPORT_HALF_WIDTH_MC * math.sqrt(2),
                            geo.SUPPORT_HALF_WIDTH_MC * math.sqrt(2), length + 0.2, 4, 1)
            gl.glPopMatrix()
        gl.glDisable(gl.GL_CLIP_PLANE0)
        glu.gluQuadricNormals(self._quadric, glu.GLU_SMOOTH)

    def build_rod(self, wire: bool) -> None:
        """The hanging rod: from the pivot straight down to the tub's floor (R_x(90°): z → -y)."""
        self._style(wire)
        gl.glPushMatrix()
        gl.glRotatef(90, 1, 0, 0)
        glu.gluCylinder(self._quadric, geo.ROD_RADIUS_MC, geo.ROD_RADIUS_MC, geo.ROD_LENGTH_MC,
                        6, 1)
        gl.glPopMatrix()

    def build_tub(self, wire: bool, evaluator: bool = False) -> None:
        """The tub (kuipje): one Bézier surface (§8.5.2) and its mirror image.

        ``glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 6, points)``: u runs
        across (4 points, stride 3 floats), v along (6 points, stride 12);
        texture coordinates come from a second, bilinear map.  Placed by
        T(0, rim, 0)·R_y(90°)·S(w, d, l) (transforms.tub_half_local); the mirror
        S(-1, 1, 1) reverses the winding, hence glFrontFace(GL_CW) for that half.

        With ``evaluator`` the list holds ``glEvalMesh2`` itself, which Mesa evaluates at
        every frame (drawn with key k, beside the control points); without, the same
        vertices as plain quad strips, evaluated once (:func:`.bezier.surface_grid`).
        """
        if not evaluator:
            self._plain_tub(wire)
            return
        nu, nv = self.tub_grid
        points = np.ascontiguousarray(geo.tub_control_points(), dtype=np.float32)
        texcoords = np.array([[[0, 0], [1, 0]], [[0, 1], [1, 1]]], dtype=np.float32)
        _glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 6, points)
        _glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, texcoords)
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
        gl.glMapGrid2f(nu, 0.0, 1.0, nv, 0.0, 1.0)
        for mirror in (False, True):
            gl.glPushMatrix()
            if mirror:
                gl.glScalef(-1, 1, 1)
                gl.glFrontFace(gl.GL_CW)
            gl.glTranslatef(0, geo.TUB_RIM_Y_MC, 0)
            gl.glRotatef(90, 0, 1, 0)
            gl.glScalef(geo.TUB_HALF_WIDTH_MC, geo.TUB_DEPTH_MC, geo.TUB_HALF_LENGTH_MC)
            gl.glEvalMesh2(gl.GL_LINE if wire else gl.GL_FILL, 0, nu, 0, nv)
            gl.glFrontFace(gl.GL_CCW)
            gl.glPopMatrix()
        gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_2)
        gl.glDisable(gl.GL_MAP2_VERTEX_3)

    def _plain_tub(self, wire: bool) -> None:
        """Both halves of the tub as one primitive (llvmpipe pays per primitive), placed by
        the matrices of transforms.py instead of GL's: glEvalMesh2's quads [j, i], [j+1, i],
        [j+1, i+1], [j, i+1] (GL_FILL) or every edge along the rows and the columns (GL_LINE);
        the mirror's quads in reverse order, so that their front faces stay counter-clockwise
        (what glFrontFace(GL_CW) does for the evaluator)."""
        position, normal, st = surface_grid(geo.tub_control_points(), *self.tub_grid)
        rows, cols = position.shape[:2]
        if wire:
            j, i = np.mgrid[:rows, :cols - 1]
            along_rows = np.stack([(j, i), (j, i + 1)], -1).reshape(2, -1, 2)
            j, i = np.mgrid[:rows - 1, :cols]
            along_cols = np.stack([(j, i), (j + 1, i)], -1).reshape(2, -1, 2)
            corners = np.concatenate([along_rows, along_cols], axis=1).transpose(1, 2, 0)
        else:
            j, i = np.mgrid[:rows - 1, :cols - 1]
            corners = np.stack([(j, i), (j + 1, i), (j + 1, i + 1), (j, i + 1)],
                               -1).reshape(2, -1, 4).transpose(1, 2, 0)
        halves = []
        for half in (np.eye(4), MIRROR_X):
            m = half @ tub_half_local()
            kept = corners if np.linalg.det(m[:3, :3]) > 0 else corners[:, ::-1]
            j, i = kept.reshape(-1, 2).T
            halves.append((st[j, i], apply_normals(m, normal[j, i]), apply(m, position[j, i])))
        draw_vertices(gl.GL_LINES if wire else gl.GL_QUADS,
                      *(np.concatenate(part) for part in zip(*halves)))

    def build_roof(self, wire: bool) -> None:
        """The roof (dak): a quarter B-spline of order 4 on C×C points (§8.5.3), four times.

        gluNurbsSurface(nurb, C+4, knots, C+4, knots, 3C, 3, points, 4, 4,
        GL_MAP2_VERTEX_3), preceded by a bilinear GL_MAP2_TEXTURE_COORD_2 surface;
        each quarter is the previous one turned 90° about y (transforms.roof_quarter_local,
        applied to GLU's vertices).  GLU tessellates here, once (:mod:`.nurbs`): the
        display list holds plain vertices with their normals and texture coordinates,
        the whole roof one GL_QUADS.  The outline (key l) is
        glPolygonMode(GL_LINE), which GLU_OUTLINE_POLYGON would set in GLU's
        rendering mode.
        """
        c = geo.ROOF_C
        points = np.ascontiguousarray(geo.roof_control_points(c), dtype=np.float32)
        knots = np.asarray(geo.clamped_knots(c), dtype=np.float32)
        tex_points = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], dtype=np.float32)
        tex_knots = np.array([0, 0, 1, 1], dtype=np.float32)
        nurb = self.roof_tessellator.nurb
        gl.glPushAttrib(gl.GL_POLYGON_BIT)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE if wire else gl.GL_FILL)
        for quarter in range(4):
            self.roof_tessellator.place(roof_quarter_local(quarter))
            glu.gluBeginSurface(nurb)
            _gluNurbsSurface(nurb, 4, tex_knots, 4, tex_knots, 2 * 2, 2, tex_points,
                             2, 2, gl.GL_MAP2_TEXTURE_COORD_2)
            _gluNurbsSurface(nurb, c + 4, knots, c + 4, knots, 3 * c, 3, points,
                             4, 4, gl.GL_MAP2_VERTEX_3)
            glu.gluEndSurface(nurb)
        self.roof_tessellator.flush()  # the four quarters as one primitive
        gl.glPopAttrib()
        self.roof_tessellator.check()

    def build_cone_roof(self, wire: bool) -> None:
        """The simple version of the roof: a cone (gluCylinder with top radius 0) and its base."""
        self._style(wire)
        gl.glPushMatrix()
        gl.glTranslatef(0, geo.ROOF_BASE_Y_MC, 0)
        gl.glRotatef(-90, 1, 0, 0)
        radius = geo.ROOF_HALF_MC * math.sqrt(2)
        glu.gluCylinder(self._quadric, radius, 0.0, geo.ROOF_HEIGHT_MC, SLICES, 2)
        glu.gluQuadricOrientation(self._quadric, glu.GLU_INSIDE)
        glu.gluDisk(self._quadric, 0.0, radius, SLICES, 1)
        glu.gluQuadricOrientation(self._quadric, glu.GLU_OUTSIDE)
        gl.glPopMatrix()

    def build_ground(self) -> None:
        """The ground: a grid of quads (so the spot's circle shows on it), texture repeated;
        ``ground_half_mc`` in every direction from the wheel (geometry.ground_lines_mc)."""
        xs = zs = geo.ground_lines_mc(self.ground_half_mc)
        tiles_per_mc = 2.0
        gl.glNormal3f(0, 1, 0)
        for i in range(len(xs) - 1):
            gl.glBegin(gl.GL_QUAD_STRIP)
            for z in zs[::-1]:
                for x in (xs[i], xs[i + 1]):
                    gl.glTexCoord2f(x * tiles_per_mc, z * tiles_per_mc)
                    gl.glVertex3f(x, geo.GROUND_Y_MC, z)
            gl.glEnd()

    def build_control_points(self, part: str) -> None:
        """The control points of the tub (both halves) or the roof (4 quarters) in the cabin
        frame."""
        if part == "kuipje":
            pts = [apply(h @ tub_half_local(), geo.tub_control_points())
                   for h in (np.eye(4), MIRROR_X)]
        else:
            pts = [apply(roof_quarter_local(q), geo.roof_control_points()) for q in range(4)]
        gl.glBegin(gl.GL_POINTS)
        for p in np.concatenate(pts):
            gl.glVertex3f(*p)
        gl.glEnd()

    def _frame_list(self, cabins: int, wire: bool) -> int:
        """The turning frame for ``cabins`` cabins: axle, connecting cylinders, spokes (cached)."""
        key = ("frame", cabins, wire)
        if key not in self._lists:
            self._compile(key, self._build_frame, cabins, wire)
        return self._lists[key]

    def static_list(self, state: SceneState) -> int:
        """The whole scene for ``state`` as one display list (cached), for a wheel that
        stands still: the answer sheets draw it for many cameras.

        Right for any camera only without fog and with the discs opaque or, as glass, all
        alike: fog and the glass discs' order are fitted to the camera at compile time.
        """
        if state.fog:
            raise ValueError("fog is fitted to the camera: no static display list")
        key = ("static", state)
        if key not in self._lists:
            self._prepare(state)  # no glNewList inside glNewList
            self._compile(key, self.draw_kermis, state)
        return self._lists[key]

    def _build_frame(self, cabins: int, wire: bool) -> None:
        gl.glCallList(self._lists[("axle", wire)])
        for angle in geo.cabin_angles_deg(cabins, 0.0):
            gl.glPushMatrix()
            gl.glRotatef(angle, 0, 0, 1)
            gl.glPushMatrix()
            gl.glTranslatef(geo.PIVOT_RADIUS_MC, 0, 0)
            gl.glCallList(self._lists[("connector", wire)])
            gl.glPopMatrix()
            for z in (geo.SPOKE_Z_MC, -geo.SPOKE_Z_MC):
                gl.glPushMatrix()
                gl.glTranslatef(0, 0, z)
                gl.glCallList(self._lists[("spoke", wire)])
                gl.glPopMatrix()
            gl.glPopMatrix()

    # ------------------------------------------------------------- drawing
    def draw_kermis(self, state: SceneState, parts: tuple[str, ...] = (STILL, MOVING)) -> None:
        """Draw the scene for ``state`` into the current context (see the module's contract).

        ``parts``: STILL is what stays put while the wheel turns and the cabins swing (the
        axes, the ground, the supports, opaque discs), MOVING the rest (the turning frame,
        the cabins, glass discs — blended after everything opaque —, the control points);
        both by default.  The window keeps STILL in a layer of its own (:mod:`.still`).
        """
        self._prepare(state)
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        view_mat = np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).T  # WC → VC, row-major
        gl.glScalef(state.radius, state.radius, state.radius)
        self._enable(state)
        self.set_lights(state)
        still, moving = STILL in parts, MOVING in parts
        if still and state.axes:
            self.draw_axes(state)
        self.set_fog(state, view_mat)
        if still:
            self.draw_ground(state)
        for wheel in range(state.wheels):
            gl.glPushMatrix()
            gl.glTranslatef(*geo.wheel_offset_mc(wheel))
            if still:
                self.draw_supports(state)
                if not state.glass:
                    self.draw_discs(state)
            if moving:
                self.draw_wheel(state)
                self.draw_cabins(state)
            gl.glPopMatrix()
        if moving and state.glass:
            self.draw_glass(state, view_mat)
        if moving and state.control_points:
            self.draw_control_points(state)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPopMatrix()
        gl.glPopAttrib()

    def _state_list(self, key: tuple, build, *args) -> int:
        """The display list of state calls ``build(*args)`` (cached under ``key``): one
        glCallList a frame instead of PyOpenGL's wrapped calls, with their conversion of
        tuples into arrays (measured: the lights 0.56 ms, a material 0.08 ms).  Lists are
        never compiled again: a static list may call them."""
        if key not in self._lists:
            self._compile(key, build, *args)
        return self._lists[key]

    def _enable(self, state: SceneState) -> None:
        """Hidden surfaces, lighting and normals (§6.3, §7.1.1); shading s/S."""
        gl.glCallList(self._enable_list(state))

    def _enable_list(self, state: SceneState) -> int:
        return self._state_list(("enable", state.smooth), self._enable_calls, state)

    @staticmethod
    def _enable_calls(state: SceneState) -> None:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthMask(gl.GL_TRUE)
        gl.glDisable(gl.GL_BLEND)
        gl.glDisable(gl.GL_CULL_FACE)
        gl.glFrontFace(gl.GL_CCW)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glShadeModel(gl.GL_SMOOTH if state.smooth else gl.GL_FLAT)
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, GLOBAL_AMBIENT)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glDisable(gl.GL_TEXTURE_2D)

    def set_lights(self, state: SceneState) -> None:
        """The four lights (§6.2), positioned in the scene (modelview = view · scale): the
        list's glLightfv(GL_POSITION) takes the modelview current when it is called."""
        gl.glCallList(self._lights_list(state))

    def _lights_list(self, state: SceneState) -> int:
        return self._state_list(("lights", lights(state), state.lights), self._light_calls, state)

    @staticmethod
    def _light_calls(state: SceneState) -> None:
        for index, (light, on) in enumerate(zip(lights(state), state.lights)):
            name = gl.GL_LIGHT0 + index
            if not on:
                gl.glDisable(name)
                continue
            gl.glLightfv(name, gl.GL_POSITION, light.position_mc)
            gl.glLightfv(name, gl.GL_AMBIENT, light.ambient)
            gl.glLightfv(name, gl.GL_DIFFUSE, light.diffuse)
            gl.glLightfv(name, gl.GL_SPECULAR, light.specular)
            gl.glLightfv(name, gl.GL_SPOT_DIRECTION, light.spot_direction)
            gl.glLightf(name, gl.GL_SPOT_CUTOFF, light.spot_cutoff_deg)
            gl.glLightf(name, gl.GL_SPOT_EXPONENT, light.spot_exponent)
            gl.glEnable(name)

    def set_fog(self, state: SceneState, view_mat: np.ndarray) -> None:
        """Fog (§7.2) fitted to the camera: eye distances of the front and rear wheel.

        Linear: from (front - r) to (rear + 2.5·r), so the rear wheel is the
        haziest; exponential (M): density with f = 0.75 at the front wheel.
        """
        if not state.fog:
            gl.glDisable(gl.GL_FOG)
            return
        depths = [self._eye_depth(view_mat, state, geo.wheel_offset_mc(w))
                  for w in range(state.wheels)]
        front, rear = min(depths), max(depths)
        gl.glEnable(gl.GL_FOG)
        gl.glFogfv(gl.GL_FOG_COLOR, (*state.background, 1.0))
        if state.fog_exp:
            gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
            gl.glFogf(gl.GL_FOG_DENSITY, math.log(1 / FOG_FRONT_FACTOR) / max(front, 1e-3))
        else:
            gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
            gl.glFogf(gl.GL_FOG_START, max(front - state.radius, 0.0))
            gl.glFogf(gl.GL_FOG_END, rear + 2.5 * state.radius)

    @staticmethod
    def _eye_depth(view_mat: np.ndarray, state: SceneState, point_mc) -> float:
        """Distance in front of the eye (−z_VC) of a point given in mc."""
        p_wc = np.append(np.asarray(point_mc) * state.radius, 1.0)
        return float(-(view_mat @ p_wc)[2])

    def set_material(self, material: mat.Material, shininess: float) -> None:
        """glMaterialfv for both faces (§6.1.4)."""
        gl.glCallList(self._material_list(material, shininess))

    def _material_list(self, material: mat.Material, shininess: float) -> int:
        return self._state_list(("material", material, shininess), self._material_calls,
                                material, shininess)

    @staticmethod
    def _material_calls(material: mat.Material, shininess: float) -> None:
        face = gl.GL_FRONT_AND_BACK
        gl.glMaterialfv(face, gl.GL_AMBIENT, material.ambient)
        gl.glMaterialfv(face, gl.GL_DIFFUSE, material.diffuse)
        gl.glMaterialfv(face, gl.GL_SPECULAR, material.specular)
        gl.glMaterialf(face, gl.GL_SHININESS, shininess)

    def _texture(self, state: SceneState, name: str) -> None:
        if state.textures:
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glBindTexture(gl.GL_TEXTURE_2D, self._textures[name])
        else:
            gl.glDisable(gl.GL_TEXTURE_2D)

    def draw_axes(self, state: SceneState) -> None:
        """The xyz axes (red, green, blue) and a marker at every light that is on."""
        gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_LINE_BIT | gl.GL_CURRENT_BIT)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glLineWidth(2.0)
        gl.glBegin(gl.GL_LINES)
        for axis in range(3):
            end = [0.0, 0.0, 0.0]
            end[axis] = 2.0
            colour = [0.0, 0.0, 0.0]
            colour[axis] = 1.0
            gl.glColor3f(*colour)
            gl.glVertex3f(0, 0, 0)
            gl.glVertex3f(*end)
        gl.glEnd()
        self.draw_light_markers(state)
        gl.glPopAttrib()

    def draw_light_markers(self, state: SceneState) -> None:
        """A small sphere at each point light that is on; the spot also shows its direction."""
        glu.gluQuadricDrawStyle(self._quadric, glu.GLU_FILL)
        for light, on in zip(lights(state), state.lights):
            if not on or light.position_mc[3] == 0.0:
                continue
            gl.glColor3f(*light.marker)
            gl.glPushMatrix()
            gl.glTranslatef(*light.position_mc[:3])
            glu.gluSphere(self._quadric, 0.06, 10, 8)
            if light.spot_cutoff_deg < 180.0:
                gl.glBegin(gl.GL_LINES)
                gl.glVertex3f(0, 0, 0)
                gl.glVertex3f(*(0.5 * np.asarray(light.spot_direction)))
                gl.glEnd()
            gl.glPopMatrix()

    def draw_ground(self, state: SceneState) -> None:
        self.set_material(mat.GROUND, state.shininess)
        self._texture(state, "grond")
        gl.glCallList(self._lists[("ground",)])
        gl.glDisable(gl.GL_TEXTURE_2D)

    def draw_supports(self, state: SceneState) -> None:
        self.set_material(mat.MATERIALS["stangen"][state.bar_material], state.shininess)
        gl.glCallList(self._lists[("supports", state.wire)])

    def draw_wheel(self, state: SceneState) -> None:
        """The turning frame: R_z(wheel angle), then axle, connecting cylinders and spokes."""
        self.set_material(mat.MATERIALS["stangen"][state.bar_material], state.shininess)
        gl.glPushMatrix()
        gl.glRotatef(state.wheel_angle_deg, 0, 0, 1)
        gl.glCallList(self._frame_list(state.cabins, state.wire))
        gl.glPopMatrix()

    def draw_discs(self, state: SceneState, material: mat.Material | None = None,
                   order: tuple[float, ...] = (geo.DISC_Z_MC, -geo.DISC_Z_MC)) -> None:
        """The two discs at z = ±DISC_Z (the rear one turned to face -z), in the given order."""
        self.set_material(material or mat.MATERIALS["stangen"][state.bar_material], state.shininess)
        for z in order:
            gl.glPushMatrix()
            gl.glTranslatef(0, 0, z)
            if z < 0:
                gl.glRotatef(180, 0, 1, 0)
            gl.glCallList(self._lists[("disc", state.wire)])
            gl.glPopMatrix()

    def draw_glass(self, state: SceneState, view_mat: np.ndarray) -> None:
        """The discs as glass (§7.1.4): after the opaque parts, depth buffer read-only, far to
        near."""
        material = mat.glass(mat.MATERIALS["stangen"][state.bar_material])
        discs = [(self._eye_depth(view_mat, state, np.add(geo.wheel_offset_mc(w), (0, 0, z))), w, z)
                 for w in range(state.wheels) for z in (geo.DISC_Z_MC, -geo.DISC_Z_MC)]
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glDepthMask(gl.GL_FALSE)
        for _, wheel, z in sorted(discs, reverse=True):
            gl.glPushMatrix()
            gl.glTranslatef(*geo.wheel_offset_mc(wheel))
            self.draw_discs(state, material, order=(z,))
            gl.glPopMatrix()
        gl.glDepthMask(gl.GL_TRUE)
        gl.glDisable(gl.GL_BLEND)

    def _each_cabin(self, state: SceneState, list_index: int) -> None:
        """Call ``list_index`` in every cabin's frame: R_z(α)·T(r, 0, 0)·R_z(-α)·R_z(swing)
        (transforms.cabin_mat), given to GL as T(r cos α, r sin α, 0)·R_z(swing), the same
        matrix in two calls instead of four."""
        swing = swing_angle_deg(state)
        for alpha in geo.cabin_angles_deg(state.cabins, state.wheel_angle_deg):
            _glPushMatrix()
            _glTranslatef(*geo.pivot_mc(alpha))
            _glRotatef(swing, 0, 0, 1)
            _glCallList(list_index)
            _glPopMatrix()

    def draw_cabins(self, state: SceneState) -> None:
        """Rods, tubs and roofs of all cabins, upright; one pass per material and texture."""
        self.set_material(mat.MATERIALS["stangen"][state.bar_material], state.shininess)
        self._each_cabin(state, self._lists[("rod", state.wire)])
        self.set_material(mat.MATERIALS["kuipje"][state.tub_material], state.shininess)
        self._texture(state, "kuipje")
        tub = "tub_eval" if state.control_points else "tub"  # k: the evaluator, as taught
        self._each_cabin(state, self._lists[(tub, state.wire)])
        self.set_material(mat.MATERIALS["dak"][state.roof_material], state.shininess)
        self._texture(state, "dak")
        self._each_cabin(state, self._lists[(state.roof, state.wire)])
        gl.glDisable(gl.GL_TEXTURE_2D)

    def draw_control_points(self, state: SceneState) -> None:
        """Key k: every control point, unlit, 5 px, in front of everything (depth test off)."""
        gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_POINT_BIT | gl.GL_CURRENT_BIT)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glDisable(gl.GL_FOG)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glPointSize(5.0)
        parts = ("kuipje", "dak") if state.roof == "bspline" else ("kuipje",)
        for part in parts:
            gl.glColor3f(*CONTROL_POINT_COLOURS[part])
            for wheel in range(state.wheels):
                gl.glPushMatrix()
                gl.glTranslatef(*geo.wheel_offset_mc(wheel))
                self._each_cabin(state, self._lists[("cps", part)])
                gl.glPopMatrix()
        gl.glPopAttrib()

    def delete(self) -> None:
        """Free the display lists, textures, quadric and NURBS renderer (context still current)."""
        for index in self._lists.values():
            gl.glDeleteLists(index, 1)
        if self._textures:
            gl.glDeleteTextures(list(self._textures.values()))
        self._textures.clear()
        glu.gluDeleteQuadric(self._quadric)
        self.roof_tessellator.delete()
        self._lists.clear()
