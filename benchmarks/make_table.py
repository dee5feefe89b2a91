"""Random valid class tables, for benchmarks: ``python benchmarks/make_table.py N [SEED] > t.csv``.

Cameras lie in exactly one coordinate plane with positive in-plane
coordinates (like the course's table), one decimal; windows, near/far and
viewports in the table's ranges.
"""
from __future__ import annotations

import random
import sys

HEADER = "nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far"


def random_row(rng: random.Random, nr: int) -> str:
    coords = [round(rng.uniform(1, 8), 1) for _ in range(3)]
    coords[rng.randrange(3)] = 0.0
    xwmin = round(rng.uniform(-3, -0.5), 1)
    ywmin = round(rng.uniform(-3, -0.5), 1)
    xwmax = round(xwmin + rng.uniform(1, 6), 1)
    ywmax = round(ywmin + rng.uniform(1, 6), 1)
    near = round(rng.uniform(0.5, 4), 1)
    far = round(near + rng.uniform(1, 15), 1)
    b, h = rng.randrange(100, 801), rng.randrange(100, 801)
    values = [nr, f"Student{nr:04d}", b, h, *coords, xwmin, xwmax, ywmin, ywmax, near, far]
    return ",".join(str(v) for v in values)


def random_table_csv(n: int, seed: int = 0) -> str:
    rng = random.Random(seed)
    return "\n".join([HEADER] + [random_row(rng, i + 1) for i in range(n)]) + "\n"


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    sys.stdout.write(random_table_csv(n, seed))
