"""Benchmark: the class overview for 500 graded submissions (target < 5 s beyond the grading).

Grades 500 generated submissions in this process (the same mix as bench_grade.py: the class's
24 students in turn, three conventions, every other one with a mistake carried forward), then
times :func:`viewcalc.grading.overview_pdf.write_overview` alone: the numbers, the JSON and
Markdown, matplotlib's import and two plots, and one pdflatex run. Prints wall time and CPU
time (this process's and pdflatex's): on a loaded machine the CPU time is the figure to trust.

    .venv/bin/python benchmarks/bench_overview.py [N] [RUNS]
"""
from __future__ import annotations

import resource
import sys
import tempfile
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).parent))
from bench_grade import CONVENTIONS, _values  # noqa: E402

from viewcalc.grading import batch  # noqa: E402
from viewcalc.grading.submission import to_form  # noqa: E402
from viewcalc.table import read_table  # noqa: E402

TARGET_SECONDS = 5.0


def _cpu() -> float:
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def main_bench(n: int = 500, runs: int = 3) -> float:
    table = read_table()
    students = table.students
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        paths = []
        for i in range(n):
            st = students[i % len(students)]
            path = folder / f"s{i:04d}.yaml"
            path.write_text(yaml.safe_dump(to_form(
                _values(st, CONVENTIONS[i % 3], (i // 2) % 4 if i % 2 else 0), st.nr)))
            paths.append(str(path))
        outcomes = batch.grade_files(paths, table)
        wall, cpu = [], []
        for run in range(runs):
            started, started_cpu = time.perf_counter(), _cpu()
            from viewcalc.grading.overview_pdf import write_overview  # first run: the imports

            error = write_overview(outcomes, folder / f"out{run}")
            wall.append(time.perf_counter() - started)
            cpu.append(_cpu() - started_cpu)
            assert error is None and (folder / f"out{run}" / "klasoverzicht.pdf").exists(), error
    first = wall[0]
    print(f"overview of {n} graded submissions: first run (with matplotlib's import) "
          f"{first:.2f} s wall, {cpu[0]:.2f} CPU-s; later runs best {min(wall[1:] or wall):.2f} s "
          f"wall, {min(cpu[1:] or cpu):.2f} CPU-s (target < {TARGET_SECONDS:g} s): "
          f"{'OK' if first < TARGET_SECONDS else 'TOO SLOW'}")
    return first


if __name__ == "__main__":
    main_bench(int(sys.argv[1]) if len(sys.argv) > 1 else 500,
               int(sys.argv[2]) if len(sys.argv) > 2 else 3)
