"""Reports written in Word or Writer: a ``.docx`` (python-docx) or ``.odt`` (odfpy), turned
into PDF by LibreOffice headless (``soffice --headless --convert-to pdf``), as a student's
"Exporteren als PDF" does.

Layouts: ``above`` (each matrix a bordered table, its label on the line above), ``caption``
(tables with a caption "Tabel 3: …" under them, decimal commas, Unicode minus, the points in a
results table), ``tabs`` (matrix rows as tab-separated numbers on right-aligned tab stops too
close together, so wide numbers glue: ``-1.181822.181818``), ``omml`` (Word equations: the
matrices as OMML ``m:m``), ``odt`` (a Writer document: tables with the label above, decimal
commas, points on one line each).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from student_work import STAGES

NAMES = {"T": "T", "R": "R", "WC_VC": "M_WC,VC", "VC_PC": "M_VC,PC", "T_n": "T_n",
         "S_n": "S_n", "PC_NC": "M_PC,NC", "VC_NC": "M_VC,NC", "NC_DC": "M_NC,DC"}
CAPTIONS = {"T": "translatie T", "R": "rotatie R", "WC_VC": "viewmatrix M_WC,VC = R·T",
            "VC_PC": "perspectiefmatrix M_VC,PC", "T_n": "translatie T_n",
            "S_n": "schaling S_n", "PC_NC": "normalisatie M_PC,NC", "VC_NC": "M_VC,NC",
            "NC_DC": "viewportmatrix M_NC,DC"}
SECTIONS = [("Viewtransformatie", ("T", "R", "WC_VC")),
            ("Perspectiefprojectie", ("VC_PC",)),
            ("Normalisatie", ("T_n", "S_n", "PC_NC", "VC_NC")),
            ("Viewport", ("NC_DC",))]
STAGE_WORDS = {"VC": "VC", "PC_h": "PC (homogeen)", "PC": "PC", "NC": "NC", "DC": "DC"}


def _intro(student) -> str:
    cam = ", ".join(_data(c) for c in student.camera)
    return (f"Camera in ({cam}), kijkend naar de oorsprong. Clipping window: xw van "
            f"{_data(student.xwmin)} tot {_data(student.xwmax)}, yw van {_data(student.ywmin)} "
            f"tot {_data(student.ywmax)}; near = {_data(student.near)}, far = "
            f"{_data(student.far)}; viewport {student.b} x {student.h}.")


def _data(x) -> str:
    x = float(x)
    return str(int(x)) if x == int(x) else f"{x:g}"


def _points_lines(printed: dict, sep: str):
    for p in ("P1", "P2"):
        for s in STAGES:
            item = f"{p}.{s}"
            if item in printed:
                yield f"{p} in {STAGE_WORDS[s]}: (" + sep.join(printed[item]) + ")"


def _closest_line(printed: dict) -> str | None:
    c = printed.get("closest")
    return f"Besluit: {c} ligt het dichtst bij de camera." if c else None


# --- .docx -----------------------------------------------------------------------------

def build_docx(spec: dict, student, printed: dict, path: Path) -> None:
    import docx
    from docx.enum.table import WD_TABLE_ALIGNMENT
    from docx.shared import Cm, Pt

    layout = spec["layout"]
    doc = docx.Document()
    style = doc.styles["Normal"]
    style.font.name = "Liberation Sans" if layout != "omml" else "Liberation Serif"
    style.font.size = Pt(11)
    doc.add_heading("Computergrafieken – verslag Deel 1", level=1)
    doc.add_paragraph(f"Naam: {student.naam}    Studentnummer: {student.nr}")
    doc.add_paragraph(_intro(student))
    table_no = 0
    for title, items in SECTIONS:
        doc.add_heading(title, level=2)
        for item in items:
            if item not in printed:
                continue
            rows = printed[item]
            if layout == "omml":
                _omml_matrix(doc, NAMES[item], rows)
            elif layout == "tabs":
                doc.add_paragraph(f"{NAMES[item]} =")
                for row in rows:
                    p = doc.add_paragraph("\t" + "\t".join(row))
                    fmt = p.paragraph_format
                    fmt.space_after = Pt(0)
                    for k in range(len(row)):
                        fmt.tab_stops.add_tab_stop(Cm(2.6 + 1.45 * k), alignment=2)  # right
            else:
                if layout == "above":
                    doc.add_paragraph(f"{NAMES[item]} =")
                t = doc.add_table(rows=len(rows), cols=len(rows[0]))
                t.style = "Table Grid"
                t.alignment = WD_TABLE_ALIGNMENT.CENTER
                for r, row in enumerate(rows):
                    for c, cell in enumerate(row):
                        t.cell(r, c).text = cell
                        t.cell(r, c).width = Cm(2.2)
                if layout == "caption":
                    table_no += 1
                    cap = doc.add_paragraph(f"Tabel {table_no}: {CAPTIONS[item]}")
                    cap.runs[0].italic = True
    doc.add_heading("De punten P1 en P2", level=2)
    sep = "; " if spec.get("comma") else ", "
    if layout == "caption":
        stages = [s for s in STAGES if f"P1.{s}" in printed or f"P2.{s}" in printed]
        t = doc.add_table(rows=len(stages) + 1, cols=3)
        t.style = "Table Grid"
        t.cell(0, 1).text, t.cell(0, 2).text = "P1", "P2"
        for r, s in enumerate(stages, start=1):
            t.cell(r, 0).text = STAGE_WORDS[s]
            for c, p in enumerate(("P1", "P2"), start=1):
                if f"{p}.{s}" in printed:
                    t.cell(r, c).text = "(" + sep.join(printed[f"{p}.{s}"]) + ")"
        table_no += 1
        doc.add_paragraph(f"Tabel {table_no}: de punten door de pipeline").runs[0].italic = True
    elif layout == "omml":
        for p in ("P1", "P2"):
            for s in STAGES:
                if f"{p}.{s}" in printed:
                    _omml_vector(doc, f"{p}_{s}", printed[f"{p}.{s}"])
    else:
        for line in _points_lines(printed, sep):
            doc.add_paragraph(line)
    line = _closest_line(printed)
    if line:
        doc.add_paragraph(line)
    doc.save(str(path))


def _m(tag: str, *children, text: str | None = None):
    from docx.oxml import OxmlElement
    el = OxmlElement(f"m:{tag}")
    if text is not None:
        el.text = text
    for ch in children:
        el.append(ch)
    return el


def _mrun(text: str):
    return _m("r", _m("t", text=text))


def _omml_matrix(doc, name: str, rows) -> None:
    """An equation ``name = [matrix]`` as Word's equation editor stores it (OMML)."""
    rows_el = [_m("mr", *[_m("e", _mrun(t)) for t in row]) for row in rows]
    matrix = _m("d", _m("dPr", _m_val("begChr", "["), _m_val("endChr", "]")),
                _m("e", _m("m", *rows_el)))
    _equation(doc, [_name_run(name), _mrun("="), matrix])


def _omml_vector(doc, name: str, values) -> None:
    point, _, stage = name.partition("_")
    label = _m("sSup", _m("e", _mrun(point)), _m("sup", _mrun(stage)))
    body = _m("d", _m("e", *[_mrun(v if k == 0 else f", {v}") for k, v in enumerate(values)]))
    _equation(doc, [label, _mrun("="), body])


def _m_val(tag: str, value: str):
    from docx.oxml.ns import qn
    el = _m(tag)
    el.set(qn("m:val"), value)
    return el


def _name_run(name: str):
    """``M_WC,VC`` as M with a subscript."""
    base, _, sub = name.partition("_")
    if not sub:
        return _mrun(base)
    return _m("sSub", _m("e", _mrun(base)), _m("sub", _mrun(sub)))


def _equation(doc, parts) -> None:
    para = doc.add_paragraph()
    para._p.append(_m("oMathPara", _m("oMath", *parts)))


# --- .odt ------------------------------------------------------------------------------

def build_odt(spec: dict, student, printed: dict, path: Path) -> None:
    from odf.opendocument import OpenDocumentText
    from odf.style import (ParagraphProperties, Style, TableCellProperties, TableColumnProperties,
                           TextProperties)
    from odf.table import Table, TableCell, TableColumn, TableRow
    from odf.text import H, P

    doc = OpenDocumentText()
    body_style = Style(name="Body", family="paragraph")
    body_style.addElement(TextProperties(fontsize="11pt", fontfamily="Liberation Serif"))
    body_style.addElement(ParagraphProperties(marginbottom="0.15cm"))
    head_style = Style(name="Kop", family="paragraph")
    head_style.addElement(TextProperties(fontsize="14pt", fontweight="bold"))
    cell_style = Style(name="Cel", family="table-cell")
    cell_style.addElement(TableCellProperties(border="0.5pt solid #000000", padding="0.05cm"))
    col_style = Style(name="Kol", family="table-column")
    col_style.addElement(TableColumnProperties(columnwidth="2.4cm"))
    for s in (body_style, head_style, cell_style, col_style):
        doc.automaticstyles.addElement(s)

    def para(text, style=body_style):
        doc.text.addElement(P(stylename=style, text=text))

    doc.text.addElement(H(outlinelevel=1, stylename=head_style,
                          text="Verslag project computergrafieken (deel 1)"))
    para(f"{student.naam}, nr. {student.nr}")
    para(_intro(student))
    for title, items in SECTIONS:
        doc.text.addElement(H(outlinelevel=2, stylename=head_style, text=title))
        for item in items:
            if item not in printed:
                continue
            rows = printed[item]
            para(f"{NAMES[item].replace('_', '')}:")
            t = Table(name=f"{item}")
            t.addElement(TableColumn(numbercolumnsrepeated=len(rows[0]), stylename=col_style))
            for row in rows:
                tr = TableRow()
                for cell in row:
                    tc = TableCell(stylename=cell_style, valuetype="string")
                    tc.addElement(P(text=cell))
                    tr.addElement(tc)
                t.addElement(tr)
            doc.text.addElement(t)
    doc.text.addElement(H(outlinelevel=2, stylename=head_style, text="Punten"))
    for line in _points_lines(printed, "; " if spec.get("comma") else ", "):
        para(line)
    line = _closest_line(printed)
    if line:
        para(line)
    doc.save(str(path))


# --- PDF -------------------------------------------------------------------------------

def to_pdf(source: Path, out: Path) -> None:
    """LibreOffice headless, with a profile of its own (parallel runs must not share one)."""
    soffice = shutil.which("soffice")
    if soffice is None:
        raise RuntimeError("soffice not found: apt-get install libreoffice-writer-nogui")
    with tempfile.TemporaryDirectory() as tmp:
        profile = Path(tmp) / "profile"
        done = subprocess.run([soffice, f"-env:UserInstallation=file://{profile}", "--headless",
                               "--convert-to", "pdf", "--outdir", tmp, str(source)],
                              capture_output=True, text=True, timeout=180)
        made = Path(tmp) / (source.stem + ".pdf")
        if done.returncode != 0 or not made.exists():
            raise RuntimeError(f"soffice failed for {source.name}: {done.stderr[-500:]}")
        tmp_out = out.with_suffix(".pdf.tmp")
        shutil.copyfile(made, tmp_out)
        os.replace(tmp_out, out)


def build(spec: dict, student, printed: dict, out: Path) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        ext = "odt" if spec["layout"] == "odt" else "docx"
        source = Path(tmp) / f"{out.stem}.{ext}"
        (build_odt if ext == "odt" else build_docx)(spec, student, printed, source)
        to_pdf(source, out)
