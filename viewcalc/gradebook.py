"""Toledo's gradebook (Blackboard Learn Ultra): read an export, fill one column, write the upload.

A teacher downloads the gradebook, fills a column offline and uploads the file again. Blackboard
exports it as

- CSV: UTF-8, with or without a byte-order mark, ``,`` between fields, every field quoted;
- "xls": not a spreadsheet but tab-delimited UTF-16 text (little-endian, with a byte-order mark).

Columns ``Last Name``, ``First Name``, ``Username``, ``Student ID``, ``Last Access``,
``Availability`` and one per gradable item, e.g. ``Deel 1 [Total Pts: 25 Score] |1234567``
(Dutch headers such as ``Achternaam`` are read too). A re-saved file (Excel: ``;`` and cp1252)
works as well.

Byte for byte: :func:`read_export` splits the decoded text into fields and keeps each field's
span; :func:`filled` replaces only the spans of one column in the rows given and encodes the text
again with the export's own encoding and byte-order mark. Decoding is checked to be lossless when
the file is read, so every other byte of the upload is the export's. Pure apart from
:func:`read_export` reading the file.
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

#: At most this many bytes: a class's gradebook is some kilobytes.
MAX_BYTES = 16 * 1024 * 1024

#: The fixed columns, by role, as Blackboard names them in English and in Dutch.
ROLES = {
    "last": ("last name", "achternaam", "familienaam"),
    "first": ("first name", "voornaam"),
    "username": ("username", "gebruikersnaam"),
    "student_id": ("student id", "studentnummer", "student-id", "studentid"),
}
FIXED = ROLES["last"] + ROLES["first"] + ROLES["username"] + ROLES["student_id"] + (
    "last access", "laatste toegang", "availability", "beschikbaarheid", "child course id")

_BOMS = ((b"\xef\xbb\xbf", "utf-8"), (b"\xff\xfe", "utf-16-le"), (b"\xfe\xff", "utf-16-be"))


class GradebookError(ValueError):
    """A gradebook that cannot be read or filled; the message names the file."""


@dataclass(frozen=True)
class Cell:
    """One field: its text and its span ``[start, end)`` in the decoded text (quotes included)."""

    value: str
    start: int
    end: int
    quoted: bool


@dataclass(frozen=True)
class Export:
    """A gradebook export as read: the decoded ``text``, how to encode it again, and its cells
    (``rows[0]`` is the header)."""

    source: str
    text: str
    encoding: str
    bom: bytes
    delimiter: str
    rows: tuple

    @property
    def header(self) -> tuple:
        return tuple(c.value.strip() for c in self.rows[0])

    def role(self, name: str) -> int | None:
        """The column of a fixed role (``last``, ``first``, ``username``, ``student_id``)."""
        names = [h.casefold() for h in self.header]
        return next((i for i, h in enumerate(names) if h in ROLES[name]), None)


@dataclass(frozen=True)
class Person:
    """A gradebook row's student (``row`` counts from 0 = the header)."""

    row: int
    last: str
    first: str
    username: str
    student_id: str

    @property
    def label(self) -> str:
        return f"{self.first} {self.last}".strip() + (f" ({self.username})" if self.username
                                                       else "")


# ---------------------------------------------------------------- reading
def decode(raw: bytes, source: str) -> tuple[str, str, bytes]:
    """``(text, encoding, bom)``; the text encodes back to exactly ``raw``."""
    for bom, encoding in _BOMS:
        if raw.startswith(bom):
            body, used = raw[len(bom):], encoding
            break
    else:
        bom, body = b"", raw
        # UTF-16 without a mark: every other byte of ASCII text is zero
        used = ("utf-16-le" if body[1:200:2].count(0) > len(body[1:200:2]) // 2 else
                "utf-16-be" if body[0:200:2].count(0) > len(body[0:200:2]) // 2 else "utf-8")
    # a re-saved file without a mark may be Excel's cp1252; a marked one is what it says
    for encoding in (used,) if bom else dict.fromkeys((used, "cp1252")):
        try:
            text = body.decode(encoding)
        except UnicodeDecodeError:
            continue
        if text.encode(encoding) == body:
            return text, encoding, bom
    raise GradebookError(f"{source}: onbekende tekstcodering; verwacht UTF-8 of UTF-16 "
                         "(unknown text encoding; expected UTF-8 or UTF-16)")


def _delimiter(text: str) -> str:
    first = text.split("\n", 1)[0]
    outside = re.sub(r'"[^"]*"', "", first)
    return max(("\t", ",", ";"), key=outside.count)


def split_cells(text: str, delimiter: str, source: str) -> tuple:
    """Rows of :class:`Cell` (RFC 4180 quoting, ``""`` inside quotes; CRLF, LF or CR lines)."""
    rows, row, i, n = [], [], 0, len(text)
    while i < n:
        start = i
        if text[i] == '"':
            i += 1
            parts = []
            while True:
                close = text.find('"', i)
                if close < 0:
                    line = text.count("\n", 0, start) + 1
                    raise GradebookError(f"{source}, regel {line}: aanhalingsteken niet gesloten "
                                         "(unclosed quote)")
                parts.append(text[i:close])
                if text.startswith('""', close):
                    parts.append('"')
                    i = close + 2
                    continue
                i = close + 1
                break
            row.append(Cell("".join(parts), start, i, True))
        else:
            while i < n and text[i] not in (delimiter, "\r", "\n"):
                i += 1
            row.append(Cell(text[start:i], start, i, False))
        if i < n and text[i] == delimiter:
            i += 1
            if i == n:
                row.append(Cell("", i, i, False))
            continue
        if i < n and text[i] not in "\r\n":
            line = text.count("\n", 0, i) + 1
            raise GradebookError(f"{source}, regel {line}: tekst na een aanhalingsteken "
                                 "(text after a closing quote)")
        i += 2 if text.startswith("\r\n", i) else 1
        rows.append(tuple(row))
        row = []
    if row:
        rows.append(tuple(row))
    return tuple(r for r in rows if any(c.value.strip() for c in r) or len(r) > 1)


def parse_export(raw: bytes, source: str) -> Export:
    """An export's bytes to an :class:`Export`; :class:`GradebookError` names what is wrong."""
    text, encoding, bom = decode(raw, source)
    if not text.strip():
        raise GradebookError(f"{source}: het bestand is leeg (the file is empty)")
    delimiter = _delimiter(text)
    export = Export(source, text, encoding, bom, delimiter, split_cells(text, delimiter, source))
    missing = [role for role in ("last", "first") if export.role(role) is None]
    if missing:
        raise GradebookError(f"{source}: geen Toledo-cijferlijst: kolom(men) "
                             f"{', '.join(ROLES[r][0].title() for r in missing)} ontbreken "
                             "(not a Toledo gradebook export: missing columns)")
    width = len(export.rows[0])
    for line, row in enumerate(export.rows[1:], start=2):
        if len(row) != width:
            raise GradebookError(f"{source}, rij {line}: {len(row)} velden, de kop heeft er "
                                 f"{width} ({len(row)} fields, the header has {width})")
    return export


def read_export(path: str | Path) -> Export:
    path = Path(path)
    try:
        with open(path, "rb") as handle:
            raw = handle.read(MAX_BYTES + 1)
    except OSError as exc:
        raise GradebookError(f"{path}: kan het bestand niet lezen (cannot read the file): "
                             f"{exc.strerror or exc}") from exc
    if len(raw) > MAX_BYTES:
        raise GradebookError(f"{path}: groter dan {MAX_BYTES // 2**20} MB (too large)")
    return parse_export(raw, str(path))


def people(export: Export) -> list[Person]:
    """Every student row of the export."""
    cols = {role: export.role(role) for role in ROLES}

    def get(row, role):
        return row[cols[role]].value.strip() if cols[role] is not None else ""

    return [Person(i, get(r, "last"), get(r, "first"), get(r, "username"), get(r, "student_id"))
            for i, r in enumerate(export.rows) if i > 0]


# ---------------------------------------------------------------- the column
def item_title(header: str) -> str:
    """``'Deel 1 [Total Pts: 25 Score] |1234567'`` → ``'Deel 1'``."""
    return re.split(r"\s*[\[|]", header, maxsplit=1)[0].strip()


def find_column(export: Export, wanted: str) -> int:
    """The item column named ``wanted``: its full header, its title (``Deel 1``) or its id."""
    key = wanted.strip().casefold()
    items = [(i, h) for i, h in enumerate(export.header) if h.casefold() not in FIXED]
    found = [i for i, h in items if key in (h.casefold(), item_title(h).casefold())
             or (h.rsplit("|", 1)[-1].strip() == key and "|" in h)]
    if len(found) == 1:
        return found[0]
    shown = "; ".join(f"'{h}'" for _, h in items) or "geen (none)"
    if found:
        raise GradebookError(f"{export.source}: kolom '{wanted}' is dubbelzinnig (ambiguous): "
                             + "; ".join(f"'{export.header[i]}'" for i in found))
    raise GradebookError(f"{export.source}: geen kolom '{wanted}' (no such column); "
                         f"de kolommen (the columns): {shown}")


# ---------------------------------------------------------------- matching
def name_key(text: str) -> str:
    """Accents, case, spaces and punctuation dropped: ``'De Smedt, Élise'`` → ``'desmedtelise'``."""
    plain = unicodedata.normalize("NFKD", text)
    plain = "".join(c for c in plain if not unicodedata.combining(c))
    return re.sub(r"[\W_]+", "", plain.casefold())


def name_keys(person: Person) -> set:
    """The ways a class table may write this person: last name, both orders, initial + last
    (the assignment's ``CHuybrechts``)."""
    last, first = person.last, person.first
    keys = {name_key(last), name_key(first + last), name_key(last + first)}
    if first:
        keys.add(name_key(first[0] + last))
    return keys - {""}


@dataclass
class Matching:
    """Which gradebook row each graded student goes to; the rest listed, never guessed.

    ``placed``: row → (student, value); ``unmatched``: students without a row;
    ``ambiguous``: (student, candidate people) — several rows fit, or several students fit one
    row, or one student has several grades.
    """

    placed: dict = field(default_factory=dict)
    unmatched: list = field(default_factory=list)
    ambiguous: list = field(default_factory=list)


def _candidates(student, persons: list[Person]) -> list[Person]:
    sid = (getattr(student, "student_id", "") or "").strip().casefold()
    user = (getattr(student, "username", "") or "").strip().casefold()
    if sid:
        return [p for p in persons if p.student_id.casefold() == sid]
    if user:
        return [p for p in persons if p.username.casefold() == user]
    key = name_key(student.naam)
    return [p for p in persons if key in name_keys(p)]


def match(scores: list, export: Export) -> Matching:
    """``scores``: (student, value) pairs. By student ID, else username (when the class table
    has them), else by name, accent- and case-insensitive; only one-to-one fits are placed."""
    persons = people(export)
    out = Matching()
    per_student: dict = {}
    for student, value in scores:
        per_student.setdefault(student.nr, []).append((student, value))
    fits: dict = {}
    for entries in per_student.values():
        student = entries[0][0]
        found = _candidates(student, persons)
        if not found:
            out.unmatched.append(student)
        elif len(found) > 1 or len(entries) > 1:
            out.ambiguous.append((student, found))
        else:
            fits.setdefault(found[0].row, []).append((student, entries[0][1], found[0]))
    for row, claims in fits.items():
        if len(claims) == 1:
            out.placed[row] = claims[0][:2]
        else:
            out.ambiguous.extend((student, [person]) for student, _, person in claims)
    return out


# ---------------------------------------------------------------- writing
def _field_text(value: str, quoted: bool, delimiter: str) -> str:
    if quoted or any(c in value for c in (delimiter, '"', "\n", "\r")):
        return '"' + value.replace('"', '""') + '"'
    return value


def filled(export: Export, column: int, values: dict) -> bytes:
    """The export's bytes with ``values`` (row → text) in ``column``; every other byte as it was."""
    pieces, at = [], 0
    for row in sorted(values):
        cell = export.rows[row][column]
        pieces += [export.text[at:cell.start],
                   _field_text(values[row], cell.quoted, export.delimiter)]
        at = cell.end
    pieces.append(export.text[at:])
    return export.bom + "".join(pieces).encode(export.encoding)


def score_text(score: float) -> str:
    """A score as Blackboard reads it back: ``24.5``, ``25``."""
    return f"{round(score, 4):g}"
