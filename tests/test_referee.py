"""The referee on a real OSMesa context (never skipped: no context is a failure).

The GL work always runs in a worker process (``verify_students`` / ``run_isolated``), so
this pytest process never fixes PyOpenGL's platform for the GLUT tests.
"""
import dataclasses
import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest

from viewcalc.referee import verify_students
from viewcalc.referee.judge import judge, solutions_of
from viewcalc.referee.probe import probe_of
from viewcalc.referee.worker import run_isolated
from viewcalc.table import parse_table, read_table

TABLE = read_table()
BY_NR = {s.nr: s for s in TABLE.students}
VIEWCALC = [sys.executable, "-m", "viewcalc"]


@pytest.fixture(scope="module")
def class_readings():
    """GL's numbers for the whole class table, from one worker and one context."""
    return run_isolated([probe_of(s) for s in TABLE.students])


@pytest.fixture(scope="module")
def class_verifications():
    return verify_students(TABLE.students)


def test_the_context_is_mesa_llvmpipe(class_readings):
    assert "llvmpipe" in class_readings.renderer
    assert re.search(r"Mesa \d+\.\d+", class_readings.version)


def test_all_24_students_agree_with_opengl(class_verifications):
    assert sorted(class_verifications) == list(range(1, 25))
    for nr, v in class_verifications.items():
        assert v.ok, (nr, [c for c in v.checks if not c.ok])
        names = {c.name for c in v.checks}
        assert {"modelview", "projection", "viewport", "feedback P1", "feedback P2",
                "pixel P1", "pixel P2", "kijkrichting", "kijkrichting GL"} <= names
        # cursus relations hold for every class camera (all coordinates positive)
        assert {"cursus", "cursus GL"} <= names


def test_mesa_is_float32_close_but_never_exact(class_verifications):
    """GL is a real, independent computation: deviations ~1e-7, never all zero."""
    devs = [v.max_deviation for v in class_verifications.values()]
    assert max(devs) < 1e-6
    assert all(d > 1e-9 for d in devs)


def test_matrices_come_back_transposed_to_the_engine_layout(class_readings):
    """Row-major after the transpose: the translation sits in the last column."""
    for s, r in zip(TABLE.students, class_readings.readings):
        mv, proj = np.array(r.modelview), np.array(r.projection)
        assert np.allclose(mv[3], [0, 0, 0, 1])
        assert np.allclose(proj[3], [0, 0, -1, 0])
        camera = np.array([float(c) for c in s.camera] + [1.0])
        assert np.allclose(mv @ camera, [0, 0, 0, 1], atol=1e-5)  # the camera is the VC origin
        assert r.viewport == (0, 0, s.b, s.h) and r.depth_range == (0.0, 1.0)


def _pixels_for(coord):
    """⌊coord⌋, or either neighbour when coord is (a float rounding of) an integer."""
    k = round(coord)
    return {k - 1, k} if abs(coord - k) < 1e-9 else {math.floor(coord)}


def test_gl_lights_the_pixel_dc_falls_in_with_dc_z_as_depth(class_readings):
    """Straight on GL's numbers: one pixel (⌊x_DC⌋, ⌊y_DC⌋), row 0 at the bottom."""
    on_an_edge = 0
    for s, r in zip(TABLE.students, class_readings.readings):
        sol = solutions_of(s)["opengl"]
        for name, p in sol.points.items():
            assert p.inside
            x, y, z = (float(c) for c in p.dc[:3])
            [lit] = r.pixels[name]
            assert lit.x in _pixels_for(x) and lit.y in _pixels_for(y)
            on_an_edge += len(_pixels_for(x)) + len(_pixels_for(y)) > 2
            assert abs(lit.depth - z) < 1e-6
            assert np.allclose(r.feedback[name], (x, y, z), rtol=1e-6, atol=1e-5)
    assert on_an_edge >= 1  # student 4's P1 has x_DC = 125 exactly: GL lights 125


def test_stamp_for_the_answer_sheets(class_verifications):
    v = class_verifications[1]
    assert re.fullmatch(r"gecontroleerd met Mesa [\d.]+ llvmpipe, grootste afwijking "
                        r"\d(\.\d)?e-\d+", v.stamp())
    assert v.stamp("en").startswith("checked with Mesa ")
    assert json.loads(json.dumps(v.to_dict(), allow_nan=False))["gl"] == v.gl_name


# ---------------------------------------------------------------- a wrong engine is caught
def _perturbed(solutions, key, i, j, relative):
    sol = solutions["opengl"]
    m = sol.matrices[key].copy()
    m[i, j] += relative * max(1.0, abs(m[i, j]))
    return dict(solutions, opengl=dataclasses.replace(sol, matrices={**sol.matrices, key: m}))


@pytest.mark.parametrize("key, check", [("WC_VC", "modelview"), ("VC_NC", "projection"),
                                        ("NC_DC", "viewport")])
def test_a_perturbed_matrix_is_caught(class_readings, key, check):
    s, reading = TABLE.students[6], class_readings.readings[6]
    solutions = solutions_of(s)
    r = class_readings
    assert judge(solutions, reading, r.renderer, r.version).ok
    wrong = judge(_perturbed(solutions, key, 1, 3, 1e-4), reading, r.renderer, r.version)
    failed = [c.name for c in wrong.checks if not c.ok]
    assert failed == [check]
    assert 5e-5 < next(c.max_dev for c in wrong.checks if c.name == check) < 2e-4
    # well below the tolerance, float noise is not a disagreement
    assert judge(_perturbed(solutions, key, 1, 3, 1e-9), reading, r.renderer, r.version).ok


def test_a_wrong_display_coordinate_is_caught_by_feedback_and_pixel(class_readings):
    s, reading = TABLE.students[0], class_readings.readings[0]
    solutions = solutions_of(s)
    sol = solutions["opengl"]
    p1 = sol.points["P1"]
    dc = p1.dc.copy()
    dc[0] += 1.0  # one pixel to the right
    wrong = dict(solutions, opengl=dataclasses.replace(
        sol, points={**sol.points, "P1": dataclasses.replace(p1, dc=dc)}))
    v = judge(wrong, reading, class_readings.renderer, class_readings.version)
    failed = {c.name: c for c in v.checks if not c.ok}
    assert set(failed) >= {"feedback P1", "pixel P1"}
    assert failed["pixel P1"].detail["problem"] == "wrong_pixel"
    assert "feedback P2" not in failed and "pixel P2" not in failed


# ---------------------------------------------------------------- clipping
CLIP_TABLE = """nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far,p1,p2
1,Opzij,500,500,5,3,0,-2,3,-1.5,2.5,2,15,1;1;1,100;0;0
2,Achter,400,300,0,3,4,-1.5,2.5,-2,3,2,14,1;1;1,0;6;8
3,Voorbij,300,300,3,0,4,-2,2,-1.5,2.5,3,12,1;1;1,-30;0;-40
4,Dichtbij,300,300,3,0,4,-2,2,-1.5,2.5,3,12,1;1;1,2.4;0;3.2
"""


def test_points_outside_the_frustum_are_clipped_in_gl_too():
    """Beside the window, behind the camera, beyond far, before near: GL gives no feedback
    vertex and lights no pixel, exactly as the engine says; P1 inside still is drawn."""
    students = parse_table(CLIP_TABLE, "<clip>").students
    readings = run_isolated([probe_of(s) for s in students])
    verifications = verify_students(students)
    for s, r in zip(students, readings.readings):
        sol = solutions_of(s)["opengl"]
        assert sol.points["P1"].inside and r.feedback["P1"] is not None
        assert len(r.pixels["P1"]) == 1
        assert not sol.points["P2"].inside
        assert r.feedback["P2"] is None and r.pixels["P2"] == []
        v = verifications[s.nr]
        assert v.ok, [c for c in v.checks if not c.ok]
        fb = next(c for c in v.checks if c.name == "feedback P2")
        assert fb.detail["gl_clipped"] and not fb.detail["engine_inside"]


def test_two_points_on_one_pixel_are_each_found():
    """The points are drawn together, each in a colour of its own; where the second covers the
    first, the first is drawn again alone: each still has its own pixel and depth."""
    good = probe_of(BY_NR[1])
    same = dataclasses.replace(good, nr=2, points={"P1": good.points["P1"],
                                                   "P2": good.points["P1"]})
    r_good, r_same = run_isolated([good, same]).readings
    assert len(r_good.pixels["P1"]) == len(r_good.pixels["P2"]) == 1
    assert r_good.pixels["P1"] != r_good.pixels["P2"]
    assert r_same.pixels["P1"] == r_same.pixels["P2"] == r_good.pixels["P1"]


def test_one_failing_probe_does_not_spoil_the_others():
    good = probe_of(BY_NR[1])
    broken = dataclasses.replace(good, nr=2, points={"P1": (1.0, 1.0), "P2": (2.0, 1.0, -1.0, 1.0)})
    readings = run_isolated([good, broken, dataclasses.replace(good, nr=3)])
    assert [r.error is None for r in readings.readings] == [True, False, True]
    assert readings.readings[2].feedback == readings.readings[0].feedback
    sols = solutions_of(BY_NR[1])
    v = judge(sols, readings.readings[1], readings.renderer, readings.version)
    assert not v.ok and v.checks[0].detail["error"]


# ---------------------------------------------------------------- the command
def run(args, env=None):
    return subprocess.run(VIEWCALC + args, capture_output=True, text=True, env=env)


def test_verify_all_text_exit_0():
    done = run(["verify", "--all"])
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("→ in overeenstemming met OpenGL") == 24
    assert "Oordeel: 24/24 studenten in overeenstemming met OpenGL" in done.stdout
    assert "llvmpipe" in done.stdout and "Mesa" in done.stdout
    assert "cursus wijkt af van OpenGL" in done.stdout


def test_verify_english_lists_the_yz_departure_of_student_12():
    done = run(["verify", "--student", "12", "--lang", "en"])
    assert done.returncode == 0, done.stderr
    assert "Verdict: 1/1 students agree with OpenGL" in done.stdout
    assert "P1 NC: " in done.stdout and "z = 1.716 (OpenGL 0.6478)" in done.stdout
    assert "Camera in the yz-plane" in done.stdout


def test_verify_json_shape():
    done = run(["verify", "--student", "1", "--student", "Kindt", "--format", "json"])
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert [o["nr"] for o in out] == [1, 12]
    for o in out:
        assert {"nr", "naam", "renderer", "version", "gl", "ok", "max_deviation", "checks",
                "departures"} <= set(o)
        assert o["ok"] and 0 < o["max_deviation"] < 1e-6
        for c in o["checks"]:
            assert set(c) == {"name", "max_dev", "ok", "tolerance", "detail"}
            assert c["max_dev"] <= c["tolerance"]
        assert [d["convention"] for d in o["departures"]] == ["cursus", "kijkrichting"]
    kindt_cursus = out[1]["departures"][0]
    assert kindt_cursus["notes"][0]["code"] == "cursus_yz_mismatch"
    nc = next(d for d in kindt_cursus["differences"] if d["item"] == "P1.NC")
    z = next(e for e in nc["entries"] if e["at"] == "z")
    assert z["relation"] == "differs" and z["other"] > 1 and -1 <= z["opengl"] <= 1


def test_exit_1_when_the_engine_disagrees_with_opengl():
    """Fault injection in a child process: a viewport matrix off by 0.1 %."""
    code = ("import sys, viewcalc.solution as s\n"
            "orig = s.viewport_matrix\n"
            "s.viewport_matrix = lambda *a, **k: orig(*a, **k) * 1.001\n"
            "from viewcalc.cli import main\n"
            "sys.exit(main(['verify', '--student', '3']))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    assert "AFWIJKING" in done.stdout
    assert "Oordeel: 1/1 studenten NIET in overeenstemming met OpenGL: 3 Caerlen" in done.stdout


def test_exit_2_on_a_bad_table(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text(CLIP_TABLE.replace("3,0,4,-2,2", "3,0,4,2,-2", 1))
    done = run(["verify", "--all", "--table", str(bad)])
    assert done.returncode == 2
    assert done.stdout == "" and "rij 4" in done.stderr and "xwmin" in done.stderr


def test_exit_3_without_a_working_osmesa(broken_osmesa_env):
    """No OSMesa context (see the fixture): exit 3, and what to install."""
    env = broken_osmesa_env
    done = run(["verify", "--student", "1"], env=env)
    assert done.returncode == 3, (done.stdout, done.stderr)
    assert done.stdout == ""
    assert "geen OpenGL-context" in done.stderr and "apt-get install libosmesa6" in done.stderr
    # the library entry point raises the same, from its worker process
    code = ("from viewcalc.referee import verify_students, ContextError\n"
            "from viewcalc.table import read_table\n"
            "try:\n    verify_students(read_table().students[:1])\n"
            "except ContextError as e:\n    print('ContextError', e)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert done.stdout.startswith("ContextError") and "libosmesa6" in done.stdout


def test_probes_on_a_callers_context_leave_its_state_as_it_was():
    """The sheets' GL worker runs the probes on its picture context: afterwards that context
    is still open and current, with the caller's clear colour, depth test and point size."""
    code = (
        "import json\n"
        "from viewcalc.glcontext import OffscreenContext\n"
        "from viewcalc.referee.glrun import run_probes\n"
        "from viewcalc.referee.probe import probe_of\n"
        "from viewcalc.table import read_table\n"
        "ctx = OffscreenContext(64, 48)\n"
        "from OpenGL import GL\n"
        "def state():\n"
        "    return [list(map(float, GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE))),\n"
        "            int(GL.glGetIntegerv(GL.GL_DEPTH_FUNC)),\n"
        "            float(GL.glGetFloatv(GL.GL_POINT_SIZE)),\n"
        "            bool(GL.glIsEnabled(GL.GL_DEPTH_TEST)), bool(GL.glIsEnabled(GL.GL_BLEND))]\n"
        "GL.glClearColor(1, 1, 1, 1); GL.glDepthFunc(GL.GL_LESS); GL.glPointSize(8)\n"
        "GL.glEnable(GL.GL_BLEND)\n"
        "before = state()\n"
        "readings = run_probes([probe_of(s) for s in read_table().students[:3]], ctx)\n"
        "after = state()\n"
        "ctx.resize(64, 48); GL.glClear(GL.GL_COLOR_BUFFER_BIT)\n"
        "red = int(ctx.read_rgba()[0, 0, 0])\n"
        "print(json.dumps([before, after, len(readings.readings), red]))\n")
    from viewcalc.glcontext import worker_env

    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=worker_env(), check=True)
    before, after, count, red = json.loads(done.stdout)
    assert after == before and count == 3
    assert red == 255, "the caller's white clear colour still clears its buffer"
