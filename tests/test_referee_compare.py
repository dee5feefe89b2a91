"""The referee's pure half: comparisons, tolerances, relations and words, without GL.

Readings are built here by hand (from independently written formulas or from the
engine's numbers, then perturbed), so every verdict path is exercised.
"""
import dataclasses

import numpy as np
import pytest

from viewcalc.referee import compare, relations
from viewcalc.referee.compare import (check_feedback, check_pixel, frustum_condition,
                                      pixel_candidates, tolerance_of)
from viewcalc.referee.judge import judge, solutions_of
from viewcalc.referee.probe import Lit, Probe, Reading, Readings, probe_of
from viewcalc.referee.report import deviation_text, difference_text
from viewcalc.referee.verdict import CheckResult, Verification
from viewcalc.solution import PointResult
from viewcalc.table import parse_table, read_table

TABLE = read_table()
BY_NR = {s.nr: s for s in TABLE.students}
RENDERER, VERSION = "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Compatibility Profile) Mesa 22.3.6"


def point(dc, inside=True, nc=None):
    """A PointResult with only what the comparison reads."""
    nc = np.array(nc if nc is not None else [0.0, 0.0, 0.0, 1.0])
    return PointResult("P1", None, None, None, nc, nc, np.array(list(dc) + [1.0]),
                       () if inside else ("violation",))


def engine_reading(sol) -> Reading:
    """What a perfect GL would return: the engine's own numbers, GL's layout."""
    st = sol.student
    return Reading(
        nr=st.nr, modelview=sol.matrices["WC_VC"].tolist(),
        projection=sol.matrices["VC_NC"].tolist(), viewport=(0, 0, st.b, st.h),
        depth_range=(0.0, 1.0),
        feedback={k: tuple(p.dc[:3]) if p.inside else None for k, p in sol.points.items()},
        pixels={k: [Lit(int(p.dc[0]), int(p.dc[1]), float(p.dc[2]))] if p.inside else []
                for k, p in sol.points.items()})


# ---------------------------------------------------------------- pixels
@pytest.mark.parametrize("coord, size, pixels, may_be_dark", [
    (10.5, 64, {10}, False),
    (10.0, 64, {9, 10}, False),          # exactly on an edge: either side
    (10.003, 64, {9, 10}, False),        # within llvmpipe's 1/256 snapping
    (10.01, 64, {10}, False),
    (9.998, 64, {9, 10}, False),
    (0.0, 64, {0}, True),                # the other candidate, -1, is off the buffer
    (63.999, 64, {63}, True),
    (64.5, 64, set(), True),
])
def test_pixel_candidates(coord, size, pixels, may_be_dark):
    assert pixel_candidates(coord, size, 0.0) == (pixels, may_be_dark)


def test_pixel_check_verdicts():
    p = point((10.5, 20.5, 0.25))
    assert check_pixel("pixel P1", [Lit(10, 20, 0.25)], p, 64, 64, 1e-6).ok
    for lit, problem in [([Lit(11, 20, 0.25)], "wrong_pixel"), ([], "no_pixel"),
                         ([Lit(10, 20, 0.25), Lit(10, 21, 0.25)], "several_pixels")]:
        c = check_pixel("pixel P1", lit, p, 64, 64, 1e-6)
        assert not c.ok and c.detail["problem"] == problem
    deep = check_pixel("pixel P1", [Lit(10, 20, 0.25 + 1e-5)], p, 64, 64, 1e-6)
    assert not deep.ok and deep.max_dev == pytest.approx(1e-5)
    outside = point((10.5, 20.5, 0.25), inside=False, nc=[0.0, 0.0, 1.5, 1.0])
    assert check_pixel("pixel P1", [], outside, 64, 64, 1e-6).ok
    drawn = check_pixel("pixel P1", [Lit(10, 20, 0.25)], outside, 64, 64, 1e-6)
    assert drawn.detail["problem"] == "not_clipped_in_gl"


def test_feedback_check_verdicts():
    p = point((10.5, 20.5, 0.25))
    assert check_feedback("feedback P1", (10.5, 20.5, 0.25), p, 64, 64, 1e-6).ok
    off = check_feedback("feedback P1", (10.5 + 64e-5, 20.5, 0.25), p, 64, 64, 1e-6)
    assert not off.ok and off.max_dev == pytest.approx(1e-5)
    assert check_feedback("feedback P1", None, p, 64, 64, 1e-6).detail["problem"] == "clipped_in_gl"
    on_face = point((64.0, 20.5, 0.25), nc=[1.0, 0.0, 0.0, 1.0])
    assert check_feedback("feedback P1", None, on_face, 64, 64, 1e-6).ok  # either way on a face


# ---------------------------------------------------------------- tolerance
def test_frustum_condition():
    assert frustum_condition((-2, 2, -1, 1), 1, 3) == 2.0          # (f+n)/(f-n)
    assert frustum_condition((2.1, 2.2, -1, 1), 1, 30) == pytest.approx(43)  # narrow window
    assert frustum_condition((-2, 3, -1.5, 2.5), 2, 15) == pytest.approx(17 / 13)
    assert max(tolerance_of(s) for s in TABLE.students) < 2e-6


def test_deviation_is_relative_with_a_floor_of_one():
    assert compare.deviation([1000.001], [1000.0]) == pytest.approx(1e-6)
    assert compare.deviation([1e-6], [0.0]) == pytest.approx(1e-6)


def test_gl_viewport_matrix_is_written_independently_of_the_engine():
    m = compare.viewport_from_gl((0, 0, 600, 400), (0.0, 1.0))
    assert (m @ [0.4, 0.0, -1.0, 1.0]).tolist() == [420.0, 200.0, 0.0, 1.0]  # §3.3's example


# ---------------------------------------------------------------- the whole judgement
@pytest.mark.parametrize("nr", [1, 4, 12])
def test_a_perfect_gl_agrees_and_every_perturbation_is_caught(nr):
    sols = solutions_of(BY_NR[nr])
    good = engine_reading(sols["opengl"])
    v = judge(sols, good, RENDERER, VERSION)
    assert v.ok and v.max_deviation < 1e-12
    modelview = np.array(good.modelview)
    modelview[2, 3] *= 1 + 1e-4
    # for a yz camera the cursus R is gluLookAt's, so its M_WC,VC is held against GL's too
    modelview_checks = ["modelview", "cursus GL"] if BY_NR[nr].plane == "yz" else ["modelview"]
    cases = [
        (dataclasses.replace(good, modelview=modelview.tolist()), modelview_checks),
        (dataclasses.replace(good, viewport=(0, 0, BY_NR[nr].b + 1, BY_NR[nr].h)), ["viewport"]),
        (dataclasses.replace(good, feedback={**good.feedback, "P2": None}), ["feedback P2"]),
        (dataclasses.replace(good, pixels={**good.pixels, "P1": []}), ["pixel P1"]),
    ]
    for reading, expected in cases:
        failed = [c.name for c in judge(sols, reading, RENDERER, VERSION).checks if not c.ok]
        assert failed == expected
    error = judge(sols, Reading(nr=nr, error="GLError: boom"), RENDERER, VERSION)
    assert not error.ok and error.checks[0].detail["error"] == "GLError: boom"


def test_a_wrong_convention_relation_is_caught():
    sols = solutions_of(BY_NR[1])
    k = sols["kijkrichting"]
    p1 = k.points["P1"]
    nc = p1.nc.copy()
    nc[0] += 1e-6
    broken = dict(sols, kijkrichting=dataclasses.replace(
        k, points={**k.points, "P1": dataclasses.replace(p1, nc=nc)}))
    [check] = [c for c in relations.relation_checks(broken) if c.name == "kijkrichting"]
    assert not check.ok and check.detail["failed"] == ["P1 PC, NC, DC = OpenGL"]


# ---------------------------------------------------------------- cursus / kijkrichting
def _departure(nr_or_student, convention):
    sols = solutions_of(BY_NR[nr_or_student] if isinstance(nr_or_student, int) else nr_or_student)
    return relations.departure(sols[convention], sols["opengl"])


def test_cursus_xy_departs_only_in_n_and_the_signs_of_vc_z_and_pc_h():
    dep = _departure(1, "cursus")
    items = {d.item: d for d in dep.differences}
    assert set(items) == {"R", "WC_VC", "VC_PC", "VC_NC",
                          "P1.VC", "P1.PC_h", "P2.VC", "P2.PC_h"}
    assert all(e["relation"] == "negated" for d in dep.differences for e in d.entries)
    assert [e["at"] for e in items["P1.VC"].entries] == ["z"]
    assert [n.code for n in dep.notes] == ["cursus_left_handed"]


def test_cursus_yz_lands_outside_the_cube_and_says_why():
    dep = _departure(12, "cursus")
    items = {d.item: d for d in dep.differences}
    assert "R" not in items and "P1.VC" not in items     # R is gluLookAt's for yz
    z = next(e for e in items["P1.NC"].entries if e["at"] == "z")
    assert z["other"] == pytest.approx(1.716, abs=1e-3) and z["relation"] == "differs"
    assert items["P1.inside"].entries[0]["other"] is False
    assert [n.code for n in dep.notes] == ["cursus_yz_mismatch"]
    assert difference_text(items["P1.PC_h"], "nl").startswith("P1 PC_h: x, y tegengesteld; z = ")
    [check] = [c for c in relations.relation_checks(solutions_of(BY_NR[12])) if c.name == "cursus"]
    assert check.ok and "P1 NC z > 1" in check.detail["relations"]


def test_kijkrichting_never_departs_in_pc_nc_dc():
    for s in TABLE.students:
        items = {d.item for d in _departure(s, "kijkrichting").differences}
        assert not any(i.endswith((".PC", ".NC", ".DC", ".inside")) for i in items), s.nr


def test_no_cursus_relation_is_claimed_for_a_camera_in_the_wrong_quadrant():
    [s] = parse_table("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n"
                      "1,Negatief,400,400,4,0,-3,-2,2,-2,2,1,12\n").students
    sols = solutions_of(s)
    names = [c.name for c in relations.relation_checks(sols)]
    assert "cursus" not in names and "kijkrichting" in names
    dep = relations.departure(sols["cursus"], sols["opengl"])
    assert "cursus_quadrant" in [n.code for n in dep.notes]
    assert judge(sols, engine_reading(sols["opengl"]), RENDERER, VERSION).ok


# ---------------------------------------------------------------- plain data and words
def test_probe_and_reading_survive_json():
    probe = probe_of(BY_NR[7])
    assert Probe.from_dict(probe.to_dict()) == probe
    reading = engine_reading(solutions_of(BY_NR[7])["opengl"])
    back = Readings.from_dict(Readings(RENDERER, VERSION, [reading]).to_dict())
    assert back.readings[0].pixels == reading.pixels
    assert back.readings[0].feedback == {k: None if v is None else tuple(float(c) for c in v)
                                         for k, v in reading.feedback.items()}


def test_stamp_and_deviation_words():
    v = Verification(1, "Beuselinck", RENDERER, VERSION,
                     (CheckResult("modelview", 4.2e-7, True, 1e-6),))
    assert v.gl_name == "Mesa 22.3.6 llvmpipe"
    assert v.stamp() == "gecontroleerd met Mesa 22.3.6 llvmpipe, grootste afwijking 4e-7"
    assert v.stamp("en") == "checked with Mesa 22.3.6 llvmpipe, largest deviation 4e-7"
    assert deviation_text(0.0) == "0" and deviation_text(1.24e-6, 2) == "1.2e-6"
    bad = dataclasses.replace(v, checks=(CheckResult("modelview", 3e-3, False, 1e-6),))
    assert bad.stamp().startswith("NIET in overeenstemming met Mesa 22.3.6 llvmpipe")
