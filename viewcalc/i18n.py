"""The words viewcalc says, in Dutch (default) and English.

Messages are looked up by a code; the engine returns codes with parameters
(:class:`~viewcalc.conventions.Note`) and never text, so every output speaks
the language the user asked for.
"""
from __future__ import annotations

LANGS = ("nl", "en")

#: The conventions' names, as the command line offers them (viewcalc.conventions registers
#: one for each; a test keeps the two equal): the parser is built without the engine and
#: numpy, so that `viewcalc sheets` starts its OpenGL worker 0.1 s sooner.
CONVENTION_NAMES = ("cursus", "kijkrichting", "opengl")

#: Command-line help (argparse reads it before --lang is known: both languages).
HELP = {
    "prog": "viewcalc: uitgewerkte oplossingen, antwoordbladen, verbetering en een OpenGL-"
            "scheidsrechter voor het project Computergrafieken (worked solutions, answer "
            "sheets, grading and an OpenGL referee).",
    "table": "klassentabel (CSV; standaard de meegeleverde students.csv) / class table",
    "student": "student (naam of nr), herhaalbaar / student name or number, repeatable",
    "all": "alle studenten (standaard) / all students (default)",
    "lang": "taal van de uitvoer / output language (nl, en)",
    "convention": "conventie: opengl (standaard), cursus, kijkrichting / convention",
    "solve": "uitgewerkte oplossing per student / worked solution per student",
}

NOTES = {
    "cursus_left_handed": {
        "nl": "De cursus (§5.4) laat n in de kijkrichting wijzen: det R = −1, het view-"
              "coördinatenstelsel is linkshandig en z_VC is het tegengestelde van die van "
              "OpenGL (gluLookAt); ook PC_h is het tegengestelde. Na de deling door h zijn "
              "PC, NC en DC gelijk aan die van OpenGL.",
        "en": "The syllabus (§5.4) points n along the viewing direction: det R = −1, view "
              "coordinates are left-handed and z_VC is the negative of OpenGL's (gluLookAt); "
              "so is PC_h. After the division by h, PC, NC and DC equal OpenGL's.",
    },
    "cursus_yz_mismatch": {
        "nl": "Camera in het yz-vlak: de R van de cursus (§5.4) is die van gluLookAt (n wijst "
              "naar de camera), maar de perspectiefmatrix van §5.5.2 (met −near) verwacht n in "
              "de kijkrichting. Met de positieve near en far uit de tabel klappen x en y om en "
              "valt NC z buiten [−1, 1]. Wie de derde rij van R omkeert ([0, −sin θ, −cos θ]) "
              "krijgt de NC en DC van OpenGL (conventie 'kijkrichting').",
        "en": "Camera in the yz-plane: the syllabus's R (§5.4) is gluLookAt's (n points towards "
              "the camera), but §5.5.2's perspective matrix (with −near) expects n along the "
              "viewing direction. With the table's positive near and far, x and y flip and NC z "
              "falls outside [−1, 1]. Negating R's third row ([0, −sin θ, −cos θ]) gives "
              "OpenGL's NC and DC (convention 'kijkrichting').",
    },
    "cursus_quadrant": {
        "nl": "tan θ = {formula} met {axis} = {value} < 0: θ = arctan({formula}) ligt in het "
              "verkeerde kwadrant, cos θ krijgt het verkeerde teken en deze camera kijkt niet "
              "naar de oorsprong. De bijzondere gevallen van §5.4 veronderstellen positieve "
              "coördinaten: deze uitwerking is fout; gebruik de conventie opengl of kijkrichting.",
        "en": "tan θ = {formula} with {axis} = {value} < 0: θ = arctan({formula}) lies in the "
              "wrong quadrant, cos θ gets the wrong sign and this camera does not look at the "
              "origin. §5.4's special cases assume positive coordinates: this solution is "
              "wrong; use the opengl or kijkrichting convention.",
    },
    "kijkrichting": {
        "nl": "n wijst in de kijkrichting (R = diag(1, 1, −1)·R_gluLookAt, det R = −1) met de "
              "perspectiefmatrix van §5.5.2 (−near): PC, NC en DC zijn gelijk aan die van OpenGL.",
        "en": "n points along the viewing direction (R = diag(1, 1, −1)·R_gluLookAt, det R = −1) "
              "with §5.5.2's perspective matrix (−near): PC, NC and DC equal OpenGL's.",
    },
    "no_projection": {
        "nl": "{point} ligt in het vlak van de camera (z_VC = 0, dus h = 0): geen projectie.",
        "en": "{point} lies in the camera's plane (z_VC = 0, so h = 0): no projection.",
    },
}

#: Words of the worked solution (terminal and sheets).
LABELS = {
    "student": {"nl": "Student", "en": "Student"},
    "camera": {"nl": "camera", "en": "camera"},
    "plane": {"nl": "{plane}-vlak", "en": "{plane}-plane"},
    "convention": {"nl": "conventie", "en": "convention"},
    "data": {"nl": "Gegevens", "en": "Data"},
    "viewport": {"nl": "viewport", "en": "viewport"},
    "window": {"nl": "clipping window", "en": "clipping window"},
    "step_view": {"nl": "1. Viewtransformatie: wereld- naar viewcoördinaten (WC → VC, §5.4)",
                  "en": "1. View transformation: world to view coordinates (WC → VC, §5.4)"},
    "step_persp": {"nl": "2. Algemene perspectiefprojectie: view- naar projectiecoördinaten "
                         "(VC → PC, §5.5.2)",
                   "en": "2. General perspective projection: view to projection coordinates "
                         "(VC → PC, §5.5.2)"},
    "step_norm": {"nl": "3. Normalisatie naar de kubus (−1,−1,−1)…(1,1,1): projectie- naar "
                        "genormaliseerde coördinaten (PC → NC, §5.5.2)",
                  "en": "3. Normalisation to the cube (−1,−1,−1)…(1,1,1): projection to "
                        "normalised coordinates (PC → NC, §5.5.2)"},
    "step_viewport": {"nl": "4. Viewport: genormaliseerde naar displaycoördinaten (NC → DC, "
                            "§3.3, §5.5.3)",
                      "en": "4. Viewport: normalised to display coordinates (NC → DC, "
                            "§3.3, §5.5.3)"},
    "step_points": {"nl": "5. De punten", "en": "5. The points"},
    "step_closest": {"nl": "6. Dichtste punt bij de camera",
                     "en": "6. Closest point to the camera"},
    "remarks": {"nl": "Opmerkingen", "en": "Remarks"},
    "inside": {"nl": "binnen het zichtvolume", "en": "inside the view volume"},
    "outside": {"nl": "buiten het zichtvolume (geclipt): {what}",
                "en": "outside the view volume (clipped): {what}"},
    "no_projection": {"nl": "geen projectie (h = 0)", "en": "no projection (h = 0)"},
    "closest": {
        "nl": "{point} ligt het dichtst bij de camera: z_NC = {z_close} < {z_far} ({other}).",
        "en": "{point} is closest to the camera: z_NC = {z_close} < {z_far} ({other})."},
    "closest_equal": {"nl": "P1 en P2 liggen even ver: z_NC is gelijk ({z}).",
                      "en": "P1 and P2 are equally far: equal z_NC ({z})."},
    "closest_only": {"nl": "{point} is het enige punt met een projectie.",
                     "en": "{point} is the only point with a projection."},
    "closest_none": {"nl": "Geen van beide punten heeft een projectie.",
                     "en": "Neither point has a projection."},
    "closest_rule": {"nl": "Hoe kleiner z_NC, hoe dichter bij de camera (near → −1, far → +1).",
                     "en": "The smaller z_NC, the closer to the camera (near → −1, far → +1)."},
}


def note_text(note, lang: str = "nl") -> str:
    """A :class:`~viewcalc.conventions.Note` in words."""
    params = {k: _plain(v) for k, v in note.params.items()}
    return NOTES[note.code][lang].format(**params)


def label(key: str, lang: str = "nl", **params) -> str:
    return LABELS[key][lang].format(**params)


def _plain(value) -> str:
    from . import exact

    return value if isinstance(value, str) else exact.text(value)
