"""The keys (point 7 of the assignment) and the drawing routines, held as data.

Every key names a pure action of :mod:`.actions` with its arguments and a Dutch
and English description.  ``viewcalc wheel --keys-help``, the README's key
table and the list of routines the report asks for ("een opsomming van de
verschillende ontwikkelde routines en een lijst van letters") are all generated
from :data:`KEYS` and :data:`ROUTINES`, so they cannot drift from the program.
Lower case lowers, upper case raises (v "verkleind", V "vergroot"); a/A … d/D
switch a light on/off; s/S choose FLAT/SMOOTH.
"""
from __future__ import annotations

from dataclasses import dataclass

from . import actions
from .actions import EXPONENT_STEP, EYE_STEP_WC, SPOT_CUTOFF_STEP_DEG, SPOT_HEIGHT_STEP_MC
from .state import SceneState, advance

QUIT = "quit"
ESC = "\x1b"


@dataclass(frozen=True)
class Key:
    key: str
    action: str                # a function of .actions, or QUIT
    args: tuple
    nl: str
    en: str


def _light_keys(letter: str, index: int, nl: str, en: str) -> list[Key]:
    return [Key(letter, "set_light", (index, True), f"{nl} aan", f"{en} on"),
            Key(letter.upper(), "set_light", (index, False), f"{nl} uit", f"{en} off")]


def _pair(letter, action, step, nl_low, nl_high, en_low, en_high) -> list[Key]:
    return [Key(letter, action, (-step,), nl_low, en_low),
            Key(letter.upper(), action, (step,), nl_high, en_high)]


KEYS: tuple[Key, ...] = tuple(
    [Key(c, "move_eye", (axis, sign * EYE_STEP_WC),
         f"oog {EYE_STEP_WC} naar {'-+'[sign > 0]}{c.lower()}",
         f"eye {EYE_STEP_WC} towards {'-+'[sign > 0]}{c.lower()}")
     for axis, low in enumerate("xyz") for c, sign in ((low, -1), (low.upper(), 1))]
    + _light_keys("a", 0, "lichtbron 0 (ambient, wit)", "light 0 (ambient, white)")
    + _light_keys("b", 1, "lichtbron 1 (diffuus, groen-blauw)", "light 1 (diffuse, green-blue)")
    + _light_keys("c", 2, "lichtbron 2 (specular, rood)", "light 2 (specular, red)")
    + _light_keys("d", 3, "lichtbron 3 (gele spot)", "light 3 (yellow spot)")
    + [Key("s", "set_smooth", (False,), "FLAT shading", "flat shading"),
       Key("S", "set_smooth", (True,), "SMOOTH shading (Gouraud)", "smooth (Gouraud) shading")]
    + _pair("v", "change_spot_cutoff", SPOT_CUTOFF_STEP_DEG,
            f"spothoek {SPOT_CUTOFF_STEP_DEG:g}° kleiner",
            f"spothoek {SPOT_CUTOFF_STEP_DEG:g}° groter",
            f"spot cutoff {SPOT_CUTOFF_STEP_DEG:g}° smaller",
            f"spot cutoff {SPOT_CUTOFF_STEP_DEG:g}° wider")
    + _pair("w", "change_spot_exponent", EXPONENT_STEP,
            "spot exponent -5 (begint op 20)", "spot exponent +5",
            "spot exponent -5 (starts at 20)", "spot exponent +5")
    + _pair("e", "change_shininess", EXPONENT_STEP,
            "shininess -5 (begint op 10)", "shininess +5",
            "shininess -5 (starts at 10)", "shininess +5")
    + [Key("l", "toggle", ("wire",),
           "draadmodellen van cylinders, schijven en oppervlakken aan/uit",
           "wireframes of cylinders, discs and surfaces on/off"),
       Key("j", "toggle", ("axes",), "xyz-assen en plaats van de lichtbronnen aan/uit",
           "xyz axes and light positions on/off"),
       Key("k", "toggle", ("control_points",), "controlepunten van de oppervlakken aan/uit",
           "control points of the surfaces on/off"),
       Key("n", "more_wheels", (), "een reuzenrad meer (na 3 terug naar 1)",
           "one more wheel (back to 1 after 3)"),
       Key("N", "fewer_wheels", (), "een reuzenrad minder", "one wheel fewer")]
    + _pair("h", "change_spot_height", SPOT_HEIGHT_STEP_MC,
            "spot lager", "spot hoger", "spot lower", "spot higher")
    + [Key("g", "toggle", ("turning",), "het rad draait aan/uit", "the wheel turns on/off"),
       Key("G", "toggle", ("swinging",), "de cabines wiebelen aan/uit", "the cabins swing on/off"),
       Key("t", "toggle", ("textures",), "texturen op kuipjes, daken en grond aan/uit",
           "textures on tubs, roofs and ground on/off"),
       Key("f", "toggle", ("glass",), "de schijven worden glas (doorzichtig) aan/uit",
           "the discs become glass (transparent) on/off"),
       Key("m", "toggle", ("fog",), "mist aan/uit", "fog on/off"),
       Key("M", "toggle_fog_exp", (), "exponentiële mist (GL_EXP) i.p.v. lineair, aan/uit",
           "exponential fog (GL_EXP) instead of linear, on/off"),
       Key("q", QUIT, (), "stoppen", "quit"),
       Key(ESC, QUIT, (), "stoppen", "quit")]
)

BY_KEY: dict[str, Key] = {k.key: k for k in KEYS}


class UnknownKey(ValueError):
    pass


def apply_key(state: SceneState, key: str) -> SceneState:
    """The state after pressing ``key`` (QUIT and unknown keys are the caller's affair)."""
    entry = BY_KEY.get(key)
    if entry is None:
        raise UnknownKey(key)
    if entry.action == QUIT:
        return state
    return getattr(actions, entry.action)(state, *entry.args)


def prepare(state: SceneState, keys: list[str], time_s: float) -> SceneState:
    """The state after the keys (in order, at t = 0) and ``time_s`` seconds of animation."""
    for key in keys:
        state = apply_key(state, key)
    return advance(state, time_s)


def parse_keys(text: str) -> list[str]:
    """``"a b c g"`` → keys; tokens are single characters or ``Esc``; raises UnknownKey."""
    keys = [ESC if tok.lower() == "esc" else tok for tok in text.split()]
    for key in keys:
        if key not in BY_KEY:
            raise UnknownKey(key)
    return keys


@dataclass(frozen=True)
class Routine:
    name: str       # the assignment's name for it
    where: str      # module:Class.method (or module:function) that does it
    nl: str
    en: str


ROUTINES: tuple[Routine, ...] = (
    Routine("raam", "app:WheelApp.on_reshape",
            "herschaal-callback: viewport en glOrtho, gluPerspective of glFrustum "
            "zonder vervorming",
            "reshape callback: viewport and glOrtho, gluPerspective or glFrustum "
            "without distortion"),
    Routine("teken", "app:WheelApp.on_display",
            "teken-callback: gluLookAt en kermis; het stilstaande deel één keer getekend",
            "display callback: gluLookAt and kermis; the still part drawn once"),
    Routine("toets", "app:WheelApp.on_key", "toets-callback: zoekt de toets op in de keymap",
            "keyboard callback: looks the key up in the keymap"),
    Routine("menu", "app:WheelApp.on_menu", "menu-callback: materiaal van kuipje, stangen of dak",
            "menu callback: material of tub, bars or roof"),
    Routine("anim", "app:WheelApp.on_timer",
            "timer-callback: het rad draait, de cabines wiebelen, naar de verstreken tijd",
            "timer callback: the wheel turns, the cabins swing, by the time that passed"),
    Routine("kermis", "scene:Kermis.draw_kermis",
            "basisfunctie: lichten, assen, grond, de raderen, glas, controlepunten",
            "base function: lights, axes, ground, the wheels, glass, control points"),
    Routine("licht", "scene:Kermis.set_lights",
            "vier lichtbronnen met glLight (positie na gluLookAt)",
            "four light sources with glLight (positioned after gluLookAt)"),
    Routine("assen", "scene:Kermis.draw_axes", "xyz-assen en de plaats van de lichtbronnen",
            "xyz axes and the light positions"),
    Routine("grond", "scene:Kermis.draw_ground", "grondvlak, kasseien als textuur",
            "ground, cobblestones as texture"),
    Routine("steunbalken", "scene:Kermis.draw_supports",
            "vier schuine balken, afgesneden door glClipPlane",
            "four slanted beams cut by glClipPlane"),
    Routine("rad", "scene:Kermis.draw_wheel", "as, verbindingscylinders en spaken (gluCylinder)",
            "axle, connecting cylinders and spokes (gluCylinder)"),
    Routine("schijven", "scene:Kermis.draw_discs",
            "de twee schijven: ringen (gluDisk met binnenstraal), doorzichtig met blending",
            "the two discs: rings (gluDisk with an inner radius), transparent with blending"),
    Routine("cabines", "scene:Kermis.draw_cabins", "ophangstaaf, kuipje en dak per cabine, rechtop",
            "rod, tub and roof per cabin, kept upright"),
    Routine("kuipje", "scene:Kermis.build_tub",
            "half kuipje: Bézier-oppervlak 6×4 (glMap2f, glEvalMesh2; eenmaal geëvalueerd), "
            "gespiegeld",
            "half tub: Bézier surface 6×4 (glMap2f, glEvalMesh2; evaluated once), mirrored"),
    Routine("dak", "scene:Kermis.build_roof",
            "kwart dak: B-spline orde 4 (gluNurbsSurface), driemaal over 90° gedraaid; "
            "of een kegel",
            "quarter roof: B-spline of order 4 (gluNurbsSurface), rotated three times by 90°; "
            "or a cone"),
    Routine("controlepunten", "scene:Kermis.draw_control_points",
            "de controlepunten van kuipje en dak",
            "the control points of tub and roof"),
    Routine("mist", "scene:Kermis.set_fog", "glFog lineair of exponentieel",
            "glFog linear or exponential"),
    Routine("textuur", "textures:cobblestones", "procedurele texturen (kasseien, strepen, pannen)",
            "procedural textures (cobbles, stripes, tiles)"),
)


def _key_label(key: str) -> str:
    return "Esc" if key == ESC else key


def keys_markdown() -> str:
    """The README's key table (Dutch and English columns)."""
    rows = ["| Toets / key | Betekenis | Meaning |", "|---|---|---|"]
    rows += [f"| `{_key_label(k.key)}` | {k.nl} | {k.en} |" for k in KEYS]
    return "\n".join(rows) + "\n"


def routines_markdown() -> str:
    """The README's list of drawing routines."""
    rows = ["| Routine | Python | Wat | What |", "|---|---|---|---|"]
    rows += [f"| {r.name} | `{r.where.replace(':', '.')}` | {r.nl} | {r.en} |" for r in ROUTINES]
    return "\n".join(rows) + "\n"


def menu_markdown() -> str:
    """The right-button menu: the assignment's material table (ambient, diffuse, specular RGB)."""
    from .materials import MATERIALS

    rows = ["| Menu | Materiaal | ambient | diffuus | specular |", "|---|---|---|---|---|"]
    for part, choices in MATERIALS.items():
        for choice, m in choices.items():
            cells = [" ".join(f"{v:.2f}" for v in c[:3])
                     for c in (m.ambient, m.diffuse, m.specular)]
            rows.append(f"| {part} | {choice} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


README_BEGIN = "<!-- wheel:generated (viewcalc.wheel.keymap.readme_block) -->"
README_END = "<!-- /wheel:generated -->"


def readme_block() -> str:
    """What the README holds between README_BEGIN and README_END: keys, routines, menu."""
    return ("#### Toetsen / keys\n\n" + keys_markdown() + "\n#### Routines\n\n"
            + routines_markdown()
            + "\n#### Menu (rechtermuisknop / right button)\n\n" + menu_markdown())


def keys_help(lang: str) -> str:
    """``viewcalc wheel --keys-help``: keys and routines as plain text in one language."""
    pick = (lambda item: item.nl) if lang == "nl" else (lambda item: item.en)
    title_keys, title_routines = (("Toetsen", "Routines") if lang == "nl" else ("Keys", "Routines"))
    lines = [title_keys + ":"]
    lines += [f"  {_key_label(k.key):4} {pick(k)}" for k in KEYS]
    lines += ["", title_routines + ":"]
    lines += [f"  {r.name:15} {r.where.replace(':', '.'):34} {pick(r)}" for r in ROUTINES]
    return "\n".join(lines) + "\n"
