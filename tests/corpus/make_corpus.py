"""Make the report corpus: one report per student of the bundled table, each in one style,
typeset by the real tools, with its truth (reading-shared.md).

    .venv/bin/python tests/corpus/make_corpus.py            # every report
    .venv/bin/python tests/corpus/make_corpus.py --only 01-latex-bmatrix --only 07-latex-table

Writes ``tests/corpus/reports/<id>.pdf`` and ``<id>.truth.json``; ``items`` in the truth are
exactly the numbers the report prints, as printed (a deliberate mistake as printed).  Needs
pdflatex; LibreOffice, Octave and the pip packages of ``scripts/corpus-tools.sh`` for the
other styles.  The reports are committed; regenerate them only to change them (pdflatex's PDFs
come out byte-identical, LibreOffice's carry the date they were made).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import random
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from printed import exact_items, printed_items  # noqa: E402
from student_work import work  # noqa: E402
from viewcalc.solution import solve  # noqa: E402
from viewcalc.table import read_table  # noqa: E402

REPORTS = HERE / "reports"
SHUFFLED = HERE / "shuffled"

#: The reports: (student nr, style, convention, options), every student at least once (7 also
#: on one page, for the phone photo).  ``style`` is ``tool-layout``; the options are
#: :func:`printed.printed_items`'s, ``mistakes`` :mod:`student_work`'s and ``lang``.
SPECS = [
    (1, "latex-bmatrix", "opengl", {"decimals": 4}),
    (2, "latex-pmatrix", "cursus", {"decimals": 3, "mistakes": ["forgot_divide"]}),
    (4, "latex-array", "kijkrichting", {"decimals": 5, "mistakes": ["tr_order"]}),
    (7, "latex-table", "opengl", {"decimals": 4, "mistakes": ["closest_inverted"]}),
    (7, "latex-compact", "opengl", {"decimals": 3, "point_size": 3, "items": [
        "WC_VC", "VC_NC", "NC_DC", "P1.VC", "P1.PC", "P1.NC", "P1.DC", "P2.VC", "P2.PC", "P2.NC",
        "P2.DC", "closest"]}),
    (5, "latex-table_t", "cursus", {"decimals": 2, "point_size": 3}),
    (8, "latex-frac", "opengl", {"decimals": 4, "exact": True}),
    (10, "latex-chain", "cursus", {"decimals": 4, "mistakes": ["single_entry"]}),
    (13, "latex-english", "opengl", {"decimals": 6, "lang": "en", "r3": True,
                                     "mistakes": ["viewport_homogeneous"]}),
    (16, "latex-lower", "kijkrichting", {"decimals": 3, "keep_zeros": False,
                                         "mistakes": ["transposed"]}),
    (19, "latex-arrow", "opengl", {"decimals": 4, "dc2": True, "mistakes": ["degrees_radians"]}),
    (14, "latex-sidebyside", "cursus", {"decimals": 4, "mistakes": ["coarse_rounding"]}),
    (11, "latex-enline", "opengl", {"decimals": 4, "vp3": True,
                                    "mistakes": ["mixed_conventions"]}),
    (3, "docx-above", "cursus", {"decimals": 4}),
    (6, "docx-caption", "opengl", {"decimals": 4, "comma": True, "minus": "\u2212",
                                   "mistakes": ["forgot_divide"]}),
    (12, "docx-tabs", "opengl", {"decimals": 6}),
    (15, "docx-omml", "kijkrichting", {"decimals": 3, "r3": True}),
    (18, "octave-short", "opengl", {"mistakes": ["viewport_homogeneous"]}),
    (20, "octave-long", "cursus", {"dc2": True}),
    (17, "octave-short", "kijkrichting", {"r3": True, "vp3": True}),
    (21, "latex-frac", "cursus", {"decimals": 3, "exact": True, "lmodern": True}),
    (22, "numpy-print", "opengl", {"mistakes": ["tr_order"]}),
    (23, "numpy-repr", "kijkrichting", {"r3": True}),
    (24, "numpy-jupyter", "cursus", {"dc2": True, "mistakes": ["degrees_radians"]}),
    (9, "odt-odt", "cursus", {"decimals": 4, "comma": True, "dc2": True,
                              "mistakes": ["closest_inverted"]}),
]


#: Reports made again with their numbers shuffled over the same layout (READING.md's test that
#: identity never comes from values): written to ``shuffled/<id>-shuffled.pdf``.
SHUFFLE = ("01-latex-bmatrix", "03-docx-above")


def shuffled(printed: dict, seed: int) -> dict:
    """The same items and shapes, the numbers of all of them permuted among their places."""
    places = [(item, r, c) for item, v in printed.items() if item != "closest"
              for r, row in enumerate(v) for c in (range(len(row)) if isinstance(row, list)
                                                   else [None])]
    texts = [printed[i][r] if c is None else printed[i][r][c] for i, r, c in places]
    random.Random(seed).shuffle(texts)
    out = json.loads(json.dumps(printed))
    for (i, r, c), t in zip(places, texts):
        if c is None:
            out[i][r] = t
        else:
            out[i][r][c] = t
    return out


def theta_text(student, convention: str, spec: dict):
    """(tan θ, θ in degrees) as a student of the syllabus's §5.4 writes them, else None."""
    if convention == "opengl":
        return None
    theta = solve(student, convention, exact=False).view.theta
    return theta.formula, f"{math.degrees(theta.radians):.2f}"


def make(spec_row, table, shuffle: bool = False) -> dict:
    nr, style, convention, options = spec_row
    student = next(s for s in table.students if s.nr == nr)
    tool, layout = style.split("-", 1)
    spec = dict(options, layout=layout, style=style, convention=convention)
    rid = f"{nr:02d}-{style}"
    values = work(student, convention, spec.get("mistakes", ()))
    exact_values = exact_items(student, convention) if spec.get("exact") else None
    printed = printed_items(values, spec, exact_values)
    folder = REPORTS
    if shuffle:
        printed, rid, folder = shuffled(printed, nr), f"{rid}-shuffled", SHUFFLED
    pdf = folder / f"{rid}.pdf"
    if tool == "latex":
        import latex_report
        tex = latex_report.build(spec, student, printed, theta_text(student, convention, spec))
        latex_report.compile_pdf(tex, pdf)
        tool_name = "pdflatex"
    elif tool in ("docx", "odt"):
        import office_report
        office_report.build(spec, student, printed, pdf)
        tool_name = "libreoffice"
    elif tool in ("octave", "numpy"):
        import numpy_report
        import octave_report
        module = octave_report if tool == "octave" else numpy_report
        printed = module.build(spec, student, values, list(printed), pdf)
        tool_name = "octave" if tool == "octave" else "ipython" if layout == "jupyter" else "numpy"
    else:
        raise ValueError(f"unknown tool {tool}")
    truth = {"id": rid, "style": style, "tool": tool_name, "student": nr, "naam": student.naam,
             "convention": convention, "lang": spec.get("lang", "nl"),
             "mistakes": list(spec.get("mistakes", ())), "items": printed}
    if shuffle:
        truth["shuffled_from"] = rid[:-len("-shuffled")]
    write_json(folder / f"{rid}.truth.json", truth)
    return truth


def write_json(path: Path, data) -> None:
    tmp = path.with_suffix(".tmp")
    text = json.dumps(data, ensure_ascii=False, indent=1)
    # innermost lists (a row, a point) on one line each, so a truth file reads as the report
    text = re.sub(r'\[\s*((?:"[^"]*",\s*)*"[^"]*")\s*\]',
                  lambda m: json.dumps(json.loads(f"[{m.group(1)}]"), ensure_ascii=False), text)
    tmp.write_text(text + "\n", encoding="utf-8")
    os.replace(tmp, path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", action="append", default=[], help="report id (repeatable)")
    args = ap.parse_args(argv)
    REPORTS.mkdir(parents=True, exist_ok=True)
    SHUFFLED.mkdir(exist_ok=True)
    table = read_table(None)
    for row in SPECS:
        rid = f"{row[0]:02d}-{row[1]}"
        if args.only and rid not in args.only:
            continue
        make(row, table)
        print(rid)
        if rid in SHUFFLE:
            make(row, table, shuffle=True)
            print(f"{rid}-shuffled")
    return 0


if __name__ == "__main__":
    sys.exit(main())
