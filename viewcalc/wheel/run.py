"""``viewcalc wheel``: from parsed arguments to a window, a PNG or the key table.

Exit codes as the rest of viewcalc: 0 fine, 2 bad input (nothing written),
3 no OpenGL context.
"""
from __future__ import annotations

import sys
from dataclasses import replace

from ..neutralise import visible
from . import keymap
from .state import SceneState
from .texts import message


class UsageError(ValueError):
    pass


def parse_size(text: str, lang: str) -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise UsageError(message("bad_size", lang, text)) from None
    if width <= 0 or height <= 0:
        raise UsageError(message("bad_size", lang, text))
    return width, height


def main(args) -> int:
    lang = args.lang
    if args.keys_help:
        sys.stdout.write(keymap.keys_help(lang))
        return 0
    try:
        size = parse_size(args.size, lang)
        if args.cabins < 1:
            raise UsageError(message("bad_cabins", lang, args.cabins))
        if args.time < 0:
            raise UsageError(message("bad_time", lang, args.time))
        try:
            keys = keymap.parse_keys(args.keys)
        except keymap.UnknownKey as exc:
            raise UsageError(message("bad_key", lang, exc.args[0])) from None
    except UsageError as exc:
        print(f"viewcalc wheel: {visible(exc)}", file=sys.stderr)
        return 2
    state = replace(SceneState(), cabins=args.cabins, projection=args.projection, roof=args.roof)
    if args.offscreen:
        return _offscreen(state, keys, args, size, lang)
    from .window import run_window

    return run_window(keymap.prepare(state, keys, args.time), size=size, lang=lang,
                      verbose=args.verbose, show_fps=args.fps)


def _offscreen(state: SceneState, keys: list[str], args, size, lang: str) -> int:
    from ..glcontext import ContextError
    from .offscreen import Renderer, write_png

    state = keymap.prepare(state, keys, args.time)
    try:
        renderer = Renderer(*size)
    except ContextError as exc:
        print(f"viewcalc wheel: {message('no_context', lang, exc)}", file=sys.stderr)
        return 3
    try:
        write_png(renderer.frame(state, *size), args.offscreen)
        print(message("written", lang, args.offscreen))
        if args.fps:
            print(message("fps", lang, renderer.fps(state, *size)))
    finally:
        renderer.close()
    return 0
