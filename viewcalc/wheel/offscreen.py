"""Frames without a window: OSMesa through :mod:`viewcalc.glcontext` (§ "Running it").

:class:`Renderer` turns a state (after :func:`~.keymap.prepare`) into one
frame as an RGBA array and times repeated frames; ``write_png`` stores a frame
atomically.  :class:`FrameServer` keeps one OSMesa context in a separate process
so that tests and benchmarks can ask for many frames without starting a process
each time and without OpenGL in their own process.
"""
from __future__ import annotations

import os
import pickle
import subprocess
import sys
import time

import numpy as np

from .state import SceneState


class Renderer:
    """One OSMesa context and one WheelApp; frames of any size (pure state in, pixels out)."""

    def __init__(self, width: int, height: int):
        from ..glcontext import OffscreenContext

        self.ctx = OffscreenContext(width, height)
        from .app import WheelApp

        self.app = WheelApp(SceneState())

    def frame(self, state: SceneState, width: int, height: int) -> np.ndarray:
        """``height × width × 4`` uint8, top row first."""
        self.ctx.resize(width, height)
        self.app.state = state
        self.app.on_reshape(width, height)
        self.app.on_display()
        return self.ctx.read_rgba()

    def fps(self, state: SceneState, width: int, height: int, seconds: float = 2.0,
            dt_s: float = 1 / 60) -> float:
        """Frames per second, animating as the window would (each frame finished with glFinish)."""
        import OpenGL.GL as gl

        self.ctx.resize(width, height)
        self.app.state = state
        self.app.on_reshape(width, height)
        self.app.on_display()  # the frame list for this cabin count is compiled here
        gl.glFinish()
        frames, start = 0, time.perf_counter()
        while time.perf_counter() - start < seconds:
            self.app.on_timer(dt_s)
            self.app.on_display()
            gl.glFinish()
            frames += 1
        return frames / (time.perf_counter() - start)

    def close(self) -> None:
        self.app.close()
        self.ctx.close()


def write_png(rgba: np.ndarray, path: str) -> None:
    """Write the frame as PNG atomically (:func:`viewcalc.files.write_atomic`)."""
    import io

    from PIL import Image

    from ..files import write_atomic

    png = io.BytesIO()
    Image.fromarray(rgba[..., :3]).save(png, format="PNG")
    write_atomic(path, png.getvalue())


def _handle(renderer_box: list, target: str, args: tuple):
    import importlib

    if not renderer_box:
        renderer_box.append(Renderer(64, 64))
    renderer = renderer_box[0]
    if ":" in target:
        module, name = target.split(":")
        return getattr(importlib.import_module(module), name)(renderer, *args)
    return getattr(renderer, target)(*args)


def serve() -> None:
    """The server's loop on stdin/stdout: pickled ``(target, args)`` →
    ``("ok", value)``/``("error", text)``.

    ``target`` is a Renderer method or ``"module:function"``, called as
    ``function(renderer, *args)`` (probes that need the context itself).
    Anything printed in here goes to stderr; stdout carries the replies only.
    """
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    requests = sys.stdin.buffer
    box: list = []
    try:
        while True:
            try:
                target, args = pickle.load(requests)
            except EOFError:
                break
            try:
                reply = ("ok", _handle(box, target, args))
            except Exception as exc:  # report it and keep serving
                reply = ("error", f"{type(exc).__name__}: {exc}")
            pickle.dump(reply, replies)
            replies.flush()
    finally:
        if box:
            box[0].close()


class FrameServer:
    """A process holding one offscreen Renderer: ``server.frame(state, w, h)``, ``.fps``, ``.call``.

    A plain subprocess (``python -c``), so it needs no ``__main__`` guard in the
    caller and never imports OpenGL into the caller's process.  ``code_root``: run the
    viewcalc found there instead (a checkout of another commit, for a benchmark).
    """

    def __init__(self, code_root: str | None = None):
        path = ([code_root] if code_root else []) + [p for p in sys.path if p]
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(path))
        self._proc = subprocess.Popen(
            [sys.executable, "-c", "from viewcalc.wheel.offscreen import serve; serve()"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
            cwd=code_root)  # `python -c` looks in its working directory first

    def call(self, target: str, *args):
        """Run ``target`` (a Renderer method or ``"module:function"``) in the server."""
        pickle.dump((target, args), self._proc.stdin)
        self._proc.stdin.flush()
        try:
            status, value = pickle.load(self._proc.stdout)
        except EOFError:
            raise RuntimeError("the frame server stopped "
                               f"(exit code {self._proc.wait()})") from None
        if status != "ok":
            raise RuntimeError(value)
        return value

    def frame(self, state: SceneState, width: int, height: int) -> np.ndarray:
        return self.call("frame", state, width, height)

    def fps(self, state: SceneState, width: int, height: int, seconds: float = 2.0) -> float:
        return self.call("fps", state, width, height, seconds)

    def close(self) -> None:
        if self._proc.poll() is None:
            self._proc.stdin.close()
            self._proc.wait(30)
        self._proc.stdout.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
