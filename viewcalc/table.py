"""The class table: one row of parameters per student (the assignment's table, Deel 1).

Reads the bundled ``students.csv`` or any table in the same shape, also as a
Belgian spreadsheet exports it (``;`` separator, decimal commas, a UTF-8
byte-order mark, accented names).  Every value becomes an exact rational, a
``fractions.Fraction`` (``"2.5"`` → ``5/2``), so the pipeline can work exactly; the
exact engine makes sympy numbers of them where it needs them (sympy's 0.4 s import
is spared the grader, whose answers are floats).  Every problem is a
:class:`TableError` that names the file, the row and the column.
"""
from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

COLUMNS = ("nr", "naam", "b", "h", "x", "y", "z",
           "xwmin", "xwmax", "ywmin", "ywmax", "near", "far")
#: ``p1``/``p2`` override the points; ``student_id`` and ``username`` (Toledo's) let the grades
#: find the student's row of the gradebook (viewcalc.gradebook) without going by the name.
OPTIONAL_COLUMNS = ("p1", "p2", "student_id", "username")

#: P1 for every camera; P2 by the camera's plane (assignment, Deel 1).
DEFAULT_P1 = (1, 1, 1, 1)
DEFAULT_P2 = {"xy": (2, 1, -1, 1), "yz": (2, -1, 1, 1), "xz": (2, 2, -1, 1)}

PLANE_OF_ZERO_AXIS = {2: "xy", 0: "yz", 1: "xz"}

#: The largest viewport side: the sheets draw "what the camera sees" at b × h pixels and
#: typeset it in a picture environment measured in those pixels; at 4096 that is a 48 MB
#: frame and a picture TeX can still measure (16384 fails with "Dimension too large"),
#: and every GL (Mesa: GL_MAX_VIEWPORT_DIMS 16384) draws it. The course's viewports are 500.
MAX_VIEWPORT = 4096
#: The largest student number: it names the files (``01-Beuselinck.pdf``).
MAX_NR = 99999
#: Every number of the table is at most this many characters long, and its magnitude lies
#: in [MIN_MAGNITUDE, MAX_MAGNITUDE] (or it is 0): checked on the text, before it is made
#: exact (``1e99999999`` would take minutes) and before floats overflow to inf.
MAX_NUMBER_CHARS = 32
MAX_MAGNITUDE = 10 ** 6
MIN_MAGNITUDE = Fraction(1, 10 ** 6)
#: The longest name (the hostile corpus has one of 286 characters); a bigger field is
#: refused before the csv module's own limit (128 kB) turns it into a crash.
MAX_NAME_CHARS = 500
#: A class table is a few kB; a bigger file (``/dev/zero``) is refused after this many bytes.
MAX_TABLE_BYTES = 4 * 1024 * 1024


class TableError(ValueError):
    """A problem in the table, located as precisely as it can be."""

    def __init__(self, source: str, message: str, row: int | None = None,
                 column: str | None = None):
        self.source, self.row, self.column, self.message = source, row, column, message
        where = source
        if row is not None:
            where += f", rij {row}"
        if column is not None:
            where += f", kolom '{column}'"
        super().__init__(f"{where}: {message}")


@dataclass(frozen=True)
class Student:
    """One student's parameters, exact.

    ``camera`` is ``(x, y, z)`` in world coordinates (WC); the clipping window
    ``xwmin … ywmax`` lies on the near plane; ``near`` and ``far`` are positive
    distances; ``b × h`` is the viewport in pixels.  ``p1``/``p2`` are the WC
    points, homogeneous ``(x, y, z, 1)``.  ``row`` is the line in the file; ``student_id`` and
    ``username`` are Toledo's (empty when the table has no such columns).
    """

    nr: int
    naam: str
    b: int
    h: int
    camera: tuple
    xwmin: Fraction
    xwmax: Fraction
    ywmin: Fraction
    ywmax: Fraction
    near: Fraction
    far: Fraction
    p1: tuple
    p2: tuple
    plane: str
    row: int = 0
    student_id: str = ""
    username: str = ""

    @property
    def points(self) -> dict:
        return {"P1": self.p1, "P2": self.p2}

    @property
    def label(self) -> str:
        return f"{self.nr} {self.naam}"


@dataclass(frozen=True)
class Table:
    source: str
    students: tuple


def camera_plane(camera) -> str | None:
    """``'xy'``, ``'yz'`` or ``'xz'`` when exactly one coordinate is zero, else ``None``."""
    zeros = [i for i, c in enumerate(camera) if c == 0]
    return PLANE_OF_ZERO_AXIS[zeros[0]] if len(zeros) == 1 else None


#: A decimal (``-2.5``, ``1e-3``) or a fraction of integers (``5/2``), ASCII digits only.
_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE](?P<exp>[-+]?[0-9]+))?"
                     r"|[-+]?[0-9]+/[0-9]+")


def _shown(text: str) -> str:
    """A field as it goes into a message: at most 40 characters of it."""
    return text if len(text) <= 40 else text[:40] + "…"


def _number(text: str, source: str, row: int, column: str) -> Fraction:
    cleaned = text.strip().replace("\u2212", "-")
    if "," in cleaned and "." not in cleaned:
        cleaned = cleaned.replace(",", ".")  # Belgian decimal comma
    match = _NUMBER.fullmatch(cleaned) if len(cleaned) <= MAX_NUMBER_CHARS else None
    if match is None:
        raise TableError(source, f"'{_shown(text)}' is geen getal (not a number)", row, column)
    _, slash, denominator = cleaned.partition("/")
    if slash and int(denominator) == 0:
        raise TableError(source, f"'{text}': deling door nul (division by zero)", row, column)
    # no exponent beyond ±40 is made exact (1e99999999 would take minutes)
    huge = match["exp"] is not None and abs(int(match["exp"])) > 40
    value = None if huge else Fraction(cleaned)
    if huge or value != 0 and not MIN_MAGNITUDE <= abs(value) <= MAX_MAGNITUDE:
        raise TableError(source, f"'{text}' ligt buiten het bereik 1e-6 … 1e6 (outside the "
                                 "range 1e-6 … 1e6)", row, column)
    return value


def _point(text: str, source: str, row: int, column: str) -> tuple:
    parts = [p for p in text.replace(" ", ";").split(";") if p.strip()]
    if len(parts) not in (3, 4):
        raise TableError(source, f"'{text}' is geen punt: verwacht 3 of 4 getallen gescheiden "
                                 "door ';' (expected 3 or 4 numbers separated by ';')", row, column)
    values = [_number(p, source, row, column) for p in parts]
    if len(values) == 4 and values[3] != 1:
        raise TableError(source, f"'{text}': de homogene coördinaat moet 1 zijn "
                                 "(the homogeneous coordinate must be 1)", row, column)
    return tuple(values[:3]) + (Fraction(1),)


_LIMITS = {"nr": ("het grootste nr", "the largest nr"),
           "b": ("de grootste viewport die de bladen kunnen zetten",
                 "the largest viewport the sheets can typeset")}
_LIMITS["h"] = _LIMITS["b"]


def _positive_int(text: str, source: str, row: int, column: str, largest: int) -> int:
    value = _number(text, source, row, column)
    if value.denominator != 1 or value <= 0:
        raise TableError(source, f"'{text}' is geen positief geheel getal "
                                 "(not a positive integer)", row, column)
    if value > largest:
        nl, en = _LIMITS[column]
        raise TableError(source, f"{column} = {value} is groter dan {nl}, {largest} "
                                 f"(exceeds {en}, {largest})", row, column)
    return int(value)


def _sniff_delimiter(text: str) -> str:
    header = text.splitlines()[0] if text else ""
    return ";" if header.count(";") > header.count(",") else ","


def parse_student(record: dict, source: str, row: int) -> Student:
    """One CSV record (column → text) to a validated :class:`Student`."""
    num = {c: _number(record[c], source, row, c) for c in COLUMNS[4:]}
    nr = _positive_int(record["nr"], source, row, "nr", MAX_NR)
    naam = record["naam"].strip()
    if not naam:
        raise TableError(source, "lege naam (empty name)", row, "naam")
    if len(naam) > MAX_NAME_CHARS:
        raise TableError(source, f"naam van {len(naam)} tekens, hoogstens {MAX_NAME_CHARS} "
                                 f"(name of {len(naam)} characters, at most {MAX_NAME_CHARS})",
                         row, "naam")
    b = _positive_int(record["b"], source, row, "b", MAX_VIEWPORT)
    h = _positive_int(record["h"], source, row, "h", MAX_VIEWPORT)
    camera = (num["x"], num["y"], num["z"])
    plane = camera_plane(camera)
    if plane is None:
        zeros = sum(1 for c in camera if c == 0)
        what = {3: "is de oorsprong (is the origin)",
                2: "ligt op een as (lies on an axis)",
                0: "ligt in geen enkel coördinaatvlak (lies in no coordinate plane)"}[zeros]
        raise TableError(source, f"camera ({', '.join(str(c) for c in camera)}) {what}; "
                                 "ze moet in precies één coördinaatvlak liggen "
                                 "(it must lie in exactly one coordinate plane)", row, "x,y,z")
    if num["near"] <= 0:
        raise TableError(source, f"near = {num['near']} moet > 0 zijn (must be > 0)", row, "near")
    if num["far"] <= num["near"]:
        raise TableError(source, f"far = {num['far']} moet groter zijn dan near = {num['near']} "
                                 "(must exceed near)", row, "far")
    for lo, hi in (("xwmin", "xwmax"), ("ywmin", "ywmax")):
        if num[lo] >= num[hi]:
            raise TableError(source, f"{lo} = {num[lo]} moet kleiner zijn dan {hi} = {num[hi]} "
                                     f"(must be less than {hi})", row, lo)
    p1 = (_point(record["p1"], source, row, "p1") if (record.get("p1") or "").strip()
          else tuple(map(Fraction, DEFAULT_P1)))
    p2 = (_point(record["p2"], source, row, "p2") if (record.get("p2") or "").strip()
          else tuple(map(Fraction, DEFAULT_P2[plane])))
    return Student(nr=nr, naam=naam, b=b, h=h, camera=camera,
                   xwmin=num["xwmin"], xwmax=num["xwmax"], ywmin=num["ywmin"],
                   ywmax=num["ywmax"], near=num["near"], far=num["far"],
                   p1=p1, p2=p2, plane=plane, row=row,
                   student_id=(record.get("student_id") or "").strip(),
                   username=(record.get("username") or "").strip())


def parse_table(text: str, source: str = "<tabel>") -> Table:
    """Parse the text of a table; raises :class:`TableError` on the first problem."""
    text = text.lstrip("\ufeff")
    if not text.strip():
        raise TableError(source, "de tabel is leeg (the table is empty)")
    # newline="": CR, LF and CRLF all end a row (a CR-only file from an old Mac included)
    reader = csv.DictReader(io.StringIO(text, newline=""), delimiter=_sniff_delimiter(text))
    try:
        header = [(h or "").strip().lower() for h in reader.fieldnames or []]
    except csv.Error as exc:
        raise TableError(source, f"onleesbare kop (unreadable header): {exc}", 1) from None
    reader.fieldnames = header
    twice = sorted({h for h in header if h and header.count(h) > 1})
    if twice:
        raise TableError(source, "kolom komt twee keer voor (duplicate column)", 1,
                         ", ".join(twice))
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        unknown = [h for h in header if h not in COLUMNS + OPTIONAL_COLUMNS]
        hint = f"; onbekend (unknown): {', '.join(unknown)}" if unknown else ""
        raise TableError(source, f"ontbrekende kolom(men) (missing column(s)): "
                                 f"{', '.join(missing)}{hint}", 1)
    students, seen = [], {}
    while True:
        try:
            record = next(reader)
        except StopIteration:
            break
        except csv.Error as exc:  # a field above csv's limit, a stray quote
            raise TableError(source, f"onleesbare rij (unreadable row): {exc}",
                             reader.line_num + 1) from None  # the row it was reading
        row = reader.line_num
        if not any((v or "").strip() for k, v in record.items() if k is not None):
            continue  # blank line
        if None in record or any(record.get(c) is None for c in COLUMNS):
            raise TableError(source, "verkeerd aantal velden (wrong number of fields)", row)
        student = parse_student(record, source, row)
        if student.nr in seen:
            raise TableError(source, f"nr {student.nr} komt twee keer voor (duplicate), "
                                     f"ook in rij {seen[student.nr]}", row, "nr")
        seen[student.nr] = row
        students.append(student)
    if not students:
        raise TableError(source, "de tabel bevat geen studenten (the table has no students)")
    return Table(source=source, students=tuple(students))


def bundled_table_path() -> Path:
    """The class table shipped with viewcalc (the assignment's 24 rows)."""
    # beside this module (the package is installed as files, never zipped; importlib.resources
    # would cost every command 15 ms of imports)
    return Path(__file__).parent / "data" / "students.csv"


def read_table(path: str | Path | None = None) -> Table:
    """Read and validate a table file (default: the bundled ``students.csv``)."""
    path = Path(path) if path else bundled_table_path()
    try:
        with open(path, "rb") as fh:  # bounded: /dev/zero ends here too
            raw = fh.read(MAX_TABLE_BYTES + 1)
    except OSError as exc:
        raise TableError(str(path), f"kan het bestand niet lezen (cannot read the file): "
                                    f"{exc.strerror or exc}") from exc
    if len(raw) > MAX_TABLE_BYTES:
        mb = MAX_TABLE_BYTES // 2 ** 20
        raise TableError(str(path), f"groter dan {mb} MB, geen klastabel "
                                    f"(larger than {mb} MB, not a class table)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        text = raw.decode("cp1252")  # what Excel on a Belgian Windows machine writes
    return parse_table(text, str(path))


def select_students(table: Table, selectors: list[str]) -> list[Student]:
    """The students named by ``selectors`` (nr or naam, case-insensitive); all when empty."""
    if not selectors:
        return list(table.students)
    chosen = []
    for sel in selectors:
        key = sel.strip()
        match = [s for s in table.students
                 if (key.isascii() and key.isdigit() and s.nr == int(key))
                 or s.naam.casefold() == key.casefold()]
        if not match:
            raise TableError(table.source, f"onbekende student (unknown student) '{sel}'",
                             column="--student")
        chosen.extend(m for m in match if m not in chosen)
    return chosen
