"""Reports with real Octave output pasted in: ``octave-cli`` prints the student's matrices
and points (``T =``, a blank line, the rows; ``ans =``; ``Diagonal Matrix``; with ``format long``
a wide matrix as ``Columns 1 through 3:`` … ``Column 4:``), and pdflatex sets that output in
``verbatim`` blocks between a few lines of Dutch, as a student pastes it from the command
window.

The numbers are Octave's, so the truth is read back from Octave's own output
(:func:`parse_output`), per displayed name.  Layouts: ``short`` (``format short``, points as
column vectors, ``S_n`` as ``diag(…)``, ``M_VC,NC`` shown as ``ans``), ``long`` (``format
long``: wide matrices split in columns; points as row vectors).
"""
from __future__ import annotations

import re
import subprocess

import numpy as np

from latex_report import PREAMBLE, finish, verbatim
from student_work import STAGES, reduced

#: item → the variable name a student gives it in Octave.
NAMES = {"T": "T", "R": "R", "WC_VC": "M", "VC_PC": "Mp", "T_n": "Tn", "S_n": "Sn",
         "PC_NC": "Mpcnc", "VC_NC": "Mvcnc", "NC_DC": "Mvp"}
POINT_NAMES = {s: s.replace("_", "").lower() for s in STAGES}  # P1vc, P1pch, …
SECTIONS = [("Viewtransformatie", ("T", "R", "WC_VC")), ("Perspectief", ("VC_PC",)),
            ("Normalisatie", ("T_n", "S_n", "PC_NC", "VC_NC")), ("Viewport", ("NC_DC",))]
MARK = "@@sectie "


def _literal(value) -> str:
    value = np.atleast_2d(value)
    return "[" + "; ".join(" ".join(repr(float(x)) for x in row) for row in value) + "]"


def script(spec: dict, values: dict, printed_items: list) -> tuple[str, dict]:
    """The Octave script and display name → item of what it prints."""
    lines = [f"format {spec['layout']}"]
    shown = {}
    for title, items in SECTIONS:
        lines.append(f"disp('{MARK}{title}')")
        for item in items:
            if item not in printed_items:
                continue
            name = NAMES[item]
            v = values[item]
            if item == "R" and spec.get("r3") or item == "NC_DC" and spec.get("vp3"):
                v = reduced(item, v, 3)
            if item == "S_n" and spec["layout"] == "short":
                diag = " ".join(repr(float(x)) for x in np.diag(v))
                lines.append(f"disp('>> {name} = diag([2/(xwmax-xwmin) 2/(ywmax-ywmin) 1 1])')")
                lines.append(f"{name} = diag([{diag}])")
            elif item == "VC_NC" and spec["layout"] == "short":
                lines.append("disp('>> Sn*Tn*Mp')")  # a product not assigned: Octave says ans
                lines.append("ans = " + _literal(v))
                name = "ans"
            else:
                lines.append(f"disp('>> {name}')")
                lines.append(f"{name} = {_literal(v)}")
            shown[name] = item
    lines.append(f"disp('{MARK}Punten')")
    for p in ("P1", "P2"):
        for s in STAGES:
            item = f"{p}.{s}"
            if item not in printed_items:
                continue
            name = f"{p}{POINT_NAMES[s]}"
            v = values[item]
            if s == "DC" and spec.get("dc2"):
                v = v[:2]
            col = spec["layout"] == "short"
            lines.append(f"disp('>> {name}')")
            lines.append(f"{name} = {_literal(v)}" + ("'" if col else ""))
            shown[name] = item
    return "\n".join(lines) + "\n", shown


def run_octave(source: str) -> str:
    done = subprocess.run(["octave-cli", "-q", "--no-window-system", "--eval", source],
                          capture_output=True, text=True, timeout=120)
    if done.returncode != 0:
        raise RuntimeError(f"octave failed: {done.stderr[-500:]}")
    return "\n".join(line for line in done.stdout.splitlines()
                     if not line.startswith("error: ignoring"))


_COLUMNS = re.compile(r"\s*Columns? (\d+)(?: (?:through|and) (\d+))?:\s*$")


def parse_output(text: str, shown: dict) -> dict:
    """item → the number texts Octave printed for it (rows; a vector flat).

    A display is ``NAME =``, a blank line, then rows of numbers (after an optional
    ``Diagonal Matrix`` line, in column chunks after ``Columns a through b:``) up to the
    next display."""
    out, name, rows, chunk = {}, None, [], 0

    def close():
        if name in shown and rows:
            if len(rows) == 1:
                out[shown[name]] = rows[0]                  # a row vector
            elif len(rows[0]) == 1:
                out[shown[name]] = [r[0] for r in rows]     # a column vector
            else:
                out[shown[name]] = rows

    for line in text.splitlines():
        m = re.fullmatch(r"(\w+) =\s*", line)
        if m:
            close()
            name, rows, chunk = m.group(1), [], -1
            continue
        if name is None:
            continue
        if _COLUMNS.match(line):
            chunk, k = chunk + 1, 0
            continue
        tokens = line.split()
        if tokens and all(re.fullmatch(r"-?\d+(\.\d+)?(e[-+]\d+)?", t) for t in tokens):
            if chunk <= 0:
                rows.append(tokens)
            else:
                rows[k].extend(tokens)
                k += 1
        elif tokens and not line.startswith("Diagonal Matrix"):
            close()
            name = None
    close()
    return out


def build(spec: dict, student, values: dict, printed_items: list, out) -> dict:
    """Run Octave, typeset its output, write ``out``; returns the truth items."""
    source, shown = script(spec, values, printed_items)
    output = run_octave(source)
    items = parse_output(output, shown)
    tex = [PREAMBLE % ("", "dutch"),
           r"\section*{Project Computergrafieken: deel 1}",
           f"{student.naam} (nummer {student.nr}). Alle berekeningen zijn gedaan in Octave; "
           "hieronder de uitvoer uit het command window."]
    parts = output.split("\n")
    block = []
    for line in parts:
        if line.startswith(MARK):
            if block:
                tex.append(verbatim(block))
            block = []
            tex.append(rf"\subsection*{{{line[len(MARK):]}}}")
        else:
            block.append(line)
    if block:
        tex.append(verbatim(block))
    closing = None
    if "closest" in printed_items:
        closing = (rf"\textbf{{Besluit:}} {values['closest']} ligt het dichtst bij de camera "
                   "(kleinste $z$ in NC).")
        items["closest"] = values["closest"]
    finish(tex, closing, out)
    return items
