"""Grading: full marks in every convention, each named mistake recognised, follow-through credit.

Every mistaken submission is built from the engine's right answers with one
mistake applied by the code below (independently of viewcalc.grading), the
later stages recomputed from it as a careful student would.
"""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st_

from grading_support import pipeline_from, right_values, student
from strategies import students
from viewcalc.grading.diagnose import rotation_form
from viewcalc.grading.grade import grade
from viewcalc.grading.score import Weights
from viewcalc.grading.submission import Submission
from viewcalc.solution import solve

# one student per plane and a second xy and yz (θ never 45°, cos/sin never "round")
STUDENTS = (1, 4, 12, 19, 22)
CONVENTIONS = ("opengl", "cursus", "kijkrichting")
TOTAL = Weights().total


def graded(values, st):
    return grade(Submission("test", str(st.nr), values), st)


def verdicts(g) -> dict:
    return {r.item: r.verdict for r in g.items}


def codes(g) -> set:
    return {d.code for d in g.diagnoses}


# ---------------------------------------------------------------- full marks
@pytest.mark.parametrize("nr", range(1, 25))
@pytest.mark.parametrize("convention", CONVENTIONS)
def test_right_answers_score_full_marks_in_every_convention(nr, convention):
    st = student(nr)
    g = graded(right_values(st, convention), st)
    assert g.score == g.max == TOTAL
    assert set(verdicts(g).values()) == {"correct"}
    # the convention reported explains every item (xy/xz: cursus and kijkrichting coincide)
    assert g.matched[g.convention] == len(verdicts(g))
    assert right_values(st, g.convention).keys() == right_values(st, convention).keys()
    expected_remarks = ({"yz_literal_near"} if (st.plane == "yz" and convention == "cursus")
                        else set())
    assert codes(g) == expected_remarks


@settings(max_examples=25, deadline=None)
@given(st=students, convention=st_.sampled_from(CONVENTIONS))
def test_random_students_right_answers_full_marks(st, convention):
    sol = solve(st, convention, exact=False)
    if not all(p.projected for p in sol.points.values()):
        return  # a point in the camera's plane: PC/NC/DC do not exist
    g = graded(right_values(st, convention), st)
    assert g.score == g.max


def test_nothing_given_scores_zero_and_everything_missing():
    st = student(12)
    g = graded({}, st)
    assert g.score == 0 and set(verdicts(g).values()) == {"missing"}


# ---------------------------------------------------------------- named mistakes
def forgot_divide(v, st):
    v = dict(v)
    v["P1.PC"] = v["P1.PC_h"]  # PC written down without dividing by h, then carried on
    return pipeline_from(v, st, "PC"), {"P1.PC": "forgot_divide"}


def forgot_divide_in_nc(v, st):
    v = dict(v)
    del v["P1.PC"]
    v["P1.NC"] = v["PC_NC"] @ v["P1.PC_h"]
    v["P1.DC"] = v["NC_DC"] @ v["P1.NC"]
    return v, {"P1.NC": "forgot_divide"}


def viewport_homogeneous(v, st):
    v = dict(v)
    v["P2.DC"] = v["NC_DC"] @ (v["VC_NC"] @ v["P2.VC"])
    return v, {"P2.DC": "viewport_homogeneous"}


def tr_order(v, st):
    v = dict(v)
    v["WC_VC"] = v["T"] @ v["R"]
    return pipeline_from(v, st, "WC_VC"), {"WC_VC": "tr_order"}


def transposed(v, st):
    v = dict(v)
    v["VC_PC"] = v["VC_PC"].T.copy()
    return pipeline_from(v, st, "VC_PC"), {"VC_PC": "transposed"}


def single_entry(v, st):
    v = dict(v)
    m = v["NC_DC"].copy()
    m[1, 3] += 17  # h/2 copied wrongly
    v["NC_DC"] = m
    return v, {"NC_DC": "single_entry"}


def degrees_radians(v, st):
    """cos θ and sin θ taken of θ in degrees with the calculator in radians."""
    v = dict(v)
    theta = solve(st, "opengl", exact=False).view.theta
    cos, sin = math.cos(theta.radians), math.sin(theta.radians)
    wrong_cos, wrong_sin = math.cos(theta.degrees), math.sin(theta.degrees)
    R = v["R"].copy()
    for index, e in np.ndenumerate(R[:3, :3]):
        if abs(abs(e) - cos) < 1e-9:  # e = ±cos θ
            R[index] = e / cos * wrong_cos
        elif abs(abs(e) - sin) < 1e-9:
            R[index] = e / sin * wrong_sin
    assert not np.allclose(R, v["R"])
    v["R"] = R
    return pipeline_from(v, st, "R"), {"R": "degrees_radians"}


def closest_inverted(v, st):
    v = dict(v)
    v["closest"] = {"P1": "P2", "P2": "P1"}[v["closest"]]
    return v, {"closest": "closest_inverted"}


def coarse_rounding(v, st):
    v = dict(v)
    v["R"] = np.array([[float(f"{e:.2g}") for e in row] for row in v["R"]])
    v["P1.NC"] = np.array([float(f"{e:.1g}") for e in v["P1.NC"]])
    return v, {"R": "coarse_rounding", "P1.NC": "coarse_rounding"}


MISTAKES = (forgot_divide, forgot_divide_in_nc, viewport_homogeneous, tr_order, transposed,
            single_entry, degrees_radians, closest_inverted, coarse_rounding)


@pytest.mark.parametrize("nr", STUDENTS)
@pytest.mark.parametrize("convention", CONVENTIONS)
@pytest.mark.parametrize("mistake", MISTAKES, ids=lambda f: f.__name__)
def test_each_named_mistake_is_recognised(mistake, convention, nr):
    st = student(nr)
    right = right_values(st, convention)
    values, wrong = mistake(right, st)
    g = graded(values, st)
    v = verdicts(g)
    for item, code in wrong.items():
        assert v[item] == "wrong", (item, g.item(item))
        assert g.item(item).mistakes == (code,), (item, g.item(item).mistakes)
        assert any(d.code == code and item in d.items for d in g.diagnoses)
    # everything else is right or follows through; nothing else is blamed
    for item, verdict in v.items():
        if item not in wrong:
            assert verdict in ("correct", "follow_through", "missing"), (item, g.item(item))
            assert g.item(item).mistakes == ()
    assert codes(g) - {"yz_literal_near"} == set(wrong.values())
    assert g.convention in ((convention, "cursus") if convention == "kijkrichting"
                            else (convention,))
    lost = sum(r.weight * (1 - r.credit) for r in g.items if r.item in wrong)
    missing = sum(r.weight for r in g.items if r.verdict == "missing")
    assert g.score == pytest.approx(g.max - lost - missing)


def test_partial_credit_for_typo_and_rounding_follows_the_weights():
    st = student(1)
    values, _ = single_entry(right_values(st), st)
    g = graded(values, st)
    nc_dc = g.item("NC_DC")
    assert nc_dc.credit == 0.5 and g.score == g.max - 0.5 * nc_dc.weight
    assert nc_dc.wrong_cells.sum() == 1 and nc_dc.wrong_cells[1, 3]
    assert nc_dc.params["cell"] == (1, 3)
    strict = Weights(partial={"follow_through": 1.0, "single_entry": 0.0, "coarse_rounding": 0.0})
    assert grade(Submission("t", "1", values), st, weights=strict).score == g.max - nc_dc.weight


def test_rotation_form_is_the_engines_R_at_the_true_angle():
    for st in (student(nr) for nr in range(1, 25)):
        theta = solve(st, "opengl", exact=False).view.theta.radians
        for conv in CONVENTIONS:
            R = np.array(solve(st, conv, exact=False).matrices["R"], dtype=float)
            assert np.allclose(rotation_form(st.plane, conv, math.cos(theta), math.sin(theta)), R)


def test_yz_literal_near_is_a_convention_with_a_remark_not_a_loss():
    st = student(12)  # camera (0, 2, 5): NC z = 1.716 in the syllabus's literal reading
    g = graded(right_values(st, "cursus"), st)
    assert g.convention == "cursus" and g.score == g.max
    remark = next(d for d in g.diagnoses if d.code == "yz_literal_near")
    assert set(remark.items) == {"P1.NC", "P2.NC"}
    assert abs(right_values(st, "cursus")["P1.NC"][2]) > 1


def test_mixing_conventions_is_flagged():
    st = student(1)
    values = right_values(st, "opengl")
    values["VC_PC"] = right_values(st, "cursus")["VC_PC"]  # the syllabus's M_p with gluLookAt's R
    values = pipeline_from(values, st, "VC_PC")
    g = graded(values, st)
    assert g.convention == "opengl"
    assert g.item("VC_PC").verdict == "correct" and g.item("VC_PC").convention == "cursus"
    mixed = next(d for d in g.diagnoses if d.code == "mixed_conventions")
    assert "VC_PC" in mixed.items
    assert g.item("P1.PC_h").verdict == "follow_through"


# ---------------------------------------------------------------- follow-through
@pytest.mark.parametrize("nr", STUDENTS)
def test_follow_through_from_own_wrong_matrix(nr):
    st = student(nr)
    values = right_values(st)
    m = values["VC_PC"].copy()
    m[2, 2:] *= 1.1  # s_z and t_z miscalculated, then computed on consistently
    values["VC_PC"] = m
    values = pipeline_from(values, st, "VC_PC")
    g = graded(values, st)
    assert g.item("VC_PC").verdict == "wrong"
    for p in ("P1", "P2"):
        for s in ("PC_h", "PC", "NC", "DC"):
            r = g.item(f"{p}.{s}")
            assert r.verdict in ("follow_through", "correct"), (p, s, r)
        assert g.item(f"{p}.PC_h").basis.startswith("VC_PC*")
    assert g.item("closest").verdict in ("correct", "follow_through")
    assert g.score == g.max - g.item("VC_PC").weight


def test_follow_through_from_own_wrong_point():
    st = student(4)
    values = right_values(st)
    values["P2.VC"] = values["P2.VC"] + np.array([0.5, 0, 0, 0])  # a slip in VC, then consistent
    g = graded(pipeline_from(values, st, "VC"), st)
    assert g.item("P2.VC").verdict == "wrong"
    for s in ("PC_h", "PC", "NC", "DC"):
        assert g.item(f"P2.{s}").verdict == "follow_through"
        assert g.item(f"P1.{s}").verdict == "correct"
    assert g.item("P2.PC").basis == "PC_h*/h"
    assert g.item("P2.PC_h").basis == "VC_PC·VC*"


def test_closest_follows_from_own_nc():
    st = student(1)
    values = right_values(st)
    z1, z2 = values["P1.NC"][2], values["P2.NC"][2]
    values["P1.NC"] = values["P1.NC"].copy()
    values["P2.NC"] = values["P2.NC"].copy()
    values["P1.NC"][2], values["P2.NC"][2] = z2, z1  # NC z swapped, conclusion drawn from them
    values["closest"] = "P1" if z2 < z1 else "P2"
    g = graded(values, st)
    assert g.item("closest").verdict == "follow_through"


def test_no_follow_through_for_trivial_values():
    st = student(12)
    values = right_values(st)
    values["R"] = np.eye(4)  # rotation left out
    values["WC_VC"] = values["R"] @ values["T"]
    values["VC_PC"] = np.eye(4)  # projection left out: PC_h = VC carried unchanged
    values["P1.PC_h"] = values["P1.VC"]
    values["P2.VC"] = np.zeros(4)  # zeros carried on
    values["P2.PC_h"] = np.zeros(4)
    g = graded(values, st)
    assert g.item("WC_VC").verdict == "wrong"
    assert g.item("P1.PC_h").verdict == "wrong"
    assert g.item("P2.PC_h").verdict == "wrong"


def test_three_by_three_forms_are_accepted():
    st = student(19)
    values = right_values(st)
    values["R"] = values["R"][:3, :3]
    values["NC_DC"] = values["NC_DC"][np.ix_([0, 1, 3], [0, 1, 3])]  # §3.3's form
    values["P1.DC"] = values["P1.DC"][:2]
    values["P2.NC"] = values["P2.NC"][:3]
    g = graded(values, st)
    assert g.score == g.max


def test_dc_tolerance_is_half_a_pixel():
    st = student(1)
    values = right_values(st)
    values["P1.DC"] = np.round(values["P1.DC"][:2])  # whole pixels: right
    values["P2.DC"] = values["P2.DC"][:2] + np.array([0.8, 0])
    g = graded(values, st)
    assert g.item("P1.DC").verdict == "correct"
    assert g.item("P2.DC").verdict == "wrong"
