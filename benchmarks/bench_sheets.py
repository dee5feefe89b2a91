"""Times viewcalc's documents against bare pdflatex on the very same ``.tex`` files, in one run.

1. ``viewcalc sheets --all`` (24 sheets with pictures + the answer key), the README's
   command, against bare pdflatex on the ``.tex`` files one untimed run kept
   (``--keep-tex``: the whole documents, preamble included), with the same number of
   parallel jobs (default: one more than the cores), the same command line and
   environment (:mod:`viewcalc.latex.runner`).  Every timed run's PDFs are checked
   byte-identical to the untimed run's.  Target: at most 0.75 × bare pdflatex, the
   preamble's format cached (issue 13).  The first run after a TeX Live update (no
   format yet: it is built during the run) is a separate figure.
2. ``viewcalc grade`` of 24 submissions with their feedback PDFs against bare pdflatex
   on those feedback documents (the same jobs as ``grade``: the cores).  Target: 0.75×.

Prints the best of ``--runs`` runs of each side, their ratio, and the median of the
runs' own ratios (each viewcalc run against the bare run right after it).  The cache
is a fresh ``XDG_CACHE_HOME`` of the benchmark's own.
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import yaml

from viewcalc.grading import items as it
from viewcalc.grading import report
from viewcalc.grading.batch import grade_files
from viewcalc.grading.submission import to_form
from viewcalc.latex import runner
from viewcalc.sheets.build import default_jobs
from viewcalc.solution import solve
from viewcalc.table import read_table

TARGET = 0.75


def timed(args: list, env: dict) -> float:
    """``python -m viewcalc ARGS``: its wall time."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "viewcalc", *args], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def time_bare_latex(docs: list[Path], jobs: int) -> float:
    """pdflatex once per ``.tex`` (each in its own directory), ``jobs`` at a time."""
    def run(tex: Path) -> None:
        subprocess.run(runner.command(tex.name), cwd=tex.parent, env=runner.environment(),
                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, check=True)

    start = time.perf_counter()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(run, docs))
    return time.perf_counter() - start


def compare(name: str, runs: int, ours, bare) -> None:
    """``ours()`` and ``bare()`` in turn, ``runs`` times; prints the figures."""
    t_ours, t_bare = [], []
    for _ in range(runs):
        t_ours.append(ours())
        t_bare.append(bare())
    best_o, best_b = min(t_ours), min(t_bare)
    paired = statistics.median(o / b for o, b in zip(t_ours, t_bare))
    print(f"{name}: {best_o:.2f} s, bare pdflatex {best_b:.2f} s; ratio best/best "
          f"{best_o / best_b:.2f}, median of pairs {paired:.2f} (target <= {TARGET})")


def submissions(folder: Path, n: int = 24) -> list[str]:
    """``n`` answer forms (the class in turn; every other one with T·R for R·T)."""
    students = read_table().students
    paths = []
    for i in range(n):
        st = students[i % len(students)]
        values = it.expected_values(solve(st, "opengl", exact=False))
        if i % 2:
            values["WC_VC"] = values["T"] @ values["R"]
        path = folder / f"s{i:02d}.yaml"
        path.write_text(yaml.safe_dump(to_form(values, st.nr)))
        paths.append(str(path))
    return paths


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=default_jobs())
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp, "cache")
        env = dict(os.environ, XDG_CACHE_HOME=str(cache))
        formats = cache / "viewcalc" / "formats"
        jobs = ["--jobs", str(args.jobs)]
        # the .tex files (and pictures) once, untimed: copying them out is not the user's work
        reference, keep = Path(tmp, "reference"), Path(tmp, "tex")
        timed(["sheets", "--all", "--out", str(reference), "--keep-tex", str(keep), *jobs], env)
        pdfs = sorted(p.name for p in reference.glob("*.pdf"))
        assert len(pdfs) == 25, "expected 24 sheets and the key"
        docs = sorted(keep.glob("*/*.tex"))
        count = iter(range(10 ** 6))

        def sheets(first: bool = False) -> float:
            if first:  # as after a TeX Live update: the format is made during the run
                shutil.rmtree(formats, ignore_errors=True)
            out = Path(tmp, f"out{next(count)}")
            seconds = timed(["sheets", "--all", "--out", str(out), *jobs], env)
            # byte-identical PDFs: bare LaTeX compiled the very documents viewcalc made
            assert all((out / p).read_bytes() == (reference / p).read_bytes() for p in pdfs)
            return seconds

        print(f"jobs: {args.jobs}, runs: {args.runs} (best of each)")
        compare("viewcalc sheets --all (24 sheets + key), format cached", args.runs, sheets,
                lambda: time_bare_latex(docs, args.jobs))
        compare("viewcalc sheets --all, first run after a TeX Live update (format built)",
                max(3, args.runs // 3), lambda: sheets(first=True),
                lambda: time_bare_latex(docs, args.jobs))

        # the grader: 24 submissions, their feedback PDFs
        forms = Path(tmp, "forms")
        forms.mkdir()
        paths = submissions(forms)
        feedback = Path(tmp, "feedback-tex")
        for i, outcome in enumerate(grade_files(paths, read_table())):
            work = feedback / f"{i:02d}"
            work.mkdir(parents=True)
            (work / "feedback.tex").write_text(report.latex(outcome.grade), encoding="utf-8")
        feedback_docs = sorted(feedback.glob("*/*.tex"))
        cores = os.cpu_count() or 1
        compare(f"viewcalc grade, 24 submissions with feedback PDFs ({cores} jobs)", args.runs,
                lambda: timed(["grade", *paths, "--out", str(Path(tmp, f"g{next(count)}"))],
                              env),
                lambda: time_bare_latex(feedback_docs, cores))


if __name__ == "__main__":
    main()
