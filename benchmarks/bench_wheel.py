"""CPU time per frame and frames per second of the Ferris wheel on OSMesa/llvmpipe.

Each scene is drawn as the window draws it while the wheel turns (``on_timer`` with
1/60 s, ``on_display``, ``glFinish``) for ``--seconds``, in a frame server (a process of
its own, :class:`viewcalc.wheel.offscreen.FrameServer`).  CPU time is that process's
own, every thread included (``time.process_time``: llvmpipe's rasteriser threads count
too); it is the figure that counts on a shared machine, where frames per second
depend on what else runs.  With ``--against DIR`` the same frames are also drawn by
the viewcalc in DIR (e.g. ``git worktree add ../base 1c889f0``: the code before
issue 12), in a second server, round by round in turn with this one, and the ratio
this/DIR of the medians is printed.  The display lists are compiled before timing.

    .venv/bin/python benchmarks/bench_wheel.py [--against ../wt-wheel-base] [--rounds 5]

Exit status 1 when, against DIR, the main scene's CPU per frame is more than half
of DIR's (issue 12's target).
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from viewcalc.wheel.offscreen import FrameServer  # noqa: E402

TARGET_RATIO = 0.5
# (label, keys, wheels, cabins, width, height); the first is the README's figure
SCENES = (
    ("2 wheels x 8 cabins, 800x600, textures, 4 lights", "a b c d t g", 2, 8, 800, 600),
    ("1 wheel x 6 cabins, 800x600, the defaults turning", "g", 1, 6, 800, 600),
    ("3 wheels x 16 cabins, 800x600, textures, 4 lights", "a b c d t g", 3, 16, 800, 600),
    ("2 x 8, glass and fog", "a b c d t g f m", 2, 8, 800, 600),
    ("2 x 8, 320x240", "a b c d t g", 2, 8, 320, 240),
)


def timed_frames(renderer, keys, wheels, cabins, width, height, seconds):
    """In the server: ``(frames, CPU s, wall s)`` of frames drawn for ``seconds``.

    Only what every version of the wheel has is used (keymap.prepare, SceneState's fields,
    the app's on_timer and on_display), so one probe times both.
    """
    from dataclasses import replace

    import OpenGL.GL as gl

    from viewcalc.wheel import keymap
    from viewcalc.wheel.state import SceneState

    state = replace(keymap.prepare(SceneState(), keys.split(), 0.0), wheels=wheels,
                    cabins=cabins)
    renderer.frame(state, width, height)      # lists, textures and shaders made here
    gl.glFinish()
    frames, cpu0, wall0 = 0, time.process_time(), time.perf_counter()
    while time.perf_counter() - wall0 < seconds:
        renderer.app.on_timer(1 / 60)
        renderer.app.on_display()
        gl.glFinish()
        frames += 1
    return frames, time.process_time() - cpu0, time.perf_counter() - wall0


def where_viewcalc(renderer):
    import viewcalc

    return os.path.dirname(os.path.dirname(os.path.abspath(viewcalc.__file__)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.5, help="per scene and round")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--against", metavar="DIR", help="a checkout to compare with")
    args = parser.parse_args()
    servers = {"this": FrameServer()}
    if args.against:
        servers["against"] = FrameServer(os.path.abspath(args.against))
    try:
        for name, server in servers.items():
            print(f"{name}: viewcalc from {server.call('bench_wheel:where_viewcalc')}")
        print(f"LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', '(unset)')}, "
              f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; "
              f"median of {args.rounds} rounds of {args.seconds:g} s each\n")
        head = f"{'scene':52}" + "".join(f"{n + ' ms CPU/frame':>24}{'frames/s':>10}"
                                         for n in servers)
        print(head + ("   CPU ratio" if args.against else ""))
        ratios = {}
        for label, *scene in SCENES:
            runs = {name: [] for name in servers}
            for _ in range(args.rounds):
                for name, server in servers.items():  # in turn: the same load for both
                    runs[name].append(server.call("bench_wheel:timed_frames", *scene,
                                                  args.seconds))
            line = f"{label:52}"
            cpu_ms = {}
            for name, results in runs.items():
                cpu_ms[name] = statistics.median(1000 * cpu / n for n, cpu, _ in results)
                fps = statistics.median(n / wall for n, _, wall in results)
                line += f"{cpu_ms[name]:24.1f}{fps:10.1f}"
            if args.against:
                ratios[label] = cpu_ms["this"] / cpu_ms["against"]
                line += f"{ratios[label]:12.2f}"
            print(line, flush=True)
    finally:
        for server in servers.values():
            server.close()
    print(f"\nload average at the end {os.getloadavg()[0]:.1f}")
    if not args.against:
        return 0
    main_ratio = ratios[SCENES[0][0]]
    verdict = "ok" if main_ratio <= TARGET_RATIO else "ABOVE TARGET"
    print(f"CPU per frame, main scene: {main_ratio:.2f}x of {args.against} "
          f"(target <= {TARGET_RATIO}: {verdict})")
    return 0 if main_ratio <= TARGET_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
