"""The answer sheets for real: pdflatex, OSMesa (in its own process) and the referee.

A few bundled students (one per camera plane, and Lerner whose points are equally
far) are built once per module; the tests read the PDFs back with pdftotext and
pdftoppm and compare with the engine's own numbers, and check in GL's picture that
the dot lies where viewcalc's DC says.
"""
import gc
import re
import shutil
import subprocess
import sys
import unicodedata
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from viewcalc import cli, exact, i18n
from viewcalc.latex import templates as render
from viewcalc.sheets import build, geometry
from viewcalc.solution import solve
from viewcalc.table import read_table, select_students

pytestmark = pytest.mark.skipif(
    shutil.which("pdflatex") is None or shutil.which("pdftotext") is None,
    reason="pdflatex / poppler-utils missing")

CHOSEN = ["1", "4", "12", "13"]  # xy, xz, yz, and equal NC z
STEMS = ["01-Beuselinck", "04-Colignon", "12-Kindt", "13-Lerner"]


def norm(text: str) -> str:
    """Text as pdftotext gives it back: NFKC (… → ...), minus signs and quotes plain."""
    return unicodedata.normalize("NFKC", text).replace("\u2212", "-").replace("\u2019", "'")


def pdf_text(pdf: Path) -> str:
    return norm(subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                               text=True, check=True).stdout)


def squeeze(text: str) -> str:
    return re.sub(r"\s+", "", norm(text))


@pytest.fixture(scope="module")
def students():
    return select_students(read_table(None), CHOSEN)


@pytest.fixture(scope="module")
def built(tmp_path_factory, students):
    out = tmp_path_factory.mktemp("out")
    keep = tmp_path_factory.mktemp("tex")
    result = build.build(students, out, keep_tex=keep)
    return result, out, keep


def test_writes_one_pdf_per_student_and_the_key(built):
    result, out, _ = built
    assert result.ok, result.failures
    assert sorted(p.name for p in out.iterdir()) == sorted(
        [f"{s}.pdf" for s in STEMS] + ["antwoordsleutel.pdf"])
    assert all(p.read_bytes().startswith(b"%PDF") for p in out.iterdir())


def _point_numbers(sol) -> list:
    """The engine's decimals of what the sheet must show for each point."""
    numbers = []
    for p in sol.points.values():
        for space in (p.vc, p.nc, p.dc):
            numbers += [exact.decimal(v) for v in space[:3]]
    return numbers


def test_sheet_text_has_the_name_and_the_engines_numbers(built, students):
    _, out, _ = built
    for st, stem in zip(students, STEMS):
        sol = solve(st)
        text = pdf_text(out / f"{stem}.pdf")
        assert st.naam in text and f"nr. {st.nr}" in text
        flat = squeeze(text)
        for number in _point_numbers(sol) + [exact.decimal(sol.s_z), exact.decimal(sol.t_z)]:
            assert number in flat, (stem, number)
        if sol.closest == "equal":
            assert "P1 en P2 liggen even ver van de camera." in text
        else:
            assert f"{sol.closest} ligt het dichtst bij de camera." in text
        assert "controleerdmetMesa" in flat and "grootsteafwijking" in flat  # the referee's stamp
        for title in ("step_view", "step_persp", "step_norm", "step_viewport"):
            assert squeeze(i18n.label(title, "nl")) in flat, title


def test_key_has_every_student_and_their_numbers(built, students):
    _, out, _ = built
    text = pdf_text(out / "antwoordsleutel.pdf")
    flat = squeeze(text)
    assert "Antwoordsleutel" in text
    for st in students:
        sol = solve(st)
        assert f"{st.nr} {st.naam}" in text
        for p in sol.points.values():
            assert squeeze(f"({', '.join(exact.decimal(v) for v in p.dc[:3])})") in flat
    assert "gelijk" in text  # Lerner: P1 and P2 have the same NC z


def test_gl_dot_lies_at_viewcalcs_dc(built, students):
    """The visual verification: in GL's own picture the point's colour is at viewcalc's DC."""
    _, _, keep = built
    for st, stem in zip(students, STEMS):
        img = np.array(Image.open(keep / stem / "camera.png"))
        assert img.shape == (st.h, st.b, 3)
        for name, p in solve(st).points.items():
            if not p.inside:
                continue
            col, row = int(float(p.dc[0])), st.h - 1 - int(float(p.dc[1]))  # DC origin: bottom left
            patch = img[max(row - 1, 0):row + 2, max(col - 1, 0):col + 2].reshape(-1, 3)
            want = np.array(geometry.POINT_COLOURS[name]) * 255
            assert np.abs(patch - want).max(axis=1).min() < 40, (stem, name)


def test_pages_render_and_the_pictures_are_in_colour(built, tmp_path):
    _, out, _ = built
    subprocess.run(["pdftoppm", "-r", "40", "-png", str(out / "04-Colignon.pdf"),
                    str(tmp_path / "page")], check=True)
    pages = sorted(tmp_path.glob("page-*.png"))
    assert len(pages) >= 2
    first = np.array(Image.open(pages[0]).convert("RGB")).astype(int)
    assert (first < 128).any()  # text on it
    last = np.array(Image.open(pages[-1]).convert("RGB")).astype(int)
    saturation = last.max(axis=2) - last.min(axis=2)
    assert (saturation > 80).sum() > 200  # GL's coloured pictures


def test_running_twice_gives_the_same_files(built, students, tmp_path):
    """Byte for byte, every sheet, even with the students in another order (so that the
    pictures are drawn and compressed in another order, by another GL process)."""
    _, out, _ = built
    again = build.build(list(reversed(students)), tmp_path, key=False)
    assert again.ok
    names = sorted(f"{stem}.pdf" for stem in STEMS)
    assert sorted(p.name for p in tmp_path.iterdir()) == names
    for name in names:
        assert (tmp_path / name).read_bytes() == (out / name).read_bytes(), name


def test_english_and_the_cursus_remarks(students, tmp_path):
    kindt = [s for s in students if s.nr == 12]
    result = build.build(kindt, tmp_path, lang="en", convention="cursus", key=False)
    assert result.ok, result.failures
    text = pdf_text(tmp_path / "12-Kindt.pdf")
    assert "Worked solution" in text and "What the camera sees" in text
    flat = squeeze(text)
    note = i18n.note_text(solve(kindt[0], "cursus").notes[0], "en")
    assert squeeze(note)[:60] in flat
    assert "outside the view volume" in text


def test_one_failing_sheet_spoils_nothing_else(students, tmp_path, monkeypatch, capsys):
    real = render.render

    def broken_for_colignon(template, context):
        tex = real(template, context)
        if template == "sheet.tex.j2" and context["st"].nr == 4:
            tex = tex.replace(r"\end{document}", r"\ditbestaatniet\end{document}")
        return tex

    monkeypatch.setattr(render, "render", broken_for_colignon)
    code = cli.main(["sheets", "--student", "1", "--student", "4", "--out", str(tmp_path)])
    assert code == 1
    err = capsys.readouterr().err
    assert "4 Colignon" in err and "! Undefined control sequence." in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["01-Beuselinck.pdf",
                                                         "antwoordsleutel.pdf"]
    assert gc.isenabled(), "the run switches the cycle collector off only while it lasts"


def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys):
    table = tmp_path / "t.csv"
    table.write_text("nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n"
                     "1,A,500,500,5,3,0,-2,3,-1.5,2.5,2,abc\n")
    out = tmp_path / "out"
    assert cli.main(["sheets", "--table", str(table), "--out", str(out)]) == 2
    assert "kolom 'far'" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())
    assert cli.main(["sheet", "--out", str(out)]) == 2
    assert cli.main(["sheets", "--student", "Niemand", "--out", str(out)]) == 2


def test_exit_3_without_a_working_osmesa(tmp_path, broken_osmesa_env):
    """The GL worker starts first and makes its context early; a broken OSMesa still
    means exit 3, the install hint, and no PDF."""
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "viewcalc", "sheet", "--student", "1",
                           "--out", str(out)], capture_output=True, text=True,
                          env=broken_osmesa_env)
    assert done.returncode == 3, done.stderr
    assert "apt-get install libosmesa6" in done.stderr
    assert not out.exists() or not any(out.iterdir())


def test_a_bug_while_writing_one_sheet_spoils_nothing_else(students, tmp_path, monkeypatch):
    """An exception in the template step (not LaTeX) fails that student's sheet only."""
    from viewcalc.sheets import content

    real = content.sheet_context

    def broken_for_bleyaert(sol, *args):
        if sol.student.nr == 2:
            raise KeyError("kapot")
        return real(sol, *args)

    monkeypatch.setattr(content, "sheet_context", broken_for_bleyaert)
    chosen = [s for s in read_table().students if s.nr in (1, 2)]
    result = build.build(chosen, tmp_path)
    assert [f.label for f in result.failures] == [chosen[1].label]
    assert "KeyError" in result.failures[0].lines[0]
    assert sorted(p.name for p in result.written) == ["01-Beuselinck.pdf", "antwoordsleutel.pdf"]


def test_the_main_job_makes_the_whole_class_and_twice_the_same_files(tmp_path):
    """The README's first command, for real: `viewcalc sheets --all` on the bundled class
    writes 24 sheets and the key, and a second run writes the very same bytes."""
    runs = []
    for name in ("first", "second"):
        out = tmp_path / name
        done = subprocess.run([sys.executable, "-m", "viewcalc", "sheets", "--all", "--out",
                               str(out)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        runs.append({p.name: p.read_bytes() for p in out.iterdir()})
    assert len(runs[0]) == 25 and "antwoordsleutel.pdf" in runs[0]
    assert runs[1].keys() == runs[0].keys()
    assert [n for n in runs[0] if runs[0][n] != runs[1][n]] == []
