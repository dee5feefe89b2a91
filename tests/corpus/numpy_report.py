"""Reports with real numpy or Jupyter output pasted in, typeset by pdflatex (``verbatim``).

Layouts:
- ``print``: a script's ``print("T =")``, ``print(T)`` with numpy's default print options
  (``[[ 1.  0.  0. -5.]``, ``[ 0.2425 -1.5 …]``);
- ``repr``: a Python prompt (``>>> T``, ``array([[…]])``) after
  ``np.set_printoptions(precision=4, suppress=True)``;
- ``jupyter``: cells run by IPython's own shell: ``In [3]: T`` and what IPython's displayhook
  prints, ``Out[3]: array([[…]])`` (with ``precision=5``).

The numbers are numpy's, so the truth is read back from the printed text
(:func:`parse_arrays`), per cell.
"""
from __future__ import annotations

import contextlib
import io
import re

import numpy as np

from latex_report import PREAMBLE, finish, verbatim
from student_work import reduced

NAMES = {"T": "T", "R": "R", "WC_VC": "M_wcvc", "VC_PC": "M_vcpc", "T_n": "T_n", "S_n": "S_n",
         "PC_NC": "M_pcnc", "VC_NC": "M_vcnc", "NC_DC": "M_ncdc"}
HEADINGS = {"T": "Viewtransformatie", "VC_PC": "Perspectief", "T_n": "Normalisatie",
            "NC_DC": "Viewport", "P1.VC": "Punten"}


def _variables(values: dict, items: list, spec: dict) -> list[tuple[str, str, np.ndarray]]:
    out = []
    for item in items:
        if item == "closest":
            continue
        v = np.array(values[item])
        if item == "R" and spec.get("r3") or item == "NC_DC" and spec.get("vp3"):
            v = reduced(item, v, 3)
        if item.endswith(".DC") and spec.get("dc2"):
            v = v[:2]
        name = NAMES.get(item) or item.replace(".", "_").replace("_h", "h").lower()
        out.append((item, name, v))
    return out


def printed_output(spec: dict, values: dict, items: list) -> list[tuple[str, str, str]]:
    """(item, what the student typed or printed as a label, what numpy/IPython printed)."""
    out = []
    variables = _variables(values, items, spec)
    if spec["layout"] == "jupyter":
        from IPython.core.interactiveshell import InteractiveShell
        shell = InteractiveShell.instance(colors="NoColor")
        shell.run_cell("import numpy as np\nnp.set_printoptions(precision=5, suppress=True)")
        for item, name, v in variables:
            shell.user_ns[name] = v
            buf = io.StringIO()
            with contextlib.redirect_stdout(buf):
                shell.run_cell(name, store_history=True)
            n = shell.execution_count - 1
            out.append((item, f"In [{n}]: {name}", buf.getvalue().rstrip("\n")))
        return out
    options = {"print": {}, "repr": {"precision": 4, "suppress": True}}[spec["layout"]]
    with np.printoptions(**options):
        for item, name, v in variables:
            if spec["layout"] == "print":
                out.append((item, f"{name} =", str(v)))
            else:
                out.append((item, f">>> {name}", repr(v)))
    return out


_TOKEN = re.compile(r"\[|\]|-?\d+\.?\d*(?:e[-+]\d+)?")


def parse_arrays(text: str):
    """The number texts of one printed array, nested as printed (rows of texts / texts)."""
    stack, top = [], None
    for tok in _TOKEN.findall(text.replace("array(", "")):
        if tok == "[":
            stack.append([])
        elif tok == "]":
            done = stack.pop()
            if stack:
                stack[-1].append(done)
            else:
                top = done
        elif stack:
            stack[-1].append(tok)
    return top


def build(spec: dict, student, values: dict, items: list, out) -> dict:
    """Run numpy / IPython, typeset the output, write ``out``; returns the truth items."""
    shown = printed_output(spec, values, items)
    truth = {item: parse_arrays(text) for item, _, text in shown}
    intro = {"print": "Ik heb alles uitgerekend met een Python-script (numpy); dit is de "
                      "uitvoer van het script.",
             "repr": "Berekend in de Python-shell met numpy:",
             "jupyter": "Uitgewerkt in een Jupyter-notebook; de cellen en hun uitvoer:"}
    tex = [PREAMBLE % ("", "dutch"), r"\section*{Computergrafieken -- project deel 1}",
           f"Student: {student.naam}, nr.\\ {student.nr}\n\n{intro[spec['layout']]}"]
    block = []

    def flush():
        if block:
            tex.append(verbatim(block))
            block.clear()

    for item, label, text in shown:
        if item in HEADINGS:
            flush()
            tex.append(rf"\subsection*{{{HEADINGS[item]}}}")
        block.extend([label, text, ""] if spec["layout"] != "repr" else [label, text])
    flush()
    closing = None
    if "closest" in items:
        closing = (f"Conclusie: {values['closest']} ligt het dichtst bij de camera, want zijn "
                   "$z$ in NC is het kleinst.")
        truth["closest"] = values["closest"]
    finish(tex, closing, out)
    return truth

