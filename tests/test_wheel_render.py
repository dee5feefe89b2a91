"""Offscreen frames of the wheel (OSMesa, in one server process), checked on their pixels.

Where a thing must appear is computed with the pure matrices of viewcalc.wheel.camera
and viewcalc.wheel.transforms; the first test checks those equal GL's own.
"""
import subprocess
import sys
from collections import deque
from dataclasses import replace

import numpy as np
import pytest

from viewcalc.wheel import geometry as geo, keymap
from viewcalc.wheel.camera import (project_dc, projection_call, projection_mat, scene_box_wc,
                                   target_wc, view_mat)
from viewcalc.wheel.lights import lights
from viewcalc.wheel.state import SceneState
from viewcalc.wheel.transforms import control_points_wc

W, H = 320, 240
FRONT = replace(SceneState(), projection="o", eye_wc=(0.0, 0.0, 10.0))  # looking down -z


@pytest.fixture(scope="module")
def server():
    from viewcalc.wheel.offscreen import FrameServer

    with FrameServer() as s:
        yield s


def frame(server, state, keys="", w=W, h=H):
    return server.frame(keymap.prepare(state, keymap.parse_keys(keys), 0.0),
                        w, h)[..., :3].astype(int)


# --------------------------------------------------------------- probes (run in the server)
def probe_matrices(renderer, state, w, h):
    import OpenGL.GL as gl

    renderer.frame(state, w, h)
    return (np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).T,
            np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).T)


def _gl_snapshot():
    import OpenGL.GL as gl

    enables = [gl.GL_LIGHTING, gl.GL_DEPTH_TEST, gl.GL_BLEND, gl.GL_FOG, gl.GL_TEXTURE_2D,
               gl.GL_CLIP_PLANE0, gl.GL_LIGHT0, gl.GL_LIGHT3, gl.GL_NORMALIZE, gl.GL_AUTO_NORMAL,
               gl.GL_MAP2_VERTEX_3, gl.GL_CULL_FACE]
    return {
        "enabled": [bool(gl.glIsEnabled(e)) for e in enables],
        "matrix_mode": int(gl.glGetIntegerv(gl.GL_MATRIX_MODE)),
        "modelview": np.array(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).tolist(),
        "projection": np.array(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)).tolist(),
        "viewport": list(gl.glGetIntegerv(gl.GL_VIEWPORT)),
        "depth_mask": bool(gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)),
        "colour": list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)),
        "shade_model": int(gl.glGetIntegerv(gl.GL_SHADE_MODEL)),
        "front_face": int(gl.glGetIntegerv(gl.GL_FRONT_FACE)),
        "texture": int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)),
        "point_size": float(gl.glGetFloatv(gl.GL_POINT_SIZE)),
        "clear_colour": list(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)),
        "stack_depth": int(gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)),
    }


def _student_camera(renderer, camera, w, h):
    import OpenGL.GL as gl
    import OpenGL.GLU as glu

    eye, window, near, far = camera
    renderer.ctx.resize(w, h)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(*window, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0, 0, 0, 0, 1, 0)
    gl.glClearColor(1, 1, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def probe_contract(renderer, state, camera, w, h):
    """draw_kermis under a caller's own camera and state, as the answer sheets call it."""
    import OpenGL.GL as gl

    _student_camera(renderer, camera, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)      # a caller may leave any matrix mode
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glColor3f(0.2, 0.4, 0.6)
    before = _gl_snapshot()
    renderer.app.kermis.draw_kermis(state)
    after = _gl_snapshot()
    return before, after, renderer.ctx.read_rgba()[..., :3]


def probe_static_list(renderer, state, cameras, w, h):
    """The static display list against draw_kermis itself, camera by camera (the list is
    compiled under the first camera); and whether a fogged state is refused."""
    import OpenGL.GL as gl

    kermis = renderer.app.kermis
    worst = []
    for camera in cameras:
        images = []
        # the list first: as in the sheets, it is compiled before anything else is drawn
        for draw in (lambda s: gl.glCallList(kermis.static_list(s)), kermis.draw_kermis):
            _student_camera(renderer, camera, w, h)
            draw(state)
            images.append(renderer.ctx.read_rgba()[..., :3].astype(int))
        worst.append(int(np.abs(images[0] - images[1]).max()))
    try:
        kermis.static_list(replace(state, fog=True))
    except ValueError:
        return worst, True
    return worst, False


def probe_spot_direction(renderer, state):
    """GL_SPOT_DIRECTION of light 3 after a frame: in eye coordinates (GL keeps it so)."""
    import OpenGL.GL as gl

    renderer.frame(state, 32, 32)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glScalef(state.radius, state.radius, state.radius)
    renderer.app.kermis.set_lights(state)
    direction = gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_SPOT_DIRECTION)
    gl.glPopMatrix()
    gl.glPopAttrib()
    d = np.asarray(direction, dtype=float)
    return (d / np.linalg.norm(d)).tolist()


def probe_tub_both_ways(renderer, wire, w, h):
    """One cabin's tub, close up, lit and textured: drawn from the list of plain vertices
    (bezier.surface_grid) and from the evaluator's list (glMap2f, glEvalMesh2)."""
    import OpenGL.GL as gl
    import OpenGL.GLU as glu

    kermis = renderer.app.kermis
    state = keymap.prepare(SceneState(), ["t", "c"] + (["l"] if wire else []) + ["k"], 0.0)
    kermis._prepare(state)                 # both lists, and the textures
    images = []
    for name in ("tub", "tub_eval"):
        renderer.ctx.resize(w, h)
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
        gl.glViewport(0, 0, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(30, w / h, 0.1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(0.5, 0.1, 0.6, 0, geo.TUB_RIM_Y_MC - 0.08, 0, 0, 1, 0)
        gl.glClearColor(1, 1, 1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        kermis._enable(state)
        kermis.set_lights(state)
        kermis.set_material(geo_material(state), state.shininess)
        kermis._texture(state, "kuipje")
        gl.glCallList(kermis._lists[(name, wire)])
        gl.glPopAttrib()
        images.append(renderer.ctx.read_rgba()[..., :3].astype(int))
    return images


def geo_material(state):
    from viewcalc.wheel.materials import MATERIALS

    return MATERIALS["kuipje"][state.tub_material]


def probe_still_layer(renderer, states, w, h):
    """Frames through the app (still layer on) against whole frames drawn without the layer,
    how often the layer was drawn again, and whether its rows are stored top first
    (GL_FRAMEBUFFER_FLIP_Y_MESA), as the window's."""
    import ctypes

    import OpenGL.GL as gl
    from OpenGL.GL.MESA.framebuffer_flip_y import GL_FRAMEBUFFER_FLIP_Y_MESA
    from OpenGL.raw.GL.VERSION.GL_4_3 import glGetFramebufferParameteriv

    layer, drawn = renderer.app.still, []
    draw = layer.draw

    def counting(key, size, draw_still, *rest):
        return draw(key, size, lambda: (drawn.append(key), draw_still()), *rest)

    try:
        layer.draw = counting
        layered = [renderer.frame(s, w, h)[..., :3].astype(int) for s in states]
        flip_y = ctypes.c_int(-1)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, layer._fbo)
        glGetFramebufferParameteriv(gl.GL_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA, flip_y)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        layer.draw = lambda *args: False
        whole = [renderer.frame(s, w, h)[..., :3].astype(int) for s in states]
    finally:
        layer.draw = draw
    return layered, whole, len(drawn), layer.usable, flip_y.value


def probe_list_counts(renderer, state, w, h):
    """How many display lists the Kermis holds after a frame, after 20 frames of turning,
    after the spot moved up (H) and after it moved back down (h)."""
    app = renderer.app
    renderer.frame(state, w, h)
    counts = [len(app.kermis._lists)]
    for _ in range(20):
        app.on_timer(1 / 60)
        app.on_display()
    counts.append(len(app.kermis._lists))
    for key in ("H", "h"):
        app.on_key(key)
        app.on_display()
        counts.append(len(app.kermis._lists))
    return counts


def probe_menu(renderer, item_ids, w, h):
    """Choose menu items through the app's menu callback, then draw."""
    renderer.app.state = SceneState()
    for item in item_ids:
        renderer.app.on_menu(item)
    state = renderer.app.state
    return state, renderer.frame(state, w, h)[..., :3].astype(int)


# --------------------------------------------------------------- helpers
def at(img, point):
    """The pixel nearest to a projected (col, row)."""
    col, row = np.round(point).astype(int)
    return img[row, col]


def diff_mask(a, b, threshold=12):
    return np.abs(a - b).sum(-1) > threshold


def components(mask):
    """Connected regions (4-neighbour) of a boolean mask, as a list of pixel counts."""
    seen = np.zeros_like(mask)
    sizes = []
    for r, c in zip(*np.nonzero(mask)):
        if seen[r, c]:
            continue
        seen[r, c] = True
        queue, size = deque([(r, c)]), 0
        while queue:
            y, x = queue.popleft()
            size += 1
            for ny, nx in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
                if (0 <= ny < mask.shape[0] and 0 <= nx < mask.shape[1] and mask[ny, nx]
                        and not seen[ny, nx]):
                    seen[ny, nx] = True
                    queue.append((ny, nx))
        sizes.append(size)
    return sizes


def mc_to_wc(state, points_mc, wheel=0):
    offset = np.array(geo.wheel_offset_mc(wheel))
    return (np.asarray(points_mc, dtype=float) + offset) * state.radius


# --------------------------------------------------------------- GL agrees with the pure matrices
@pytest.mark.parametrize("kind,size",
                         [("o", (W, H)), ("p", (W, H)), ("f", (W, H)), ("p", (200, 300))])
def test_gl_matrices_are_the_pure_ones(server, kind, size):
    state = replace(SceneState(), projection=kind)
    proj, model = server.call("test_wheel_render:probe_matrices", state, *size)
    assert np.allclose(proj, projection_mat(state, size[0] / size[1]), rtol=1e-6, atol=1e-7)
    assert np.allclose(model, view_mat(state.eye_wc, target_wc(state)), rtol=1e-6, atol=1e-6)


# --------------------------------------------------------------- the contract for the answer sheets
STUDENT_CAMERAS = [  # (eye, (xwmin, xwmax, ywmin, ywmax), near, far) from the assignment's table
    ((5.0, 3.0, 0.0), (-2.0, 3.0, -1.5, 2.5), 2.0, 15.0),
    ((4.0, 0.0, 5.0), (-1.5, 3.5, -1.0, 2.0), 2.0, 12.0),
    ((0.0, 2.0, 5.0), (-1.5, 2.5, -2.0, 2.0), 1.0, 12.0),
    ((5.0, 0.0, 4.0), (-1.5, 4.5, -1.0, 2.0), 4.0, 15.0),
]


@pytest.mark.parametrize("camera", STUDENT_CAMERAS)
def test_draw_kermis_keeps_the_callers_state_and_fits_student_cameras(server, camera):
    state = keymap.prepare(SceneState(), ["t", "f", "m", "c", "d", "j", "k"], 0.0)
    before, after, img = server.call("test_wheel_render:probe_contract", state, camera, W, H)
    assert after == before
    drawn = (img != 255).any(-1)
    assert 0.10 < drawn.mean() < 0.98, "the wheel is visible in a student's window, not all of it"
    # the origin (the wheel's axle) is inside the student's view
    eye, (left, r, b, t), near, far = camera
    vc = view_mat(eye) @ [0, 0, 0, 1]
    x_near, y_near = near * vc[0] / -vc[2], near * vc[1] / -vc[2]
    assert left < x_near < r and b < y_near < t


def test_the_static_display_list_draws_what_draw_kermis_draws(server):
    """The answer sheets' scene, compiled once, looks the same from every student's camera."""
    state = replace(SceneState(), lights=(True, True, True, False), glass=True)
    for textured in (state, replace(state, textures=True, cabins=11)):
        worst, fog_refused = server.call("test_wheel_render:probe_static_list", textured,
                                         STUDENT_CAMERAS, W, H)
        assert max(worst) <= 2, worst  # rounding only
        assert fog_refused


def test_state_lists_are_made_once_per_value_not_per_frame(server):
    """Lights, enables and materials are display lists made the first time their values
    are drawn: turning adds none, a new spot height one (its lights), the old height none."""
    state = keymap.prepare(SceneState(), keymap.parse_keys("d t g G"), 0.0)
    first, turned, raised, lowered = server.call("test_wheel_render:probe_list_counts", state,
                                                 W, H)
    assert turned == first
    assert raised == first + 1
    assert lowered == raised


# --------------------------------------------------------------- lights
def _lit(server, keys):
    return frame(server, SceneState(), "A B C D " + keys)


def test_each_light_changes_the_image_as_its_colour_predicts(server):
    dark = _lit(server, "")
    sky = (dark == dark[0, 0]).all(-1)
    assert dark[~sky].mean() < 25, "with every light off only the low global ambient remains"
    # a: white ambient brightens everything that is drawn, in all three channels
    amb = _lit(server, "a")
    d = (amb - dark)[~sky]
    assert (d.mean(0) > 8).all()
    assert (amb[sky] == dark[sky]).all(), "lights do not change the sky"
    # b: diffuse green-blue light: green and blue rise, red hardly
    dif = _lit(server, "b") - dark
    changed = dif.sum(-1) > 30
    r, g, b = dif[changed].mean(0)
    assert changed.sum() > 1000 and g > 2.5 * r and b > 2.5 * r
    # c: red specular highlights: some pixels get much redder, not greener or bluer
    spec = _lit(server, "c") - dark
    red = ((spec[..., 0] > 60) & (spec[..., 0] > 2 * spec[..., 1])
           & (spec[..., 0] > 2 * spec[..., 2]))
    assert red.sum() > 30
    assert (_lit(server, "c C") == dark).all(), "and they go with the light"
    # d: yellow spot: red and green rise, blue does not
    spot = _lit(server, "d") - dark
    lit = spot.sum(-1) > 60
    r, g, b = spot[lit].mean(0)
    assert lit.sum() > 300 and r > 3 * b and g > 3 * b


def _spot_patch(server, keys):
    """The yellow spot's light alone: its weight per pixel (red + green it adds)."""
    base = _lit(server, "a " + keys)
    img = _lit(server, "a d " + keys)
    return np.clip((img - base)[..., :2].sum(-1) - 40, 0, None).astype(float)


def test_the_spot_stays_on_the_wheel_at_every_height(server):
    s = SceneState()
    rows, cols = np.mgrid[:H, :W]
    on_wheel = np.zeros((H, W), bool)
    for z in (geo.DISC_Z_MC, -geo.DISC_Z_MC):   # within the outline of either disc on screen
        centre = project_dc(s, mc_to_wc(s, [(0, 0, z)]), W, H)[0]
        rim = project_dc(s, mc_to_wc(s, [(np.cos(a), np.sin(a), z)
                                         for a in np.linspace(0, 2 * np.pi, 48)]), W, H)
        on_wheel |= (np.hypot(cols + 0.5 - centre[0], rows + 0.5 - centre[1])
                     < np.hypot(*(rim - centre).T).mean())
    patches, on = {}, {}
    # the spot's whole range: 20× H goes to the highest (2 mc above the axle), 40× h the lowest
    for key, presses in (("H", 0), ("H", 6), ("H", 20), ("h", 8), ("h", 40)):
        weight = _spot_patch(server, f"{key} " * presses)
        patches[key, presses], on[key, presses] = weight, weight[on_wheel].sum()
    # a fixed (0, 0, -1) would pass above the wheel after some 16× H: nothing on it
    assert min(on.values()) > 0.25 * max(on.values()) and min(on.values()) > 3000, on
    # the height changes what the spot lights (it is aimed, not fixed)
    assert np.abs(patches["H", 20] - patches["h", 40]).sum() > 0.3 * patches["H", 0].sum()
    # light 3's direction in GL is the one lights.py computes, towards the centre
    assert server.call("test_wheel_render:probe_spot_direction", keymap.prepare(
        s, ["d"] + ["H"] * 20, 0.0)) == pytest.approx(
        (view_mat(s.eye_wc, target_wc(s))[:3, :3]
         @ lights(keymap.prepare(s, ["H"] * 20, 0.0))[3].spot_direction).tolist(), abs=1e-5)


# --------------------------------------------------------------- glass
def test_the_discs_are_rings_and_glass_shows_what_lies_behind_them(server):
    state = replace(FRONT, cabins=6)
    w = h = 400
    # a spoke shows through the ring's hole, opaque or glass
    spoke = [(r, 0.0, geo.SPOKE_Z_MC) for r in np.linspace(0.2, 0.4, 5)]      # spoke at 0°
    gap = [(r * np.cos(np.radians(30)), r * np.sin(np.radians(30)), geo.SPOKE_Z_MC)
           for r in np.linspace(0.2, 0.4, 5)]                                  # between spokes
    # behind the ring: the connecting cylinder at 0° (a cabin's pivot), and the ring at 30°
    ring = (geo.DISC_INNER_RADIUS_MC + 1.0) / 2
    connector = [(geo.PIVOT_RADIUS_MC, dy, geo.DISC_Z_MC) for dy in (-0.01, 0.0, 0.01)]
    ring_gap = [(ring * np.cos(np.radians(a)), ring * np.sin(np.radians(a)), geo.DISC_Z_MC)
                for a in (28, 30, 32)]

    def contrast(img, a, b):
        pa, pb = (project_dc(state, mc_to_wc(state, p), w, h) for p in (a, b))
        return np.abs(np.median([at(img, p) for p in pa], axis=0)
                      - np.median([at(img, p) for p in pb], axis=0)).sum()

    opaque, clear = frame(server, state, "", w, h), frame(server, state, "f", w, h)
    assert contrast(opaque, spoke, gap) > 40, "the spokes show through the ring"
    assert contrast(opaque, connector, ring_gap) < 12, "an opaque ring hides what is behind it"
    assert contrast(clear, connector, ring_gap) > 25, "through the glass the connector shows"


# --------------------------------------------------------------- n and fog
def _haze(img, mask, fog_colour):
    return np.abs(img[mask] - fog_colour).sum(-1).mean()


def probe_fixed_camera(renderer, state, camera_wheels, w, h):
    """draw_kermis(state) under the app's camera for ``camera_wheels`` wheels, whatever the
    number ``state`` draws (the app's window widens with the number of wheels)."""
    import OpenGL.GL as gl
    import OpenGL.GLU as glu

    camera = replace(state, wheels=camera_wheels)
    renderer.ctx.resize(w, h)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    name, args = projection_call(camera, w / h)
    (getattr(glu, name, None) or getattr(gl, name))(*args)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*camera.eye_wc, *target_wc(camera), 0, 1, 0)
    gl.glClearColor(*state.background, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    renderer.app.kermis.draw_kermis(state)
    return renderer.ctx.read_rgba()[..., :3].astype(int)


def test_n_adds_wheels_and_fog_hazes_the_rear_one(server):
    s = SceneState()

    def fixed(keys, camera_wheels, state=s):
        return server.call("test_wheel_render:probe_fixed_camera",
                           keymap.prepare(state, keymap.parse_keys(keys), 0.0), camera_wheels,
                           W, H)

    camera = replace(s, wheels=3)  # all three seen through one camera
    frames = [fixed("n " * k, 3) for k in range(3)]
    for before, after, wheel in ((frames[0], frames[1], 1), (frames[1], frames[2], 2)):
        added = diff_mask(before, after)
        assert added.sum() > 300
        rows, cols = np.nonzero(added)
        centre = project_dc(camera, mc_to_wc(camera, [(0, -0.3, 0)], wheel), W, H)[0]
        assert abs(cols.mean() - centre[0]) < 40 and abs(rows.mean() - centre[1]) < 40
    # the fog, through the app's camera for two wheels
    one, two = fixed("", 2), fixed("n", 2)
    rear = diff_mask(one, two)
    front = diff_mask(one, fixed("", 2, replace(s, wheel_angle_deg=30.0))) & ~rear
    fog_colour = np.round(np.array(s.background) * 255)
    for keys in ("m", "M"):
        fogged = fixed("n " + keys, 2)
        ratio_rear = _haze(fogged, rear, fog_colour) / _haze(two, rear, fog_colour)
        ratio_front = _haze(fogged, front, fog_colour) / _haze(two, front, fog_colour)
        assert ratio_rear < ratio_front < 1.0, keys


@pytest.mark.parametrize("size", [(800, 600), (1200, 400), (400, 1200)])
def test_three_wheels_in_frame_and_ground_to_the_horizon_at_any_window_shape(server, size):
    w, h = size
    s = SceneState()
    three = keymap.prepare(s, ["n", "n"], 0.0)
    img = frame(server, three, "", w, h)
    sky = (img == np.round(np.array(s.background) * 255)).all(-1)
    # the sky is one band at the top: every column turns from sky to ground at one row,
    # the same row across the window (the far plane's line on a level ground)
    first_ground = np.argmin(sky, axis=0)
    assert sky[:first_ground.min()].all() and not sky[first_ground.max():].any()
    assert first_ground.max() - first_ground.min() <= 1 + 0.02 * h
    assert 0.1 * h < np.median(first_ground) < 0.6 * h
    # each wheel: its box projects inside the window and its pixels are drawn there
    for wheel in range(3):
        box = project_dc(three, scene_box_wc(replace(three, wheels=wheel + 1))[8 * wheel:], w, h)
        assert (box >= 0).all() and (box[:, 0] <= w).all() and (box[:, 1] <= h).all()
    lone = keymap.prepare(s, [], 0.0)
    assert diff_mask(img, frame(server, lone, "", w, h)).sum() > 0.02 * w * h


# --------------------------------------------------------------- control points
def _colour_mask(img, colour):
    return (np.abs(img - np.array(colour) * 255) < 30).all(-1)


def test_k_shows_the_control_points_where_they_project(server):
    state = replace(SceneState(), cabins=4)
    plain, shown = frame(server, state), frame(server, state, "k")
    assert not _colour_mask(plain, (1, 0, 1)).any() and not _colour_mask(plain, (0, 1, 1)).any()
    cps = control_points_wc(state)
    for part, colour in (("kuipje", (1, 0, 1)), ("dak", (0, 1, 1))):
        mask = _colour_mask(shown, colour)
        pts = project_dc(state, cps[part], W, H)
        inside = (pts[:, 0] > 3) & (pts[:, 0] < W - 3) & (pts[:, 1] > 3) & (pts[:, 1] < H - 3)
        assert inside.sum() > 50
        found = [mask[int(r) - 2:int(r) + 3, int(c) - 2:int(c) + 3].any() for c, r in pts[inside]]
        assert np.mean(found) > 0.9, part
        # and every point of that colour is near a control point
        rows, cols = np.nonzero(mask)
        nearest = np.min(np.hypot(cols[:, None] + 0.5 - pts[None, :, 0],
                                  rows[:, None] + 0.5 - pts[None, :, 1]), 1)
        assert np.percentile(nearest, 99) < 4.5, part
    # the cone roof has no control points
    cone = frame(server, replace(state, roof="kegel"), "k")
    assert not _colour_mask(cone, (0, 1, 1)).any() and _colour_mask(cone, (1, 0, 1)).any()


def test_the_menu_callback_changes_the_materials(server):
    # witachtig, chroom, lila
    state, img = server.call("test_wheel_render:probe_menu", [2, 3, 6], W, H)
    assert ((state.tub_material, state.bar_material, state.roof_material)
            == ("witachtig", "chroom", "lila"))
    assert (img == frame(server, state)).all()
    default = frame(server, SceneState())
    r, g, b = (img - default).transpose(2, 0, 1)
    assert ((b > 40) & (r < b)).sum() > 100, "the roofs turn lilac"


# --------------------------------------------------------------- the roof: tessellated once
def probe_roof_callbacks(renderer, states, w, h):
    """GLU's tessellator callbacks into a fresh Kermis: when made, after drawing ``states``
    once, and after drawing them all again."""
    from viewcalc.wheel.scene import NURBS_STEPS, Kermis

    kermis, app_kermis = Kermis(), renderer.app.kermis
    counts = [dict(kermis.roof_tessellator.calls)]
    renderer.app.kermis = kermis
    try:
        for _ in range(2):
            for state in states:
                renderer.frame(state, w, h)
            counts.append(dict(kermis.roof_tessellator.calls))
    finally:
        renderer.app.kermis = app_kermis
    kermis.delete()
    return NURBS_STEPS, *counts


def test_glu_tessellates_each_roof_style_once_the_first_time_it_is_drawn(server):
    states = [keymap.prepare(SceneState(), keymap.parse_keys(keys), 1.0)
              for keys in ("", "l", "t g G", "t l k", "z z f n")]
    states.append(replace(states[2], roof="kegel"))
    steps, made, first, again = server.call("test_wheel_render:probe_roof_callbacks",
                                            states, W, H)
    assert made == {}, "a Kermis tessellates a roof style only once it is drawn"
    assert again == first, "drawing the roofs again made GLU tessellate again"
    # GLU_DOMAIN_DISTANCE: `steps` samples per unit of u and v; the clamped knots cut
    # the quarter into spans × spans Bézier patches, each a quad strip per row of quads
    spans = len(np.unique(geo.clamped_knots())) - 1
    per_patch = steps / spans
    strips = 2 * 4 * spans ** 2 * per_patch          # fill and wire lists, 4 quarters each
    assert first["begin"] == first["end"] == strips
    assert first["vertex"] == strips * 2 * (per_patch + 1)
    assert first["normal"] == first["texcoord"] == first["vertex"], "each vertex: a normal, (s, t)"


def _feedback_primitives(values, tokens):
    """A GL_3D_COLOR_TEXTURE feedback buffer as [(kind, (n, 11) array)], kind "polygon" or "line".

    ``tokens`` maps GL's token values to those kinds; a vertex is x, y, z (window),
    r, g, b, a (lit colour), s, t, r, q.
    """
    prims, i = [], 0
    while i < len(values):
        kind = tokens[int(values[i])]
        n = int(values[i + 1]) if kind == "polygon" else 2
        start = i + 2 if kind == "polygon" else i + 1
        prims.append((kind, values[start:start + 11 * n].reshape(n, 11)))
        i = start + 11 * n
    return prims


def probe_roof_feedback(renderer):
    """Feedback of the roof built by Kermis.build_roof (fill, wire) and of GLU's own rendering mode.

    GLU's rendering mode (the default, GLU_NURBS_RENDERER) draws through evaluators with
    GL_AUTO_NORMAL; it gets the same control points, sampling and quarter matrices.
    Lit by one directional light only, front faces red, back faces green.
    """
    import OpenGL.GL as gl
    import OpenGL.GLU as glu
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer, glRenderMode
    from OpenGL.raw.GLU import gluNurbsSurface

    from viewcalc.wheel.scene import NURBS_STEPS
    from viewcalc.wheel.transforms import roof_quarter_local

    tokens = {int(gl.GL_POLYGON_TOKEN): "polygon", int(gl.GL_LINE_TOKEN): "line",
              int(gl.GL_LINE_RESET_TOKEN): "line"}

    def feedback(draw, size=1 << 18):
        buf = (gl.GLfloat * size)()
        glFeedbackBuffer(size, gl.GL_3D_COLOR_TEXTURE, buf)
        glRenderMode(gl.GL_FEEDBACK)
        draw()
        count = glRenderMode(gl.GL_RENDER)
        assert 0 < count < size
        return _feedback_primitives(np.ctypeslib.as_array(buf)[:count].copy(), tokens)

    renderer.ctx.resize(200, 200)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glViewport(0, 0, 200, 200)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-0.3, 0.3, -0.3, 0.3, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.4, 0.5, 0.3, 0, geo.ROOF_BASE_Y_MC, 0, 0, 1, 0)
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_NORMALIZE, gl.GL_AUTO_NORMAL):
        gl.glEnable(cap)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 0.5, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0, 1, 0, 1))
    lists = {}
    for wire in (False, True):
        lists[wire] = gl.glGenLists(1)
        gl.glNewList(lists[wire], gl.GL_COMPILE)
        renderer.app.kermis.build_roof(wire)
        gl.glEndList()
    fill = feedback(lambda: gl.glCallList(lists[False]))
    wire = feedback(lambda: gl.glCallList(lists[True]))

    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
    glu.gluNurbsProperty(nurb, glu.GLU_U_STEP, NURBS_STEPS)
    glu.gluNurbsProperty(nurb, glu.GLU_V_STEP, NURBS_STEPS)
    c = geo.ROOF_C
    points = np.ascontiguousarray(geo.roof_control_points(c), dtype=np.float32)
    knots = np.asarray(geo.clamped_knots(c), dtype=np.float32)
    st_points = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], dtype=np.float32)
    st_knots = np.array([0, 0, 1, 1], dtype=np.float32)

    def glu_rendering():
        for quarter in range(4):
            gl.glPushMatrix()
            gl.glMultMatrixd(roof_quarter_local(quarter).T)
            glu.gluBeginSurface(nurb)
            gluNurbsSurface(nurb, 4, st_knots, 4, st_knots, 4, 2, st_points, 2, 2,
                            gl.GL_MAP2_TEXTURE_COORD_2)
            gluNurbsSurface(nurb, c + 4, knots, c + 4, knots, 3 * c, 3, points, 4, 4,
                            gl.GL_MAP2_VERTEX_3)
            glu.gluEndSurface(nurb)
            gl.glPopMatrix()

    reference = feedback(glu_rendering)
    glu.gluDeleteNurbsRenderer(nurb)
    gl.glDeleteLists(lists[False], 1)
    gl.glDeleteLists(lists[True], 1)
    gl.glPopAttrib()
    return fill, wire, reference


def _window_area(polygons):
    """Total window area of convex polygons (fans from their first vertex)."""
    total = 0.0
    for p in polygons:
        u, v = p[1:-1, :2] - p[0, :2], p[2:, :2] - p[0, :2]
        total += 0.5 * np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]).sum()
    return total


def test_the_tessellated_roof_is_what_glu_draws_with_evaluators(server):
    fill, wire, reference = server.call("test_wheel_render:probe_roof_feedback")
    mine = [v for kind, v in fill if kind == "polygon"]
    theirs = [v for kind, v in reference if kind == "polygon"]
    assert len(mine) == len(fill) and len(theirs) == len(reference) > 100
    assert len(mine) == len(theirs)
    a, b = np.concatenate(mine), np.concatenate(theirs)
    # every vertex (window position, lit colour, texture coordinate) is one GLU's evaluators make
    distance = np.abs(a[:, None, :] - b[None, :, :]).max(-1)
    assert distance.min(1).max() < 1e-3 and distance.min(0).max() < 1e-3
    assert _window_area(mine) == pytest.approx(_window_area(theirs), rel=1e-4)
    assert (a[:, 7:9] < 0.01).any(0).all() and (a[:, 7:9] > 0.99).any(0).all(), "(s, t) spans 0…1"
    # n = ∂P/∂u × ∂P/∂v points into the roof: from above every facet shows its (lit) back
    assert (a[:, 4] > 0.05).all() and (a[:, 3] == 0).all(), "one orientation for all facets"
    # the outline: edges only, along the same vertices
    edges = np.concatenate([v for kind, v in wire if kind == "line"])
    assert all(kind == "line" for kind, _ in wire) and len(wire) > len(mine)
    assert np.abs(edges[:, None, :3] - a[None, :, :3]).max(-1).min(1).max() < 1e-3


def probe_glu_error(renderer):
    """A surface GLU rejects (decreasing knots): NurbsTessellator.check names the error."""
    import OpenGL.GL as gl
    import OpenGL.GLU as glu
    from OpenGL.raw.GLU import gluNurbsSurface

    from viewcalc.wheel.nurbs import NurbsTessellator

    tessellator = NurbsTessellator(8.0, 8.0)
    knots = np.array([0, 0, 0, 0, 1, 1, 1, 0.5], dtype=np.float32)
    glu.gluBeginSurface(tessellator.nurb)
    gluNurbsSurface(tessellator.nurb, 8, knots, 8, knots, 12, 3, np.zeros((4, 4, 3), np.float32),
                    4, 4, gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(tessellator.nurb)
    try:
        tessellator.check()
    except RuntimeError as exc:
        message = str(exc)
    else:
        message = None
    tessellator.check()  # reported once
    tessellator.delete()
    return message, dict(tessellator.calls)


def test_a_surface_glu_rejects_raises_with_glus_message(server):
    message, calls = server.call("test_wheel_render:probe_glu_error")
    assert message is not None and message.startswith("GLU NURBS: ") and "knot" in message
    assert calls == {}


# --------------------------------------------------------------- the tub, both ways
@pytest.mark.parametrize("wire", [False, True])
def test_the_tub_drawn_from_plain_vertices_is_the_evaluators(server, wire):
    plain, evaluator = server.call("test_wheel_render:probe_tub_both_ways", wire, 240, 180)
    drawn = (evaluator != 255).any(-1)
    assert drawn.mean() > (0.02 if wire else 0.2), "a tub fills the picture"
    assert ((plain != 255).any(-1) == drawn).mean() > 0.995, "the same outline"
    differ = np.abs(plain - evaluator).max(-1)
    assert (differ > 24).mean() < 0.003 and np.median(differ[drawn]) <= 2, "lit and textured alike"


def test_the_key_k_draws_the_tub_with_the_evaluator(server):
    plain = frame(server, SceneState(), "")
    with_k = frame(server, SceneState(), "k")
    cps = _colour_mask(with_k, (1, 0, 1)) | _colour_mask(with_k, (0, 1, 1))
    assert cps.sum() > 50
    near_cps = cps.copy()
    for shift in range(1, 4):
        for axis in (0, 1):
            near_cps |= np.roll(cps, shift, axis) | np.roll(cps, -shift, axis)
    assert (diff_mask(plain, with_k)[~near_cps]).mean() < 0.002, "the same tubs either way"


# --------------------------------------------------------------- the still layer
def test_the_still_layer_gives_the_whole_frame_and_is_drawn_only_when_needed(server):
    s = keymap.prepare(SceneState(), keymap.parse_keys("t d g G"), 0.0)
    states = [keymap.prepare(s, [], t) for t in (0.0, 0.4, 1.3)]      # the wheel turns
    states += [keymap.prepare(states[-1], ["f"], 0.0),                 # glass: another layer
               keymap.prepare(states[-1], ["f"], 0.5),
               keymap.prepare(states[-1], ["f", "m", "n"], 0.0)]       # fog, two wheels
    layered, whole, drawn, usable, flip_y = server.call("test_wheel_render:probe_still_layer",
                                                        states, W, H)
    assert usable
    assert flip_y == 1, "rows top first, as the window's: the copies are copies of memory"
    assert drawn == 3, "once for the turning wheel, once with glass, once with fog and n"
    for a, b in zip(layered, whole):
        assert diff_mask(a, b).mean() < 0.002, "what the whole frame shows"
    assert diff_mask(layered[0], layered[1]).sum() > 300, "and the wheel moves in it"


def test_the_benchmarks_frames_through_the_still_layer_are_the_whole_frames(server):
    """The benchmark's main scene (2 wheels × 8 cabins, textures, 4 lights, 800×600) and three
    wheels at 1200×400, turning and swinging: each frame from the still layer, with the
    moving parts drawn over it, is the frame drawn whole, pixel for pixel."""
    s = replace(keymap.prepare(SceneState(), keymap.parse_keys("a b c d t g G"), 0.0),
                wheels=2, cabins=8)
    states = [keymap.prepare(s, [], t) for t in (0.0, 0.7, 2.9)]
    layered, whole, drawn, _, _ = server.call("test_wheel_render:probe_still_layer", states,
                                              800, 600)
    wide = [replace(states[1], wheels=3)]
    layered_wide, whole_wide, _, _, _ = server.call("test_wheel_render:probe_still_layer",
                                                    wide, 1200, 400)
    assert drawn == 1, "the layer drawn once while the wheel turns and the cabins swing"
    for a, b in zip(layered + layered_wide, whole + whole_wide):
        assert (a == b).all(), "the layer is drawn as the window would draw it, and copied"
    assert diff_mask(layered[0], layered[2]).sum() > 2000, "the wheel turned between them"


# --------------------------------------------------------------- cabins, textures, shading, wire
@pytest.mark.parametrize("cabins", [3, 5, 8])
def test_the_number_of_cabins_follows_z(server, cabins):
    state = replace(FRONT, cabins=cabins, roof_material="lila", lights=(True, False, False, False))
    img = frame(server, state, "f", 400, 400)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    lila = (b > g + 40) & (r > g + 15) & (b > r)
    # a spoke in front of a roof cuts it in two: close gaps of a few pixels first
    closed = lila.copy()
    for shift in range(1, 7):
        for axis in (0, 1):
            closed |= np.roll(lila, shift, axis) | np.roll(lila, -shift, axis)
    roofs = [size for size in components(closed) if size > 40]
    assert len(roofs) == cabins


def test_textures_change_the_ground(server):
    s = SceneState()
    patch_wc = mc_to_wc(s, [(x, geo.GROUND_Y_MC, z) for x in (-1.5, -1.0) for z in (1.2, 1.8)])
    cols, rows = project_dc(s, patch_wc, W, H).T
    box = (slice(int(rows.min()), int(rows.max())), slice(int(cols.min()), int(cols.max())))
    plain, textured = frame(server, s)[box], frame(server, s, "t")[box]
    assert plain.size > 300
    assert textured.sum(-1).std() > 3 * plain.sum(-1).std(), "cobblestones: light and dark stones"
    assert abs(textured.mean() - plain.mean()) > 20


def test_shading_wire_axes_and_projections_change_the_picture(server):
    s = SceneState()
    smooth = frame(server, s)
    assert diff_mask(smooth, frame(server, s, "s")).sum() > 300
    wire = frame(server, s, "l f")
    assert diff_mask(wire, frame(server, s, "f")).sum() > 1500, "lines instead of surfaces"
    axes = frame(server, s, "j")
    x_end = project_dc(s, [(1.5 * s.radius, 0, 0)], W, H)[0]
    red = (axes[..., 0] > 200) & (axes[..., 1] < 60) & (axes[..., 2] < 60)
    assert red[int(x_end[1]) - 3:int(x_end[1]) + 4, int(x_end[0]) - 3:int(x_end[0]) + 4].any()
    images = [frame(server, replace(s, projection=k)) for k in "opf"]
    assert (diff_mask(images[0], images[1]).sum() > 1000
            and diff_mask(images[1], images[2]).sum() > 1000)


# --------------------------------------------------------------- the command line
def run_cli(*argv, cwd=None):
    return subprocess.run([sys.executable, "-m", "viewcalc", "wheel", *argv],
                          capture_output=True, text=True, cwd=cwd, timeout=120)


def test_offscreen_cli_writes_a_deterministic_png(server, tmp_path):
    from PIL import Image

    keys = "a b c d g t f"
    out = [tmp_path / "a.png", tmp_path / "b.png"]
    for path in out:
        result = run_cli("--offscreen", str(path), "--size", "160x120", "--keys", keys,
                         "--time", "2.5", "-z5")
        assert result.returncode == 0, result.stderr
    a, b = (np.asarray(Image.open(p)) for p in out)
    assert a.shape == (120, 160, 3) and (a == b).all()
    state = keymap.prepare(replace(SceneState(), cabins=5), keymap.parse_keys(keys), 2.5)
    assert state.wheel_angle_deg == pytest.approx(50.0)
    assert (server.frame(state, 160, 120)[..., :3] == a).all(), \
        "the CLI draws what the library draws"
    assert list(tmp_path.iterdir()) == sorted(out) or set(tmp_path.iterdir()) == set(out)


def test_cli_rejects_bad_input_and_writes_nothing(tmp_path):
    target = tmp_path / "x.png"
    for argv in (["--keys", "a ?"], ["--size", "80"], ["--size", "0x10"], ["-z", "0"],
                 ["--time", "-1"]):
        result = run_cli("--offscreen", str(target), *argv)
        assert result.returncode == 2 and "viewcalc wheel:" in result.stderr, argv
    assert not any(tmp_path.iterdir())
    result = run_cli("--keys-help", "--lang", "en")
    assert result.returncode == 0 and "the discs become glass" in result.stdout
