"""Copied numbers (issue 10 item 4): a report that fits another student's row is flagged with
the evidence; honest reports never are, also where rows share numbers (7 and 9 DeSmedt/DeWit
share camera and window; 14/24 and 15/23 share cameras)."""
import csv
import json

import numpy as np
import pytest
import yaml

from grading_support import pipeline_from, right_values, student
from viewcalc.cli import main
from viewcalc.grading.copies import MIN_EVIDENCE, CopyCheck
from viewcalc.grading.grade import CONVENTION_ORDER
from viewcalc.grading.submission import to_form
from viewcalc.table import read_table

TABLE = read_table()
CHECK = CopyCheck([(s, "") for s in TABLE.students])


def test_a_report_copied_from_a_neighbour_is_flagged_with_the_evidence():
    copied = right_values(student(7))  # DeSmedt's right answers, handed in by 8 DeSmet
    d = CHECK.check(copied, student(8))
    assert d is not None and d.code == "copied"
    assert (d.params["nr"], d.params["naam"], d.params["table"]) == (7, "DeSmedt", "")
    assert d.params["fit"] == d.params["given"] == 19  # every item but closest compared
    assert d.params["own"] < d.params["fit"] / 2 and len(d.items) >= MIN_EVIDENCE


@pytest.mark.parametrize("convention", CONVENTION_ORDER)
def test_copied_in_any_convention_and_from_a_row_that_shares_numbers(convention):
    # 9 DeWit copies 7 DeSmedt: same camera and window, so T, R, M, T_n, S_n, VC fit both
    d = CHECK.check(right_values(student(7), convention), student(9))
    assert d is not None and d.params["nr"] == 7
    assert not {"T", "R", "WC_VC", "P1.VC", "P2.VC"} & set(d.items)  # shared: no evidence


def test_a_partly_copied_report_is_flagged_with_fewer_items():
    own, other = right_values(student(12)), right_values(student(11))
    partly = dict(own) | {k: other[k] for k in ("VC_PC", "T_n", "S_n", "PC_NC", "VC_NC",
                                                "NC_DC", "P1.DC", "P2.DC")}
    d = CHECK.check(partly, student(12))
    assert d is not None and d.params["nr"] == 11
    assert MIN_EVIDENCE <= len(d.items) <= 8 and d.params["own"] > d.params["fit"] - 8
    fewer = dict(own) | {k: other[k] for k in ("T_n", "S_n", "PC_NC")}
    assert CHECK.check(fewer, student(12)) is None  # three items are no evidence


@pytest.mark.parametrize("convention", CONVENTION_ORDER)
def test_no_false_flags_on_the_class_s_honest_reports(convention):
    for st in TABLE.students:
        assert CHECK.check(right_values(st, convention), st) is None, st.label


@pytest.mark.parametrize("start, slip", [
    ("WC_VC", lambda v: v["T"] @ v["R"]),  # T·R, carried on
    ("VC_PC", lambda v: v["VC_PC"].T),  # transposed, carried on
])
def test_no_false_flags_on_honest_mistakes_carried_forward(start, slip):
    for st in TABLE.students:
        v = right_values(st)
        v[start] = slip(v)
        assert CHECK.check(pipeline_from(v, st, start), st) is None, st.label


def test_empty_or_trivial_reports_are_not_flagged():
    assert CHECK.check({}, student(3)) is None
    assert CHECK.check({"T": np.eye(4), "R": np.eye(4), "closest": "P1"}, student(3)) is None


def _write(tmp_path, name, values, who):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(to_form(values, who)))
    return str(path)


def test_grade_shows_the_flag_in_feedback_json_and_klas_csv(tmp_path, capsys):
    subs = [_write(tmp_path, "08.yaml", right_values(student(7)), 8),
            _write(tmp_path, "09.yaml", right_values(student(9)), 9)]
    out = tmp_path / "out"
    assert main(["grade", *subs, "--out", str(out), "--no-pdf"]) == 0
    md = (out / "08-DeSmet.md").read_text()
    assert "Deze getallen horen bij de gegevens van 7 DeSmedt: 19 van 19 items" in md
    data = json.loads((out / "08-DeSmet.json").read_text())
    flag = next(d for d in data["diagnoses"] if d["code"] == "copied")
    assert "7 DeSmedt" in flag["text"]
    rows = {r["nr"]: r for r in csv.DictReader((out / "klas.csv").open(newline=""))}
    assert rows["8"]["kopie"] == "7 DeSmedt: 19 van 19 items" and rows["9"]["kopie"] == ""
    assert not any(d["code"] == "copied"
                   for d in json.loads((out / "09-DeWit.json").read_text())["diagnoses"])


def test_grade_copies_from_another_years_table(tmp_path, capsys):
    new = tmp_path / "2026.csv"
    assert main(["table", "new", "--count", "24", "--seed", "5", "--out", str(new)]) == 0
    last_year = next(s for s in TABLE.students if s.nr == 12)
    sub = _write(tmp_path, "12.yaml", right_values(last_year), 12)  # last year's public report
    out = tmp_path / "out"
    assert main(["grade", sub, "--table", str(new), "--out", str(out), "--no-pdf",
                 "--lang", "en"]) == 0
    assert "numbers belong to the data of" not in (out / "12-Student012.md").read_text()
    assert main(["grade", sub, "--table", str(new), "--copies-from", TABLE.source,
                 "--out", str(out), "--no-pdf", "--lang", "en"]) == 0
    md = (out / "12-Student012.md").read_text()
    assert "These numbers belong to the data of 12 Kindt of students.csv: 19 of 19 items" in md
