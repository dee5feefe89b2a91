"""Benchmark: grade 500 generated submissions (target < 10 s on the 2-core CI machine).

The submissions are YAML files written to a temporary folder: the class's 24
students in turn, each in one of the three conventions, every other one with
a mistake carried forward (T·R, a transposed matrix, no perspective divide, …).
They are graded through the real command line (``viewcalc.cli.main`` in this
process: ``viewcalc grade *.yaml --out DIR --no-pdf``), so the figure includes
reading and bounds-checking every file, solving each student in three
conventions, diagnosing, and writing Markdown, JSON and the class CSV
atomically.  PDFs (pdflatex, ~0.3 s each) are left out; their cost is printed
separately for a handful.

    .venv/bin/python benchmarks/bench_grade.py [N]
"""
from __future__ import annotations

import contextlib
import io
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from viewcalc.cli import main
from viewcalc.grading import items as it
from viewcalc.grading.submission import to_form
from viewcalc.solution import solve
from viewcalc.table import read_table

TARGET_SECONDS = 10.0
CONVENTIONS = ("opengl", "cursus", "kijkrichting")


def _values(st, convention: str, mistake: int) -> dict:
    sol = solve(st, convention, exact=False)
    v = it.expected_values(sol)
    if mistake == 1:
        v["WC_VC"] = v["T"] @ v["R"]
        for p, res in sol.points.items():
            v[f"{p}.VC"] = v["WC_VC"] @ np.asarray(res.wc, dtype=float)
    elif mistake == 2:
        v["VC_PC"] = v["VC_PC"].T
    elif mistake == 3:
        v["P1.PC"] = v["P1.PC_h"]
    return v


def main_bench(n: int = 500) -> float:
    students = read_table().students
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        paths = []
        for i in range(n):
            st = students[i % len(students)]
            values = _values(st, CONVENTIONS[i % 3], (i // 2) % 4 if i % 2 else 0)
            path = folder / f"s{i:04d}.yaml"
            path.write_text(yaml.safe_dump(to_form(values, st.nr)))
            paths.append(str(path))
        out = folder / "out"
        started, cpu = time.perf_counter(), time.process_time()
        with contextlib.redirect_stdout(io.StringIO()):
            code = main(["grade", *paths, "--out", str(out), "--no-pdf"])
        seconds, cpu = time.perf_counter() - started, time.process_time() - cpu
        assert code == 0, code
        rows = (out / "klas.csv").read_text().count("\n") - 1
        assert rows == n, rows
        print(f"graded {n} submissions (files, real CLI, Markdown+JSON+CSV, no PDF) in "
              f"{seconds:.2f} s ({cpu:.2f} CPU-s, load average {os.getloadavg()[0]:.1f}) = "
              f"{1000 * seconds / n:.1f} ms each "
              f"(target < {TARGET_SECONDS:g} s): "
              f"{'OK' if seconds < TARGET_SECONDS else 'TOO SLOW'}")

        few = paths[:4]
        started = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):
            main(["grade", *few, "--out", str(folder / "pdf")])
        pdf_seconds = time.perf_counter() - started
        print(f"with PDF feedback: {len(few)} submissions in {pdf_seconds:.2f} s "
              f"({pdf_seconds / len(few):.2f} s each, pdflatex in parallel on all cores)")
    return seconds


if __name__ == "__main__":
    main_bench(int(sys.argv[1]) if len(sys.argv) > 1 else 500)
