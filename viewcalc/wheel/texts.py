"""The wheel's command-line help and messages (argparse help in both languages, like i18n.HELP)."""
from __future__ import annotations

HELP = {
    "wheel": "het reuzenrad van Deel 2 (venster of PNG) / "
             "the Ferris wheel of part 2 (window or PNG)",
    "cabins": "aantal cabines, bijv. -z5 / number of cabins",
    "projection": "o: glOrtho, p: gluPerspective (standaard), f: glFrustum / projection",
    "roof": "dak: bspline (standaard) of kegel (eenvoudige versie) / roof: B-spline or cone",
    "offscreen": "geen venster: schrijf één beeld naar dit PNG-bestand (OSMesa) / "
                 "write one frame as PNG",
    "size": "beeldgrootte BxH, bijv. 800x600 / frame or window size WxH",
    "keys": 'toetsen, met spaties, vóór het beeld, bijv. "a b c d g t f" / keys applied first',
    "time": "seconden animatie na de toetsen / seconds of animation after the keys",
    "fps": "toon beelden per seconde / print frames per second",
    "keys_help": "toon de toetsen en de routines / print the keys and the routines",
    "verbose": "meld elke toets in het venster / echo every key in the window",
}

MESSAGES = {
    "bad_size": {"nl": "--size {value!r}: verwacht BxH met positieve gehele getallen, "
                       "bijv. 800x600",
                 "en": "--size {value!r}: expected WxH with positive integers, e.g. 800x600"},
    "bad_key": {"nl": "--keys: onbekende toets {value!r} (zie --keys-help)",
                "en": "--keys: unknown key {value!r} (see --keys-help)"},
    "size_memory": {"nl": "--size {value!r}: meer dan {limit} pixels (te veel geheugen)",
                    "en": "--size {value!r}: more than {limit} pixels (too much memory)"},
    "size_gl": {"nl": "--size {value!r}: groter dan wat de OpenGL-context tekent, {limit} "
                      "(GL_MAX_VIEWPORT_DIMS, OSMESA_MAX_WIDTH/HEIGHT)",
                "en": "--size {value!r}: larger than the OpenGL context draws, {limit} "
                      "(GL_MAX_VIEWPORT_DIMS, OSMESA_MAX_WIDTH/HEIGHT)"},
    "bad_cabins": {"nl": "-z/--cabins {value}: 1 tot {limit} cabines",
                   "en": "-z/--cabins {value}: 1 to {limit} cabins"},
    "bad_time": {"nl": "--time {value}: een getal van 0 tot {limit:g} seconden",
                 "en": "--time {value}: a number from 0 to {limit:g} seconds"},
    "no_context": {"nl": "geen OpenGL-context: {value}", "en": "no OpenGL context: {value}"},
    "no_display": {"nl": "geen beeldscherm voor het venster ({value}); zet DISPLAY, gebruik "
                         "xvfb-run, of --offscreen BEELD.png",
                   "en": "no display for the window ({value}); set DISPLAY, use xvfb-run, "
                         "or --offscreen FRAME.png"},
    "written": {"nl": "geschreven: {value}", "en": "written: {value}"},
    "fps": {"nl": "{value:.1f} beelden per seconde", "en": "{value:.1f} frames per second"},
}


def message(code: str, lang: str, value, **more) -> str:
    return MESSAGES[code][lang].format(value=value, **more)
