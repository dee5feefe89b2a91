"""Benchmark: ``viewcalc table new --count 1000`` (target < 10 s on the 2-core machine).

Runs the real command in this process (generation by the rules, the table read back as every
command reads it, every row verified against OpenGL by the referee, the atomic write) and prints
the wall time and this process's CPU time, and the same for generation alone (no GL), so the
referee's share is visible.

    .venv/bin/python benchmarks/bench_table.py [N] [RUNS]
"""
from __future__ import annotations

import contextlib
import io
import sys
import tempfile
import time
from pathlib import Path

from viewcalc.cli import main
from viewcalc.newtable import rules
from viewcalc.newtable.generate import Entrant, generate
from viewcalc.table import read_table

TARGET_SECONDS = 10.0


def main_bench(n: int = 1000, runs: int = 3) -> float:
    avoid = tuple(rules.row_of_student(s) for s in read_table().students)
    best = best_cpu = float("inf")
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(runs):
            out = Path(tmp) / f"t{run}.csv"
            wall, cpu = time.perf_counter(), time.process_time()
            with contextlib.redirect_stdout(io.StringIO()):
                code = main(["table", "new", "--count", str(n), "--seed", str(run),
                             "--out", str(out)])
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
            assert code == 0 and out.read_text().count("\n") == n + 1, code
            best, best_cpu = min(best, wall), min(best_cpu, cpu)
        started = time.process_time()
        generate([Entrant(f"S{i}") for i in range(n)], 0, dict.fromkeys(rules.PLANES, 1), 0.0,
                 avoid=avoid)
        gen_cpu = time.process_time() - started
    print(f"table new --count {n}: best of {runs} {best:.2f} s wall, {best_cpu:.2f} CPU-s "
          f"(target < {TARGET_SECONDS:g} s): {'OK' if best < TARGET_SECONDS else 'TOO SLOW'}; "
          f"generation alone {gen_cpu:.2f} CPU-s, the rest is reading back and the referee")
    return best


if __name__ == "__main__":
    main_bench(int(sys.argv[1]) if len(sys.argv) > 1 else 1000,
               int(sys.argv[2]) if len(sys.argv) > 2 else 3)
