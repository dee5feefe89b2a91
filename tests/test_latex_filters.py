"""The sheets' pure LaTeX filters (viewcalc.latex.filters), the PNG encoder and file names:
table-driven values plus properties (hypothesis)."""
import io
import re

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from viewcalc.latex import filters as f
from viewcalc.files import file_stem
from viewcalc.sheets.png import png_bytes

r34 = sp.sqrt(34)

ESCAPES = [
    ("Beuselinck", "Beuselinck"),
    (r"\input{/etc/passwd}", r"{\textbackslash}input{\{}/etc/passwd{\}}"),
    ("^^5c", r"{\textasciicircum}{\textasciicircum}5c"),
    ("100% #1 & $x$ _a_ ~", r"100{\%} {\#}1 {\&} {\$}x{\$} {\_}a{\_} {\textasciitilde}"),
    ("D'Hondt", r"D{\textquotesingle{}}Hondt"),
    ("a--b", "a{-{}}{-{}}b"),
    ("Çelik", r"{\c{C}}elik"),
    ("x\n\ty  z", "x y z"),
    ("a\u200fb", r"a\ensuremath{\langle}\texttt{U+200F}\ensuremath{\rangle}\allowbreak{}b"),
    ("\x01", r"{\ensuremath{\langle}\texttt{U+0001}\ensuremath{\rangle}\allowbreak{}}"),
    # every alphabet: Cyrillic and Greek in their encodings, accents stacked, or codes
    ("Жанна", r"\mbox{\fontencoding{T2A}\selectfont Жанна}"),
    ("Γιώργος", r"\mbox{\fontencoding{LGR}\selectfont Γιώργος}"),
    ("tan θ", r"tan {\ensuremath{\theta}}"),  # a lone Greek letter: the maths symbol
    ("Nguye\u0302\u0303n", r"Nguy\~{\^{e}}n"),  # NFC: ễ, which T1 has not: stacked
    ("Spin\u0308al", r'Spi\"{n}al'),  # no precomposed n̈ at all
    ("Ba\u0309o", r"Ba\ensuremath{\langle}\texttt{U+0309}\ensuremath{\rangle}\allowbreak{}o"),
    ("김", r"\ensuremath{\langle}\texttt{U+AE40}\ensuremath{\rangle}\allowbreak{}"),
    ("\u0645", r"\ensuremath{\langle}\texttt{U+0645}\ensuremath{\rangle}\allowbreak{}"),
]


@pytest.mark.parametrize("text,latex", ESCAPES)
def test_escape_table(text, latex):
    assert f.escape(text) == latex


def test_escape_breaks_very_long_words():
    out = f.escape("A" * 60)
    assert out.count(r"\allowbreak{}") == 2 and out.replace(r"\allowbreak{}", "") == "A" * 60


def _unescaped_specials(latex: str) -> list:
    """Characters with a special meaning to TeX that are not part of an escape."""
    stripped = re.sub(r"\\[A-Za-z]+|\\.", "", latex)  # control words and symbols
    return [c for c in stripped if c in "%#$&_^~\\"]


def _balanced(latex: str) -> bool:
    depth = 0
    for c in re.sub(r"\\.", "", latex):
        depth += {"{": 1, "}": -1}.get(c, 0)
        if depth < 0:
            return False
    return depth == 0


@settings(max_examples=200, deadline=None)
@given(st.text())
def test_escape_leaves_nothing_active(text):
    """Whatever the text, the LaTeX has balanced braces and no active special character."""
    out = f.escape(text)
    assert _balanced(out)
    assert _unescaped_specials(out) == []
    assert "\n" not in out and "\r" not in out


NUMBERS = [
    # value, number, decimal, approx, given
    (sp.Integer(2), "2", "2", "2", "2"),
    (sp.Rational(-3, 2), r"- \frac{3}{2}", "-1.5", "-1.5", "(-1.5)"),
    (sp.Rational(1, 4), r"\frac{1}{4}", "0.25", "0.25", "0.25"),
    (sp.Rational(2, 13), r"\frac{2}{13}", "0.1538", r"\frac{2}{13} \approx 0.1538", "0.1538"),
    (5 * r34 / 34, r"\frac{5 \sqrt{34}}{34}", "0.8575", r"\frac{5 \sqrt{34}}{34} \approx 0.8575",
     "0.8575"),
    (200 * r34 / 21 + 200, "255.5", "255.5", "255.5", "255.5"),
    (0.25, "0.25", "0.25", "0.25", "0.25"),
]


@pytest.mark.parametrize("value,number,decimal,approx,given_", NUMBERS)
def test_number_filters(value, number, decimal, approx, given_):
    assert f.number(value) == number
    assert f.decimal(value) == decimal
    assert f.approx(value) == approx
    assert f.given(value) == given_


def test_matrices_and_vectors():
    m = [[sp.Integer(1), sp.Rational(1, 2)], [sp.Integer(0), -r34]]
    assert f.bmatrix(m) == (r"\begin{bmatrix} 1 & \dfrac{1}{2} \\[0.9ex] 0 & - \sqrt{34} "
                            r"\end{bmatrix}")
    assert f.bmatrix([[1, 2], [3, 4]]) == r"\begin{bmatrix} 1 & 2 \\ 3 & 4 \end{bmatrix}"
    assert f.bmatrix_decimal(m) == (r"\begin{bmatrix} 1 & 0.5 \\ 0 & -5.831 \end{bmatrix}")
    assert f.smallmatrix(m) == (r"\left[\begin{smallmatrix} 1 & 0.5 \\ 0 & -5.831 "
                                r"\end{smallmatrix}\right]")
    assert f.column([1, 2]) == r"\begin{bmatrix} 1 \\ 2 \end{bmatrix}"
    assert f.row([sp.Integer(5), sp.Integer(3), sp.Integer(0)]) == "(5, 3, 0)"
    assert f.row_decimal([sp.Rational(5, 2), -1]) == "(2.5, -1)"
    assert f.row_approx([r34 / 17]) == r"(\frac{\sqrt{34}}{17} \approx 0.343)"
    assert f.cells([1, sp.Rational(1, 4)]) == "$1$ & $0.25$"
    assert f.any_irrational(m) and not f.any_irrational([[1, sp.Rational(1, 2)]])
    assert f.degrees(0.5404195002705842) == r"30.96^\circ"


PROSE = [
    ("plain § text", r"plain {\textsection} text"),
    ("met $b = 500$, en", "met $b = 500$, en"),
    ("$x$ en $y$", "$x$ en $y$"),
    ("100% $x_1$", r"100{\%} $x_1$"),
]


@pytest.mark.parametrize("text,latex", PROSE)
def test_prose_keeps_maths_escapes_the_rest(text, latex):
    assert f.prose(text) == latex


def test_prose_refuses_unbalanced_dollars():
    with pytest.raises(ValueError):
        f.prose("a $b")


STEMS = [
    (1, "Beuselinck", "01-Beuselinck"),
    (12, "Kindt", "12-Kindt"),
    (3, "Çelik-Ünal", "03-Celik-Unal"),
    (4, "D'Hondt", "04-DHondt"),
    (5, "Van Aeken", "05-Van_Aeken"),
    (6, r"\input{/etc/passwd}", "06-inputetcpasswd"),
    (7, "../../etc", "07-etc"),
    (8, "中文", "08"),
    (123, "X" * 80, "123-" + "X" * 40),
]


@pytest.mark.parametrize("nr,naam,stem", STEMS)
def test_file_stem(nr, naam, stem):
    assert file_stem(nr, naam) == stem


@settings(max_examples=100, deadline=None)
@given(st.integers(1, 999), st.text())
def test_file_stem_is_always_a_plain_file_name(nr, naam):
    stem = file_stem(nr, naam)
    assert re.fullmatch(r"\d{2,3}(-[A-Za-z0-9][A-Za-z0-9._-]*)?", stem)
    assert ".." not in stem and "/" not in stem and len(stem) <= 44


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 40), st.integers(1, 40), st.integers(0, 2**32 - 1))
def test_png_bytes_decodes_to_the_same_pixels(width, height, seed):
    rgb = np.random.default_rng(seed).integers(0, 256, (height, width, 3), dtype=np.uint8)
    decoded = np.array(Image.open(io.BytesIO(png_bytes(rgb))))
    assert decoded.shape == (height, width, 3)
    assert np.array_equal(decoded, rgb)


def test_png_bytes_accepts_a_flipped_view_and_refuses_rgba():
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    assert np.array_equal(np.array(Image.open(io.BytesIO(png_bytes(rgb[::-1])))), rgb[::-1])
    with pytest.raises(ValueError):
        png_bytes(np.zeros((2, 2, 4), dtype=np.uint8))


# ------------------------------------------------------------------ the templates' cache
def _fresh_environment():
    from viewcalc.latex import templates as render

    return render.environment.__wrapped__()  # not the process's cached one


def test_templates_are_compiled_once_into_the_user_cache(tmp_path, monkeypatch):
    import jinja2

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    first = _fresh_environment().get_template("key.tex.j2")
    assert list(tmp_path.glob("viewcalc/jinja2-*/*.cache")), "no compiled template kept"

    def no_compiling(*args, **kwargs):
        raise AssertionError("compiled again instead of loaded from the cache")

    monkeypatch.setattr(jinja2.Environment, "compile", no_compiling)
    again = _fresh_environment().get_template("key.tex.j2")
    assert again.filename == first.filename and again is not first


def test_a_cache_that_cannot_be_made_or_written_is_not_used(tmp_path, monkeypatch):
    import jinja2

    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker / "below"))
    assert _fresh_environment().bytecode_cache is None
    assert _fresh_environment().get_template("key.tex.j2")

    def full_disk(self, bucket):
        raise OSError(28, "No space left on device")

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setattr(jinja2.FileSystemBytecodeCache, "dump_bytecode", full_disk)
    assert _fresh_environment().get_template("key.tex.j2")
