"""The interactive program: a double-buffered GLUT window (§2.6–2.7) around WheelApp.

GLUT and OSMesa cannot share a process (PyOpenGL fixes its platform at the
first import), so this module is only imported by ``viewcalc wheel`` without
``--offscreen``.  freeglut's ``glutLeaveMainLoop`` ends the loop on q/Esc or
when the window is closed, and the program returns normally (exit code 0).
The timer runs only while something moves (:class:`~.animation.Ticker`, on
``time.monotonic``); with ``--fps`` it runs always, to measure.
"""
from __future__ import annotations

import sys
import time

from ..glcontext import check_glu
from .animation import TICK_MS, Ticker
from .materials import menu_items
from .state import SceneState


class NoDisplay(RuntimeError):
    """No X display to open a window on (freeglut would print and exit(1) by itself)."""


def _check_display() -> None:
    """Opens and closes the X display GLUT will use, so that a missing one is a message and
    exit 3 instead of freeglut's own exit."""
    import ctypes
    import ctypes.util
    import os

    name = os.environ.get("DISPLAY")
    if not name:
        raise NoDisplay("DISPLAY is niet gezet (DISPLAY is not set)")
    try:
        xlib = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
    except OSError as exc:
        raise NoDisplay(f"libX11: {exc}") from None
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = xlib.XOpenDisplay(name.encode())
    if not display:
        raise NoDisplay(f"DISPLAY={name} kan niet geopend worden (cannot be opened)")
    xlib.XCloseDisplay(display)


def run_window(state: SceneState, *, size=(800, 600), lang: str = "nl", verbose: bool = False,
               show_fps: bool = False, title: str = "reuzenrad") -> int:
    _check_display()
    from OpenGL import GLUT as glut

    from .app import WheelApp

    glut.glutInit(sys.argv[:1])
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | glut.GLUT_RGBA | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(*size)
    glut.glutCreateWindow(title.encode())
    check_glu()
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    log = (lambda line: print(line, flush=True)) if verbose else None
    app = WheelApp(state, log=log, lang=lang)
    fps_clock = {"start": time.perf_counter(), "frames": 0}

    def display():
        app.on_display()
        glut.glutSwapBuffers()
        if show_fps:
            fps_clock["frames"] += 1
            elapsed = time.perf_counter() - fps_clock["start"]
            if elapsed >= 2.0:
                print(f"fps: {fps_clock['frames'] / elapsed:.1f}", flush=True)
                fps_clock.update(start=time.perf_counter(), frames=0)

    ticker = Ticker(continuous=show_fps)

    def redraw():
        """After any input: draw once, and start the timer if something began to move."""
        if ticker.after_input(app.state, time.monotonic()):
            glut.glutTimerFunc(TICK_MS, timer, 0)
        glut.glutPostRedisplay()

    def keyboard(key: bytes, x: int, y: int):
        if not app.on_key(key.decode("latin-1")):
            glut.glutLeaveMainLoop()
            return
        redraw()

    def timer(value: int):
        dt_s = ticker.on_tick(app.state, time.monotonic())
        if dt_s is not None:
            app.on_timer(dt_s)
            glut.glutPostRedisplay()
            glut.glutTimerFunc(TICK_MS, timer, 0)

    def menu(item_id: int) -> int:
        app.on_menu(item_id)
        redraw()
        return 0

    def reshape(width: int, height: int):
        app.on_reshape(width, height)
        redraw()

    # §2.6.2: submenus first (bottom-up), then the main menu on the right button
    submenus = {}
    for item_id, part, choice in menu_items():
        if part not in submenus:
            submenus[part] = glut.glutCreateMenu(menu)
        glut.glutSetMenu(submenus[part])
        glut.glutAddMenuEntry(choice.encode(), item_id)
    glut.glutCreateMenu(menu)
    for part, submenu in submenus.items():
        glut.glutAddSubMenu(part.encode(), submenu)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)

    glut.glutDisplayFunc(display)
    glut.glutReshapeFunc(reshape)
    glut.glutKeyboardFunc(keyboard)
    glut.glutMainLoop()
    if verbose:
        print("einde" if lang == "nl" else "end", flush=True)
    return 0
