"""Times ``viewcalc solve --all --format json`` (1000 random students) and the exact text
solution for the bundled 24, each as the real command in a fresh process.

Targets (issue 2, this 2-core machine): 1000 students < 5 s; the bundled 24 with exact
forms < 2 s.  Prints the best of three runs of each.
"""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from make_table import random_table_csv  # noqa: E402


def best_of(cmd, runs: int = 3) -> tuple[float, str]:
    times, out = [], ""
    for _ in range(runs):
        start = time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        times.append(time.perf_counter() - start)
    return min(times), out


def main() -> None:
    viewcalc = [sys.executable, "-m", "viewcalc"]
    with tempfile.TemporaryDirectory() as tmp:
        table = Path(tmp) / "random1000.csv"
        table.write_text(random_table_csv(1000, seed=1))
        t_json, out = best_of(viewcalc + ["solve", "--all", "--format", "json",
                                          "--table", str(table)])
        assert len(json.loads(out)) == 1000
    t_text, out = best_of(viewcalc + ["solve", "--all"])
    assert out.count("Student ") >= 24
    t_start, _ = best_of(viewcalc + ["solve", "--student", "1", "--format", "json"])
    print(f"solve --format json, 1000 random students: {t_json:.2f} s (target < 5 s)")
    print(f"solve (exact text), bundled 24 students:   {t_text:.2f} s (target < 2 s)")
    print(f"process start-up + 1 student (json):       {t_start:.2f} s")


if __name__ == "__main__":
    main()
