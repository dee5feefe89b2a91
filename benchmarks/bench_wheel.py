"""Frames per second of the Ferris wheel on OSMesa/llvmpipe (issue 6's performance target).

Target: >= 60 frames/s at 800×600 with two wheels of 8 cabins, textures and all
four lights on (the wheel turning, so every frame changes its transforms).
Then how it scales with the number of wheels and cabins.  Each figure is the
best of three timed runs of ``--seconds`` (default 1) after a warm-up frame, since
other processes on the 2 cores disturb single runs; the surfaces are compiled
into display lists once, before timing.

    .venv/bin/python benchmarks/bench_wheel.py [--seconds 2]
"""
from __future__ import annotations

import argparse
import os
import sys
from dataclasses import replace

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from viewcalc.wheel import keymap  # noqa: E402
from viewcalc.wheel.offscreen import FrameServer  # noqa: E402
from viewcalc.wheel.state import SceneState  # noqa: E402

TARGET_FPS = 60.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0)
    args = parser.parse_args()
    full = keymap.prepare(SceneState(), keymap.parse_keys("a b c d t g"), 0.0)
    with FrameServer() as server:
        def best(state, width=800, height=600):
            return max(server.fps(state, width, height, args.seconds) for _ in range(3))

        fps = best(replace(full, wheels=2, cabins=8))
        verdict = "ok" if fps >= TARGET_FPS else "BELOW TARGET"
        print(f"800x600, 2 wheels x 8 cabins, textures, 4 lights: {fps:.1f} frames/s "
              f"(target {TARGET_FPS:.0f}: {verdict})")
        print("\nscaling at 800x600 (frames/s):")
        print("cabins" + "".join(f"{w} wheel(s)".rjust(12) for w in (1, 2, 3)))
        for cabins in (4, 8, 16, 32):
            row = [best(replace(full, wheels=w, cabins=cabins))
                   for w in (1, 2, 3)]
            print(f"{cabins:6d}" + "".join(f"{v:12.1f}" for v in row))
        plain = replace(full, wheels=2, cabins=8, textures=False, lights=(True, True, False, False))
        print(f"\n2 x 8 without textures, 2 lights: {best(plain):.1f}")
        glass_fog = keymap.prepare(replace(full, wheels=2, cabins=8), ["f", "m"], 0.0)
        print(f"2 x 8 with glass and fog too:      {best(glass_fog):.1f}")
        print("320x240, 2 x 8, full:              "
              f"{best(replace(full, wheels=2, cabins=8), 320, 240):.1f}")
    return 0 if fps >= TARGET_FPS else 1


if __name__ == "__main__":
    sys.exit(main())
