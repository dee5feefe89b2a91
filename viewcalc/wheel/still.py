"""The still layer: what stays put while the wheel turns, drawn once, copied into each frame.

While only the wheel turns (g) and the cabins swing (G), the sky, the ground, the
supports and opaque discs look the same in every frame, and the ground alone fills
most of the window.  :class:`StillLayer` draws them once into a framebuffer object
(colour and depth renderbuffers of the window's size) and copies both into every
frame with ``glBlitFramebuffer``; the moving parts are then drawn over it, depth
tested against the still ones.  It draws the layer again whenever its key (the
window's size and the state without the wheel's angle and the swing) changes: a
key, the menu or a reshape.  Where the window's framebuffer cannot take the copy
(no framebuffer objects, depth formats that differ), it draws the whole frame.
"""
from __future__ import annotations

import OpenGL.GL as gl
from OpenGL.error import GLError
from OpenGL.GL.MESA.framebuffer_flip_y import (GL_FRAMEBUFFER_FLIP_Y_MESA,
                                               glInitFramebufferFlipYMESA)

# GL_DEPTH_BITS, GL_STENCIL_BITS of the window → the layer's depth format (they must match)
DEPTH_FORMATS = {(24, 8): gl.GL_DEPTH24_STENCIL8, (24, 0): gl.GL_DEPTH_COMPONENT24,
                 (16, 0): gl.GL_DEPTH_COMPONENT16, (32, 0): gl.GL_DEPTH_COMPONENT32}


class StillLayer:
    """A framebuffer object holding the frame's still part; needs the window's context."""

    def __init__(self):
        self._fbo = None
        self._renderbuffers: list[int] = []
        self._size = (0, 0)
        self._key = None
        self._depth_rect = (0, 0, 0, 0)
        self._depth_bits = gl.GL_DEPTH_BUFFER_BIT  # what the depth blit copies
        self.usable = True       # False once the window's framebuffer refused the copy

    def draw(self, key, size: tuple[int, int], draw_still, depth_rect=None) -> bool:
        """Put the still layer for ``key`` into the window's framebuffer: all its colour, and
        its depth within the rectangle ``depth_rect()`` gives (x0, y0, x1, y1; default the
        whole window), where the moving parts will be drawn — elsewhere nothing is depth
        tested.

        ``draw_still()`` draws it (clearing first) and ``depth_rect()`` is asked (it costs
        about a millisecond) when ``key`` or ``size`` changed.
        False: no layer here, the caller draws the still part itself.
        """
        if not self.usable:
            return False
        width, height = size
        if size != self._size:
            self._allocate(width, height)
        if not self.usable:
            return False
        if key != self._key:
            gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self._fbo)
            draw_still()
            gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
            self._key = key
            self._depth_rect = depth_rect() if depth_rect else (0, 0, width, height)
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, self._fbo)
        gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, 0)
        x0, y0, x1, y1 = self._depth_rect
        try:
            gl.glBlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                                 gl.GL_COLOR_BUFFER_BIT, gl.GL_NEAREST)
            if x1 > x0 and y1 > y0:
                gl.glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, self._depth_bits,
                                     gl.GL_NEAREST)
        except GLError:  # the window's buffers do not match the layer's after all
            self.usable = False
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        return self.usable

    def _allocate(self, width: int, height: int) -> None:
        """Renderbuffers of the window's size, the depth one in the window's own format."""
        self.delete()
        depth_format = DEPTH_FORMATS.get((int(gl.glGetIntegerv(gl.GL_DEPTH_BITS)),
                                          int(gl.glGetIntegerv(gl.GL_STENCIL_BITS))))
        if depth_format is None:
            self.usable = False
            return
        self._depth_bits = gl.GL_DEPTH_BUFFER_BIT | (
            gl.GL_STENCIL_BUFFER_BIT if depth_format == gl.GL_DEPTH24_STENCIL8 else 0)
        self._fbo = int(gl.glGenFramebuffers(1))
        self._renderbuffers = [int(rb) for rb in gl.glGenRenderbuffers(2)]
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, self._fbo)
        if glInitFramebufferFlipYMESA() and bool(gl.glFramebufferParameteri):  # GL 4.3's
            # rows top first, as the window's (see the module)
            gl.glFramebufferParameteri(gl.GL_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA, gl.GL_TRUE)
        for renderbuffer, storage, attachment in (
                (self._renderbuffers[0], gl.GL_RGBA8, gl.GL_COLOR_ATTACHMENT0),
                (self._renderbuffers[1], depth_format,
                 gl.GL_DEPTH_STENCIL_ATTACHMENT if depth_format == gl.GL_DEPTH24_STENCIL8
                 else gl.GL_DEPTH_ATTACHMENT)):
            gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, renderbuffer)
            gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, storage, width, height)
            gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, attachment, gl.GL_RENDERBUFFER,
                                         renderbuffer)
        gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, 0)
        complete = (gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
                    == gl.GL_FRAMEBUFFER_COMPLETE)
        gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        self.usable = complete
        self._size, self._key = (width, height), None

    def delete(self) -> None:
        """Free the framebuffer object and its renderbuffers (context still current)."""
        if self._fbo is not None:
            gl.glDeleteFramebuffers(1, [self._fbo])
            gl.glDeleteRenderbuffers(2, self._renderbuffers)
        self._fbo, self._renderbuffers, self._key = None, [], None
