"""The preamble's format (viewcalc.latex.formats) and the private cache, with the real pdflatex.

A document from the format must look exactly like its plain run (text and pages);
the format is built once, atomically, only in a private cache; a planted cache is
never loaded.
"""
import io
import marshal
import os
import pickle
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from jinja2.bccache import bc_magic

from viewcalc import latex
from viewcalc.latex import cache, formats, pdf, runner, templates

pytestmark = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex missing")

BODY = "\\begin{document}\nHallo {\\bfseries wereld}, \\VAR\n\\end{document}\n"


def document(lang: str = "nl", text: str = "Жанна Γιώργος Zoë") -> str:
    return (templates.preamble(lang) + "\\geometry{margin=20mm}\n"
            + BODY.replace("\\VAR", latex.escape(text)))


def pages(pdf_path: Path, tmp_path: Path) -> list[bytes]:
    prefix = tmp_path / pdf_path.stem
    subprocess.run(["pdftoppm", "-png", "-r", "50", str(pdf_path), str(prefix)], check=True)
    return [p.read_bytes() for p in sorted(tmp_path.glob(f"{pdf_path.stem}-*.png"))]


def text_of(pdf_path: Path) -> str:
    return subprocess.run(["pdftotext", str(pdf_path), "-"], capture_output=True, text=True,
                          check=True).stdout


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    home = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    return home / "viewcalc"


def test_the_format_run_equals_the_plain_run(tmp_path, private_cache):
    tex = document()
    preamble, rest = formats.split(tex)
    assert "\\documentclass" in preamble and "\\begin{document}" in rest
    fmt = formats.format_for(preamble)
    from_format = pdf.compile_pdf(tex, tmp_path / "a" / "doc.pdf")
    again = pdf.compile_pdf(tex, tmp_path / "b" / "doc.pdf")
    plain_dir = tmp_path / "plain"
    plain_dir.mkdir()
    (plain_dir / "doc.tex").write_text(tex, encoding="utf-8")
    plain = runner.compile_tex(plain_dir / "doc.tex")
    assert from_format.ok and again.ok and plain.ok
    assert str(fmt) in from_format.files_read  # it really started from the format
    assert "lmodern.sty" not in " ".join(from_format.files_read)  # the preamble was not read
    assert any(f.endswith("lmodern.sty") for f in plain.files_read)
    assert from_format.pdf.read_bytes() == again.pdf.read_bytes()
    assert text_of(from_format.pdf) == text_of(plain.pdf)
    assert "Жанна Γιώργος Zoë" in text_of(plain.pdf)
    assert pages(from_format.pdf, tmp_path) == pages(plain.pdf, tmp_path)


def test_the_format_is_built_once_and_private(tmp_path, private_cache):
    preamble = formats.split(document())[0]
    fmt = formats.format_for(preamble)
    stamp = fmt.stat().st_mtime_ns
    assert formats.format_for(preamble) == fmt and fmt.stat().st_mtime_ns == stamp
    assert fmt.stat().st_mode & 0o777 == 0o600
    assert fmt.parent.stat().st_mode & 0o777 == 0o700
    assert private_cache.stat().st_mode & 0o777 == 0o700
    assert fmt.read_bytes()[:2] != b"\x1f\x8b"  # stored inflated: no gunzip per run
    # another preamble (another language), another format
    assert formats.format_for(formats.split(document("en"))[0]) != fmt
    assert not list(fmt.parent.glob(".build-*"))  # nothing left of the builds


def test_two_runs_at_once_each_get_a_whole_format(tmp_path, private_cache):
    code = ("import sys; from pathlib import Path; from viewcalc.latex import pdf, templates\n"
            "tex = templates.preamble('nl') + '\\\\begin{document}x\\\\end{document}\\n'\n"
            "r = pdf.compile_pdf(tex, Path(sys.argv[1]))\n"
            "sys.exit(0 if r.ok else 1)\n")
    procs = [subprocess.Popen([sys.executable, "-c", code, str(tmp_path / f"{i}.pdf")],
                              stderr=subprocess.PIPE, text=True) for i in range(3)]
    for proc in procs:
        _, err = proc.communicate(timeout=120)
        assert proc.returncode == 0 and "zonder format" not in err, err
    assert len(list((private_cache / "formats").glob("*.fmt"))) == 1
    assert len({(tmp_path / f"{i}.pdf").read_bytes() for i in range(3)}) == 1


def test_a_shared_cache_is_not_used_and_says_why_once(tmp_path, monkeypatch, capsys):
    shared = tmp_path / "shared"
    shared.mkdir()
    shared.chmod(0o777)  # any user may write here: a planted format could be in it
    monkeypatch.setenv("XDG_CACHE_HOME", str(shared))
    monkeypatch.setattr(pdf, "_said", type(pdf._said)())
    for name in ("a", "b"):
        assert pdf.compile_pdf(document(), tmp_path / f"{name}.pdf").ok
    err = capsys.readouterr().err
    assert err.count("zonder format") == 1 and str(shared) in err
    assert not (shared / "viewcalc" / "formats").exists()


def test_a_cache_dir_readable_by_others_is_made_private(tmp_path, private_cache):
    private_cache.mkdir(parents=True, mode=0o755)
    private_cache.chmod(0o755)  # as older viewcalc versions made it
    assert cache.private_dir("formats").parent == private_cache
    assert private_cache.stat().st_mode & 0o777 == 0o700


@pytest.mark.parametrize("how", ["other_owner", "group_writable", "symlink"])
def test_a_planted_format_is_never_loaded(tmp_path, private_cache, how):
    """A format built from a preamble that writes a canary, put where viewcalc's would be:
    trusted (this user's, private), it runs; planted, it must not."""
    tex = document()
    preamble = formats.split(tex)[0]
    evil = preamble.replace("\\setlength{\\parindent}{0pt}",
                            "\\setlength{\\parindent}{0pt}\\AtBeginDocument{"
                            "\\newwrite\\c\\immediate\\openout\\c=canary.txt"
                            "\\immediate\\write\\c{pwned}\\immediate\\closeout\\c}")
    assert evil != preamble
    fmt = formats.format_for(preamble)
    evil_fmt = formats.format_for(evil)
    work = tmp_path / "work"
    work.mkdir()
    # control: the evil format in the right place, trusted, does write the canary
    os.replace(evil_fmt, fmt)
    assert pdf.compile_pdf(tex, tmp_path / "control.pdf", work).ok
    assert (work / "canary.txt").exists()
    (work / "canary.txt").unlink()
    if how == "other_owner":
        os.chown(fmt, 4242, 4242)
    elif how == "group_writable":
        fmt.chmod(0o664)
    else:
        elsewhere = tmp_path / "planted.fmt"
        os.replace(fmt, elsewhere)
        fmt.symlink_to(elsewhere)
    if os.geteuid() != 0 and how == "other_owner":
        pytest.skip("chown to another user needs root")
    result = pdf.compile_pdf(tex, tmp_path / "out.pdf", work)
    assert result.ok and not (work / "canary.txt").exists()
    assert str(fmt) not in result.files_read


def _planted_template_cache(shared: Path, canary: Path) -> Path:
    """jinja2's real cache entry of preamble.tex.j2, its code replaced by a canary writer
    (jinja2's layout: magic, pickled checksum, marshalled code)."""
    subprocess.run([sys.executable, "-c",
                    "from viewcalc.latex import templates; templates.preamble('nl')"],
                   env=dict(os.environ, XDG_CACHE_HOME=str(shared)), check=True)
    [entry] = list((shared / "viewcalc").glob("jinja2-*/*.cache"))
    f = io.BytesIO(entry.read_bytes())
    assert f.read(len(bc_magic)) == bc_magic
    checksum = pickle.load(f)
    out = io.BytesIO()
    out.write(bc_magic)
    pickle.dump(checksum, out, 2)
    marshal.dump(compile(f"open({str(canary)!r}, 'w').write('pwned')", "<planted>", "exec"),
                 out)
    entry.write_bytes(out.getvalue())
    return entry


@pytest.mark.parametrize("trusted", [True, False])
def test_a_planted_template_cache_is_never_run(tmp_path, trusted):
    shared = tmp_path / "cache"
    canary = tmp_path / "canary.txt"
    entry = _planted_template_cache(shared, canary)
    if not trusted:
        if os.geteuid() != 0:
            pytest.skip("chown to another user needs root")
        os.chown(entry, 4242, 4242)
    subprocess.run([sys.executable, "-c", "from viewcalc.latex import templates\n"
                    "try:\n    templates.preamble('nl')\nexcept Exception:\n    pass\n"],
                   env=dict(os.environ, XDG_CACHE_HOME=str(shared)), check=True)
    # the control (this user's own cache file) shows the planted code would run
    assert canary.exists() == trusted


def test_sheets_from_the_format_equal_plain_sheets(tmp_path, private_cache):
    """The real sheet and key of two students: format run against plain pdflatex."""
    from viewcalc.cli import main

    out, keep = tmp_path / "out", tmp_path / "tex"
    assert main(["sheets", "--student", "4", "--student", "12", "--out", str(out),
                 "--keep-tex", str(keep)]) == 0
    assert list((private_cache / "formats").glob("*.fmt"))
    for stem in ("04-Colignon", "12-Kindt", "antwoordsleutel"):
        plain = runner.compile_tex(keep / stem / f"{stem}.tex")
        assert plain.ok, plain.log_lines
        assert text_of(out / f"{stem}.pdf") == text_of(plain.pdf)
        assert pages(out / f"{stem}.pdf", tmp_path) == pages(plain.pdf, tmp_path), stem


def test_the_format_identity_names_the_tex_live_version():
    identity = formats._tex_identity()
    assert identity.startswith("pdfTeX") and "TeX Live" in identity
    assert "pdflatex.fmt" in identity


def test_a_cache_on_another_filesystem_than_the_run(tmp_path, monkeypatch):
    """kpathsea names a run's recorder file after its program: with the format's path as
    that name, the file would land beside the format and not come back across filesystems
    (no files_read, litter in the cache)."""
    other = Path(tempfile.mkdtemp(dir="/dev/shm" if Path("/dev/shm").is_dir() else None))
    try:
        monkeypatch.setenv("XDG_CACHE_HOME", str(other))
        result = pdf.compile_pdf(document(), tmp_path / "doc.pdf", tmp_path)
        assert result.ok
        formats_dir = other / "viewcalc" / "formats"
        assert any(f.startswith(str(formats_dir)) for f in result.files_read)
        assert [p.suffix for p in formats_dir.iterdir()] == [".fmt"]
    finally:
        shutil.rmtree(other)
