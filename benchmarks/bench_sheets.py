"""Times ``viewcalc sheets --all`` (24 sheets with pictures + the answer key) against the bare
pdflatex compilation of the very same ``.tex`` files (kept by one untimed run beforehand;
every timed run's PDFs are byte-identical to that run's), in the same run.

Targets (issue 4, this 2-core machine): the whole class < 15 s, and viewcalc's total at
most 1.3 × LaTeX's own time.  Both sides use the same number of parallel jobs (default:
one more than the cores), the same pdflatex command line and environment (viewcalc.latex).
Prints the best of ``--runs`` runs of each, their ratio, and the median of the runs' own
ratios (each viewcalc run against the bare LaTeX run right after it).
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from viewcalc import latex
from viewcalc.sheets.build import default_jobs


def viewcalc_sheets(out: Path, jobs: int, *extra: str) -> float:
    """``viewcalc sheets --all`` as the README runs it (plus ``--jobs``); its wall time."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "viewcalc", "sheets", "--all", "--out", str(out),
                    "--jobs", str(jobs), *extra], check=True)
    return time.perf_counter() - start


def time_bare_latex(keep: Path, jobs: int) -> float:
    """pdflatex once per kept ``.tex`` (each in its own directory), ``jobs`` at a time."""
    docs = sorted(keep.glob("*/*.tex"))

    def run(tex: Path) -> None:
        subprocess.run(latex.command(tex.name), cwd=tex.parent, env=latex.environment(),
                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, check=True)

    start = time.perf_counter()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(run, docs))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=default_jobs())
    args = parser.parse_args()
    t_viewcalc, t_latex = [], []
    with tempfile.TemporaryDirectory() as tmp:
        # the .tex files (and pictures) once, untimed: copying them out is not the user's work
        reference, keep = Path(tmp, "reference"), Path(tmp, "tex")
        viewcalc_sheets(reference, args.jobs, "--keep-tex", str(keep))
        pdfs = sorted(p.name for p in reference.glob("*.pdf"))
        assert len(pdfs) == 25, "expected 24 sheets and the key"
        for i in range(args.runs):
            out = Path(tmp, f"out{i}")
            t_viewcalc.append(viewcalc_sheets(out, args.jobs))
            t_latex.append(time_bare_latex(keep, args.jobs))
            # byte-identical PDFs: bare LaTeX compiled the very documents viewcalc made
            assert all((out / p).read_bytes() == (reference / p).read_bytes() for p in pdfs)
    best_v, best_l = min(t_viewcalc), min(t_latex)
    # each run's viewcalc against the bare LaTeX right after it: a shared machine's speed
    # drifts between runs, and the pairs' median is steadier than the ratio of two minima
    paired = statistics.median(v / lat for v, lat in zip(t_viewcalc, t_latex))
    print(f"jobs: {args.jobs}, runs: {args.runs} (best of each)")
    print(f"viewcalc sheets --all (24 sheets + key, with pictures): {best_v:.2f} s "
          f"(target < 15 s)")
    print(f"bare pdflatex on the same 25 .tex files:                {best_l:.2f} s")
    print(f"ratio viewcalc / LaTeX, best against best:              {best_v / best_l:.2f} "
          f"(target <= 1.3)")
    print(f"ratio viewcalc / LaTeX, median of the runs' pairs:      {paired:.2f}")


if __name__ == "__main__":
    main()
