"""``viewcalc verify``'s output: a table per student (Dutch by default, English with
``--lang en``), a verdict line with the renderer, and JSON for machines."""
from __future__ import annotations

import json
import textwrap

from .. import exact
from ..i18n import label, note_text
from .texts import WORDS

MATRIX_NAMES = {"WC_VC": "M_WC,VC", "VC_PC": "M_VC,PC", "PC_NC": "M_PC,NC",
                "VC_NC": "M_VC,NC", "NC_DC": "M_NC,DC"}
WIDTH = 100


def word(key: str, lang: str, **params) -> str:
    return WORDS[key][lang].format(**params)


def deviation_text(dev: float, digits: int = 1) -> str:
    """``4e-7``-style: ``digits`` significant digits, no zero-padded exponent; ``0`` for zero."""
    return "0" if dev == 0 else f"{dev:.{digits}g}".replace("e-0", "e-")


def stamp(verification, lang: str = "nl") -> str:
    key = "stamp_ok" if verification.ok else "stamp_fail"
    return word(key, lang, gl=verification.gl_name,
                dev=deviation_text(verification.max_deviation))


def no_context(error, lang: str = "nl") -> str:
    return word("no_context", lang, error=error)


def check_label(name: str, lang: str) -> str:
    kind, _, rest = name.partition(" ")
    if kind in ("feedback", "pixel"):
        return word(kind, lang, point=rest)
    if kind in ("cursus", "kijkrichting"):
        return word("relation_gl" if rest == "GL" else "relation", lang, conv=kind)
    return word(kind, lang)


def _number(v: float) -> str:
    return exact.decimal(v, 7)


def check_remark(check, lang: str) -> str:
    """A short account of what GL gave, or of what went wrong (with the engine's DC)."""
    remark = _gl_remark(check, lang)
    engine = check.detail.get("engine")
    if not check.ok and isinstance(engine, list) and not isinstance(engine[0], list):
        remark += f"; {word('engine', lang)} DC (" + ", ".join(_number(v) for v in engine) + ")"
    return remark


def _gl_remark(check, lang: str) -> str:
    d = check.detail
    if "error" in d:
        return word("gl_error", lang, error=d["error"])
    if "problem" in d:
        expected = ", ".join(f"({x}, {y})" for x, y in d.get("expected", [])) or "—"
        return word(d["problem"], lang, expected=expected)
    if "failed" in d:
        if d["failed"]:
            return word("failed", lang, what="; ".join(d["failed"]))
        n = len(d["relations"])
        return word("relations_one" if n == 1 else "relations", lang, n=n)
    if check.name.startswith("feedback"):
        return (word("clipped", lang) if d["gl"] is None
                else "(" + ", ".join(_number(v) for v in d["gl"]) + ")")
    if check.name.startswith("pixel"):
        if not d["gl"]:
            return word("dark", lang)
        x, y, depth = d["gl"][0]
        return f"({x}, {y}), {word('depth', lang)} {_number(depth)}"
    if check.name == "viewport":
        return "glViewport({}, {}, {}, {}), glDepthRange({}, {})".format(
            *d["viewport"], *(_number(v) for v in d["depth_range"]))
    return ""


def _table(rows: list[list[str]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]


def _shown(v, lang: str) -> str:
    if isinstance(v, bool):
        return word("inside" if v else "outside", lang)
    if v is None:
        return "—"
    if isinstance(v, list):
        return "(" + ", ".join(exact.decimal(c) for c in v) + ")"
    return exact.decimal(v)


def difference_text(diff, lang: str) -> str:
    """``P1 NC: x, y tegengesteld; z = 1.716 (OpenGL 0.55)``."""
    item = MATRIX_NAMES.get(diff.item) or diff.item.replace(".", " ").replace(" inside", "")
    negated = [e["at"] for e in diff.entries if e["relation"] == "negated"]
    parts = [", ".join(negated) + " " + word("negated", lang)] if negated else []
    for e in diff.entries:
        if e["relation"] != "negated":
            at = f"{e['at']} = " if e["at"] and e["at"] != "inside" else ""
            parts.append(f"{at}{_shown(e['other'], lang)} "
                         f"({word('opengl', lang)} {_shown(e['opengl'], lang)})")
    return f"{item}: " + "; ".join(parts)


def _wrapped(text: str, indent: str) -> list[str]:
    if len(indent) + len(text) <= WIDTH and text.strip() == text and text.isprintable():
        return [indent + text]  # what textwrap makes of a line that fits, at a tenth of the cost
    return textwrap.wrap(text, WIDTH, initial_indent=indent, subsequent_indent=indent + "  ")


def departure_lines(dep, lang: str) -> list[str]:
    if not dep.differences:
        return [word("no_departure", lang, conv=dep.convention)]
    lines = [word("departs", lang, conv=dep.convention)]
    for diff in dep.differences:
        lines += _wrapped(difference_text(diff, lang), "  ")
    for note in dep.notes:
        lines += _wrapped(f"{word('why', lang)} {note_text(note, lang)}", "  ")
    return lines


def student_lines(student, verification, lang: str) -> list[str]:
    """One student's table of checks, the departures of cursus and kijkrichting, a verdict."""
    v = verification
    plane = label("plane", lang, plane=student.plane)
    head = (f"{label('student', lang)} {student.label} — {plane}, "
            f"{label('viewport', lang)} {student.b} × {student.h}")
    rows = [word("head", lang).split("|")]
    for c in v.checks:
        rows.append([check_label(c.name, lang), deviation_text(c.max_dev),
                     deviation_text(c.tolerance, 2), word("ok" if c.ok else "fail", lang),
                     check_remark(c, lang)])
    lines = [head] + ["  " + r for r in _table(rows)]
    for dep in v.departures:
        lines += ["  " + line for line in departure_lines(dep, lang)]
    if v.ok:
        lines.append("  " + word("student_ok", lang))
    else:
        failed = ", ".join(check_label(c.name, lang) for c in v.checks if not c.ok)
        lines.append("  " + word("student_fail", lang, checks=failed))
    return lines


def render_all(students, verifications: dict, lang: str = "nl") -> str:
    """The whole text report: every student, then the verdict and the renderer."""
    lines = []
    for s in students:
        lines += student_lines(s, verifications[s.nr], lang) + [""]
    results = [verifications[s.nr] for s in students]
    bad = [s for s in students if not verifications[s.nr].ok]
    if bad:
        lines.append(word("verdict_fail", lang, bad=len(bad), n=len(students),
                          who=", ".join(s.label for s in bad)))
    else:
        lines.append(word("verdict_ok", lang, n=len(students), dev=deviation_text(
            max((v.max_deviation for v in results), default=0.0))))
    if results:
        lines.append(word("renderer", lang, renderer=results[0].renderer,
                          version=results[0].version))
    return "\n".join(lines) + "\n"


def dumps(students, verifications: dict, lang: str = "nl") -> str:
    """JSON: an array with one :meth:`Verification.to_dict` object per student."""
    return json.dumps([verifications[s.nr].to_dict(lang) for s in students],
                      ensure_ascii=False, indent=1, allow_nan=False)
