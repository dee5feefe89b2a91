"""The referee's outcome for one student: plain, JSON-ready data (no GL, no sympy).

:class:`Verification` is what ``viewcalc verify`` prints and what the answer
sheets stamp: "gecontroleerd met Mesa 22.3.6 llvmpipe, grootste afwijking 4e-7".
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field


@dataclass(frozen=True)
class CheckResult:
    """One check: its ``name`` (``modelview``, ``feedback P1``, ``cursus``, …), the largest
    deviation found (relative, see :mod:`viewcalc.referee.compare`), whether it passed (within
    ``tolerance`` and no ``problem`` in the detail), and the numbers behind it (``detail``,
    JSON-ready)."""

    name: str
    max_dev: float
    ok: bool
    tolerance: float
    detail: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"name": self.name, "max_dev": self.max_dev, "ok": self.ok,
                "tolerance": self.tolerance, "detail": self.detail}


@dataclass(frozen=True)
class Difference:
    """Where another convention's number differs from OpenGL's: the ``item`` (``R``,
    ``VC_PC``, ``P1.NC``, …) and per differing entry (``at``: ``z`` or ``(3,4)``) whether it
    is the negative (``negated``) or something else (``differs``), with both values."""

    item: str
    entries: tuple  # of {"at", "relation", "opengl", "other"}

    def to_dict(self) -> dict:
        return {"item": self.item, "entries": list(self.entries)}


@dataclass(frozen=True)
class Departure:
    """Everything by which ``convention`` parts from OpenGL for one student, and why
    (the engine's :class:`~viewcalc.conventions.Note` s for that convention)."""

    convention: str
    differences: tuple
    notes: tuple

    def to_dict(self, lang: str = "nl") -> dict:
        from ..i18n import note_text

        return {"convention": self.convention,
                "differences": [d.to_dict() for d in self.differences],
                "notes": [{"code": n.code, "params": n.params, "text": note_text(n, lang)}
                          for n in self.notes]}


@dataclass(frozen=True)
class Verification:
    """One student checked against real OpenGL (renderer and version as GL reports them)."""

    nr: int
    naam: str
    renderer: str
    version: str
    checks: tuple
    departures: tuple = ()

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checks)

    @property
    def max_deviation(self) -> float:
        return max((c.max_dev for c in self.checks), default=0.0)

    @property
    def gl_name(self) -> str:
        """``'Mesa 22.3.6 llvmpipe'``: the driver from GL_VERSION, the renderer's first word."""
        driver = re.search(r"(Mesa \S+)", self.version)
        return " ".join(filter(None, (driver.group(1) if driver else self.version,
                                      self.renderer.split(" ")[0])))

    def stamp(self, lang: str = "nl") -> str:
        """The answer sheet's line, e.g. ``gecontroleerd met Mesa 22.3.6 llvmpipe,
        grootste afwijking 4e-07``."""
        from .report import stamp

        return stamp(self, lang)

    def to_dict(self, lang: str = "nl") -> dict:
        return {"nr": self.nr, "naam": self.naam, "renderer": self.renderer,
                "version": self.version, "gl": self.gl_name, "ok": self.ok,
                "max_deviation": self.max_deviation,
                "checks": [c.to_dict() for c in self.checks],
                "departures": [d.to_dict(lang) for d in self.departures]}
