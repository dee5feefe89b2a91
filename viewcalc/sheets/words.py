"""The words of the sheets and the answer key that only they use, in Dutch and English.

Words shared with the terminal output (step titles, "binnen het zichtvolume",
…) come from :mod:`viewcalc.i18n`; the engine's remarks from
``i18n.note_text``.  These words are our own, so they may hold maths:
``$…$`` is LaTeX maths, the rest plain text that the ``prose`` filter escapes.
``{…}`` are ``str.format`` fields, so a LaTeX brace is written ``{{``.
"""
from __future__ import annotations

from .. import i18n

COURSE = "Computer Graphics met OpenGL"
SCHOOL = "KU Leuven, Campus De Nayer"
YEAR = "2018-19"

WORDS = {
    "title": {"nl": "Project Computergrafieken {year}, Deel 1: coördinatensystemen",
              "en": "Project Computergrafieken {year}, part 1: coordinate systems"},
    "title_short": {"nl": "Project Computergrafieken {year}, Deel 1",
                    "en": "Project Computergrafieken {year}, part 1"},
    "part1": {"nl": "coördinatensystemen", "en": "coordinate systems"},
    "sheet": {"nl": "Uitgewerkte oplossing", "en": "Worked solution"},
    "key": {"nl": "Antwoordsleutel", "en": "Answer key"},
    "nr": {"nl": "nr.", "en": "no."},
    "page": {"nl": "blz.", "en": "page"},
    "conventions": {"nl": "conventie", "en": "convention"},
    "convention_opengl": {"nl": "opengl: wat OpenGL berekent (gluLookAt, glFrustum)",
                          "en": "opengl: what OpenGL computes (gluLookAt, glFrustum)"},
    "convention_cursus": {"nl": "cursus: de formules van de cursus (§5.4, §5.5.2) letterlijk",
                          "en": "cursus: the syllabus's formulas (§5.4, §5.5.2) literally"},
    "convention_kijkrichting": {"nl": "kijkrichting: n in de kijkrichting, M_p van §5.5.2",
                                "en": "kijkrichting: n along the viewing direction, "
                                      "§5.5.2's M_p"},
    "given": {"nl": "Gegeven", "en": "Given"},
    "camera_position": {"nl": "camerapositie", "en": "camera position"},
    "looks_at": {"nl": "kijkt naar de oorsprong", "en": "looks at the origin"},
    "points": {"nl": "punten (WC)", "en": "points (WC)"},
    "in_plane": {"nl": "De camera staat in het {plane}-vlak en kijkt naar de oorsprong; "
                       "de view-up-vector is",
                 "en": "The camera lies in the {plane}-plane and looks at the origin; "
                       "the view-up vector is"},
    "angle": {"nl": "Hoek van de camera in het vlak (§5.4):",
              "en": "The camera's angle in its plane (§5.4):"},
    "basis_opengl": {"nl": "De assen van het viewcoördinatenstelsel zoals gluLookAt ze "
                           "bepaalt (§5.6.2); n wijst van de oorsprong naar de camera:",
                     "en": "The axes of the view coordinate system as gluLookAt makes them "
                           "(§5.6.2); n points from the origin towards the camera:"},
    "basis_kijkrichting": {"nl": "De assen van het viewcoördinatenstelsel; n wijst in de "
                                 "kijkrichting (§5.4: \u201en definieert de richting waarin "
                                 "de camera kijkt\u201d):",
                           "en": "The axes of the view coordinate system; n points along the "
                                 "viewing direction (§5.4: \u201cn defines the direction the "
                                 "camera looks in\u201d):"},
    "special_case": {"nl": "Het bijzondere geval van §5.4 voor een camera in het {plane}-vlak:",
                     "en": "§5.4's special case for a camera in the {plane}-plane:"},
    "translation_rotation": {"nl": "Translatie van de camera naar de oorsprong en rotatie "
                                   "(§5.4):",
                             "en": "Translation of the camera to the origin, and rotation "
                                   "(§5.4):"},
    "translation": {"nl": "Translatie van de camera naar de oorsprong (§5.4):",
                    "en": "Translation of the camera to the origin (§5.4):"},
    "view_matrix": {"nl": "De viewmatrix:", "en": "The view matrix:"},
    "persp_general": {"nl": "De algemene perspectiefmatrix (§5.5.2); de pseudo-diepte $s_z$, "
                            "$t_z$ brengt $[\\near, \\far]$ naar $[-1, +1]$.",
                      "en": "The general perspective matrix (§5.5.2); the pseudo-depth $s_z$, "
                            "$t_z$ takes $[\\near, \\far]$ to $[-1, +1]$."},
    "persp_opengl": {"nl": "OpenGL (glFrustum, §5.6.1) kijkt langs $-z_{{\\mathrm{{VC}}}}$: "
                           "$h = -z$, $x_h = \\near \\cdot x$, $y_h = \\near \\cdot y$, dus "
                           "$\\near$ op de diagonaal:",
                     "en": "OpenGL (glFrustum, §5.6.1) looks along $-z_{{\\mathrm{{VC}}}}$: "
                           "$h = -z$, $x_h = \\near \\cdot x$, $y_h = \\near \\cdot y$, so "
                           "$\\near$ on the diagonal:"},
    "persp_cursus": {"nl": "Zoals in de cursus, met $d = \\near$: $h = -z$, $x_h = -d\\,x$, "
                           "$y_h = -d\\,y$:",
                     "en": "As in the syllabus, with $d = \\near$: $h = -z$, $x_h = -d\\,x$, "
                           "$y_h = -d\\,y$:"},
    "norm_translation": {"nl": "Eerst een translatie: het midden van het clipping window naar "
                               "de z-as,",
                         "en": "First a translation: the centre of the clipping window onto "
                               "the z-axis,"},
    "norm_scaling": {"nl": "dan een schaling: het window naar $[-1, 1] \\times [-1, 1]$:",
                     "en": "then a scaling: the window to $[-1, 1] \\times [-1, 1]$:"},
    "norm_product": {"nl": "Samen, en gecombineerd met de perspectiefmatrix:",
                     "en": "Together, and combined with the perspective matrix:"},
    "equals_frustum": {"nl": "Dit is precies de matrix van glFrustum(xwmin, xwmax, ywmin, ywmax, "
                             "near, far) (§5.6.1).",
                       "en": "This is exactly the matrix of glFrustum(xwmin, xwmax, ywmin, "
                             "ywmax, near, far) (§5.6.1)."},
    "syllabus_final": {"nl": "Vergelijk met de eindmatrix van §5.5.2 (met \u2212near):",
                       "en": "Compare with §5.5.2's final matrix (with \u2212near):"},
    "viewport_text": {"nl": "glViewport(0, 0, $b$, $h$) met $b = {b}$, $h = {h}$, en het "
                            "standaard dieptebereik glDepthRange(0, 1): "
                            "$x_d = \\frac b2 (x_n + 1)$, $y_d = \\frac h2 (y_n + 1)$, en "
                            "$z_d = \\frac12 (z_n + 1)$ is de waarde in de dieptebuffer "
                            "(§3.3, §5.5.3, §5.6.2).",
                      "en": "glViewport(0, 0, $b$, $h$) with $b = {b}$, $h = {h}$, and the "
                            "default depth range glDepthRange(0, 1): "
                            "$x_d = \\frac b2 (x_n + 1)$, $y_d = \\frac h2 (y_n + 1)$, and "
                            "$z_d = \\frac12 (z_n + 1)$ is the depth-buffer value "
                            "(§3.3, §5.5.3, §5.6.2)."},
    "points_text": {"nl": "Elk punt gaat door de pijplijn van §5.3 (WC \u2192 VC \u2192 PC "
                          "\u2192 NC \u2192 DC); $P_h$ wordt gedehomogeniseerd door te delen "
                          "door $h$ (§5.5.2).",
                    "en": "Each point goes through §5.3's pipeline (WC \u2192 VC \u2192 PC "
                          "\u2192 NC \u2192 DC); $P_h$ is dehomogenised by dividing by $h$ "
                          "(§5.5.2)."},
    "step": {"nl": "stap", "en": "step"},
    "verdict": {"nl": "Zichtvolume", "en": "View volume"},
    "closest_by": {"nl": "Volgens de z-coördinaten in NC (hoe kleiner, hoe dichter bij de "
                         "camera: near \u2192 $-1$, far \u2192 $+1$):",
                   "en": "By the z coordinates in NC (the smaller, the closer to the camera: "
                         "near \u2192 $-1$, far \u2192 $+1$):"},
    "closest_same": {"nl": "P1 en P2 liggen even ver van de camera.",
                     "en": "P1 and P2 are equally far from the camera."},
    "closest_is": {"nl": "{point} ligt het dichtst bij de camera.",
                   "en": "{point} is closest to the camera."},
    "pictures": {"nl": "Figuren, getekend door OpenGL", "en": "Pictures, drawn by OpenGL"},
    "camera_sees": {"nl": "Wat de camera ziet", "en": "What the camera sees"},
    "camera_sees_caption": {
        "nl": "gluLookAt en glFrustum met de waarden hierboven, viewport {b} \u00d7 {h} pixels. "
              "De stippen tekent OpenGL; de ringen en namen staan op de DC die hier berekend "
              "zijn. Vallen ze samen, dan klopt de berekening.",
        "en": "gluLookAt and glFrustum with the values above, viewport {b} \u00d7 {h} pixels. "
              "OpenGL draws the dots; the rings and names sit at the DC computed here. "
              "Where they coincide, the computation is right."},
    "not_in_picture": {"nl": "{point} valt buiten het zichtvolume en staat niet in beeld.",
                       "en": "{point} lies outside the view volume and is not in the picture."},
    "overview": {"nl": "Overzicht", "en": "Overview"},
    "overview_caption": {
        "nl": "De camera C van buitenaf: wereldassen (x rood, y groen, z blauw), de kijkrichting "
              "naar de oorsprong, het near-vlak (clipping window) en het zichtvolume, P1 en P2.",
        "en": "The camera C from outside: world axes (x red, y green, z blue), the viewing "
              "direction to the origin, the near plane (clipping window) and the view volume, "
              "P1 and P2."},
    "volume": {"nl": "Het hele zichtvolume, van near tot far",
               "en": "The whole view volume, from near to far"},
    "scene": {"nl": "De scène is het reuzenrad van Deel 2.",
                 "en": "The scene is the Ferris wheel of part 2."},
    "verified": {"nl": "Controle met echte OpenGL (viewcalc verify)",
                 "en": "Check with real OpenGL (viewcalc verify)"},
    "equal": {"nl": "gelijk", "en": "equal"},
    "closest_short": {"nl": "dichtst", "en": "closest"},
    "student_col": {"nl": "student", "en": "student"},
    "matrices_col": {"nl": "matrices", "en": "matrices"},
    "point_col": {"nl": "punt", "en": "point"},
    "key_intro": {
        "nl": "Per student de sleutelmatrices en de coördinaten van P1 en P2 (4 beduidende "
              "cijfers). Conventie: {convention}.",
        "en": "Per student the key matrices and the coordinates of P1 and P2 (4 significant "
              "digits). Convention: {convention}."},
    "in": {"nl": "binnen", "en": "inside"},
    "out": {"nl": "buiten", "en": "outside"},
    "none": {"nl": "geen projectie", "en": "no projection"},
}


#: Command-line help (argparse reads it before --lang is known: both languages).
HELP = {
    "sheets": "antwoordbladen (PDF) per student en de antwoordsleutel / answer sheets and key",
    "sheet": "het antwoordblad (PDF) van één student / one student's answer sheet",
    "out": "map voor de PDF's / output directory",
    "jobs": "aantal parallelle LaTeX-processen (standaard: kernen + 1) / parallel jobs",
    "keep_tex": "bewaar de .tex-bestanden en figuren in deze map / keep .tex and pictures here",
    "no_key": "geen antwoordsleutel maken / no answer key",
}


def say(lang: str):
    """A ``say(key, **params)`` for the templates: sheet words first, then i18n's labels."""

    def lookup(key: str, **params) -> str:
        params.setdefault("year", YEAR)
        if key in WORDS:
            return WORDS[key][lang].format(**params)
        return i18n.label(key, lang, **params)

    return lookup
