"""The program's callbacks (§2.6–2.7), independent of how the window is made.

:class:`WheelApp` holds the scene state and a :class:`~.scene.Kermis`; GLUT
(:mod:`.window`) or an offscreen context (:mod:`.offscreen`) calls its
``on_reshape``, ``on_display``, ``on_key``, ``on_timer`` and ``on_menu``.
"""
from __future__ import annotations

from dataclasses import replace

import OpenGL.GL as gl
import OpenGL.GLU as glu

from . import keymap
from .actions import set_material
from .camera import GROUND_HALF_MC, projection_call, target_wc, wheels_rect_dc
from .materials import menu_items
from .scene import MOVING, STILL, Kermis
from .state import SceneState, advance
from .still import StillLayer


class WheelApp:
    def __init__(self, state: SceneState, *, log=None, lang: str = "nl"):
        self.state = state
        self.size = (1, 1)
        self.frames = 0
        self._log = log          # a callable for one line per key (--verbose), or None
        self._lang = lang
        self.kermis = Kermis(ground_half_mc=GROUND_HALF_MC)   # needs the current context
        self._menu = {item_id: (part, choice) for item_id, part, choice in menu_items()}
        self.still = StillLayer()

    def on_reshape(self, width: int, height: int) -> None:
        """raam: viewport over the whole window, projection for its aspect (no distortion)."""
        self.size = (width, max(height, 1))
        gl.glViewport(0, 0, width, self.size[1])
        self._project()

    def _project(self) -> None:
        """The projection for the window's aspect and the state (the number of wheels)."""
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        name, args = projection_call(self.state, self.size[0] / self.size[1])
        (getattr(glu, name, None) or getattr(gl, name))(*args)
        gl.glMatrixMode(gl.GL_MODELVIEW)

    def on_display(self) -> None:
        """teken: the eye (gluLookAt at the middle of the wheels), the kermis: its still part
        from the still layer (drawn again only when more than the wheel's angle and the
        swing changed), the moving part over it."""
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(*self.state.eye_wc, *target_wc(self.state), 0.0, 1.0, 0.0)
        state = self.state
        still_key = replace(state, wheel_angle_deg=0.0, swing_time_s=0.0)
        if self.still.draw(still_key, self.size, lambda: self._clear_and_draw(state, (STILL,)),
                           lambda: wheels_rect_dc(state, *self.size)):
            self.kermis.draw_kermis(state, (MOVING,))
        else:
            self._clear_and_draw(state, (STILL, MOVING))
        self.frames += 1

    def _clear_and_draw(self, state: SceneState, parts: tuple[str, ...]) -> None:
        """The stencil is cleared too (unused, but the still layer copies it with the depth)."""
        gl.glClearColor(*state.background, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
        self.kermis.draw_kermis(state, parts)

    def on_key(self, key: str) -> bool:
        """toets: apply the key's action; False means quit, unknown keys are ignored."""
        entry = keymap.BY_KEY.get(key)
        if entry is None:
            return True
        if self._log:
            self._log(f"{'Esc' if key == keymap.ESC else key}: "
                      f"{entry.nl if self._lang == 'nl' else entry.en}")
        if entry.action == keymap.QUIT:
            return False
        self.state = keymap.apply_key(self.state, key)
        self._project()  # n/N: the window fits the wheels
        return True

    def on_timer(self, dt_s: float) -> None:
        """anim: advance the turning and the swinging by ``dt_s`` seconds."""
        self.state = advance(self.state, dt_s)

    def on_menu(self, item_id: int) -> None:
        """menu: the material chosen in the right-button menu."""
        part, choice = self._menu[item_id]
        if self._log:
            self._log(f"menu: {part} {choice}")
        self.state = set_material(self.state, part, choice)

    def close(self) -> None:
        self.still.delete()
        self.kermis.delete()
