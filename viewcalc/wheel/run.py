"""``viewcalc wheel``: from parsed arguments to a window, a PNG or the key table.

Exit codes as the rest of viewcalc: 0 fine, 2 bad input (nothing written),
3 no OpenGL context or no display for the window.

Bounds: ``--size`` at most :data:`MAX_PIXELS` pixels (checked before any memory is
taken) and no side beyond what the context draws (``GL_MAX_VIEWPORT_DIMS`` and
OSMesa's own maximum, asked of the context); ``-z`` 1 … :data:`MAX_CABINS`;
``--time`` finite, 0 … :data:`MAX_TIME_S`.
"""
from __future__ import annotations

import math
import re
import sys
from dataclasses import replace

from ..files import OutputError, check_target
from ..glcontext import ContextError
from ..neutralise import visible
from . import keymap
from .state import SceneState
from .texts import message


#: A frame costs some 15 bytes a pixel (colour and depth buffer, the copy read back, the
#: PNG's rows): 8192 × 8192 is about 1 GB.
MAX_PIXELS = 8192 * 8192
MAX_CABINS = 64
MAX_TIME_S = 24 * 3600.0

_SIZE = re.compile(r"([0-9]{1,20})x([0-9]{1,20})")


class UsageError(ValueError):
    pass


def parse_size(text: str, lang: str) -> tuple[int, int]:
    """``"800x600"`` → ``(800, 600)``: ASCII digits, both positive, at most :data:`MAX_PIXELS`."""
    match = _SIZE.fullmatch(text.strip().lower())
    if match is None or 0 in (width := int(match[1]), height := int(match[2])):
        raise UsageError(message("bad_size", lang, text))
    if width * height > MAX_PIXELS:
        raise UsageError(message("size_memory", lang, text, limit=MAX_PIXELS))
    return width, height


def check_size(size: tuple[int, int], largest: tuple[int, int], text: str, lang: str) -> None:
    """Refuses a size beyond what the context can draw (``largest``: its width, height)."""
    if size[0] > largest[0] or size[1] > largest[1]:
        raise UsageError(message("size_gl", lang, text, limit="x".join(map(str, largest))))


def main(args) -> int:
    lang = args.lang
    if args.keys_help:
        sys.stdout.write(keymap.keys_help(lang))
        return 0
    try:
        size = parse_size(args.size, lang)
        if not 1 <= args.cabins <= MAX_CABINS:
            raise UsageError(message("bad_cabins", lang, args.cabins, limit=MAX_CABINS))
        if not (math.isfinite(args.time) and 0 <= args.time <= MAX_TIME_S):
            raise UsageError(message("bad_time", lang, args.time, limit=MAX_TIME_S))
        try:
            keys = keymap.parse_keys(args.keys)
        except keymap.UnknownKey as exc:
            raise UsageError(message("bad_key", lang, exc.args[0])) from None
        if args.offscreen:  # before any drawing: a device or a link as the PNG is refused
            check_target(args.offscreen)
    except (UsageError, OutputError) as exc:
        print(f"viewcalc wheel: {visible(exc)}", file=sys.stderr)
        return 2
    state = replace(SceneState(), cabins=args.cabins, projection=args.projection, roof=args.roof)
    if args.offscreen:
        return _offscreen(state, keys, args, size, lang)
    from .window import NoDisplay, run_window

    try:
        return run_window(keymap.prepare(state, keys, args.time), size=size, lang=lang,
                          verbose=args.verbose, show_fps=args.fps)
    except NoDisplay as exc:
        print(f"viewcalc wheel: {message('no_display', lang, visible(exc))}", file=sys.stderr)
        return 3
    except ContextError as exc:
        print(f"viewcalc wheel: {message('no_context', lang, visible(exc))}", file=sys.stderr)
        return 3


def _offscreen(state: SceneState, keys: list[str], args, size, lang: str) -> int:
    from .offscreen import Renderer, write_png

    state = keymap.prepare(state, keys, args.time)
    try:
        renderer = Renderer(1, 1)  # the context first: its limits decide the size
    except ContextError as exc:
        print(f"viewcalc wheel: {message('no_context', lang, visible(exc))}", file=sys.stderr)
        return 3
    try:
        try:
            check_size(size, renderer.ctx.max_size, args.size, lang)
            write_png(renderer.frame(state, *size), args.offscreen)
        except (UsageError, OutputError) as exc:
            print(f"viewcalc wheel: {visible(exc)}", file=sys.stderr)
            return 2
        print(message("written", lang, args.offscreen))
        if args.fps:
            print(message("fps", lang, renderer.fps(state, *size)))
    finally:
        renderer.close()
    return 0
