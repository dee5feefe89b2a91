"""The referee's words (Dutch and English): command-line help and the report's phrases.

Apart from :mod:`.report`, so that building the command line costs no sympy import.
"""
from __future__ import annotations

#: Command-line help (argparse reads it before --lang is known: both languages).
HELP = {
    "verify": "controleer elk getal met echte OpenGL (OSMesa) / check every number against "
              "real OpenGL (OSMesa)",
    "format": "uitvoer: tabel per student (text) of JSON / output: a table per student or JSON",
}

WORDS = {
    "modelview": {"nl": "gluLookAt → M_WC,VC", "en": "gluLookAt → M_WC,VC"},
    "projection": {"nl": "glFrustum → M_VC,NC", "en": "glFrustum → M_VC,NC"},
    "viewport": {"nl": "glViewport → M_NC,DC", "en": "glViewport → M_NC,DC"},
    "feedback": {"nl": "feedback {point} → DC", "en": "feedback {point} → DC"},
    "pixel": {"nl": "pixel {point} → DC", "en": "pixel {point} → DC"},
    "relation": {"nl": "{conv} ↔ opengl", "en": "{conv} ↔ opengl"},
    "relation_gl": {"nl": "{conv} ↔ OpenGL (Mesa)", "en": "{conv} ↔ OpenGL (Mesa)"},
    "opengl": {"nl": "OpenGL", "en": "OpenGL"},
    "head": {"nl": "controle|grootste afwijking|tolerantie|oordeel|",
             "en": "check|largest deviation|tolerance|verdict|"},
    "ok": {"nl": "ok", "en": "ok"},
    "fail": {"nl": "AFWIJKING", "en": "MISMATCH"},
    "clipped": {"nl": "geclipt", "en": "clipped"},
    "dark": {"nl": "geen pixel", "en": "no pixel"},
    "depth": {"nl": "diepte", "en": "depth"},
    "engine": {"nl": "engine", "en": "engine"},
    "relations": {"nl": "{n} relaties", "en": "{n} relations"},
    "relations_one": {"nl": "1 relatie", "en": "1 relation"},
    "failed": {"nl": "faalt: {what}", "en": "fails: {what}"},
    "clipped_in_gl": {"nl": "GL clipt het punt, de engine niet",
                      "en": "GL clips the point, the engine does not"},
    "not_clipped_in_gl": {"nl": "GL tekent het punt, de engine clipt het",
                          "en": "GL draws the point, the engine clips it"},
    "lit_without_projection": {"nl": "GL tekent een punt zonder projectie (h = 0)",
                               "en": "GL draws a point without projection (h = 0)"},
    "several_pixels": {"nl": "meer dan één pixel", "en": "more than one pixel"},
    "wrong_pixel": {"nl": "verkeerde pixel, verwacht {expected}",
                    "en": "wrong pixel, expected {expected}"},
    "no_pixel": {"nl": "geen pixel, verwacht {expected}", "en": "no pixel, expected {expected}"},
    "gl_error": {"nl": "OpenGL-fout: {error}", "en": "OpenGL error: {error}"},
    "departs": {"nl": "{conv} wijkt af van OpenGL:", "en": "{conv} departs from OpenGL:"},
    "no_departure": {"nl": "{conv} is overal gelijk aan OpenGL",
                     "en": "{conv} equals OpenGL everywhere"},
    "negated": {"nl": "tegengesteld", "en": "negated"},
    "inside": {"nl": "binnen", "en": "inside"},
    "outside": {"nl": "buiten", "en": "outside"},
    "why": {"nl": "waarom:", "en": "why:"},
    "student_ok": {"nl": "→ in overeenstemming met OpenGL",
                   "en": "→ agrees with OpenGL"},
    "student_fail": {"nl": "→ NIET in overeenstemming met OpenGL: {checks}",
                     "en": "→ does NOT agree with OpenGL: {checks}"},
    "verdict_ok": {"nl": "Oordeel: {n}/{n} studenten in overeenstemming met OpenGL; "
                         "grootste afwijking {dev}.",
                   "en": "Verdict: {n}/{n} students agree with OpenGL; largest deviation {dev}."},
    "verdict_fail": {"nl": "Oordeel: {bad}/{n} studenten NIET in overeenstemming met OpenGL: "
                           "{who}.",
                     "en": "Verdict: {bad}/{n} students do NOT agree with OpenGL: {who}."},
    "renderer": {"nl": "Renderer: {renderer}; {version}", "en": "Renderer: {renderer}; {version}"},
    "stamp_ok": {"nl": "gecontroleerd met {gl}, grootste afwijking {dev}",
                 "en": "checked with {gl}, largest deviation {dev}"},
    "stamp_fail": {"nl": "NIET in overeenstemming met {gl} (grootste afwijking {dev})",
                   "en": "does NOT agree with {gl} (largest deviation {dev})"},
    "no_context": {"nl": "viewcalc verify: geen OpenGL-context: {error}",
                   "en": "viewcalc verify: no OpenGL context: {error}"},
}
