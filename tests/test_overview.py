"""The class overview (klasoverzicht) on a generated class whose mistakes are known: the counts
are the schedule's, the flags name exactly the copier and the mixer, and the PDF is one real
page (pdflatex, pdftotext), the same bytes when made twice."""
import json
import re
import subprocess
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import yaml

from grading_support import pipeline_from, right_values
from viewcalc.cli import main
from viewcalc.neutralise import markdown
from viewcalc.grading.overview import class_overview, histogram
from viewcalc.grading.submission import to_form
from viewcalc.table import read_table

STUDENTS = read_table().students
CONVENTIONS = ("opengl", "cursus", "kijkrichting")


def _tr(v, st):
    v["WC_VC"] = v["T"] @ v["R"]
    return pipeline_from(v, st, "WC_VC")


def _transposed(v, st):
    v["VC_PC"] = v["VC_PC"].T
    return pipeline_from(v, st, "VC_PC")


def _no_divide(v, st):
    v["P1.PC"] = v["P1.PC_h"]
    return v


SLIPS = {"tr_order": _tr, "transposed": _transposed, "forgot_divide": _no_divide}


def make_class(folder, n=36):
    """``n`` reports: the class's students in turn, each in a convention; every third one with
    a named slip (in turn T·R, transposed M_p, no divide); report 4 copies student 7's numbers;
    report 10 mixes conventions; one file that cannot be read. Returns the paths and what was
    scheduled."""
    paths, schedule = [], Counter()
    for i in range(n):
        st = STUDENTS[i % len(STUDENTS)]
        conv = "opengl" if st.plane == "yz" else CONVENTIONS[i % 3]  # yz cursus: a remark
        v = right_values(st, conv)
        if i % 3 == 2:
            code = list(SLIPS)[(i // 3) % 3]
            v = SLIPS[code](v, st)
            schedule[code] += 1
        who = st.nr
        if i == 4:
            v, who = right_values(STUDENTS[6]), 8  # DeSmedt's numbers, handed in by DeSmet
        if i == 10:
            other = right_values(st, "kijkrichting")
            v = right_values(st) | {"VC_PC": other["VC_PC"]}
        path = folder / f"s{i:03d}.yaml"
        path.write_text(yaml.safe_dump(to_form(v, who)))
        paths.append(str(path))
    bad = folder / "kapot.yaml"
    bad.write_text("student: [unclosed\n")
    return paths + [str(bad)], schedule


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class")
    paths, schedule = make_class(folder)
    out = folder / "out"
    code = main(["grade", *paths, "--out", str(out), "--no-pdf"])
    return out, schedule, code


def test_the_overview_counts_what_the_class_was_made_with(graded):
    out, schedule, code = graded
    assert code == 2  # the unreadable file
    data = json.loads((out / "klasoverzicht.json").read_text())
    assert data["graded"] == 36 and len(data["not_graded"]) == 1
    assert "kapot.yaml" in data["not_graded"][0]["source"]
    mistakes = {m["code"]: m for m in data["mistakes"]}
    for code_, k in schedule.items():
        assert mistakes[code_]["students"] == k, code_
    assert set(mistakes["tr_order"]["items"]) >= {"WC_VC"}
    assert set(mistakes["forgot_divide"]["items"]) == {"P1.PC"}
    assert sum(data["scores"]["histogram"]["counts"]) == 36
    for item, counts in data["items"].items():
        assert sum(counts.values()) == 36, item
    assert data["items"]["P1.PC"]["wrong"] >= schedule["forgot_divide"]
    assert data["items"]["T"]["correct"] == 35  # all but the copier's
    assert sum(g["n"] for g in data["groups"]["plane"].values()) == 36
    assert sum(g["n"] for g in data["groups"]["convention"].values()) == 36
    plane_tr = sum(next((m["students"] for m in g["mistakes"] if m["code"] == "tr_order"), 0)
                   for g in data["groups"]["plane"].values())
    assert plane_tr == schedule["tr_order"]


def test_the_flags_name_exactly_the_copier_and_the_mixer(graded):
    out, _, _ = graded
    data = json.loads((out / "klasoverzicht.json").read_text())
    flags = {(f["nr"], flag["code"]) for f in data["flagged"] for flag in f["flags"]}
    assert flags == {(8, "copied"), (STUDENTS[10].nr, "mixed_conventions")}
    md = (out / "klasoverzicht.md").read_text()
    assert "**8 DeSmet**: " + markdown("getallen van 7 DeSmedt: 19 van 19 items") in md
    assert "T·R in plaats van R·T" in md and markdown("kapot.yaml") in md


def test_histogram_bins_of_one_point_the_last_closed():
    assert histogram([0, 0.5, 24.5, 25, 25], 25) == {
        "edges": list(range(26)), "counts": [2] + [0] * 23 + [3]}
    assert class_overview([])["graded"] == 0


def test_the_pdf_is_one_page_says_what_it_shows_and_is_reproducible(tmp_path, graded):
    folder = tmp_path / "few"
    folder.mkdir()
    paths, _ = make_class(folder, n=12)
    outs = []
    for k in (1, 2):
        out = tmp_path / f"out{k}"
        assert main(["grade", *paths[:-1], "--out", str(out), "--lang", "en"]) == 0
        outs.append(out / "klasoverzicht.pdf")
    assert outs[0].read_bytes() == outs[1].read_bytes()
    info = subprocess.run(["pdfinfo", str(outs[0])], capture_output=True, text=True).stdout
    assert re.search(r"^Pages: +1$", info, re.M)
    text = subprocess.run(["pdftotext", "-layout", str(outs[0]), "-"], capture_output=True,
                          text=True).stdout
    for words in ("Class overview, part 1", "12 reports graded", "Students flagged",
                  "8 DeSmet", "numbers of 7 DeSmedt", "Named mistakes", "xz-plane"):
        assert words in text, words


def test_the_pdf_bars_are_coloured_by_verdict(tmp_path):
    """The item chart on the page: a report with a wrong P1.PC gives a red bar segment."""
    folder = tmp_path / "c"
    folder.mkdir()
    paths, _ = make_class(folder, n=6)
    out = tmp_path / "out"
    assert main(["grade", *paths[:-1], "--out", str(out)]) == 0
    subprocess.run(["pdftoppm", "-png", "-r", "60", str(out / "klasoverzicht.pdf"),
                    str(tmp_path / "page")], check=True)
    from PIL import Image
    page = np.asarray(Image.open(tmp_path / "page-1.png").convert("RGB")).astype(int)
    red = (page[..., 0] > 180) & (page[..., 1] < 90) & (page[..., 2] < 90)
    green = (page[..., 1] > 130) & (page[..., 0] < 80) & (page[..., 2] < 100)
    assert red.sum() > 20 and green.sum() > 2000


def test_hostile_names_print_as_typed_in_the_overview(tmp_path):
    lines = Path(read_table().source).read_text().splitlines()
    hostile = {"7": r"\input{/etc/passwd}", "8": "Ünïcødé & $x$ #_%"}
    rows = [lines[0]] + [",".join([r.split(",")[0], hostile.get(r.split(",")[0],
                                                                 r.split(",")[1])]
                                  + r.split(",")[2:]) for r in lines[1:]]
    table = tmp_path / "t.csv"
    table.write_text("\n".join(rows) + "\n")
    sub = tmp_path / "8.yaml"
    st7 = read_table(table).students[6]
    sub.write_text(yaml.safe_dump(to_form(right_values(st7), 8)))
    out = tmp_path / "out"
    assert main(["grade", str(sub), "--table", str(table), "--out", str(out)]) == 0
    text = subprocess.run(["pdftotext", "-layout", str(out / "klasoverzicht.pdf"), "-"],
                          capture_output=True, text=True).stdout
    assert r"\input{/etc/passwd}" in text and "Ünïcødé & $x$ #_%" in text
