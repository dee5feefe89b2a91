"""Whose report is it: the student named on the pages, by name or by number.  Pure.

A number counts after ``nr``, ``nummer``, ``studentnummer`` or ``student``
(``Beuselinck — nr. 1``, ``Studentnummer: 3``); a name counts when the page
spells a student's ``naam`` as one word or as consecutive words (``De Smedt``
for ``DeSmedt``), case and accents folded.  Name and number must agree; two
names or two numbers, or none: ``None`` with the reason (never a guess).
"""
from __future__ import annotations

import re
import unicodedata

from .layout import lines_of

_NUMBER_WORDS = {"nr", "nr.", "nr:", "nummer", "studentnummer", "studentnr", "student",
                 "number", "no", "no."}


def _key(text: str) -> str:
    text = unicodedata.normalize("NFKD", text.casefold())
    return re.sub(r"[^0-9a-z]", "", "".join(c for c in text if not unicodedata.combining(c)))


def identify_student(pages, table):
    """``(student, "")`` for the one student the pages name, else ``(None, reason)``.

    ``reason`` is Dutch with English, for the pile splitter's list of pages it
    could not attribute.
    """
    # line by line (layout's lines): OCR boxes one line's words a few points apart in top
    words = [t.word.text for page in pages for line in lines_of(page) for t in line.tokens]
    keys = [_key(w) for w in words]
    by_name = {_key(s.naam): s for s in table.students}
    longest = max((len(k) for k in by_name), default=0)
    named = set()
    for i in range(len(keys)):
        joined = ""
        for j in range(i, min(i + 4, len(keys))):
            joined += keys[j]
            if len(joined) > longest:
                break
            if joined in by_name:
                named.add(by_name[joined].nr)
    numbered = set()
    by_nr = {s.nr: s for s in table.students}
    for i, w in enumerate(words[:-1]):
        if w.casefold().rstrip(":") in _NUMBER_WORDS or w.casefold() in _NUMBER_WORDS:
            nxt = words[i + 1].strip(":.,;()")
            if nxt.isdigit() and int(nxt) in by_nr:
                numbered.add(int(nxt))
    both = named & numbered if named and numbered else named or numbered
    if len(both) == 1:
        return by_nr[both.pop()], ""
    if named and numbered and not (named & numbered):
        numbers = ", ".join(map(str, sorted(numbered)))
        return None, (f"naam ({_names(named, by_nr)}) en nr ({numbers}) "
                      "spreken elkaar tegen (name and number disagree)")
    if len(both) > 1:
        return None, (f"meerdere studenten genoemd (several students named): "
                      f"{_names(both, by_nr)}")
    return None, "geen naam of nr van een student gevonden (no student's name or number found)"


def _names(nrs, by_nr) -> str:
    return ", ".join(by_nr[n].label for n in sorted(nrs))
