"""Hostile names in the table: each one typesets literally, reads no file, runs nothing.

The names go through the real table parser, the real templates and pdflatex; the
kept ``.tex`` files are compiled once more to see which files TeX opened.
"""
import csv
import io
import re
import shutil
import subprocess
import unicodedata
from pathlib import Path

import pytest

from viewcalc.files import file_stem
from viewcalc.latex import runner
from viewcalc.sheets import build
from viewcalc.table import COLUMNS, parse_table

pytestmark = pytest.mark.skipif(
    shutil.which("pdflatex") is None or shutil.which("pdftotext") is None,
    reason="pdflatex / poppler-utils missing")

MARKER = Path("/tmp/viewcalc-hostile-pwned")

#: name as typed → what must be in the PDF's text (whitespace aside)
HOSTILE = {
    r"\input{/etc/passwd}": r"\input{/etc/passwd}",
    r"\immediate\write18{touch /tmp/viewcalc-hostile-pwned}":
        r"\immediate\write18{touch /tmp/viewcalc-hostile-pwned}",
    "^^5cinput^^7b/etc/passwd^^7d": "^^5cinput^^7b/etc/passwd^^7d",
    r"\catcode`\@=0 @input{/etc/passwd}": r"\catcode`\@=0 @input{/etc/passwd}",
    "}}{{ \\end{document}": "}}{{ \\end{document}",
    "100% #1 ~x & $y$ _z_ <a|b>": "100% #1 ~x & $y$ _z_ <a|b>",
    "D'Hondt": "D'Hondt",
    "O'Neill \"Jr\" -- ``x''": "O'Neill \"Jr\" -- ``x''",
    "Çelik-Ünal Ærøskøbing Łukasz Dvořák Şahin": "Çelik-Ünal Ærøskøbing Łukasz Dvořák Şahin",
    "Ngô Bảo Châu": None,  # Vietnamese: accents T1 lacks become visible codes (below)
    "Жанна Ёлкина-Щукина": "Жанна Ёлкина-Щукина",  # Cyrillic (T2A)
    "Γιώργος Παπαδόπουλος": "Γιώργος Παπαδόπουλος",  # Greek (LGR)
    "محمد عبد الله": None,  # Arabic: no pdflatex font here, codes
    "王小明 김민준": None,  # CJK: codes
    "Spin\u0308al Zoe\u0308 A\u0301\u0327": None,  # combining accents: stacked or codes
    "Moh\u200fammed \u202eevil": "Moh⟨U+200F⟩ammed ⟨U+202E⟩evil",
    "Vanden" + "Bossche" * 40: "Vanden" + "Bossche" * 40,
}


def norm(text: str) -> str:
    text = unicodedata.normalize("NFKC", text)
    for a, b in (("\u2212", "-"), ("\u2019", "'"), ("\u27e8", "⟨"), ("\u27e9", "⟩"),
                 ("\u3008", "⟨"), ("\u3009", "⟩")):
        text = text.replace(a, b)
    return re.sub(r"\s+", "", text)


def shown(char: str, text: str) -> bool:
    """``char`` in a PDF's text: itself, its code, or its base letter with each accent
    (pdftotext gives a stacked accent as a spacing one) or the accent's code."""
    if (char in text or char in unicodedata.normalize("NFD", text)
            or f"U+{ord(char):04X}" in text):
        return True
    parts = unicodedata.normalize("NFD", char)
    if not unicodedata.category(parts[0]).startswith("M"):
        if len(parts) == 1 or parts[0] not in text:
            return False
        parts = parts[1:]
    names = {unicodedata.name(c, "") for c in text}
    return all(f"U+{ord(m):04X}" in text or unicodedata.name(m).replace("COMBINING ", "")
               in names for m in parts)


@pytest.fixture(scope="module")
def hostile(tmp_path_factory):
    rows = io.StringIO()
    writer = csv.writer(rows)
    writer.writerow(COLUMNS)
    for nr, naam in enumerate(HOSTILE, start=1):
        writer.writerow([nr, naam, 300, 300, 5.0, 3.0, 0.0, -2.0, 3.0, -1.5, 2.5, 2.0, 15.0])
    students = parse_table(rows.getvalue(), "hostile.csv").students
    out, keep = tmp_path_factory.mktemp("out"), tmp_path_factory.mktemp("tex")
    MARKER.unlink(missing_ok=True)
    result = build.build(students, out, keep_tex=keep)
    return students, result, out, keep


def test_every_hostile_name_typesets_literally(hostile):
    students, result, out, _ = hostile
    assert result.ok, result.failures
    # the key's first column only (x < 125 pt of the landscape page): a name broken over
    # lines there must not be interleaved with the other columns' text; -raw: no de-hyphenation
    key_text = norm(subprocess.run(["pdftotext", "-raw", "-x", "0", "-y", "0", "-W", "125",
                                    "-H", "595", str(out / "antwoordsleutel.pdf"), "-"],
                                   capture_output=True, text=True, check=True).stdout)
    for st, expected in zip(students, HOSTILE.values()):
        pdf = out / f"{file_stem(st.nr, st.naam)}.pdf"
        text = norm(subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True,
                                   text=True, check=True).stdout)
        want = norm(expected) if expected is not None else None
        if want is None:  # every letter is there, as itself, its parts or its code point
            for char in st.naam.replace(" ", ""):
                assert shown(char, text), (st.naam, char)
        else:
            assert want in text, (st.naam, text[:300])
            assert want in key_text, st.naam


def test_no_file_is_read_and_nothing_runs(hostile):
    students, _, _, keep = hostile
    assert not MARKER.exists()
    # TeX Live's trees, and its own cache of generated font metrics (TEXMFVAR: mktextfm)
    var = subprocess.run(["kpsewhich", "-var-value=TEXMFVAR"], capture_output=True,
                         text=True).stdout.strip()
    texmf = ("/usr/share/texlive/", "/usr/share/texmf/", "/var/lib/texmf/", "/etc/texmf/",
             "/usr/share/texmf-dist/", f"{var}/fonts/tfm/")
    for st in students:
        stem = file_stem(st.nr, st.naam)
        result = runner.compile_tex(keep / stem / f"{stem}.tex")
        assert result.ok, result.log_lines
        for path in result.files_read:
            in_workdir = not path.startswith("/") and ".." not in path
            assert path.startswith(texmf) or in_workdir, (st.naam, path)
        assert "/etc/passwd" not in result.files_read
    assert not MARKER.exists()
