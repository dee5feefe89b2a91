"""Times ``viewcalc verify --all`` on 1000 random students (``make_table.random_table_csv``),
as the real command in a fresh process, one OSMesa context for the whole run.

Target (issue 3, this 2-core machine): under 10 s.  Prints the best of three runs (wall
time, and the CPU time of that run: the command and its GL worker process, which work in
parallel), the bundled 24 students, and the largest deviation found.
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from make_table import random_table_csv  # noqa: E402


def _children_cpu() -> float:
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    return used.ru_utime + used.ru_stime


def best_of(cmd, runs: int = 3) -> tuple[tuple[float, float], str]:
    """``((wall, cpu), stdout)`` of the fastest of ``runs`` runs of ``cmd``."""
    times, out = [], ""
    for _ in range(runs):
        start, cpu = time.perf_counter(), _children_cpu()
        done = subprocess.run(cmd, capture_output=True, text=True)
        times.append((time.perf_counter() - start, _children_cpu() - cpu))
        if done.returncode != 0:
            sys.exit(f"{' '.join(cmd)} exited {done.returncode}:\n{done.stderr}")
        out = done.stdout
    return min(times), out


def main() -> None:
    verify = [sys.executable, "-m", "viewcalc", "verify", "--all"]
    with tempfile.TemporaryDirectory() as tmp:
        table = Path(tmp) / "random1000.csv"
        table.write_text(random_table_csv(1000, seed=3))
        t_text, out = best_of(verify + ["--table", str(table)])
        assert out.count("→ in overeenstemming met OpenGL") == 1000
        t_json, out = best_of(verify + ["--table", str(table), "--format", "json"])
        results = json.loads(out)
        assert len(results) == 1000 and all(r["ok"] for r in results)
    t_class, _ = best_of(verify)
    worst = max(r["max_deviation"] for r in results)
    print(f"verify --all, 1000 random students (text): {t_text[0]:.2f} s, {t_text[1]:.2f} CPU-s "
          "(target < 10 s)")
    print(f"verify --all, 1000 random students (json): {t_json[0]:.2f} s, {t_json[1]:.2f} CPU-s")
    print(f"verify --all, bundled 24 students (text):  {t_class[0]:.2f} s, {t_class[1]:.2f} CPU-s")
    print(f"load average: {os.getloadavg()[0]:.1f} (2 cores: above 2, other work shares them)")
    print(f"largest deviation over the 1000: {worst:.2g} ({results[0]['gl']})")


if __name__ == "__main__":
    main()
