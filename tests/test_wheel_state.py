"""The wheel without GL: state, keys, menu, geometry, transforms, camera, textures, README."""
import ast
import math
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from viewcalc.wheel import actions, geometry as geo, keymap, textures
from viewcalc.wheel.camera import (FIT_MARGIN, fit_scale, project_dc, projection_call,
                                   projection_mat, scene_box_wc, target_wc, view_mat,
                                   wheels_rect_dc)
from viewcalc.wheel.lights import lights, spot_direction_mc
from viewcalc.wheel.materials import MATERIALS, glass, menu_items
from viewcalc.wheel.state import MAX_WHEELS, TURN_SPEED_DEG_S, SceneState, advance, swing_angle_deg
from viewcalc.wheel.transforms import (MIRROR_X, apply, cabin_mat, control_points_wc, rotate,
                                       roof_quarter_local, tub_half_local)

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "viewcalc" / "wheel"
ORDINARY_KEYS = [k.key for k in keymap.KEYS if k.action != keymap.QUIT]
SETTINGS = settings(max_examples=60, deadline=None)


# ---------------------------------------------------------------- the keymap
def test_every_key_of_the_assignment_is_mapped():
    assignment = "xXyYzZaAbBcCdDsSvVwWeElljknhHgGtfmMq"
    assert set(assignment) <= set(keymap.BY_KEY)
    assert keymap.ESC in keymap.BY_KEY
    assert len(keymap.BY_KEY) == len(keymap.KEYS), "a key is mapped twice"
    for k in keymap.KEYS:
        assert k.action == keymap.QUIT or callable(getattr(actions, k.action))
        assert k.nl and k.en


@SETTINGS
@given(st.lists(st.sampled_from(ORDINARY_KEYS), max_size=40))
def test_any_key_sequence_keeps_the_state_in_range(keys):
    s = keymap.prepare(SceneState(), keys, 0.0)
    assert 5 <= s.spot_cutoff_deg <= 90
    assert 0 <= s.spot_exponent <= 128 and 0 <= s.shininess <= 128
    assert 1 <= s.wheels <= MAX_WHEELS
    assert -1.5 <= s.spot_height_mc <= 2.0
    assert s.spot_exponent % 5 == 0 and s.shininess % 5 == 0  # steps of 5 from 20 and 10


@SETTINGS
@given(st.sampled_from("xyzhvwe"), st.integers(1, 3))
def test_lower_and_upper_case_undo_each_other(letter, times):
    start = SceneState()
    s = keymap.prepare(start, [letter.upper()] * times + [letter] * times, 0.0)
    assert s == start


@pytest.mark.parametrize("letter,index", [("a", 0), ("b", 1), ("c", 2), ("d", 3)])
def test_light_keys_switch_exactly_their_light(letter, index):
    off = keymap.prepare(SceneState(), ["A", "B", "C", "D"], 0.0)
    assert off.lights == (False,) * 4
    on = keymap.apply_key(off, letter)
    assert [i for i, v in enumerate(on.lights) if v] == [index]
    assert keymap.apply_key(on, letter.upper()) == off


def test_initial_values_of_the_assignment():
    s = SceneState()
    assert s.spot_exponent == 20 and s.shininess == 10
    assert (s.tub_material, s.bar_material, s.roof_material) == ("grijs", "brons", "geel")
    assert keymap.apply_key(s, "W").spot_exponent == 25
    assert keymap.apply_key(s, "e").shininess == 5
    assert keymap.apply_key(s, "s").smooth is False and keymap.apply_key(s, "S").smooth is True


def test_n_adds_wheels_and_wraps():
    counts = [keymap.prepare(SceneState(), ["n"] * i, 0.0).wheels for i in range(5)]
    assert counts == [1, 2, 3, 1, 2]
    assert keymap.prepare(SceneState(), ["n", "n", "N"], 0.0).wheels == 2


def test_toggles_flip_and_flip_back():
    for key, field in [("l", "wire"), ("j", "axes"), ("k", "control_points"), ("g", "turning"),
                       ("G", "swinging"), ("t", "textures"), ("f", "glass"), ("m", "fog")]:
        once = keymap.apply_key(SceneState(), key)
        assert getattr(once, field) is not getattr(SceneState(), field)
        assert keymap.apply_key(once, key) == SceneState()
    exp = keymap.apply_key(SceneState(), "M")
    assert exp.fog and exp.fog_exp


def test_parse_keys():
    assert keymap.parse_keys("a b  c Esc") == ["a", "b", "c", keymap.ESC]
    with pytest.raises(keymap.UnknownKey):
        keymap.parse_keys("a ?")
    with pytest.raises(keymap.UnknownKey):
        keymap.parse_keys("ab")


# ---------------------------------------------------------------- animation
@SETTINGS
@given(st.floats(0, 30), st.floats(0, 30))
def test_animation_moves_only_what_is_on(t1, t2):
    still = advance(SceneState(), t1)
    assert still.wheel_angle_deg == 0 and swing_angle_deg(still) == 0
    turning = advance(replace(SceneState(), turning=True), t1)
    assert math.isclose(turning.wheel_angle_deg, (TURN_SPEED_DEG_S * t1) % 360, abs_tol=1e-9)
    # advancing in two steps is advancing once (up to the wrap at 360°)
    two = advance(advance(replace(SceneState(), turning=True, swinging=True), t1), t2)
    one = advance(replace(SceneState(), turning=True, swinging=True), t1 + t2)
    assert math.isclose(math.cos(math.radians(two.wheel_angle_deg)),
                        math.cos(math.radians(one.wheel_angle_deg)), abs_tol=1e-9)
    assert math.isclose(swing_angle_deg(two), swing_angle_deg(one), abs_tol=1e-6)


# ---------------------------------------------------------------- materials, lights, menu
def test_materials_are_the_assignments_table():
    table = {  # typed again from the assignment, Deel 2 point 6
        ("kuipje", "grijs"): (0.22, 0.22, 0.22, 0.33, 0.33, 0.33, 0.11, 0.11, 0.11),
        ("kuipje", "witachtig"): (0.66, 0.66, 0.66, 0.77, 0.77, 0.77, 0.55, 0.55, 0.55),
        ("stangen", "chroom"): (0.46, 0.58, 0.35, 0.23, 0.29, 0.17, 0.69, 0.87, 0.52),
        ("stangen", "brons"): (0.21, 0.13, 0.10, 0.39, 0.27, 0.17, 0.71, 0.43, 0.18),
        ("dak", "geel"): (0.65, 0.55, 0.15, 0.75, 0.45, 0.15, 0.85, 0.35, 0.15),
        ("dak", "lila"): (0.45, 0.15, 0.75, 0.55, 0.15, 0.65, 0.35, 0.15, 0.85),
    }
    got = {(p, c): m.ambient[:3] + m.diffuse[:3] + m.specular[:3]
           for p, choices in MATERIALS.items() for c, m in choices.items()}
    assert got == table
    assert [(p, c) for _, p, c in menu_items()] == list(table)
    assert [i for i, _, _ in menu_items()] == list(range(1, 7))
    assert all(c[3] == 0.3 for c in vars(glass(MATERIALS["stangen"]["brons"])).values())


def test_menu_sets_the_material():
    s = SceneState()
    for _, part, choice in menu_items():
        s = actions.set_material(s, part, choice)
    assert (s.tub_material, s.bar_material, s.roof_material) == ("witachtig", "brons", "lila")
    with pytest.raises(ValueError):
        actions.set_material(s, "dak", "brons")


def test_light_colours_are_as_the_assignment_asks():
    amb, dif, spec, spot = lights(SceneState())
    assert amb.ambient[0] == amb.ambient[1] == amb.ambient[2] > 0 and amb.diffuse[:3] == (0, 0, 0)
    r, g, b = dif.diffuse[:3]
    assert g > 2 * r and b > 2 * r and dif.ambient[:3] == dif.specular[:3] == (0, 0, 0)
    r, g, b = spec.specular[:3]
    assert r > 3 * g and r > 3 * b and spec.diffuse[:3] == (0, 0, 0)
    for colour in (spot.ambient, spot.diffuse, spot.specular):  # yellow: red = green, no blue
        assert colour[0] == colour[1] > 0 and colour[2] == 0
    assert spot.spot_cutoff_deg == 15 and spot.spot_exponent == 20
    moved = lights(keymap.apply_key(SceneState(), "H"))[3]
    assert moved.position_mc[1] == pytest.approx(spot.position_mc[1] + actions.SPOT_HEIGHT_STEP_MC)


# ---------------------------------------------------------------- geometry
def _bezier_surface(points, u, v):
    """Independent tensor-product Bernstein evaluation (§8.5.1): points [along][across]."""
    def bern(n, t):
        return np.array([math.comb(n, i) * t ** i * (1 - t) ** (n - i) for i in range(n + 1)])

    bv, bu = bern(points.shape[0] - 1, v), bern(points.shape[1] - 1, u)
    return np.einsum("i,j,ijk->k", bv, bu, points)


def test_tub_is_6_by_4_and_its_halves_join():
    pts = geo.tub_control_points()
    assert pts.shape == (6, 4, 3)
    assert np.allclose(pts[:, 0, 2], 0.0), "row j=0 lies in the mirror plane"
    assert np.allclose(pts[:, 1, :2], pts[:, 0, :2]), "tangent across the mirror plane is along z"
    # the mirrored half meets the first along the whole seam
    m = tub_half_local()
    for v in np.linspace(0, 1, 7):
        p = apply(m, _bezier_surface(pts, 0.0, v))
        q = apply(MIRROR_X @ m, _bezier_surface(pts, 0.0, v))
        assert np.allclose(p, q, atol=1e-12)
    # open on top, closed at the end: the end row lies on the rim
    assert np.allclose(pts[:, 3, 1], pts[0, 0, 1])
    assert pts[:, :, 1].min() < -0.9


def test_the_evaluated_tub_is_the_bernstein_surface_with_autonormal_normals():
    from viewcalc.wheel.bezier import bernstein, surface_grid

    pts = geo.tub_control_points()
    position, normal, st = surface_grid(pts, 4, 8)
    assert position.shape == normal.shape == (9, 5, 3) and st.shape == (9, 5, 2)
    h = 1e-6
    for j, v in enumerate(np.linspace(0, 1, 9)):
        for i, u in enumerate(np.linspace(0, 1, 5)):
            assert np.allclose(position[j, i], _bezier_surface(pts, u, v), atol=1e-12)
            assert st[j, i] == pytest.approx((u, v))
            # N = ∂P/∂u × ∂P/∂v, normalised (GL_AUTO_NORMAL's orientation), by differences
            du = (_bezier_surface(pts, min(u + h, 1), v) - _bezier_surface(pts, max(u - h, 0), v))
            dv = (_bezier_surface(pts, u, min(v + h, 1)) - _bezier_surface(pts, u, max(v - h, 0)))
            n = np.cross(du, dv)
            if np.linalg.norm(n) < 1e-15:      # a corner where the surface folds: no normal
                assert not normal[j, i].any()
                continue
            assert np.allclose(normal[j, i], n / np.linalg.norm(n), atol=1e-5)
    # the Bernstein polynomials: a partition of unity
    assert np.allclose(bernstein(5, np.linspace(0, 1, 11)).sum(1), 1.0)


def test_roof_quarters_tile_and_knots_are_clamped():
    c = geo.ROOF_C
    pts = geo.roof_control_points(c)
    assert c >= 4 and pts.shape == (c, c, 3)
    assert np.allclose(pts[:, :, 1], pts[:, :, 1].T), "h(x, z) = h(z, x)"
    knots = geo.clamped_knots(c)
    assert len(knots) == c + 4 and list(knots[:4]) == [0] * 4 and list(knots[-4:]) == [1] * 4
    assert np.all(np.diff(knots) >= 0)
    # the edge z = 0 of quarter q is the edge x = 0 of quarter q + 1, point for point
    for q in range(4):
        edge_a = apply(roof_quarter_local(q), pts[:, 0])
        edge_b = apply(roof_quarter_local((q + 1) % 4), pts[0, :])
        assert np.allclose(edge_a, edge_b, atol=1e-12)
    with pytest.raises(ValueError):
        geo.roof_control_points(3)


def test_support_beams_stand_on_the_ground_on_both_sides():
    beams = geo.support_beams_mc()
    assert len(beams) == 4
    assert sorted(top[2] for top, _ in beams) == [-geo.SUPPORT_Z_MC] * 2 + [geo.SUPPORT_Z_MC] * 2
    for top, foot in beams:
        assert top[:2] == (0.0, 0.0) and foot[1] == geo.GROUND_Y_MC and foot[0] != 0
    a, b, c, d = geo.ground_clip_plane()
    assert a * 0 + b * geo.GROUND_Y_MC + c * 0 + d == 0  # the plane is the ground
    assert b * 0 + d > 0                                  # and keeps the axle side


# ---------------------------------------------------------------- transforms
def test_rotate_is_gl_rotate():
    assert np.allclose(rotate(90, 0, 0, 1) @ [1, 0, 0, 1], [0, 1, 0, 1])
    assert np.allclose(rotate(90, 0, 1, 0) @ [0, 0, 1, 1], [1, 0, 0, 1])
    assert np.allclose(rotate(90, 1, 0, 0) @ [0, 0, 1, 1], [0, -1, 0, 1])


@SETTINGS
@given(st.integers(1, 16), st.floats(0, 360), st.floats(0.5, 3.0))
def test_cabins_hang_upright_at_equal_angles(cabins, angle, radius):
    s = replace(SceneState(), cabins=cabins, wheel_angle_deg=angle, radius=radius)
    pivots = []
    for k in range(cabins):
        m = cabin_mat(s, 0, k)
        assert np.allclose(m[:3, :3], radius * np.eye(3), atol=1e-9), "upright, only scaled"
        pivots.append(m[:3, 3])
    expected = [(radius * 0.92 * math.cos(math.radians(angle + 360 * k / cabins)),
                 radius * 0.92 * math.sin(math.radians(angle + 360 * k / cabins)), 0.0)
                for k in range(cabins)]
    assert np.allclose(pivots, expected, atol=1e-9)


def test_swing_tilts_the_cabin_about_its_pivot():
    s = replace(SceneState(), swinging=True, swing_time_s=0.5)  # sin(π/2): full amplitude
    m = cabin_mat(s, 0, 0)
    down = m[:3, :3] @ [0, -1, 0] / s.radius
    assert math.degrees(math.atan2(down[0], -down[1])) == pytest.approx(12.0)


def test_control_points_count_follows_cabins_wheels_and_roof():
    for cabins, wheels in [(3, 1), (5, 2)]:
        s = replace(SceneState(), cabins=cabins, wheels=wheels)
        cps = control_points_wc(s)
        assert cps["kuipje"].shape == (cabins * wheels * 2 * 24, 3)
        assert cps["dak"].shape == (cabins * wheels * 4 * geo.ROOF_C ** 2, 3)
    assert control_points_wc(replace(SceneState(), roof="kegel"))["dak"].shape == (0, 3)


# ---------------------------------------------------------------- camera
def test_view_mat_is_gluLookAt():
    eye = np.array([5.0, 3.0, 0.0])  # student 1's camera; R's rows from CONVENTIONS.md
    n = eye / np.linalg.norm(eye)
    u = np.cross([0, 1, 0], n) / np.linalg.norm(np.cross([0, 1, 0], n))
    v = np.cross(n, u)
    m = view_mat(eye)
    assert np.allclose(m[:3, :3], [u, v, n]) and np.allclose(m @ np.append(eye, 1), [0, 0, 0, 1])
    assert (view_mat((3.5, 1.5, 8.5)) @ [0, 0, 0, 1])[2] < 0, "the origin is in front of the eye"


@SETTINGS
@given(st.sampled_from("opf"), st.integers(50, 2000), st.integers(50, 2000))
def test_projection_never_distorts(kind, width, height):
    s = replace(SceneState(), projection=kind)
    name, args = projection_call(s, width / height)
    assert name == {"o": "glOrtho", "p": "gluPerspective", "f": "glFrustum"}[kind]
    m = projection_mat(s, width / height)
    # a unit square facing the camera stays square on screen: x and y scale equally in pixels
    assert m[0, 0] * width == pytest.approx(m[1, 1] * height, rel=1e-12)


def test_projection_mat_values():
    s = replace(SceneState(), projection="f")
    left, r, b, t, n, f = projection_call(s, 1.0)[1]
    assert ((left, r, b, t) == pytest.approx((0.06 - 0.51, 0.06 + 0.51, -0.66, 0.36))
            and left + r != 0 and b + t != 0)
    three = replace(s, wheels=3)
    k = fit_scale(three, 1.0)
    assert k > 1 and projection_call(three, 1.0)[1][:4] == pytest.approx([k * e for e in (
        0.06 - 0.51, 0.06 + 0.51, -0.66, 0.36)])
    # glFrustum maps the near window's corners to NC (±1, ±1, -1)
    m = projection_mat(s, 1.0)
    for x, y, ncx, ncy in [(left, b, -1, -1), (r, t, 1, 1)]:
        clip = m @ [x, y, -n, 1]
        assert np.allclose(clip[:3] / clip[3], [ncx, ncy, -1])
    o = projection_mat(replace(s, projection="o"), 2.0)
    assert (np.allclose(o @ [0, 0, -n, 1], [0, 0, -1, 1])
            and np.allclose(o @ [0, 0, -f, 1], [0, 0, 1, 1]))


def test_project_dc_centre():
    for wheels in (1, 2, 3):
        s = replace(SceneState(), wheels=wheels)
        col, row = project_dc(s, [target_wc(s)], 320, 240)[0]
        assert (col, row) == pytest.approx((160, 120))  # gluLookAt aims at the target
    one = target_wc(SceneState())
    assert one[0] == one[2] == 0 and -0.5 * SceneState().radius < one[1] < 0, "below the axle"


def test_the_default_window_is_not_widened():
    """One wheel in a landscape window: the plain gluPerspective(45°), glOrtho, glFrustum."""
    for kind in "opf":
        s = replace(SceneState(), projection=kind)
        for aspect in (4 / 3, 16 / 9, 3.0):
            assert fit_scale(s, aspect) == 1.0
    assert projection_call(SceneState(), 4 / 3)[1][0] == pytest.approx(45.0)


@SETTINGS
@given(st.sampled_from("opf"), st.integers(1, 3), st.integers(100, 2400), st.integers(100, 2400))
def test_every_wheel_stays_in_frame_at_any_window_shape(kind, wheels, width, height):
    s = replace(SceneState(), projection=kind, wheels=wheels)
    pts = project_dc(s, scene_box_wc(s), width, height)
    # within the margin of the window: every corner of every wheel's box is seen
    slack = (1 - FIT_MARGIN) / 2 - 1e-9
    assert (pts[:, 0] >= slack * width).all() and (pts[:, 0] <= (1 - slack) * width).all()
    assert (pts[:, 1] >= slack * height).all() and (pts[:, 1] <= (1 - slack) * height).all()
    # and the window is only as wide as needed: some corner touches the margin
    k = fit_scale(s, width / height)
    if k > 1:
        edge = np.minimum(np.minimum(pts[:, 0], width - pts[:, 0]) / width,
                          np.minimum(pts[:, 1], height - pts[:, 1]) / height)
        assert edge.min() == pytest.approx(slack, abs=1e-6)


@SETTINGS
@given(st.integers(1, 3), st.floats(0, 360), st.booleans(), st.sampled_from("opf"))
def test_the_wheels_rectangle_holds_every_cabin_at_any_angle(wheels, angle, swinging, kind):
    s = replace(SceneState(), wheels=wheels, wheel_angle_deg=angle, swinging=swinging,
                swing_time_s=0.5, projection=kind)
    x0, y0, x1, y1 = wheels_rect_dc(s, 800, 600)
    assert 0 <= x0 < x1 <= 800 and 0 <= y0 < y1 <= 600
    assert (x1 - x0) * (y1 - y0) < 0.8 * 800 * 600, "a part of the window, not all of it"
    cps = control_points_wc(s)                       # the tubs and roofs, wherever they hang
    col, row = project_dc(s, np.concatenate([cps["kuipje"], cps["dak"]]), 800, 600).T
    assert (col >= x0).all() and (col <= x1).all()
    assert (600 - row >= y0).all() and (600 - row <= y1).all()
    # an eye among the wheels sees corners behind it: then the whole window
    assert wheels_rect_dc(replace(s, eye_wc=(0.0, 0.0, 0.2)), 800, 600) == (0, 0, 800, 600)


def test_the_ground_reaches_past_the_far_plane_with_a_fine_grid_near_the_wheel():
    from viewcalc.wheel.camera import FAR_VC, GROUND_HALF_MC

    lines = geo.ground_lines_mc(GROUND_HALF_MC)
    assert lines[0] == -GROUND_HALF_MC and lines[-1] == GROUND_HALF_MC
    assert np.allclose(lines, -lines[::-1]) and (np.diff(lines) > 0).all()
    assert GROUND_HALF_MC * SceneState().radius > 2 * FAR_VC  # beyond every far-plane corner
    steps = np.diff(lines)
    near = np.abs(lines[1:] + lines[:-1]) / 2 < geo.GROUND_HALF_MC
    assert steps[near].max() <= geo.GROUND_STEP_MC * 1.01
    assert len(lines) < 120, "coarse far away"
    small = geo.ground_lines_mc()
    assert small[-1] == geo.GROUND_HALF_MC and np.allclose(np.diff(small), np.diff(small)[0])


@SETTINGS
@given(st.integers(-40, 40))
def test_the_spot_is_aimed_at_the_wheel_from_every_height(presses):
    s = keymap.prepare(SceneState(), ["H" if presses > 0 else "h"] * abs(presses), 0.0)
    spot = lights(s)[3]
    position = np.array(spot.position_mc[:3])
    direction = np.array(spot.spot_direction)
    assert np.linalg.norm(direction) == pytest.approx(1.0)
    # the axis through the spot along its direction passes through the wheel's centre
    to_centre = -position
    assert np.allclose(direction, to_centre / np.linalg.norm(to_centre))
    assert spot_direction_mc((0.0, 0.0, 2.5)) == pytest.approx((0.0, 0.0, -1.0))


# ---------------------------------------------------------------- textures
@pytest.mark.parametrize("make", [textures.cobblestones, textures.tub_stripes, textures.roof_tiles])
def test_textures_are_rgba_powers_of_two_and_tile(make):
    t = make()
    h, w, c = t.shape
    assert c == 4 and t.dtype == np.uint8 and h == w and h & (h - 1) == 0
    assert (t[..., 3] == 255).all() and t[..., :3].std() > 20
    # seamless: the jump across the wrap is no bigger than the typical neighbour step
    step = np.abs(np.diff(t[..., :3].astype(int), axis=1)).mean()
    wrap = np.abs(t[:, 0, :3].astype(int) - t[:, -1, :3].astype(int)).mean()
    assert wrap <= 3 * step + 1


# ---------------------------------------------------------------- routines and README
def _defined(module: str, cls: str | None) -> set[str]:
    """Functions defined in ``module`` (or methods of its class ``cls``), read without importing."""
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    body = tree.body if cls is None else next(
        (n.body for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls), [])
    return {n.name for n in body if isinstance(n, ast.FunctionDef)}


def test_every_listed_routine_exists():
    for r in keymap.ROUTINES:
        module, dotted = r.where.split(":")
        parts = dotted.split(".")
        cls, name = (parts[0], parts[1]) if len(parts) == 2 else (None, parts[0])
        assert name in _defined(module, cls), r.where


def test_readme_shows_the_generated_tables():
    text = (ROOT / "README.md").read_text()
    match = re.search(re.escape(keymap.README_BEGIN) + r"\n(.*?)" + re.escape(keymap.README_END),
                      text, re.S)
    assert match, "README lacks the wheel's generated block"
    assert match.group(1) == keymap.readme_block()


def test_keys_help_lists_every_key_in_both_languages():
    for lang in ("nl", "en"):
        out = keymap.keys_help(lang)
        for k in keymap.KEYS:
            assert (k.nl if lang == "nl" else k.en) in out
        assert all(r.name in out for r in keymap.ROUTINES)
