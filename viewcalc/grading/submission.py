"""What a student hands in, read into numbers: answer forms (YAML/JSON) and class sheets (CSV).

A :class:`Submission` holds, per item (see :mod:`.items`), a float matrix,
vector or choice, plus the :class:`Problem` s of fields that could not be read
(each named by its field).  A bad field never stops the rest of the form: it
is reported and graded as missing.  A file that cannot be read at all raises
:class:`SubmissionError` naming the file.

Forms look like (``viewcalc form`` writes one)::

    student: 12
    matrices: {T: [[1, 0, 0, 0], ...], R: ..., NC_DC: [[250, 0, 250], ...]}
    points:
      P1: {VC: [1, "0,5571", -4.0853, 1], PC_h: ..., PC: ..., NC: ..., DC: [218.1, 267]}
    closest: P1

A class sheet has one row per student: ``nr`` and/or ``naam``, then columns
named like the items (``T``, ``P1.DC``, ``closest`` …), each cell the numbers
separated by spaces or semicolons, matrices row by row.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..reading.model import ReportReading
from . import items as it
from .numbers_text import NumberError, parse_number, split_numbers
from .safe_load import LoadError, load_document, read_bounded


class SubmissionError(ValueError):
    """A submission file that cannot be read at all (``str(e)`` names the file)."""


@dataclass(frozen=True)
class Problem:
    """A field that could not be read: its item (or key) and why."""

    field: str
    message: str


@dataclass(frozen=True)
class Submission:
    """One student's answers: ``values`` item → float array or choice string."""

    source: str
    student: str | None
    values: dict = field(default_factory=dict)
    problems: tuple = ()
    naam: str | None = None  # a class sheet's name column, checked against the student found
    reading: ReportReading | None = None  # a report read from a PDF or scan: pages, boxes


# ---------------------------------------------------------------- one field
def parse_matrix(item: str, raw) -> np.ndarray:
    """Rows of numbers (lists, or strings of numbers), or all entries in one string, row by row.

    In one string, ``;`` may end a row (``"1 0 0 -5; 0 1 0 -3; …"``) or separate entries.
    """
    if isinstance(raw, str):
        flat, rows = split_numbers(raw), _semicolon_rows(raw)
    elif isinstance(raw, list) and raw and all(isinstance(r, (list, str)) for r in raw):
        rows = [split_numbers(r) if isinstance(r, str) else r for r in raw]
        flat = None
    elif isinstance(raw, list):
        flat, rows = raw, None
    else:
        raise NumberError("verwacht een matrix: een lijst van rijen (expected a matrix: a list "
                          "of rows)")
    sizes = it.MATRIX_SIZES[item]
    if rows is None:
        n = next((n for n in sizes if len(flat) == n * n), None)
        if n is None:
            raise NumberError(f"{len(flat)} getallen; verwacht {_sizes_text(sizes)} "
                              f"({len(flat)} numbers; expected {_sizes_text(sizes)})")
        rows = [flat[i * n:(i + 1) * n] for i in range(n)]
    n = len(rows)
    if n not in sizes or any(not isinstance(r, list) or len(r) != n for r in rows):
        shape = f"{n}×{'/'.join(str(len(r)) if isinstance(r, list) else '?' for r in rows)}"
        raise NumberError(f"vorm {shape}; verwacht {_sizes_text(sizes)} "
                          f"(shape {shape}; expected {_sizes_text(sizes)})")
    return np.array([[_entry(v, i, j) for j, v in enumerate(r)] for i, r in enumerate(rows)])


def _semicolon_rows(text: str) -> list | None:
    """``"1 0 0 -5; 0 1 0 -3; …"``: n rows of n space-separated numbers, else ``None``."""
    rows = [r.split() for r in text.strip().strip("[]").split(";") if r.strip()]
    return rows if len(rows) > 1 and all(len(r) == len(rows) for r in rows) else None


def _sizes_text(sizes) -> str:
    return " of (or) ".join(f"{n}×{n}" for n in sizes)


def _entry(value, i: int, j: int | None = None) -> float:
    try:
        return parse_number(value)
    except NumberError as exc:
        where = f"rij (row) {i + 1}, kolom (column) {j + 1}" if j is not None else \
            f"component {i + 1}"
        raise NumberError(f"{where}: {exc}") from None


def parse_vector(item: str, raw) -> np.ndarray:
    """A list of numbers or a string of numbers; 3 or 4 components (DC also 2)."""
    values = split_numbers(raw) if isinstance(raw, str) else raw
    if not isinstance(values, list) or any(isinstance(v, (list, dict)) for v in values):
        raise NumberError("verwacht een lijst van getallen (expected a list of numbers)")
    lengths = it.VECTOR_LENGTHS[it.stage(item)]
    if len(values) not in lengths:
        allowed = "/".join(map(str, lengths))
        raise NumberError(f"{len(values)} componenten; verwacht {allowed} "
                          f"({len(values)} components; expected {allowed})")
    return np.array([_entry(v, i) for i, v in enumerate(values)])


_CLOSEST_WORDS = {"p1": "P1", "p2": "P2", "equal": "equal", "gelijk": "equal",
                  "evenver": "equal", "beide": "equal", "both": "equal"}


def parse_closest(raw) -> str:
    """``P1``, ``P2`` or ``equal`` (also ``p_1``, ``gelijk``, ``even ver``)."""
    word = _CLOSEST_WORDS.get(it.normal_key(raw)) if isinstance(raw, str) else None
    if word is None:
        raise NumberError(f"'{str(raw)[:40]}': verwacht P1, P2 of equal (expected P1, P2 or equal)")
    return word


def parse_value(item: str, raw):
    """One field's value for ``item``; raises :class:`NumberError` saying what is wrong."""
    k = it.kind(item)
    if k == "matrix":
        return parse_matrix(item, raw)
    if k == "vector":
        return parse_vector(item, raw)
    return parse_closest(raw)


def _empty(raw) -> bool:
    return raw is None or (isinstance(raw, str) and not raw.strip()) or raw == []


# ---------------------------------------------------------------- a whole form
def _flatten(data: dict) -> list[tuple[str, object]]:
    """The form's fields as (path, raw value): ``matrices.T`` → ``T``, ``points.P1.NC`` →
    ``P1.NC``."""
    out = []
    for key, value in data.items():
        nk = it.normal_key(key)
        if nk in ("matrices", "matrix", "matrixen"):
            if isinstance(value, dict):
                out.extend((str(k), v) for k, v in value.items())
            elif not _empty(value):
                out.append(("matrices", value))
        elif nk in ("points", "punten"):
            if isinstance(value, dict):
                for point, stages in value.items():
                    if isinstance(stages, dict):
                        out.extend((f"{point}.{s}", v) for s, v in stages.items())
                    elif not _empty(stages):
                        out.append((f"points.{point}", stages))
            elif not _empty(value):
                out.append(("points", value))
        else:
            out.append((str(key), value))
    return out


STUDENT_KEYS = ("student", "nr", "naam", "name")


def parse_form(data, source: str) -> Submission:
    """A loaded form (mapping) to a :class:`Submission`; bad fields become problems."""
    if not isinstance(data, dict):
        raise SubmissionError(f"{source}: verwacht een formulier (sleutels student, matrices, "
                              "points, closest) (expected a form with those keys)")
    student, values, problems = None, {}, []
    for key, raw in _flatten(data):
        if it.normal_key(key) in STUDENT_KEYS:
            if student is None and not _empty(raw) and isinstance(raw, (str, int)):
                student = str(raw).strip()
            continue
        item = it.canonical_item(key)
        if item is None:
            problems.append(Problem(key, "onbekend veld, genegeerd (unknown field, ignored)"))
        elif not _empty(raw):
            try:
                values[item] = parse_value(item, raw)
            except NumberError as exc:
                problems.append(Problem(item, str(exc)))
    return Submission(source=source, student=student, values=values, problems=tuple(problems))


def read_form(path: Path) -> Submission:
    """A YAML or JSON answer form from disk (bounded: see :mod:`.safe_load`)."""
    try:
        return parse_form(load_document(path), str(path))
    except LoadError as exc:
        raise SubmissionError(str(exc)) from exc


def from_reading(reading: ReportReading, student: str | None) -> Submission:
    """A report read from a PDF or scan as a :class:`Submission` (``reading`` kept for its boxes).

    Each item read is parsed as a form field is; what could not be placed is a
    problem (field ``-``), so the feedback says what the reader left out.
    """
    values, problems = {}, []
    for item, raw in reading.values().items():
        try:
            values[item] = parse_value(item, raw)
        except NumberError as exc:
            problems.append(Problem(item, str(exc)))
    for u in reading.unplaced:
        problems.append(Problem("-", f"pagina (page) {u.box.page + 1}: {u.text[:60]}: "
                                     f"{u.reason}"))
    return Submission(source=reading.source, student=student, values=values,
                      problems=tuple(problems), reading=reading)


# ---------------------------------------------------------------- class sheets
def _sniff(header: str) -> str:
    counts = {d: header.count(d) for d in (",", ";", "\t")}
    return max(counts, key=counts.get)


def parse_class_sheet(text: str, source: str) -> list[Submission]:
    """One :class:`Submission` per row of a class sheet (source ``"file, rij N"``)."""
    text = text.lstrip("\ufeff")
    if not text.strip():
        raise SubmissionError(f"{source}: leeg blad (empty sheet)")
    reader = csv.reader(io.StringIO(text), delimiter=_sniff(text.splitlines()[0]))
    header = [h.strip() for h in next(reader)]
    columns, unknown = [], []
    for name in header:
        if it.normal_key(name) in STUDENT_KEYS:
            columns.append(("student", it.normal_key(name)))
        elif (item := it.canonical_item(name)) is not None:
            columns.append(("item", item))
        else:
            columns.append(("unknown", name))
            if name:
                unknown.append(name)
    if not any(kind == "student" for kind, _ in columns):
        raise SubmissionError(f"{source}, rij 1: kolom 'nr' of 'naam' ontbreekt "
                              "(column 'nr' or 'naam' missing)")
    out = []
    for record in reader:
        row = reader.line_num
        if not any(c.strip() for c in record):
            continue
        where = f"{source}, rij {row}"
        ids, values = {}, {}
        problems = [Problem(name, "onbekende kolom, genegeerd (unknown column, ignored)")
                    for name in unknown]
        if len(record) > len(columns):
            problems.append(Problem("-", f"{len(record)} velden, kop heeft er {len(columns)} "
                                         f"({len(record)} fields, header has {len(columns)})"))
        for (kind, name), cell in zip(columns, record):
            if kind == "student":
                ids[name] = cell.strip()
            elif kind == "item" and cell.strip():
                try:
                    values[name] = parse_value(name, cell)
                except NumberError as exc:
                    problems.append(Problem(name, str(exc)))
        student = ids.get("nr") or ids.get("student") or ids.get("naam") or ids.get("name") or None
        out.append(Submission(source=where, student=student, values=values,
                              problems=tuple(problems), naam=ids.get("naam") or None))
    return out


#: A class sheet of a few hundred students is well below this.
CLASS_SHEET_BYTES = 8 * 1024 * 1024


def read_submissions(path: Path) -> list[Submission]:
    """All submissions in one file: a class sheet (``.csv``) or one form (YAML/JSON)."""
    path = Path(path)
    if path.suffix.lower() in (".csv", ".tsv"):
        try:
            return parse_class_sheet(read_bounded(path, limit=CLASS_SHEET_BYTES), str(path))
        except LoadError as exc:
            raise SubmissionError(str(exc)) from exc
    return [read_form(path)]


# ---------------------------------------------------------------- writing values back
def to_form(values: dict, student) -> dict:
    """The form mapping (as :func:`parse_form` reads it) of item → value: the inverse direction."""
    data = {"student": student, "matrices": {}, "points": {p: {} for p in it.POINTS}}
    for item, value in values.items():
        plain = value.tolist() if isinstance(value, np.ndarray) else value
        if it.kind(item) == "matrix":
            data["matrices"][item] = plain
        elif it.kind(item) == "vector":
            point, stage = item.split(".")
            data["points"][point][stage] = plain
        else:
            data[item] = plain
    return data


def cell_text(value) -> str:
    """A class-sheet cell: numbers separated by spaces (``repr`` precision), matrices row by row."""
    if isinstance(value, np.ndarray):
        return " ".join(repr(float(v)) for v in value.ravel())
    return "" if value is None else str(value)
