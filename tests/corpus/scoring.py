"""What a reading of a corpus report scores against its truth (reading-shared.md).

Per item of the truth: **right** (the same item read, the same shape, every number equal
after :func:`~viewcalc.grading.numbers_text.parse_number`, relative 1e-9), **misread** (read
with other numbers or another shape), **missed** (not read).  Per item read that the truth
does not have: **misread** when its numbers are those of another item of the truth (read
under the wrong name), else **spurious**.  Used by ``benchmarks/bench_reports.py`` and
``tests/test_reading_corpus.py``.  Pure apart from :func:`documents` (reads the truth files).
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from viewcalc.grading.numbers_text import NumberError, parse_number

CORPUS = Path(__file__).resolve().parent
VERDICTS = ("right", "misread", "missed", "spurious")


@dataclass(frozen=True)
class Document:
    """One corpus file to read: its path, its truth and the group it is counted in."""

    path: Path
    truth: dict
    kind: str    # "typed", "scan", "photo", "shuffled"

    @property
    def group(self) -> str:
        """Typed reports per style (``latex-bmatrix``); scans per resolution (``scan-200dpi``)."""
        if self.kind == "scan":
            return f"scan-{self.truth['dpi']}dpi"
        if self.kind == "photo":
            return "photo"
        return self.truth["style"] if self.kind == "typed" else "shuffled"


def documents(corpus: Path = CORPUS) -> list[Document]:
    """Every report of the corpus with its truth: typed, shuffled, scans and photos (not the
    pile: its truth is per page, see ``scans/stapel.truth.json``)."""
    out = []
    for folder, kind in (("reports", "typed"), ("shuffled", "shuffled"), ("scans", "scan")):
        for truth_path in sorted((corpus / folder).glob("*.truth.json")):
            truth = json.loads(truth_path.read_text(encoding="utf-8"))
            if "items" not in truth:
                continue  # the pile
            stem = truth_path.name[:-len(".truth.json")]
            path = truth_path.with_name(stem + ".pdf")
            k = kind
            if not path.exists():
                path, k = truth_path.with_name(stem + ".jpg"), "photo"
            out.append(Document(path, truth, k))
    return out


def truth_number(text: str) -> float:
    """A number as the truth holds it; numpy's ``1.`` and ``-0.`` are 1 and 0."""
    return parse_number(text + "0" if text.endswith(".") else text)


def _read_number(text) -> float | None:
    try:
        return parse_number(text)
    except (NumberError, TypeError, ValueError):
        return None


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def _flat(value) -> tuple[tuple, list]:
    """(shape, flat list of texts) of a matrix (rows), a vector or a choice."""
    if isinstance(value, str):
        return ("choice",), [value]
    if value and isinstance(value[0], (list, tuple)):
        return (len(value),) + tuple(len(r) for r in value), [t for r in value for t in r]
    return (len(value),), list(value)


def same(truth_value, read_value) -> bool:
    """Same shape and every number equal (a choice: the same text)."""
    t_shape, t_flat = _flat(truth_value)
    r_shape, r_flat = _flat(read_value)
    if t_shape != r_shape:
        return False
    if t_shape == ("choice",):
        return str(truth_value).strip().upper() == str(read_value).strip().upper()
    for t, r in zip(t_flat, r_flat):
        r_number = _read_number(r)
        if r_number is None or not _close(truth_number(t), r_number):
            return False
    return True


@dataclass
class Score:
    """Counts of one document or a group, with the items behind each verdict."""

    right: int = 0
    misread: int = 0
    missed: int = 0
    spurious: int = 0
    truth_items: int = 0
    details: dict = field(default_factory=lambda: {v: [] for v in VERDICTS})

    def add(self, other: "Score") -> None:
        for v in VERDICTS + ("truth_items",):
            setattr(self, v, getattr(self, v) + getattr(other, v))
        for v in VERDICTS:
            self.details[v].extend(other.details[v])

    @property
    def read_rate(self) -> float:
        return self.right / self.truth_items if self.truth_items else 1.0


def score(truth_items: dict, read: dict, name: str = "") -> Score:
    """Compare item → values read (``ReportReading.values()``) with the truth's items."""
    s = Score(truth_items=len(truth_items))

    def note(verdict, item):
        setattr(s, verdict, getattr(s, verdict) + 1)
        s.details[verdict].append(f"{name}:{item}" if name else item)

    for item, value in truth_items.items():
        if item not in read:
            note("missed", item)
        else:
            note("right" if same(value, read[item]) else "misread", item)
    for item, value in read.items():
        if item in truth_items:
            continue
        elsewhere = any(same(t, value) for i, t in truth_items.items() if i != item)
        note("misread" if elsewhere else "spurious", item)
    return s
