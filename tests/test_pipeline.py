"""The engine against an independent numpy implementation, and its properties (hypothesis)."""
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings

from strategies import any_sign_students, students
from viewcalc import pipeline as pl
from viewcalc.solution import run_point, solve
from viewcalc.table import parse_table, read_table

TABLE = read_table()
BY_NR = {s.nr: s for s in TABLE.students}
SETTINGS = settings(max_examples=60, deadline=None)


# ---------------------------------------------------------------- independent reference
def reference(b, h, eye, window, near, far, points):
    """gluLookAt, glFrustum and glViewport written from the OpenGL/GLU man pages, in numpy."""
    eye = np.array(eye, float)
    f = -eye / np.linalg.norm(eye)                 # towards the centre (0, 0, 0)
    s = np.cross(f, [0, 1, 0])
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    look = np.eye(4)
    look[0, :3], look[1, :3], look[2, :3] = s, u, -f
    look[:3, 3] = -look[:3, :3] @ eye
    lf, r, bo, t = window
    frus = np.array([[2 * near / (r - lf), 0, (r + lf) / (r - lf), 0],
                     [0, 2 * near / (t - bo), (t + bo) / (t - bo), 0],
                     [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
                     [0, 0, -1, 0]])
    out = {"WC_VC": look, "VC_NC": frus}
    for name, p in points.items():
        clip = frus @ look @ np.array(p, float)
        ndc = clip[:3] / clip[3]
        win = np.array([b / 2 * (ndc[0] + 1), h / 2 * (ndc[1] + 1), (ndc[2] + 1) / 2])
        out[name] = (look @ np.array(p, float), ndc, win)
    return out


def f(values):
    return np.array([float(v) for v in np.asarray(values).flat]).reshape(np.shape(values))


@pytest.mark.parametrize("nr", [1, 4, 12, 17, 22])  # xy, xz, yz, xz, yz
def test_students_against_independent_reference(nr):
    st = BY_NR[nr]
    ref = reference(st.b, st.h, [float(c) for c in st.camera],
                    [float(st.xwmin), float(st.xwmax), float(st.ywmin), float(st.ywmax)],
                    float(st.near), float(st.far),
                    {k: [float(c) for c in p] for k, p in st.points.items()})
    sol = solve(st)
    assert np.allclose(f(sol.matrices["WC_VC"]), ref["WC_VC"], atol=1e-12)
    assert np.allclose(f(sol.matrices["VC_NC"]), ref["VC_NC"], atol=1e-12)
    for name in ("P1", "P2"):
        vc, ndc, win = ref[name]
        p = sol.points[name]
        assert np.allclose(f(p.vc), vc, atol=1e-12)
        assert np.allclose(f(p.nc[:3]), ndc, atol=1e-12)
        assert np.allclose(f(p.dc[:3]), win, atol=1e-9)


def test_hand_worked_values_student_1():
    """Beuselinck, camera (5, 3, 0): worked by hand from the formulas."""
    sol = solve(BY_NR[1])
    r34 = sp.sqrt(34)
    assert list(sol.view.n) == [5 * r34 / 34, 3 * r34 / 34, 0]
    assert list(sol.view.u) == [0, 0, -1]
    assert (sol.s_z, sol.t_z) == (sp.Rational(-17, 13), sp.Rational(-60, 13))
    # P1 = (1,1,1): VC = R·(P - C) = (-1, (−3·(−4)+5·(−2))/√34, (5·(−4)+3·(−2))/√34)
    assert list(sol.points["P1"].vc) == [-1, 2 / r34, -26 / r34, 1]
    assert sol.points["P1"].nc[1] == sp.Rational(-9, 52)
    assert sol.closest == "P2"


def test_student_12_cursus_lands_outside_the_cube():
    """CONVENTIONS.md: the syllabus literally, yz camera → NC z = 1.716 for student 12."""
    sol = solve(BY_NR[12], "cursus")
    assert float(sol.points["P1"].nc[2]) == pytest.approx(1.716, abs=5e-4)
    assert not sol.points["P1"].inside
    assert sol.points["P1"].violations[0].axis == "z"
    assert [n.code for n in sol.notes] == ["cursus_yz_mismatch"]


def test_exact_and_float_agree_for_the_whole_class():
    for st in TABLE.students:
        for conv in ("opengl", "cursus", "kijkrichting"):
            ex, fl = solve(st, conv), solve(st, conv, exact=False)
            for key in ex.matrices:
                assert np.allclose(f(ex.matrices[key]), fl.matrices[key], rtol=1e-12, atol=1e-12)
            for name in ("P1", "P2"):
                assert np.allclose(f(ex.points[name].dc), fl.points[name].dc, rtol=1e-12)
                assert ex.points[name].inside == fl.points[name].inside
            assert ex.closest == fl.closest


# ---------------------------------------------------------------- properties
def det3(R):
    return np.linalg.det(np.asarray(R, float)[:3, :3])


@SETTINGS
@given(students)
def test_rotation_is_orthonormal_with_the_right_handedness(st):
    cursus_det = 1 if st.plane == "yz" else -1
    for conv, det in (("opengl", 1), ("cursus", cursus_det), ("kijkrichting", -1)):
        R = np.asarray(solve(st, conv, exact=False).matrices["R"], float)[:3, :3]
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert det3(R) == pytest.approx(det)


@SETTINGS
@given(students)
def test_exact_rotation_determinant(st):
    R = sp.Matrix(solve(st).matrices["R"][:3, :3].tolist())
    assert sp.simplify(R.det()) == 1
    assert sp.simplify(R * R.T - sp.eye(3)) == sp.zeros(3)


@SETTINGS
@given(students)
def test_camera_maps_to_the_vc_origin_and_the_origin_onto_the_negative_z_axis(st):
    sol = solve(st, exact=False)
    view = sol.matrices["WC_VC"]
    assert np.allclose(view @ np.array([*map(float, st.camera), 1]), [0, 0, 0, 1], atol=1e-12)
    o = view @ np.array([0, 0, 0, 1.0])
    dist = float(sp.sqrt(sum(c * c for c in st.camera)))
    assert np.allclose(o, [0, 0, -dist, 1], atol=1e-12)


@SETTINGS
@given(students)
def test_vc_nc_is_the_glfrustum_formula(st):
    sol = solve(st, exact=False)
    window = [float(v) for v in (st.xwmin, st.xwmax, st.ywmin, st.ywmax)]
    ref = reference(st.b, st.h, [1.0, 0, 0], window, float(st.near), float(st.far), {})["VC_NC"]
    assert np.allclose(sol.matrices["VC_NC"], ref, rtol=1e-12, atol=1e-12)


@SETTINGS
@given(students)
def test_near_maps_to_minus_one_far_to_plus_one_and_window_corners_to_the_cube(st):
    m = solve(st, exact=False).matrices["VC_NC"]
    n, fa = float(st.near), float(st.far)
    for depth, z_nc in ((n, -1), (fa, 1)):
        for x, y in ((st.xwmin, st.ywmin), (st.xwmax, st.ywmax)):
            k = depth / n   # the window scales with depth along the frustum's edges
            clip = m @ np.array([float(x) * k, float(y) * k, -depth, 1])
            ndc = clip[:3] / clip[3]
            assert ndc[2] == pytest.approx(z_nc, abs=1e-9)
            assert abs(abs(ndc[0]) - 1) < 1e-9 and abs(abs(ndc[1]) - 1) < 1e-9


@SETTINGS
@given(students)
def test_points_inside_the_frustum_land_in_the_cube_and_the_viewport(st):
    sol = solve(st, exact=False)
    rng = np.random.default_rng(st.b * 1000 + st.h)
    n, fa = float(st.near), float(st.far)
    inv = np.linalg.inv(sol.matrices["WC_VC"])
    for _ in range(10):
        depth = rng.uniform(n, fa)
        k = depth / n
        x = rng.uniform(float(st.xwmin), float(st.xwmax)) * k
        y = rng.uniform(float(st.ywmin), float(st.ywmax)) * k
        wc = inv @ np.array([x, y, -depth, 1])
        m = sol.matrices
        p = run_point("P", wc, m["WC_VC"], m["VC_PC"], m["PC_NC"], m["NC_DC"])
        assert p.inside
        assert np.all(np.abs(p.nc[:3]) <= 1 + 1e-9)
        assert -1e-6 <= p.dc[0] <= st.b + 1e-6 and -1e-6 <= p.dc[1] <= st.h + 1e-6
        assert 0 <= p.dc[2] <= 1


@SETTINGS
@given(students)
def test_cursus_agrees_with_opengl_on_pc_nc_dc_for_xy_and_xz(st):
    gl = solve(st, "opengl", exact=False)
    cu = solve(st, "cursus", exact=False)
    for name in ("P1", "P2"):
        a, b = gl.points[name], cu.points[name]
        if st.plane in ("xy", "xz"):
            assert np.allclose(b.vc[2], -a.vc[2])
            assert np.allclose(b.pc_h, -a.pc_h)
            for space in ("pc", "nc", "dc"):
                if getattr(a, space) is not None:
                    assert np.allclose(getattr(a, space), getattr(b, space), rtol=1e-9, atol=1e-9)
    if st.plane == "yz":
        assert any(n.code == "cursus_yz_mismatch" for n in cu.notes)


@SETTINGS
@given(any_sign_students)
def test_kijkrichting_agrees_with_opengl_on_nc_and_dc_everywhere(st):
    gl = solve(st, "opengl", exact=False)
    kr = solve(st, "kijkrichting", exact=False)
    for name in ("P1", "P2"):
        a, b = gl.points[name], kr.points[name]
        assert (a.nc is None) == (b.nc is None)
        if a.nc is not None:
            assert np.allclose(a.nc, b.nc, rtol=1e-9, atol=1e-9)
            assert np.allclose(a.dc, b.dc, rtol=1e-9, atol=1e-9)
        assert a.inside == b.inside
    assert gl.closest == kr.closest


@SETTINGS
@given(any_sign_students)
def test_cursus_flags_negative_coordinates_it_cannot_handle(st):
    sol = solve(st, "cursus", exact=False)
    flagged = any(n.code == "cursus_quadrant" for n in sol.notes)
    den = {"xy": 0, "xz": 2, "yz": 2}[st.plane]
    assert flagged == (st.camera[den] < 0)
    if not flagged:   # then the literal R is the syllabus's intended one
        gl = solve(st, "opengl", exact=False).matrices["R"]
        intended = gl if st.plane == "yz" else np.diag([1, 1, -1, 1]) @ gl
        assert np.allclose(sol.matrices["R"], intended, atol=1e-12)


def test_float_rounding_in_the_camera_plane_is_still_no_projection():
    """1.2/0.4 in floats leaves h ≈ 2e-16 for a point in the camera's plane."""
    row = {"nr": "1", "naam": "T", "b": "450", "h": "957", "x": "1.2", "y": "0.0", "z": "0.4",
           "xwmin": "-1", "xwmax": "1", "ywmin": "-1", "ywmax": "1", "near": "1", "far": "10",
           "p1": "1.6;0;-0.8", "p2": "1;1;1"}
    st = parse_table(",".join(row) + "\n" + ",".join(row.values()) + "\n").students[0]
    assert solve(st).points["P1"].pc is None          # exact: h = 0 exactly
    assert solve(st, exact=False).points["P1"].pc is None


def test_point_in_the_camera_plane_has_no_projection():
    row = {"nr": "1", "naam": "X", "b": "100", "h": "100", "x": "3", "y": "0", "z": "4",
           "xwmin": "-1", "xwmax": "1", "ywmin": "-1", "ywmax": "1", "near": "1", "far": "10",
           "p1": "7;0;1", "p2": "1;1;1"}
    header = ",".join(row)
    st = parse_table(header + "\n" + ",".join(row.values()) + "\n").students[0]
    for exact in (True, False):
        sol = solve(st, exact=exact)
        p1 = sol.points["P1"]
        assert p1.pc is None and p1.nc is None and p1.dc is None and not p1.inside
        assert sol.closest == "P2"
        assert any(n.code == "no_projection" for n in sol.notes)


# ---------------------------------------------------------------- GL's other calls
@SETTINGS
@given(students)
def test_look_at_at_the_origin_is_the_exercise_view_matrix(st):
    cam = tuple(float(c) for c in st.camera)
    assert np.allclose(pl.look_at(cam), solve(st, exact=False).matrices["WC_VC"], atol=1e-12)
    # a shifted target: the same as looking at the origin from eye - target, then translating
    target = (0.5, -1.0, 2.0)
    eye = tuple(c + t for c, t in zip(cam, target))
    shifted = pl.look_at(eye, target) @ pl.translation(*target)
    assert np.allclose(shifted, pl.look_at(cam), atol=1e-12)


def test_rotation_is_glrotate():
    r = pl.rotation(90, 0, 0, 1)
    assert np.allclose(r @ [1, 0, 0, 1], [0, 1, 0, 1])        # x onto y, right-handed
    r = pl.rotation(30, 1, 2, 3)
    assert np.allclose(r[:3, :3] @ r[:3, :3].T, np.eye(3)) and np.isclose(np.linalg.det(r), 1)
    assert np.allclose(r[:3, :3] @ np.array([1, 2, 3]), [1, 2, 3])   # the axis stays


def test_symmetric_frustum_is_gluperspective():
    m = pl.symmetric_frustum(90, 2.0, 1.0, 10.0)
    assert np.allclose(m[0, 0], 0.5) and np.allclose(m[1, 1], 1.0)   # cot(45°)/aspect, cot(45°)
    assert np.allclose(m, pl.frustum(-2.0, 2.0, -1.0, 1.0, 1.0, 10.0))


def test_float_callers_never_import_sympy(loaded_after):
    """The wheel, the GL worker and the command line's parser use floats only: they are
    spared sympy's import (a fifth of a second), which the sheets' start-up overlaps."""
    code = ("from viewcalc import cli, pipeline as pl\n"
            "from viewcalc.wheel import transforms\n"
            "cli.build_parser()\n"
            "m = pl.product(pl.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 5.0), "
            "pl.look_at((1.0, 2.0, 3.0)),\n"
            "               pl.viewport_matrix(500.0, 400.0))\n"
            "assert m.dtype == float and pl.sqrt(4.0) == 2.0 and not pl.is_exact(2.0)\n")
    assert loaded_after(code, ("sympy",)) == set()
    # and once sympy is there, the same functions are exact
    assert pl.viewport_matrix(sp.Integer(500), sp.Integer(400))[0, 0] == 250
    assert pl.is_exact(pl.sqrt(sp.Integer(34)))
