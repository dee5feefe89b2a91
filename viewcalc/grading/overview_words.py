"""The words of the class overview (``klasoverzicht``), in Dutch (default) and English."""
from __future__ import annotations

WORDS = {
    "title": {"nl": "Klasoverzicht Deel 1", "en": "Class overview, part 1"},
    "summary": {"nl": "{n} verslagen verbeterd{errors}; score gemiddeld {mean} / {max}, mediaan "
                      "{median}, van {low} tot {high}",
                "en": "{n} reports graded{errors}; mean score {mean} / {max}, median {median}, "
                      "from {low} to {high}"},
    "errors": {"nl": ", {k} niet verbeterd", "en": ", {k} not graded"},
    "histogram": {"nl": "Verdeling van de scores", "en": "Score distribution"},
    "score_axis": {"nl": "score", "en": "score"},
    "students_axis": {"nl": "studenten", "en": "students"},
    "items": {"nl": "Per item: juist, juist doorgerekend, fout, ontbreekt",
              "en": "Per item: right, follow-through, wrong, missing"},
    "share_axis": {"nl": "aandeel van de verslagen", "en": "share of the reports"},
    "groups": {"nl": "Per vlak en conventie: % juist (met doorrekenen)",
               "en": "Per plane and convention: % right (with follow-through)"},
    "mistakes": {"nl": "Benoemde fouten, van vaak naar zelden",
                 "en": "Named mistakes, most frequent first"},
    "mistake": {"nl": "fout", "en": "mistake"},
    "students": {"nl": "studenten", "en": "students"},
    "most_in": {"nl": "vooral bij", "en": "mostly in"},
    "no_mistakes": {"nl": "Geen benoemde fouten.", "en": "No named mistakes."},
    "flagged": {"nl": "Gemarkeerde studenten", "en": "Students flagged"},
    "no_flagged": {"nl": "Niemand gemarkeerd.", "en": "Nobody flagged."},
    "not_graded": {"nl": "Niet verbeterd", "en": "Not graded"},
    "all": {"nl": "alle", "en": "all"},
    "group_n": {"nl": "aantal", "en": "count"},
    "group_mean": {"nl": "gem. score", "en": "mean score"},
    "plane": {"nl": "{plane}-vlak", "en": "{plane}-plane"},
    "mixed_flag": {"nl": "conventies gemengd ({chosen} en {others}): {items}",
                   "en": "conventions mixed ({chosen} and {others}): {items}"},
    "copied_flag": {"nl": "getallen van {who}: {fit} van {given} items (eigen gegevens: {own})",
                    "en": "numbers of {who}: {fit} of {given} items (own data: {own})"},
}

def word(key: str, lang: str, **params) -> str:
    return WORDS[key][lang].format(**params)
