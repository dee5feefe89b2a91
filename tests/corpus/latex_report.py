"""Reports typeset by pdflatex, in the layouts students use (one ``layout`` per report).

Layouts: ``bmatrix`` (label left, points as row tuples ``P_1^{VC} = (…)``), ``pmatrix``
(``M_{WC,VC}``-subscripts, points as column vectors), ``array`` (``\\left[\\begin{array}``),
``table`` (results table: rows stages × columns P1, P2), ``table_t`` (the transposed one),
``frac`` (exact ``\\frac``/``√`` entries), ``chain`` (``M = R·T = (…)(…) = (…)``), ``english``
(English words: "view coordinates", "normalised"), ``lower`` (``P1vc``, ``Mwc,vc``), ``arrow``
(``M_{WC→VC}``, ``T_{norm}``), ``sidebyside`` (P1 and P2 in two columns), ``enline`` (both
points on one line: "… en …").  ``build(spec, student, printed)`` returns the ``.tex`` text.
"""
from __future__ import annotations

import re
import subprocess
import tempfile
from pathlib import Path

from student_work import STAGES

PREAMBLE = r"""\documentclass[11pt,a4paper]{article}
\usepackage[utf8]{inputenc}
%s\usepackage[%s]{babel}
\usepackage{amsmath,amssymb}
\usepackage[margin=2.3cm]{geometry}
\usepackage{booktabs}
\setlength{\parindent}{0pt}\setlength{\parskip}{4pt}
\pdfinfoomitdate=1 \pdftrailerid{} \pdfsuppressptexinfo=-1
\begin{document}
"""

#: Item labels in maths mode, per label style.
LABELS = {
    "plain": {"T": "T", "R": "R", "WC_VC": "M", "VC_PC": "M_p", "T_n": "T_n", "S_n": "S_n",
              "PC_NC": "M_{PC,NC}", "VC_NC": "M_{VC,NC}", "NC_DC": "M_{NC,DC}"},
    "sub": {"T": "T", "R": "R", "WC_VC": "M_{WC,VC}", "VC_PC": "M_{VC,PC}", "T_n": "T_n",
            "S_n": "S_n", "PC_NC": "M_{PC,NC}", "VC_NC": "M_{VC,NC}", "NC_DC": "M_{NC,DC}"},
    "arrow": {"T": "T", "R": "R", "WC_VC": r"M_{WC\to VC}", "VC_PC": r"M_{VC\to PC}",
              "T_n": r"T_{norm}", "S_n": r"S_{norm}", "PC_NC": r"M_{PC\to NC}",
              "VC_NC": r"M_{VC\to NC}", "NC_DC": r"M_{NC\to DC}"},
    "lower": {"T": "T", "R": "R", "WC_VC": r"M\mathit{wc,vc}", "VC_PC": r"M\mathit{vc,pc}",
              "T_n": r"T\mathit{n}", "S_n": r"S\mathit{n}", "PC_NC": r"M\mathit{pc,nc}",
              "VC_NC": r"M\mathit{vc,nc}", "NC_DC": r"M\mathit{nc,dc}"},
}
BREAKABLE_COMMA = r", \allowbreak "
STAGE_TEX = {"VC": "VC", "PC_h": "PC_h", "PC": "PC", "NC": "NC", "DC": "DC"}

WORDS = {
    "nl": {"title": "Project Computergrafieken -- Deel 1", "data": "Gegevens",
           "view": "Viewtransformatie (WC naar VC)", "persp": "Perspectiefprojectie",
           "norm": "Normalisatie", "vp": "Viewporttransformatie", "points": "De punten",
           "end": "Besluit", "closest": "Het punt $%s$ ligt het dichtst bij de camera.",
           "intro": "De camera staat in %s en kijkt naar de oorsprong; de up-vector is "
                    "$(0,1,0)$. Het clipping window is $[%s, %s] \\times [%s, %s]$, near = %s, "
                    "far = %s, de viewport is %s $\\times$ %s pixels.",
           "t_text": "Eerst verschuiven we de camera naar de oorsprong:",
           "r_text": "Daarna draaien we de assen zodat de camera langs de $z$-as kijkt:",
           "m_text": "De samengestelde viewmatrix is",
           "p_text": "Met de near- en far-waarde uit de tabel krijgen we",
           "n_text": "Het clipping window wordt naar de kubus $[-1,1]^3$ gebracht: eerst een "
                     "translatie, dan een schaling.",
           "vc_nc_text": "Samen met de perspectiefmatrix:",
           "vp_text": "Voor de viewport van %s bij %s pixels:",
           "pt_text": "We sturen de punten door de pipeline.",
           "theta": "Voor de hoek geldt $\\tan\\theta = %s$, dus $\\theta = %s^\\circ$.",
           "stage": {"VC": "viewcoördinaten", "PC_h": "homogene projectiecoördinaten",
                     "PC": "projectiecoördinaten", "NC": "genormaliseerde coördinaten",
                     "DC": "schermcoördinaten"},
           "and": "en", "point": "Punt"},
    "en": {"title": "Computer Graphics project -- Part 1", "data": "Given",
           "view": "Viewing transformation (world to view coordinates)",
           "persp": "Perspective projection", "norm": "Normalisation",
           "vp": "Viewport transformation", "points": "The points", "end": "Conclusion",
           "closest": "Point $%s$ is closest to the camera.",
           "intro": "The camera is at %s and looks at the origin; the up vector is $(0,1,0)$. "
                    "The clipping window is $[%s, %s] \\times [%s, %s]$, near = %s, far = %s, "
                    "the viewport is %s $\\times$ %s pixels.",
           "t_text": "First the camera is translated to the origin:",
           "r_text": "Then the axes are rotated so that the camera looks along the $z$ axis:",
           "m_text": "The combined viewing matrix is",
           "p_text": "With near and far from the table the perspective matrix is",
           "n_text": "The clipping window is mapped onto the cube $[-1,1]^3$: a translation "
                     "followed by a scaling.",
           "vc_nc_text": "Combined with the perspective matrix:",
           "vp_text": "For the %s by %s viewport:",
           "pt_text": "The points through the pipeline.",
           "theta": "For the angle, $\\tan\\theta = %s$, so $\\theta = %s^\\circ$.",
           "stage": {"VC": "view coordinates", "PC_h": "homogeneous projection coordinates",
                     "PC": "projection coordinates", "NC": "normalised coordinates",
                     "DC": "device coordinates"},
           "and": "and", "point": "Point"},
}


def _num(text: str) -> str:
    """A printed number in maths mode: √ as ``\\sqrt``, a decimal comma kept tight."""
    if "√" in text or "/" in text and any(c.isdigit() for c in text):
        return _exact_tex(text)
    return text.replace(",", "{,}").replace("−", "-")


def _exact_tex(text: str) -> str:
    """``-5√34/34`` → ``-\\frac{5\\sqrt{34}}{34}``; ``√41`` → ``\\sqrt{41}``."""
    sign = "-" if text.startswith("-") else ""
    body = text.lstrip("-")
    num, _, den = body.partition("/")
    num = re.sub(r"√(\d+)", r"\\sqrt{\1}", num)
    return f"{sign}\\frac{{{num}}}{{{den}}}" if den else f"{sign}{num}"


def matrix_tex(rows, env: str = "bmatrix") -> str:
    body = r" \\ ".join(" & ".join(_num(t) for t in row) for row in rows)
    if env == "array":
        cols = "r" * len(rows[0])
        return rf"\left[\begin{{array}}{{{cols}}} {body} \end{{array}}\right]"
    return rf"\begin{{{env}}} {body} \end{{{env}}}"


def tuple_tex(values, sep: str = ", ") -> str:
    return "(" + sep.join(_num(t) for t in values) + ")"


def column_tex(values) -> str:
    return r"\begin{pmatrix} " + r" \\ ".join(_num(t) for t in values) + r" \end{pmatrix}"


def point_label(point: str, stage: str, style: str) -> str:
    """The label a student writes for point ``P1`` at ``stage``, per label style."""
    n = point[1]
    if style == "lower":
        return rf"P{n}\mathit{{{stage.replace('_', '').lower()}}}"
    if style in ("sub", "arrow"):
        return rf"P_{{{n},{STAGE_TEX[stage]}}}"
    return rf"P_{n}^{{{STAGE_TEX[stage]}}}"


def _data_sentence(w, student) -> str:
    f = _fmt_data
    cam = "(" + ", ".join(f(c) for c in student.camera) + ")"
    return w["intro"] % (f"$C = {cam}$", f(student.xwmin), f(student.xwmax), f(student.ywmin),
                         f(student.ywmax), f(student.near), f(student.far), student.b, student.h)


def _fmt_data(x) -> str:
    x = float(x)
    return str(int(x)) if x == int(x) else f"{x:g}"


def build(spec: dict, student, printed: dict, theta=None) -> str:
    """The whole ``.tex`` of one report."""
    lang = spec.get("lang", "nl")
    w = WORDS[lang]
    layout = spec["layout"]
    label_style = {"pmatrix": "sub", "arrow": "arrow", "lower": "lower", "english": "sub",
                   "table": "sub", "table_t": "sub", "chain": "sub",
                   "compact": "sub"}.get(layout, "plain")
    labels = LABELS[label_style]
    env = {"pmatrix": "pmatrix", "array": "array", "chain": "pmatrix"}.get(layout, "bmatrix")
    fonts = r"\usepackage[T1]{fontenc}\usepackage{lmodern}" if spec.get("lmodern") else ""
    out = [PREAMBLE % (fonts, "dutch" if lang == "nl" else "english")]
    if layout == "compact":  # everything on one page: smaller type, sections run on
        out[0] = out[0].replace("11pt", "10pt").replace("margin=2.3cm", "margin=1.8cm")
    out.append(rf"\begin{{center}}{{\Large {w['title']}}}\\[4pt]"
               rf"{{\large {student.naam} --- nr.\ {student.nr}}}\end{{center}}")
    out.append(rf"\section*{{{w['data']}}}" + "\n" + _data_sentence(w, student))
    if theta is not None:
        out.append(w["theta"] % theta)

    def eq(item, text=None):
        if item not in printed:
            return ""
        lead = (text + "\n") if text else ""
        return lead + rf"\[ {labels[item]} = {matrix_tex(printed[item], env)} \]"

    if layout != "compact":
        out.append(rf"\section*{{{w['view']}}}")
    out.append(eq("T", w["t_text"]))
    out.append(eq("R", w["r_text"]))
    if layout == "chain" and {"T", "R", "WC_VC"} <= printed.keys():
        out.append(w["m_text"] + "\n" + rf"\[ {labels['WC_VC']} = R \cdot T = "
                   + matrix_tex(printed["R"], env) + matrix_tex(printed["T"], env) + " = "
                   + matrix_tex(printed["WC_VC"], env) + r" \]")
    else:
        out.append(eq("WC_VC", w["m_text"]))
    if layout != "compact":
        out.append(rf"\section*{{{w['persp']}}}")
        out.append(eq("VC_PC", w["p_text"]))
        out.append(rf"\section*{{{w['norm']}}}" + "\n" + w["n_text"])
    out.append(eq("T_n"))
    out.append(eq("S_n"))
    out.append(eq("PC_NC"))
    out.append(eq("VC_NC", w["vc_nc_text"]))
    if layout != "compact":
        out.append(rf"\section*{{{w['vp']}}}")
    out.append(eq("NC_DC", w["vp_text"] % (student.b, student.h)))
    out.append(rf"\section*{{{w['points']}}}" + "\n" + w["pt_text"])
    out.append(_points(layout, label_style, w, printed))
    if "closest" in printed:
        c = printed["closest"]
        out.append(rf"\section*{{{w['end']}}}" + "\n" + w["closest"] % f"{c[0]}_{c[1]}")
    out.append(r"\end{document}")
    return "\n\n".join(s for s in out if s) + "\n"


def _points(layout: str, label_style: str, w, printed: dict) -> str:
    stages = [s for s in STAGES if any(f"{p}.{s}" in printed for p in ("P1", "P2"))]
    if layout in ("table", "table_t", "compact"):
        return _results_table(layout, w, printed, stages)
    if layout == "sidebyside":
        cols = []
        for p in ("P1", "P2"):
            lines = [rf"\textbf{{{p}}}\\[2pt]"]
            for s in stages:
                if f"{p}.{s}" in printed:
                    lines.append(rf"${STAGE_TEX[s]}: {tuple_tex(printed[f'{p}.{s}'])}$\\")
            cols.append(r"\begin{minipage}[t]{0.48\textwidth}" + "\n".join(lines)
                        + r"\end{minipage}")
        return r"\noindent" + "\n" + "\\hfill\n".join(cols)
    if layout == "enline":
        lines = []
        for s in stages:
            # a break may fall after a comma: two points on one line are wider than the page
            parts = [rf"${point_label(p, s, label_style)} = "
                     rf"{tuple_tex(printed[f'{p}.{s}'], sep=BREAKABLE_COMMA)}$"
                     for p in ("P1", "P2") if f"{p}.{s}" in printed]
            lines.append(f"{w['stage'][s].capitalize()}: " + f" {w['and']} ".join(parts) + ".")
        return "\n\n".join(lines)
    blocks = []
    for p in ("P1", "P2"):
        blocks.append(rf"\subsection*{{{w['point']} ${p[0]}_{p[1]}$}}")
        for s in stages:
            item = f"{p}.{s}"
            if item not in printed:
                continue
            label = point_label(p, s, label_style)
            if layout == "english":
                blocks.append(f"In {w['stage'][s]}: "
                              + rf"${label} = {tuple_tex(printed[item])}$")
            elif layout == "pmatrix":
                blocks.append(rf"\[ {label} = {column_tex(printed[item])} \]")
            else:
                blocks.append(rf"\[ {label} = {tuple_tex(printed[item])} \]")
    return "\n\n".join(blocks)


def _results_table(layout: str, w, printed: dict, stages) -> str:
    points = [p for p in ("P1", "P2") if any(f"{p}.{s}" in printed for s in stages)]

    def cell(p, s):
        item = f"{p}.{s}"
        return rf"${tuple_tex(printed[item])}$" if item in printed else ""

    if layout in ("table", "compact"):
        head = " & ".join([""] + [rf"${p[0]}_{p[1]}$" for p in points]) + r" \\ \midrule"
        rows = [" & ".join([STAGE_TEX[s].replace("_h", r"$_h$")] + [cell(p, s) for p in points])
                + r" \\" for s in stages]
        spec = "l" + "c" * len(points)
    else:
        head = " & ".join([""] + [STAGE_TEX[s].replace("_h", r"$_h$") for s in stages]) \
            + r" \\ \midrule"
        rows = [" & ".join([rf"${p[0]}_{p[1]}$"] + [cell(p, s) for s in stages]) + r" \\"
                for p in points]
        spec = "l" + "c" * len(stages)
    size = r"\scriptsize" if layout == "table_t" else ""
    return (rf"\begin{{center}}{size}\setlength{{\tabcolsep}}{{3pt}}\begin{{tabular}}{{{spec}}}"
            r"\toprule " + head + "\n" + "\n".join(rows)
            + r"\bottomrule\end{tabular}\end{center}")


def verbatim(lines) -> str:
    """Pasted program output, as it was printed (``\\small`` ``verbatim``)."""
    body = "\n".join(lines).strip("\n")
    return r"{\small\begin{verbatim}" + "\n" + body + "\n" + r"\end{verbatim}}"


def finish(tex: list, closing: str | None, out: Path) -> None:
    """A pasted-output report's last words (its conclusion, when it draws one), typeset."""
    compile_pdf("\n\n".join(tex + ([closing] if closing else []) + [r"\end{document}"]) + "\n",
                out)


#: How far a line may run into the margin (a matrix a little wide is fine; 30 pt is not).
MAX_OVERFULL_PT = 20.0


def compile_pdf(tex: str, out: Path) -> None:
    """pdflatex once in a temporary directory; the PDF moved to ``out`` (atomically)."""
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "verslag.tex"
        src.write_text(tex, encoding="utf-8")
        done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                               "verslag.tex"], cwd=tmp, capture_output=True, text=True,
                              timeout=120)
        if done.returncode != 0:
            tail = "\n".join(done.stdout.splitlines()[-25:])
            raise RuntimeError(f"pdflatex failed for {out.name}:\n{tail}")
        # a line past the margin may be cut off at the page edge: its numbers not printed
        wide = [float(w) for w in re.findall(r"Overfull \\hbox \((\d+\.\d+)pt too wide",
                                               done.stdout)]
        if wide and max(wide) > MAX_OVERFULL_PT:
            raise RuntimeError(f"{out.name}: a line {max(wide):.0f} pt past the margin")
        tmp_out = out.with_suffix(".pdf.tmp")
        tmp_out.write_bytes((Path(tmp) / "verslag.pdf").read_bytes())
        tmp_out.replace(out)
