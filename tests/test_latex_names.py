"""Names from every alphabet typeset, with the real pdflatex: every Cyrillic and Greek letter
viewcalc sets in T2A and LGR, and the grader's feedback PDFs of students named in Cyrillic,
Greek, Arabic, CJK and with combining accents."""
import os
import re
import shutil
import subprocess
import unicodedata
from pathlib import Path

import pytest
import yaml

from viewcalc import latex
from viewcalc.cli import main
from viewcalc.grading import items as it
from viewcalc.grading.submission import to_form
from viewcalc.latex import filters
from viewcalc.solution import solve
from viewcalc.table import COLUMNS, parse_table

pytestmark = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex missing")

NAMES = ["Жанна Ёлкина", "Γιώργος Παπαδόπουλος", "محمد عبد الله", "王小明",
         "Nguyễn Bảo", "Zoe\u0308 Spin\u0308al"]


def text_of(pdf: Path) -> str:
    return subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout


@pytest.mark.parametrize("encoding", sorted(filters.SCRIPTS))
def test_every_letter_of_an_encoding_is_declared_and_typesets(tmp_path, encoding,
                                                              monkeypatch):
    """Each letter the filter puts in T2A/LGR: declared by TeX Live's own table for that
    encoding, and printed (no 'Missing character'), back from the PDF as itself (or its
    letter and its accent)."""
    dfu = {"T2A": "t2aenc.dfu", "LGR": "lgrenc.dfu"}[encoding]
    path = subprocess.run(["kpsewhich", dfu], capture_output=True, text=True).stdout.strip()
    declared = {chr(int(c, 16)) for c in
                re.findall(r"DeclareUnicodeCharacter\{([0-9A-F]+)\}", Path(path).read_text())}
    letters = sorted(filters.SCRIPTS[encoding])
    assert set(letters) <= declared
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    words = [" ".join("".join(letters[i:i + 8]) for i in range(j, j + 40, 8))
             for j in range(0, len(letters), 40)]
    tex = (latex.preamble("nl") + "\\tracinglostchars=2\n\\begin{document}\n"
           + "\n\n".join(latex.escape(w) for w in words) + "\n\\end{document}\n")
    result = latex.compile_pdf(tex, tmp_path / "letters.pdf", tmp_path)
    assert result.ok, result.log_lines
    log = (tmp_path / "letters.log").read_text(errors="replace")
    assert "Missing character" not in log
    text = re.sub(r"\s+", "", text_of(result.pdf))
    # a Greek capital's accent stands before it, a glyph of its own in the text layer;
    # T2A sets І Ј і ј Ѕ ѕ with the Latin letters of the same shape
    latin = dict(zip("ІЈіјЅѕ", "IJijSs"))
    missing = [c for c in letters if c not in text and latin.get(c, c) not in text
               and unicodedata.normalize("NFD", c)[0] not in text]
    assert not missing, missing


def test_feedback_pdfs_of_names_from_every_alphabet(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    rows = [",".join(COLUMNS)] + [
        f'{nr},"{naam}",300,300,5,3,0,-2,3,-1.5,2.5,2,15' for nr, naam in enumerate(NAMES, 1)]
    table_path = tmp_path / "klas.csv"
    table_path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    table = parse_table(table_path.read_text(encoding="utf-8"), str(table_path))
    forms = []
    for st in table.students:
        values = it.expected_values(solve(st, "opengl", exact=False))
        form = tmp_path / f"{st.nr}.yaml"
        form.write_text(yaml.safe_dump(to_form(values, st.nr), allow_unicode=True))
        forms.append(str(form))
    out = tmp_path / "out"
    assert main(["grade", *forms, "--table", str(table_path), "--out", str(out)]) == 0
    pdfs = sorted(p for p in out.glob("*.pdf") if p.name != "klasoverzicht.pdf")
    assert len(pdfs) == len(NAMES)
    for st, pdf in zip(table.students, pdfs):
        # the codes shown for what no font has, read back as the characters they stand for
        text = unicodedata.normalize("NFC", re.sub(
            r"⟨U\+([0-9A-F]{4,6})⟩", lambda m: chr(int(m.group(1), 16)),
            re.sub(r"\s+", "", text_of(pdf))))  # a row of codes may break over lines
        for word in unicodedata.normalize("NFC", st.naam).split():
            assert word in text, (st.naam, text[:200])
        assert os.path.getsize(pdf) > 1000
