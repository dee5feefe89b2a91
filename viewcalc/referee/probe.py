"""What the referee asks OpenGL and what OpenGL answers: plain numbers, no GL, no sympy.

A :class:`Probe` is one student's parameters as floats; a :class:`Reading` is
what Mesa computed for it.  Both cross a process boundary as JSON
(:meth:`to_dict` / :meth:`from_dict`), so the OpenGL work can run in a process
of its own (:mod:`viewcalc.referee.worker`).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field


@dataclass(frozen=True)
class Probe:
    """One student's Deel 1 parameters: camera ``(x, y, z)`` in WC, the clipping window
    ``(xwmin, xwmax, ywmin, ywmax)``, ``near``/``far``, the ``b × h`` viewport and the WC
    points (homogeneous, length 4) by name."""

    nr: int
    camera: tuple
    window: tuple
    near: float
    far: float
    b: int
    h: int
    points: dict

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Probe":
        return cls(nr=d["nr"], camera=tuple(d["camera"]), window=tuple(d["window"]),
                   near=d["near"], far=d["far"], b=d["b"], h=d["h"],
                   points={k: tuple(v) for k, v in d["points"].items()})


def probe_of(student) -> Probe:
    """A :class:`~viewcalc.table.Student` (exact rationals) as a :class:`Probe` (floats)."""
    from ..pipeline import to_float

    return Probe(nr=student.nr, camera=tuple(to_float(c) for c in student.camera),
                 window=tuple(to_float(getattr(student, k))
                              for k in ("xwmin", "xwmax", "ywmin", "ywmax")),
                 near=to_float(student.near), far=to_float(student.far), b=student.b,
                 h=student.h,
                 points={k: tuple(to_float(c) for c in p) for k, p in student.points.items()})


@dataclass(frozen=True)
class Lit:
    """A pixel the point lit: column ``x``, row ``y`` (row 0 at the bottom) and the depth
    buffer there (``glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT)``)."""

    x: int
    y: int
    depth: float


@dataclass(frozen=True)
class Reading:
    """What OpenGL computed for one :class:`Probe`.

    ``modelview``/``projection``: 4×4 row-major (already transposed from GL's
    column-major ``glGetDoublev``); ``viewport``: ``GL_VIEWPORT`` ``(x0, y0, w, h)``;
    ``depth_range``: ``GL_DEPTH_RANGE`` ``(n, f)``; ``feedback``: per point the
    ``GL_3D`` feedback vertex ``(x_w, y_w, z_w)``, ``None`` when GL clipped it;
    ``pixels``: per point every pixel it lit in a cleared ``b × h`` buffer.
    ``error``: set, and everything else empty, when GL failed on this probe.
    """

    nr: int
    modelview: list = field(default_factory=list)
    projection: list = field(default_factory=list)
    viewport: tuple = ()
    depth_range: tuple = ()
    feedback: dict = field(default_factory=dict)
    pixels: dict = field(default_factory=dict)
    error: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "Reading":
        return cls(nr=d["nr"], modelview=d["modelview"], projection=d["projection"],
                   viewport=tuple(d["viewport"]), depth_range=tuple(d["depth_range"]),
                   feedback={k: None if v is None else tuple(v)
                             for k, v in d["feedback"].items()},
                   pixels={k: [Lit(**p) for p in v] for k, v in d["pixels"].items()},
                   error=d["error"])


@dataclass(frozen=True)
class Readings:
    """A whole run: the ``GL_RENDERER``/``GL_VERSION`` it ran on and one reading per probe."""

    renderer: str
    version: str
    readings: list

    def to_dict(self) -> dict:
        return {"renderer": self.renderer, "version": self.version,
                "readings": [r.to_dict() for r in self.readings]}

    @classmethod
    def from_dict(cls, d: dict) -> "Readings":
        return cls(d["renderer"], d["version"], [Reading.from_dict(r) for r in d["readings"]])
