"""The words of ``viewcalc table new``, in Dutch (default) and English."""
from __future__ import annotations

HELP = {
    "table": "klassentabellen: een nieuwe tabel maken / class tables: make a new one",
    "new": "nieuwe klassentabel voor een volgend jaar (elke rij gecontroleerd, ook met OpenGL) "
           "/ a new class table for next year (every row checked, also with OpenGL)",
    "names": "namenlijst: één naam per regel, een klassentabel (kolom naam) of een Toledo-"
             "export / list of names, a class table or a Toledo gradebook export",
    "count": "aantal studenten (namen Student001, ...) / number of students",
    "seed": "startwaarde: dezelfde seed geeft dezelfde tabel (standaard: willekeurig, "
            "getoond) / seed: the same seed gives the same table (default: random, printed)",
    "out": "de nieuwe tabel (CSV) / the new table (CSV)",
    "avoid": "tabel waarvan geen rij (of antwoorden) terug mag komen, herhaalbaar; de "
             "meegeleverde 2018-19-tabel altijd / table whose rows must not come back, "
             "repeatable; the bundled 2018-19 table always",
    "planes": "verdeling over de vlakken xy:xz:yz (standaard 1:1:1; de opdracht: 6:9:9) / "
              "share of the planes xy:xz:yz",
    "outside": "aandeel van de punten buiten het zichtvolume (standaard 0, zoals de opdracht) "
               "/ share of the points outside the view volume (default 0, as the assignment)",
    "allow_ties": "P1 en P2 mogen even diep liggen (NC z gelijk) / allow equal NC z",
}

WORDS = {
    "title": {"nl": "Nieuwe klassentabel: {n} studenten (seed {seed}) → {out}",
              "en": "New class table: {n} students (seed {seed}) → {out}"},
    "planes": {"nl": "  camera per vlak: {counts}", "en": "  cameras per plane: {counts}"},
    "points": {"nl": "  punten binnen het zichtvolume: {inside}, erbuiten: {outside} "
                     "(rijen met 0/1/2 punten buiten: {rows})",
               "en": "  points inside the view volume: {inside}, outside: {outside} "
                     "(rows with 0/1/2 points outside: {rows})"},
    "kappa": {"nl": "  conditie κ van glFrustum: {low} … {high}",
              "en": "  glFrustum's conditioning κ: {low} … {high}"},
    "verified": {"nl": "  gecontroleerd met {gl}: {ok}/{n} rijen in overeenstemming, grootste "
                       "afwijking {dev:.0e}",
                 "en": "  verified with {gl}: {ok}/{n} rows agree, largest deviation "
                       "{dev:.0e}"},
    "avoided": {"nl": "  vermeden: {tables}", "en": "  avoided: {tables}"},
    "disagree": {"nl": "OpenGL is het niet eens met rij {rows}: er is niets geschreven",
                 "en": "OpenGL disagrees with row(s) {rows}: nothing was written"},
}


def word(key: str, lang: str, **params) -> str:
    return WORDS[key][lang].format(**params)
