"""The words of grading, in Dutch (default) and English: verdicts, named mistakes, headings, help.

Each named mistake has a title and an explanation a student can learn from:
what went wrong, why, and how to do it right (with the syllabus section).
"""
from __future__ import annotations

HELP = {
    "form": "leeg antwoordformulier (YAML) of klasblad (CSV), of een ontwerp uit een "
            "getypt PDF-verslag / blank answer form, class sheet, or a draft from a typed PDF",
    "from": "verslag (PDF) waaruit een ontwerp gelezen wordt, met pagina en plaats per item "
            "/ report (PDF) to read a draft from, with page and box per item",
    "form_format": "yaml: één formulier per student; csv: een klasblad / one form per "
                   "student, or a class sheet",
    "form_out": "uitvoerbestand (standaard: standaarduitvoer) / output file (default stdout)",
    "grade": "verbeter ingediende antwoorden (formulieren, klasbladen) / grade submissions",
    "submissions": "antwoordformulieren (.yaml, .json), klasbladen (.csv) en/of verslagen "
                   "(.pdf) / answer forms, class sheets and/or reports",
    "grade_out": "map voor feedback (Markdown, PDF, JSON) en klas.csv / output folder",
    "grade_format": "uitvoer op het scherm / what is printed: text or json",
    "weights": "gewichten per item (YAML/JSON) / weights file",
    "rel_tol": "relatieve tolerantie (standaard 1e-3) / relative tolerance",
    "abs_tol": "absolute tolerantie (standaard 5e-4) / absolute tolerance",
    "pixel_tol": "tolerantie op DC x en y in pixels (standaard 0.5) / DC tolerance in pixels",
    "no_pdf": "geen PDF-feedback maken / do not typeset PDF feedback",
    "copies_from": "tabel van een ander jaar om kopieën tegen te controleren, herhaalbaar / "
                   "another year's table to check for copied numbers, repeatable",
    "gradebook": "Toledo-cijferlijst (export, .csv of .xls) om in te vullen / Toledo gradebook "
                 "export to fill",
    "column": "kolom van de cijferlijst, bv. 'Deel 1' / gradebook column, e.g. 'Deel 1'",
    "gradebook_out": "het in te laden bestand (nooit de export zelf) / the file to upload "
                     "(never the export itself)",
    "scan": "een stapel ingescande verslagen (één PDF), per student gesplitst op naam of nr "
            "(herhaalbaar) / a pile of scanned reports, split per student (repeatable)",
}

VERDICTS = {
    "correct": {"nl": "juist", "en": "correct"},
    "follow_through": {"nl": "juist doorgerekend", "en": "follow-through"},
    "wrong": {"nl": "fout", "en": "wrong"},
    "missing": {"nl": "ontbreekt", "en": "missing"},
}

LABELS = {
    "title": {"nl": "Feedback Deel 1 — {student}", "en": "Feedback part 1 — {student}"},
    "score": {"nl": "Score: {score} / {max}", "en": "Score: {score} / {max}"},
    "convention": {"nl": "Herkende conventie: {convention}", "en": "Convention recognised: "
                                                                   "{convention}"},
    "source": {"nl": "Ingediend: {source}", "en": "Submitted: {source}"},
    "items": {"nl": "Antwoorden", "en": "Answers"},
    "mistakes": {"nl": "Vastgestelde fouten en opmerkingen", "en": "Mistakes and remarks"},
    "problems": {"nl": "Niet leesbaar (als ontbrekend verbeterd)",
                 "en": "Could not be read (graded as missing)"},
    "item": {"nl": "item", "en": "item"},
    "verdict": {"nl": "oordeel", "en": "verdict"},
    "points": {"nl": "punten", "en": "points"},
    "given": {"nl": "gegeven", "en": "given"},
    "expected": {"nl": "verwacht", "en": "expected"},
    "wrong_cells": {"nl": "foute elementen: {cells}", "en": "wrong entries: {cells}"},
    "convention_of": {"nl": "juist in conventie", "en": "right in convention"},
    "follow_through": {"nl": "volgt uit je eigen {basis}", "en": "follows from your own {basis}"},
    "cell": {"nl": "rij {row}, kolom {col}", "en": "row {row}, column {col}"},
    "component": {"nl": "component {i}", "en": "component {i}"},
    "items_affected": {"nl": "bij: {items}", "en": "in: {items}"},
    "no_mistakes": {"nl": "Geen fouten gevonden.", "en": "No mistakes found."},
    "error_row": {"nl": "niet verbeterd: {message}", "en": "not graded: {message}"},
    "duplicate": {"nl": "meer dan één inzending voor deze student: {sources}",
                  "en": "more than one submission for this student: {sources}"},
    "copied_from": {"nl": "{who}: {fit} van {given} items", "en": "{who}: {fit} of {given} items"},
    "other_table": {"nl": "{who} uit {table}", "en": "{who} of {table}"},
    "nothing_read": {"nl": "OCR las geen enkel item: nagekeken als leeg; neem over uit het "
                           "verslag (form --from geeft een concept)",
                     "en": "OCR read no item: graded as empty; take them from the report "
                           "(form --from gives a draft)"},
    "naam_mismatch": {"nl": "naam '{given}' hoort niet bij nr {nr} ({naam})",
                      "en": "name '{given}' does not belong to nr {nr} ({naam})"},
    "not_found": {"nl": "Niet gevonden in het verslag (leeg gelaten): {items}",
                  "en": "Not found in the report (left empty): {items}"},
    "all_found": {"nl": "Alle items gevonden.", "en": "All items found."},
    "gradebook_done": {"nl": "Toledo: {n} score(s) ingevuld in '{column}' → {out}",
                       "en": "Toledo: {n} score(s) filled in '{column}' → {out}"},
    "gradebook_unmatched": {"nl": "Toledo: niet gevonden in de cijferlijst (niet ingevuld): "
                                  "{students}",
                            "en": "Toledo: not found in the gradebook (left out): {students}"},
    "gradebook_ambiguous": {"nl": "Toledo: dubbelzinnig (niet ingevuld): {students}",
                            "en": "Toledo: ambiguous (left out): {students}"},
    "unplaced": {"nl": "Gezien maar niet geplaatst (niets geraden; vul zelf in wat klopt):",
                 "en": "Seen but not placed (nothing guessed; fill in what is right):"},
    "read_at": {"nl": "p. {page}, ({x0:.0f}, {top:.0f})–({x1:.0f}, {bottom:.0f}) pt, {evidence}",
                "en": "p. {page}, ({x0:.0f}, {top:.0f})–({x1:.0f}, {bottom:.0f}) pt, {evidence}"},
}

CONVENTION_NAMES = {
    "opengl": {"nl": "opengl (gluLookAt en glFrustum, zoals OpenGL rekent)",
               "en": "opengl (gluLookAt and glFrustum, as OpenGL computes)"},
    "cursus": {"nl": "cursus (de formules van §5.4 en §5.5.2 letterlijk)",
               "en": "cursus (the syllabus's formulas of §5.4 and §5.5.2, literally)"},
    "kijkrichting": {"nl": "kijkrichting (n in de kijkrichting, met M_p van §5.5.2)",
                     "en": "kijkrichting (n along the viewing direction, with §5.5.2's M_p)"},
}

MISTAKES = {
    "forgot_divide": {
        "nl": ("Perspectiefdeling vergeten",
               "PC is de gedehomogeniseerde P_h: deel x_h, y_h en z_h door de homogene "
               "coördinaat h (§5.5.2, 'P_p gedehomogeniseerde P_h'). Zonder die deling hangen "
               "de coördinaten nog af van de afstand tot de camera en komt de normalisatie "
               "niet in de kubus (−1,−1,−1)…(1,1,1) uit."),
        "en": ("Perspective divide forgotten",
               "PC is P_h dehomogenised: divide x_h, y_h and z_h by the homogeneous "
               "coordinate h (§5.5.2). Without that division the coordinates still depend on "
               "the distance to the camera and normalisation does not land in the cube "
               "(−1,−1,−1)…(1,1,1)."),
    },
    "viewport_homogeneous": {
        "nl": ("Viewport op homogene coördinaten toegepast",
               "De viewportmatrix werkt op de genormaliseerde coördinaten ná de deling door h "
               "(§5.5.3): eerst P_h → PC (delen), dan normaliseren naar NC, dan pas NC → DC. "
               "Op homogene coördinaten toegepast schaalt de translatie b/2, h/2 niet mee."),
        "en": ("Viewport applied to homogeneous coordinates",
               "The viewport matrix acts on normalised coordinates after the division by h "
               "(§5.5.3): first P_h → PC (divide), then normalise to NC, only then NC → DC. "
               "Applied to homogeneous coordinates, the translation b/2, h/2 is not scaled "
               "along."),
    },
    "tr_order": {
        "nl": ("T·R in plaats van R·T",
               "M_WC,VC = R × T (§5.4): eerst verschuift T de camera naar de oorsprong, dan "
               "draait R de assen. Matrixvermenigvuldiging is niet commutatief; T·R draait "
               "eerst en verschuift dan over de niet-gedraaide cameracoördinaten."),
        "en": ("T·R instead of R·T",
               "M_WC,VC = R × T (§5.4): T first moves the camera to the origin, then R "
               "rotates the axes. Matrix multiplication does not commute; T·R rotates first "
               "and then translates by the unrotated camera coordinates."),
    },
    "transposed": {
        "nl": ("Matrix getransponeerd",
               "De matrix staat kolom per kolom in plaats van rij per rij. In de cursus werken "
               "matrices op kolomvectoren (P' = M × P): de translatie staat in de laatste "
               "kolom, de laatste rij van een perspectiefmatrix is (0, 0, −1, 0). "
               "(glGetDoublev geeft matrices kolom per kolom terug.)"),
        "en": ("Matrix transposed",
               "The matrix is written column by column instead of row by row. In the syllabus "
               "matrices act on column vectors (P' = M × P): the translation is in the last "
               "column, the last row of a perspective matrix is (0, 0, −1, 0). (glGetDoublev "
               "returns matrices column by column.)"),
    },
    "single_entry": {
        "nl": ("Eén element fout (tikfout?)",
               "Alle elementen op één na zijn juist: {where} is {given}, verwacht {expected}. "
               "Controleer die ene berekening of overschrijffout."),
        "en": ("One entry wrong (a typo?)",
               "All entries but one are right: {where} is {given}, expected {expected}. "
               "Check that one calculation or copying slip."),
    },
    "degrees_radians": {
        "nl": ("Graden en radialen verwisseld",
               "cos θ en sin θ zijn berekend van θ in de verkeerde eenheid ({mix}). Met "
               "tan θ uit de cameracoördinaten (§5.4) is θ = arctan(...) in radialen of "
               "graden: zet de rekenmachine in dezelfde modus, of reken zonder θ: "
               "cos θ = 1/√(1 + tan²θ), sin θ = tan θ · cos θ."),
        "en": ("Degrees and radians mixed up",
               "cos θ and sin θ were computed from θ in the wrong unit ({mix}). With tan θ "
               "from the camera coordinates (§5.4), θ = arctan(...) is in radians or degrees: "
               "keep the calculator in the same mode, or avoid θ: cos θ = 1/√(1 + tan²θ), "
               "sin θ = tan θ · cos θ."),
    },
    "closest_inverted": {
        "nl": ("Besluit over het dichtste punt omgekeerd",
               "Het punt met de kleinste NC z ligt het dichtst bij de camera: de normalisatie "
               "brengt near naar z = −1 en far naar z = +1 (§5.5.2)."),
        "en": ("Closest-point conclusion inverted",
               "The point with the smaller NC z is closest to the camera: normalisation maps "
               "near to z = −1 and far to z = +1 (§5.5.2)."),
    },
    "coarse_rounding": {
        "nl": ("Juist, maar te grof afgerond",
               "De waarden kloppen, maar met één tot drie beduidende cijfers is de afwijking "
               "groter dan de tolerantie. Reken met volle precisie verder en rond pas het "
               "eindresultaat af op vier beduidende cijfers (of geef de exacte vorm, "
               "bv. 5√34/34)."),
        "en": ("Right, but rounded too coarsely",
               "The values are right, but with one to three significant digits the error "
               "exceeds the tolerance. Carry full precision and round only the result, to "
               "four significant digits (or give the exact form, e.g. 5√34/34)."),
    },
    "mixed_conventions": {
        "nl": ("Conventies gemengd",
               "Deze antwoorden zijn juist in een andere conventie ({others}) dan de rest "
               "({chosen}). Elke conventie is op zich correct, maar samen geven ze geen "
               "consistente pijplijn: kies er één (zie de cursus §5.4 en §5.5.2)."),
        "en": ("Conventions mixed",
               "These answers are right in another convention ({others}) than the rest "
               "({chosen}). Each convention is correct on its own, but mixed they do not make "
               "a consistent pipeline: choose one (syllabus §5.4 and §5.5.2)."),
    },
    "yz_literal_near": {
        "nl": ("yz-camera met het teken van near uit de cursus: NC buiten de kubus",
               "Je volgde de cursus letterlijk (juist gerekend, conventie cursus), maar voor "
               "een camera in het yz-vlak wijst n in de R van §5.4 naar de camera, terwijl "
               "M_p van §5.5.2 (met −near) n in de kijkrichting verwacht. Daardoor valt NC z "
               "buiten [−1, 1] en zouden de punten geclipt worden. Keer de derde rij van R om "
               "([0, −sin θ, −cos θ]) en NC en DC worden die van OpenGL."),
        "en": ("yz camera with the syllabus's near sign: NC outside the cube",
               "You followed the syllabus literally (computed right, convention cursus), but "
               "for a camera in the yz-plane the R of §5.4 points n towards the camera, while "
               "§5.5.2's M_p (with −near) expects n along the viewing direction. So NC z falls "
               "outside [−1, 1] and the points would be clipped. Negate R's third row "
               "([0, −sin θ, −cos θ]) and NC and DC become OpenGL's."),
    },
    "copied": {
        "nl": ("Getallen van een andere student",
               "Deze getallen horen bij de gegevens van {who}: {fit} van {given} items (bij je "
               "eigen gegevens: {own}). Reken met de gegevens van je eigen rij in de tabel; de "
               "score is berekend met je eigen gegevens."),
        "en": ("Another student's numbers",
               "These numbers belong to the data of {who}: {fit} of {given} items (to your own "
               "data: {own}). Work with your own row of the table; the score is computed with "
               "your own data."),
    },
}

UNIT_MIXES = {
    "degrees_as_radians": {"nl": "θ in graden, rekenmachine in radialen",
                           "en": "θ in degrees, calculator in radians"},
    "radians_as_degrees": {"nl": "θ in radialen, rekenmachine in graden",
                           "en": "θ in radians, calculator in degrees"},
}


def label(key: str, lang: str, **params) -> str:
    return LABELS[key][lang].format(**params)


def verdict(code: str, lang: str) -> str:
    return VERDICTS[code][lang]
