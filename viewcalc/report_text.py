"""The worked solution for a terminal: aligned matrices, exact where short (``viewcalc solve``)."""
from __future__ import annotations

from . import exact
from .conventions import CONVENTIONS
from .i18n import label, note_text

#: Section of §5.4 that gives R for each plane in the cursus convention.
CURSUS_R = {
    "xy": "[[0, 0, -1], [-sin θ, cos θ, 0], [-cos θ, -sin θ, 0]]",
    "xz": "[[cos θ, 0, -sin θ], [0, 1, 0], [-sin θ, 0, -cos θ]]",
    "yz": "[[1, 0, 0], [0, cos θ, -sin θ], [0, sin θ, cos θ]]",
}
SPACES = ("WC", "VC", "PC_h", "PC", "NC", "DC")


def matrix_lines(name: str, m) -> list[str]:
    """A matrix as bracketed, right-aligned columns with ``name =`` on a middle row."""
    cells = [[exact.text(v) for v in row] for row in m]
    widths = [max(len(r[j]) for r in cells) for j in range(len(cells[0]))]
    rows = ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in cells]
    n = len(rows)
    left = ["⎡"] + ["⎢"] * (n - 2) + ["⎣"]
    right = ["⎤"] + ["⎥"] * (n - 2) + ["⎦"]
    prefix = f"{name} = "
    pad = " " * len(prefix)
    mid = (n - 1) // 2
    return [(prefix if i == mid else pad) + f"{left[i]} {r} {right[i]}" for i, r in enumerate(rows)]


def side_by_side(*blocks: list[str], gap: int = 4) -> list[str]:
    height = max(len(b) for b in blocks)
    widths = [max(len(line) for line in b) for b in blocks]
    out = []
    for i in range(height):
        parts = [(b[i] if i < len(b) else "").ljust(w) for b, w in zip(blocks, widths)]
        out.append((" " * gap).join(parts).rstrip())
    return out


def vector(v) -> str:
    return "(" + ", ".join(exact.text(c) for c in v) + ")"


def _indent(lines, by: int = 3) -> list[str]:
    return [" " * by + line if line else line for line in lines]


def _view_lines(sol, lang: str) -> list[str]:
    st, view, conv = sol.student, sol.view, CONVENTIONS[sol.convention]
    theta = view.theta
    lines = [f"{label('camera', lang)} C = {vector(st.camera)}, "
             f"{label('plane', lang, plane=st.plane)}; "
             f"tan θ = {theta.formula} = {exact.text(theta.ratio)}, θ = {theta.degrees:.2f}°"]
    if sol.convention == "cursus":
        lines.append(f"R (§5.4, {label('plane', lang, plane=st.plane)}) = {CURSUS_R[st.plane]}")
        lines.append(f"sin θ = {exact.text(theta.sin)}, cos θ = {exact.text(theta.cos)}")
    else:
        lines.append(f"n = {conv.formulas['n']} = {vector(view.n)}")
        lines.append(f"u = (up × n)/|up × n| = {vector(view.u)}   (up = (0, 1, 0))")
        lines.append(f"v = n × u = {vector(view.v)}")
    lines.append("")
    lines += side_by_side(matrix_lines("T", sol.matrices["T"]),
                          matrix_lines("R", sol.matrices["R"]))
    lines.append("")
    lines += matrix_lines("M_WC,VC = R·T", sol.matrices["WC_VC"])
    return lines


def _projection_lines(sol) -> list[str]:
    f = CONVENTIONS[sol.convention].formulas
    return [f"d = {f['d']},  s_z = {f['s_z']} = {exact.text_with_decimal(sol.s_z)},  "
            f"t_z = {f['t_z']} = {exact.text_with_decimal(sol.t_z)}", "",
            *matrix_lines("M_VC,PC", sol.matrices["VC_PC"])]


def _normalisation_lines(sol) -> list[str]:
    m = sol.matrices
    return [*side_by_side(matrix_lines("T_n", m["T_n"]), matrix_lines("S_n", m["S_n"])), "",
            *side_by_side(matrix_lines("M_PC,NC = S_n·T_n", m["PC_NC"]),
                          matrix_lines("M_VC,NC = M_PC,NC·M_VC,PC", m["VC_NC"]))]


def _point_lines(p, lang: str) -> list[str]:
    values = {"WC": p.wc, "VC": p.vc, "PC_h": p.pc_h, "PC": p.pc, "NC": p.nc, "DC": p.dc}
    lines = []
    for space in SPACES:
        v = values[space]
        shown = vector(v) if v is not None else label("no_projection", lang)
        lines.append(f"{p.name if space == 'WC' else '':3} {space:5}{shown}")
    if not p.projected:
        verdict = label("no_projection", lang)
    elif p.inside:
        verdict = label("inside", lang)
    else:
        what = ", ".join(f"{v.axis}_NC = {exact.text(v.value)} {'<' if v.bound < 0 else '>'} "
                         f"{v.bound}" for v in p.violations)
        verdict = label("outside", lang, what=what)
    lines.append(f"    → {verdict}")
    return lines


def closest_text(sol, lang: str) -> str:
    """The closest point with its reason (NC z compared), in words."""
    pts = sol.points
    if sol.closest == "equal":
        if not any(p.projected for p in pts.values()):
            return label("closest_none", lang)
        return label("closest_equal", lang, z=exact.text(pts["P1"].nc[2]))
    near, far = pts[sol.closest], pts["P2" if sol.closest == "P1" else "P1"]
    if not far.projected:
        return label("closest_only", lang, point=near.name)
    return (label("closest", lang, point=near.name, z_close=exact.text(near.nc[2]),
                  z_far=exact.text(far.nc[2]), other=far.name) + " " + label("closest_rule", lang))


def render(sol, lang: str = "nl") -> str:
    """One student's worked solution."""
    st = sol.student
    title = (f"{label('student', lang)} {st.nr} — {st.naam}  "
             f"[{label('convention', lang)} {sol.convention}]")
    window = (f"[{exact.text(st.xwmin)}, {exact.text(st.xwmax)}] × "
              f"[{exact.text(st.ywmin)}, {exact.text(st.ywmax)}]")
    lines = ["═" * len(title), title, "═" * len(title),
             f"{label('data', lang)}: {label('viewport', lang)} b × h = {st.b} × {st.h}, "
             f"{label('window', lang)} {window}, near = {exact.text(st.near)}, "
             f"far = {exact.text(st.far)}", ""]
    sections = [("step_view", _view_lines(sol, lang)),
                ("step_persp", _projection_lines(sol)),
                ("step_norm", _normalisation_lines(sol)),
                ("step_viewport",
                 matrix_lines(f"M_NC,DC ({st.b} × {st.h})", sol.matrices["NC_DC"])),
                ("step_points", [line for p in sol.points.values()
                                 for line in _point_lines(p, lang) + [""]][:-1]),
                ("step_closest", [closest_text(sol, lang)])]
    for key, body in sections:
        lines += [label(key, lang), *_indent(body), ""]
    if sol.notes:
        lines.append(label("remarks", lang))
        lines += _indent([f"• {note_text(n, lang)}" for n in sol.notes])
        lines.append("")
    return "\n".join(lines)


def render_all(solutions, lang: str = "nl") -> str:
    return "\n".join(render(s, lang) for s in solutions)
