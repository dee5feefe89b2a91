"""The new class's students, from a file: a plain list of names, another year's class table,
or Toledo's gradebook export (:mod:`viewcalc.gradebook`, then with usernames and student IDs).

- a gradebook export (``Last Name``, ``First Name``, …): the last name is the table's ``naam``,
  as in the assignment's table; students who share a last name get their first name's initial
  in front (the assignment's ``CHuybrechts``, ``JHuybrechts``), or their whole first name when
  that is not enough; Blackboard's student-preview account is left out;
- a CSV whose header has ``naam`` (a class table of any year): that column, and ``student_id``
  and ``username`` if present;
- otherwise one name per line; empty lines and lines starting with ``#`` are skipped.
"""
from __future__ import annotations

import csv
import io
from collections import Counter
from pathlib import Path

from .. import gradebook
from .generate import Entrant

MAX_BYTES = 4 * 1024 * 1024
MAX_NAME = 80


class NamesError(ValueError):
    """A names file that cannot be used; the message names the file (and line)."""


def read_names(path: str | Path) -> list[Entrant]:
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise NamesError(f"{path}: kan het bestand niet lezen (cannot read the file): "
                         f"{exc.strerror or exc}") from exc
    if len(raw) > MAX_BYTES:
        raise NamesError(f"{path}: groter dan {MAX_BYTES // 2**20} MB (too large)")
    try:
        text = gradebook.decode(raw, str(path))[0]
        export = gradebook.parse_export(raw, str(path))
    except gradebook.GradebookError:
        export = None
    if export is not None:
        entrants = from_gradebook(gradebook.people(export))
    else:
        entrants = from_text(text, str(path))
    if not entrants:
        raise NamesError(f"{path}: geen namen gevonden (no names found)")
    for i, e in enumerate(entrants, start=1):
        if len(e.naam) > MAX_NAME or any(ord(c) < 32 for c in e.naam):
            raise NamesError(f"{path}: naam {i} is te lang of bevat stuurtekens "
                             "(name too long or with control characters)")
    return entrants


def from_gradebook(persons) -> list[Entrant]:
    """Entrants from gradebook rows, named as the assignment names its students."""
    # Blackboard's "student preview" account (username ending in _previewuser) is no student
    persons = [p for p in persons if (p.last or p.first)
               and not p.username.casefold().endswith("_previewuser")]
    last = Counter(p.last.casefold() for p in persons)
    initial = Counter((p.first[:1] + p.last).casefold() for p in persons)

    def naam(p):
        if last[p.last.casefold()] == 1 or not p.first:
            return p.last or p.first
        if initial[(p.first[:1] + p.last).casefold()] == 1:
            return p.first[:1] + p.last
        return f"{p.first} {p.last}"

    return [Entrant(naam(p), p.student_id, p.username) for p in persons]


def from_text(text: str, source: str) -> list[Entrant]:
    """A class table (a header with ``naam``) or a plain list of names."""
    lines = text.splitlines()
    header = lines[0].casefold() if lines else ""
    delimiter = ";" if header.count(";") > header.count(",") else ","
    columns = [c.strip() for c in header.split(delimiter)]
    if "naam" in columns:
        reader = csv.DictReader(io.StringIO(text), delimiter=delimiter)
        reader.fieldnames = [(f or "").strip().casefold() for f in reader.fieldnames or []]
        out = []
        for record in reader:
            naam = (record.get("naam") or "").strip()
            if not naam:
                if any((v or "").strip() for v in record.values() if isinstance(v, str)):
                    raise NamesError(f"{source}, rij {reader.line_num}: lege naam (empty name)")
                continue
            out.append(Entrant(naam, (record.get("student_id") or "").strip(),
                               (record.get("username") or "").strip()))
        return out
    return [Entrant(line.strip()) for line in lines
            if line.strip() and not line.lstrip().startswith("#")]
