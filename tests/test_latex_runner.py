"""The locked-down pdflatex runner (viewcalc.latex.runner), with the real pdflatex.

Defence in depth: these documents are raw LaTeX, not escaped table text, so they
show what pdflatex itself refuses (reading /etc/passwd, writing outside its
directory, running a shell command), whatever the templates do.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from viewcalc import latex
from viewcalc.latex import runner, templates

pytestmark = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex missing")

HEAD = r"\documentclass{article}\pdfinfoomitdate=1 \pdftrailerid{}\begin{document}"
TAIL = r"\end{document}"


def _doc(tmp_path: Path, body: str, name: str = "doc") -> Path:
    work = tmp_path / name
    work.mkdir()
    tex = work / f"{name}.tex"
    tex.write_text(HEAD + body + TAIL)
    return tex


def _text(pdf: Path) -> str:
    return subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout


def test_compiles_and_is_reproducible(tmp_path):
    first = runner.compile_tex(_doc(tmp_path, "Hallo wereld.", "a"))
    second = runner.compile_tex(_doc(tmp_path, "Hallo wereld.", "b"))
    assert first.ok and second.ok and first.log_lines == ()
    assert "Hallo wereld." in _text(first.pdf)
    assert first.pdf.read_bytes() == second.pdf.read_bytes()
    assert any(f.endswith("article.cls") for f in first.files_read)


def test_error_returns_the_error_line_and_context(tmp_path):
    result = runner.compile_tex(_doc(tmp_path, r"Voor \ditbestaatniet{} na."))
    assert not result.ok and result.pdf is None
    assert result.log_lines[0].startswith("! Undefined control sequence.")
    assert any(r"\ditbestaatniet" in line for line in result.log_lines)


def test_reads_no_file_outside_its_directory(tmp_path):
    result = runner.compile_tex(_doc(tmp_path, r"\input{/etc/passwd}"))
    assert "/etc/passwd" not in result.files_read
    if result.ok:
        assert "root:" not in _text(result.pdf)
    else:
        assert any("passwd" in line for line in result.log_lines)
    secret = tmp_path / "secret.tex"
    secret.write_text("GEHEIM")
    result = runner.compile_tex(_doc(tmp_path, r"\input{../secret.tex}", "up"))
    assert not result.ok or "GEHEIM" not in _text(result.pdf)


def test_writes_no_file_outside_its_directory(tmp_path):
    body = (r"\newwrite\out\immediate\openout\out=../escaped.txt"
            r"\immediate\write\out{x}\immediate\closeout\out ok")
    runner.compile_tex(_doc(tmp_path, body))
    assert not (tmp_path / "escaped.txt").exists()


def test_runs_no_shell_command(tmp_path):
    marker = tmp_path / "pwned"
    runner.compile_tex(_doc(tmp_path, r"\immediate\write18{touch %s}ok" % marker))
    assert not marker.exists()


def test_timeout_stops_a_runaway_document(tmp_path):
    result = runner.compile_tex(_doc(tmp_path, r"\loop\iftrue\repeat"), timeout=3)
    assert not result.ok and "timeout" in result.log_lines[0]
    assert result.seconds < 20


def test_publish_replaces_atomically(tmp_path):
    pdf = tmp_path / "in.pdf"
    pdf.write_bytes(b"%PDF-new")
    target = tmp_path / "out" / "01-X.pdf"
    target.parent.mkdir()
    target.write_bytes(b"%PDF-old")
    runner.publish(pdf, target)
    assert target.read_bytes() == b"%PDF-new"
    assert [p.name for p in target.parent.iterdir()] == ["01-X.pdf"]  # no temporary left


def test_missing_pdflatex_is_reported(tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "ENGINE", "pdflatex-bestaat-niet")
    with pytest.raises(latex.LatexMissing):
        runner.compile_tex(_doc(tmp_path, "x"))


# ---------------------------------------------------------------- a broken TeX: one error, exit 3
def _fake_pdflatex(tmp_path: Path, script: str | None, mode: int = 0o755) -> dict:
    """An environment whose PATH has only a ``pdflatex`` of ours (None: a file that is not
    executable; the real one must not be found after it)."""
    bin_dir = tmp_path / "fake-bin"
    bin_dir.mkdir()
    fake = bin_dir / "pdflatex"
    fake.write_text(script if script is not None else "not a program\n")
    fake.chmod(mode)
    return dict(os.environ, PATH=str(bin_dir),
                XDG_CACHE_HOME=str(tmp_path / "cache"))


#: exits 0 and writes a "PDF" that is none (the last argument is the .tex)
NOT_A_PDF = ('#!/bin/sh\nfor last; do :; done\n'
             'case "$last" in *.tex) echo "geen pdf" > "${last%.tex}.pdf";; esac\nexit 0\n')


@pytest.mark.parametrize("script,mode", [(None, 0o644), (NOT_A_PDF, 0o755)],
                         ids=["not-executable", "not-a-pdf"])
def test_a_broken_pdflatex_stops_the_class_once_with_exit_3(tmp_path, script, mode):
    env = _fake_pdflatex(tmp_path, script, mode)
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "viewcalc", "sheets", "--all", "--out",
                           str(out)], capture_output=True, text=True, env=env, timeout=300,
                          cwd=tmp_path)
    assert done.returncode == 3, done.stderr
    assert done.stderr.count("apt-get install") == 1, done.stderr  # once, not 25 times
    assert "Traceback" not in done.stderr
    assert not list(out.glob("*.pdf")) and not list(out.glob(".*"))
    assert not list(tmp_path.glob("*.pdf"))  # nor anywhere else


def test_a_missing_package_is_named_once(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    tex = (templates.preamble("nl").replace(r"\usepackage{fancyhdr}",
                                            r"\usepackage{fancyhdr}\usepackage{vc-bestaat-niet}")
           + "\\begin{document}x\\end{document}\n")
    with pytest.raises(latex.LatexMissing, match="vc-bestaat-niet.sty"):
        latex.compile_pdf(tex, tmp_path / "a.pdf")  # the format's build meets it
    with pytest.raises(latex.LatexMissing, match="vc-bestaat-niet.sty"):
        latex.compile_all([(tex, tmp_path / f"{i}.pdf") for i in range(5)])
    assert not list(tmp_path.glob("*.pdf"))
    # a document's own missing picture is that document's failure, not a missing component
    picture = tex.replace("x\\end", "\\includegraphics{geen-plaatje.png}\\end")
    result = latex.compile_pdf(picture.replace("vc-bestaat-niet", "array"), tmp_path / "p.pdf")
    assert not result.ok and any("geen-plaatje.png" in line for line in result.log_lines)
