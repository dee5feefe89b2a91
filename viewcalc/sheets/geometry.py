"""What the two pictures of a sheet show, as numbers: cameras, frustum corners, label positions.

Pure: a :class:`~viewcalc.solution.Solution` in, plain floats out.  The GL
worker (:mod:`viewcalc.sheets.gl_pictures`) draws from these numbers; the
labels are placed by LaTeX at positions computed here with viewcalc's own
pipeline (:mod:`viewcalc.pipeline`), never read back from GL, so that GL's dot
and viewcalc's label coincide only when the computation is right.

Picture coordinates are pixels with the origin at the bottom left, like DC
(§3.3: "pixelcoördinaten (0, 0) verwijzen naar de linkerbenedenhoek").
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from .. import pipeline as pl

#: Length of the drawn world axes, in world units.
AXIS_LENGTH = 3.0
OVERVIEW_FOVY = 30.0
#: Direction the overview looks from, in the student's (u, v, n) basis: beside, above, behind.
OVERVIEW_FROM = (1.0, 0.75, 0.45)
#: P1 orange, P2 purple: apart from the axes' red, green and blue (x, y, z).
POINT_COLOURS = {"P1": (0.95, 0.45, 0.0), "P2": (0.6, 0.1, 0.75)}


@dataclass(frozen=True)
class Label:
    """A text (plain, e.g. ``P1``) at pixel ``(x, y)``; ``shown`` when inside the picture."""

    text: str
    x: float
    y: float
    shown: bool


@dataclass(frozen=True)
class CameraPicture:
    """ "Wat de camera ziet": ``gluLookAt(eye, 0, up)``, ``glFrustum(window, near, far)``, b × h."""

    width: int
    height: int
    eye: tuple
    window: tuple  # (xwmin, xwmax, ywmin, ywmax)
    near: float
    far: float
    points: dict  # name -> (x, y, z) in WC


@dataclass(frozen=True)
class OverviewPicture:
    """ "Overzicht": ``gluLookAt(eye, target, up)``, ``gluPerspective(fovy, w/h, near, far)``."""

    width: int
    height: int
    eye: tuple
    target: tuple
    fovy: float
    near: float
    far: float
    camera: tuple
    frustum: tuple  # 8 corners in WC: near plane (4, counter-clockwise), then far plane
    points: dict
    whole: bool  # the whole view volume (True) or a close-up of camera, scene and points


def _floats(values) -> tuple:
    return tuple(float(v) for v in values)


def camera_picture(student) -> CameraPicture:
    """The student's own camera, exactly as the assignment sets it up."""
    return CameraPicture(
        width=student.b, height=student.h, eye=_floats(student.camera),
        window=_floats((student.xwmin, student.xwmax, student.ywmin, student.ywmax)),
        near=float(student.near), far=float(student.far),
        points={k: _floats(p[:3]) for k, p in student.points.items()})


def _dc(matrix_wc_nc: np.ndarray, viewport: np.ndarray, point) -> tuple | None:
    """DC of a WC point through ``M_WC,NC`` (4×4, projective) and ``M_NC,DC``; None when h = 0."""
    p_h = matrix_wc_nc @ np.array(list(point) + [1.0])
    if abs(p_h[3]) < 1e-12:
        return None
    dc = viewport @ (p_h / p_h[3])
    return float(dc[0]), float(dc[1]), float(dc[2])


def _label(text: str, dc, width: int, height: int, require_depth: bool) -> Label:
    if dc is None:
        return Label(text, 0.0, 0.0, False)
    x, y, z = dc
    inside = 0 <= x <= width and 0 <= y <= height and (not require_depth or 0 <= z <= 1)
    return Label(text, x, y, inside)


def camera_labels(solution) -> list[Label]:
    """Labels of P1 and P2 at the DC of ``solution`` (its own convention), and of the axes.

    A point is labelled only where viewcalc says it lies inside the view volume
    (NC in [-1, 1]³, so DC inside b × h and depth in [0, 1]); GL clips the others.
    The axes' ends are placed with OpenGL's matrices (gluLookAt·glFrustum, §5.6).
    """
    st = solution.student
    labels = []
    for name, p in solution.points.items():
        if p.dc is None:
            labels.append(Label(name, 0.0, 0.0, False))
        else:
            labels.append(Label(name, float(p.dc[0]), float(p.dc[1]), p.inside))
    pic = camera_picture(st)
    wc_nc = pl.product(pl.frustum(*pic.window, pic.near, pic.far), pl.look_at(pic.eye))
    viewport = pl.viewport_matrix(float(st.b), float(st.h))
    for i, axis in enumerate("xyz"):
        end = [0.0, 0.0, 0.0]
        end[i] = AXIS_LENGTH
        labels.append(_label(axis, _dc(wc_nc, viewport, end), st.b, st.h, True))
    return labels


def frustum_corners(pic: CameraPicture) -> tuple:
    """The view volume's 8 corners in WC: near rectangle, then far rectangle.

    In VC (gluLookAt's right-handed u, v, n) the near corners are
    ``(xw, yw, -near)``; the far ones are those scaled by ``far/near``.
    WC = C + x·u + y·v + z·n.
    """
    u, v, n = (np.array(a, dtype=float) for a in pl.look_at_basis(pic.eye))
    eye = np.array(pic.eye)
    left, right, bottom, top = pic.window
    rect = [(left, bottom), (right, bottom), (right, top), (left, top)]
    corners = []
    for scale in (1.0, pic.far / pic.near):
        for x, y in rect:
            wc = eye + scale * (x * u + y * v - pic.near * n)
            corners.append(tuple(float(c) for c in wc))
    return tuple(corners)


#: The two overviews: a close-up of camera, near plane, scene and points (the frustum runs
#: on out of the picture), and the whole view volume from near to far.
OVERVIEWS = {"overview": {"size": (640, 480), "whole": False},
             "volume": {"size": (400, 300), "whole": True}}


def overview_picture(student, whole: bool, size: tuple) -> OverviewPicture:
    """A camera outside the student's, looking at the centre of what it must show.

    It looks from beside, above and behind the student's camera
    (:data:`OVERVIEW_FROM` in the student's u, v, n basis) at the centre of the
    bounding box of origin, camera, axes, points and near rectangle (and the far
    rectangle when ``whole``), from a distance at which the bounding sphere fits ``fovy``.
    """
    pic = camera_picture(student)
    corners = frustum_corners(pic)
    framed = corners if whole else corners[:4]
    things = np.array([(0.0, 0.0, 0.0), pic.eye, *framed, *pic.points.values(),
                       (AXIS_LENGTH, 0, 0), (0, AXIS_LENGTH, 0), (0, 0, AXIS_LENGTH)])
    lo, hi = things.min(axis=0), things.max(axis=0)
    target = (lo + hi) / 2
    radius = float(np.linalg.norm(hi - lo) / 2)
    u, v, n = (np.array(a, dtype=float) for a in pl.look_at_basis(pic.eye))
    a, b, c = OVERVIEW_FROM
    direction = a * u + b * v + c * n
    direction /= np.linalg.norm(direction)
    width, height = size
    half_fov = math.radians(OVERVIEW_FOVY) / 2
    distance = radius / math.sin(half_fov)
    eye = target + distance * direction
    return OverviewPicture(
        width=width, height=height, eye=_floats(eye), target=_floats(target),
        fovy=OVERVIEW_FOVY, near=distance * 0.05,
        far=distance + 2 * float(np.linalg.norm(np.array(corners) - target, axis=1).max()),
        camera=pic.eye, frustum=corners, points=pic.points, whole=whole)


def overview_projection(ov: OverviewPicture) -> np.ndarray:
    """``gluPerspective(fovy, w/h, near, far) · gluLookAt(eye, target, up)`` (4×4 WC → NC)."""
    return pl.product(pl.symmetric_frustum(ov.fovy, ov.width / ov.height, ov.near, ov.far),
                      pl.look_at(ov.eye, ov.target))


def overview_labels(ov: OverviewPicture) -> list[Label]:
    """Labels of the camera C, P1, P2 and the axes' ends in the overview picture."""
    wc_nc = overview_projection(ov)
    viewport = pl.viewport_matrix(float(ov.width), float(ov.height))
    named = [("C", ov.camera), *ov.points.items()]
    for i, axis in enumerate("xyz"):
        end = [0.0, 0.0, 0.0]
        end[i] = AXIS_LENGTH
        named.append((axis, tuple(end)))
    return [_label(text, _dc(wc_nc, viewport, p), ov.width, ov.height, False)
            for text, p in named]


def job(nr: int, directory: str, student) -> dict:
    """The GL worker's order for one student, as JSON-ready data."""
    return {"nr": nr, "dir": directory,
            "camera": dict(asdict(camera_picture(student)), axis_length=AXIS_LENGTH),
            "overviews": {name: dict(asdict(overview_picture(student, o["whole"], o["size"])),
                                     axis_length=AXIS_LENGTH)
                          for name, o in OVERVIEWS.items()}}


def request(jobs: list, probes: list) -> dict:
    """Everything the GL worker reads on stdin: the pictures' jobs and the referee's probes."""
    return {"colours": POINT_COLOURS, "jobs": jobs, "probes": [p.to_dict() for p in probes]}
