"""Every layout rule of the reader on small reports typeset by pdflatex (real PDFs).

Each report states its numbers once (the dicts below); the test checks that
exactly those items are read, with exactly the printed texts, and that what
cannot be placed is listed, never guessed.
"""
import random

import pytest

from reading_support import bmatrix, tuple_tex, typeset
from viewcalc.grading.numbers_text import parse_number
from viewcalc.reading import read_report

T = [["1", "0", "0", "-5"], ["0", "1", "0", "-3"], ["0", "0", "1", "0"], ["0", "0", "0", "1"]]
R = [["0", "0", "-1", "0"], ["-0.5145", "0.8575", "0", "0"], ["0.8575", "0.5145", "0", "0"],
     ["0", "0", "0", "1"]]
M = [["0", "0", "-1", "0"], ["-0.5145", "0.8575", "0", "0"], ["0.8575", "0.5145", "0", "-5.8310"],
     ["0", "0", "0", "1"]]
MP = [["2", "0", "0", "0"], ["0", "2", "0", "0"], ["0", "0", "-1.3077", "-4.6154"],
      ["0", "0", "-1", "0"]]
R3 = [["0,8944", "0", "-0,4472"], ["0", "1", "0"], ["0,4472", "0", "0,8944"]]
VP3 = [["250", "0", "250"], ["0", "150", "150"], ["0", "0", "1"]]
FRAC = [["24/11", "0", "0", "0"], ["0", "-3/8", "0", "0"], ["0", "0", "1", "0"],
        ["0", "0", "0", "1"]]
P1 = {"VC": ["-1", "0.3430", "-4.4590", "1"], "PC_h": ["-2", "0.6860", "1.2156", "4.4590"],
      "PC": ["-0.4485", "0.1538", "0.2726", "1"], "NC": ["-0.3794", "-0.1731", "0.2726", "1"],
      "DC": ["155.1465", "206.7308"]}
P2 = {"VC": ["2", "-1.3720", "-5.4880", "1"], "PC_h": ["4", "-2.7440", "2.7563", "5.4880"],
      "PC": ["0.7289", "-0.5000", "0.5022", "1"], "NC": ["-0.1356", "-0.5000", "0.5022", "1"],
      "DC": ["129.6652", "125"]}
STAGE_TEX = {"VC": "VC", "PC_h": "PC_h", "PC": "PC", "NC": "NC", "DC": "DC"}


def left_labels(matrices: dict) -> str:
    return "\n".join(rf"\[ {name} = {bmatrix(rows)} \]" for name, rows in matrices)


def points_left(p1, p2, sep=", ") -> str:
    lines = []
    for name, p in (("1", p1), ("2", p2)):
        for stage, values in p.items():
            lines.append(rf"\[ P_{name}^{{{STAGE_TEX[stage]}}} = {tuple_tex(values, sep)} \]")
    return "\n".join(lines)


def results_table(p1, p2) -> str:
    rows = "\n".join(rf"${STAGE_TEX[s]}$ & ${tuple_tex(p1[s])}$ & ${tuple_tex(p2[s])}$ \\"
                     for s in p1)
    return (r"\begin{tabular}{lll}\toprule & $P_1$ & $P_2$ \\ \midrule" + "\n" + rows +
            r"\bottomrule\end{tabular}")


def results_table_transposed(p1, p2) -> str:
    head = " & ".join(f"${STAGE_TEX[s]}$" for s in p1)
    rows = "\n".join(rf"$P_{n}$ & " + " & ".join(f"${tuple_tex(p[s])}$" for s in p) + r" \\"
                     for n, p in (("1", p1), ("2", p2)))
    return (r"{\small\begin{tabular}{llllll}\toprule & " + head + r" \\ \midrule" + "\n" + rows +
            r"\bottomrule\end{tabular}}")


BODIES = {
    "left": left_labels([("T", T), ("R", R), ("M_{WC,VC}", M), ("M_{VC,PC}", MP)]) + "\n\n" +
    points_left(P1, P2) + "\n\nHet punt $P_1$ ligt het dichtst bij de camera.",
    "chain": rf"\[ T = {bmatrix(T)} \]" + "\n" + rf"\[ R = {bmatrix(R)} \]" + "\n" +
    r"{\footnotesize\[ M_{WC,VC} = R \cdot T = " + bmatrix(R) + bmatrix(T) + " = " +
    bmatrix(M) + r" \]}",
    "juxtaposed": r"\[ M = " + bmatrix(R) + bmatrix(T) + r" \]",
    "arrow": left_labels([(r"M_{WC\to VC}", M), (r"T_{norm}", T)]),
    "table": results_table(P1, P2),
    "transposed": results_table_transposed(P1, P2),
    "commas": points_left({"NC": ["0,4472", "-1,2", "0,8", "1"]}, {"NC": ["2,5", "0", "1", "1"]},
                          sep="; ") + "\n" + rf"\[ R = {bmatrix(R3)} \]" + "\n" +
    rf"\[ M_{{NC,DC}} = {bmatrix(VP3)} \]",
    "frac": rf"\[ S_n = {bmatrix(FRAC)} \]",
    # a radical without a bar (-2√5) beside fractions on its row: its radical sign stands
    # above the row, its digits on it
    "radical": r"\[ M_{WC,VC} = \begin{bmatrix} 1 & 0 & 0 & 0 \\ 0 & \frac{2\sqrt{5}}{5} & "
    r"-\frac{\sqrt{5}}{5} & 0 \\ 0 & \frac{\sqrt{5}}{5} & \frac{2\sqrt{5}}{5} & -2\sqrt{5} "
    r"\\ 0 & 0 & 0 & 1 \end{bmatrix} \]",
    "pmatrix": r"\[ P_{1,VC} = " + bmatrix([[v] for v in P1["VC"]], "pmatrix") + r" \]",
    "enline": "Viewco\\\"ordinaten: $P_1^{VC} = " + tuple_tex(P1["VC"]) + "$ en $P_2^{VC} = " +
    tuple_tex(P2["VC"]) + "$.",
    "twice": rf"\[ T = {bmatrix(T)} \]" + "\n" + rf"\[ T = {bmatrix(R)} \]" + "\n" +
    rf"\[ R = {bmatrix(R3[:2])} \]" + "\n" + rf"\[ {bmatrix(M)} \]",
    "octave": r"""\begin{verbatim}
>> T
T =

   1   0   0  -5
   0   1   0  -3
   0   0   1   0
   0   0   0   1

>> M_vcpc
M_vcpc =

 Columns 1 through 3:

   2.00000   0.00000   0.00000
   0.00000   2.00000   0.00000
   0.00000   0.00000  -1.30769
   0.00000   0.00000  -1.00000

 Column 4:

   0.00000
   0.00000
  -4.61538
   0.00000

>> S_n
S_n =

Diagonal Matrix

   0.4000        0        0        0
        0   0.5000        0        0
        0        0        1        0
        0        0        0        1

\end{verbatim}""",
    "numpy": r"""\begin{verbatim}
R =
[[ 0.      0.     -1.      0.    ]
 [-0.5145  0.8575  0.      0.    ]
 [ 0.8575  0.5145  0.      0.    ]
 [ 0.      0.      0.      1.    ]]
>>> p1_nc
array([-0.3794, -0.1731,  0.2726,  1.    ])
\end{verbatim}""",
}


@pytest.fixture(scope="session")
def pdfs(tmp_path_factory):
    return typeset(tmp_path_factory.mktemp("layout"), BODIES)


def values_of(pdf):
    return read_report(pdf).values()


def plain(texts):
    """Unicode minus as ASCII, as the reports' sources wrote them."""
    if isinstance(texts, dict):
        return {k: plain(v) for k, v in texts.items()}
    if isinstance(texts, list):
        return [plain(t) for t in texts]
    return texts.replace("\u2212", "-")


def test_label_left_of_the_grid_and_points_and_closest(pdfs):
    got = values_of(pdfs["left"])
    assert plain(got.pop("T")) == T and plain(got.pop("R")) == R
    assert plain(got.pop("WC_VC")) == M and plain(got.pop("VC_PC")) == MP
    for name, p in (("P1", P1), ("P2", P2)):
        for stage, values in p.items():
            assert plain(got.pop(f"{name}.{stage}")) == values, (name, stage)
    assert got == {"closest": "P1"}


def test_product_chain_reads_its_result_not_its_factors(pdfs):
    got = values_of(pdfs["chain"])
    assert plain(got["WC_VC"]) == M and plain(got["T"]) == T and plain(got["R"]) == R
    assert set(got) == {"T", "R", "WC_VC"}


def test_juxtaposed_matrices_without_a_result_are_not_an_item(pdfs):
    reading = read_report(pdfs["juxtaposed"])
    assert reading.values() == {}


def test_arrow_and_norm_labels(pdfs):
    got = values_of(pdfs["arrow"])
    assert plain(got) == {"WC_VC": M, "T_n": T}


def test_results_table_rows_stages_columns_points_and_transposed(pdfs):
    want = {f"{n}.{s}": v for n, p in (("P1", P1), ("P2", P2)) for s, v in p.items()}
    assert plain(values_of(pdfs["table"])) == want
    assert plain(values_of(pdfs["transposed"])) == want


def test_decimal_commas_3x3_rotation_and_viewport(pdfs):
    got = values_of(pdfs["commas"])
    assert plain(got) == {"P1.NC": ["0,4472", "-1,2", "0,8", "1"], "P2.NC": ["2,5", "0", "1", "1"],
                          "R": R3, "NC_DC": VP3}
    assert parse_number(got["P1.NC"][1]) == -1.2


def test_stacked_fractions_become_a_over_b(pdfs):
    assert plain(values_of(pdfs["frac"])) == {"S_n": FRAC}


def test_a_radical_stands_on_the_row_of_its_digits(pdfs):
    assert plain(values_of(pdfs["radical"])) == {"WC_VC": [
        ["1", "0", "0", "0"], ["0", "2√5/5", "-√5/5", "0"], ["0", "√5/5", "2√5/5", "-2√5"],
        ["0", "0", "0", "1"]]}


def test_column_vector_beside_its_label(pdfs):
    assert plain(values_of(pdfs["pmatrix"])) == {"P1.VC": P1["VC"]}


def test_two_points_on_one_line(pdfs):
    assert plain(values_of(pdfs["enline"])) == {"P1.VC": P1["VC"], "P2.VC": P2["VC"]}


def test_ambiguous_places_are_listed_not_guessed(pdfs):
    reading = read_report(pdfs["twice"])
    assert reading.values() == {}  # T twice with different numbers; R 2×3; M unlabelled
    reasons = " | ".join(u.reason for u in reading.unplaced)
    assert reasons.count("T staat er 2 keer") == 2
    assert "vorm 2×3" in reasons and "geen label" in reasons


def test_octave_blocks_columns_through_and_diagonal_matrix(pdfs):
    got = values_of(pdfs["octave"])
    assert got["T"] == T
    assert got["VC_PC"] == [["2.00000", "0.00000", "0.00000", "0.00000"],
                            ["0.00000", "2.00000", "0.00000", "0.00000"],
                            ["0.00000", "0.00000", "-1.30769", "-4.61538"],
                            ["0.00000", "0.00000", "-1.00000", "0.00000"]]
    assert got["S_n"][0] == ["0.4000", "0", "0", "0"] and got["S_n"][3] == ["0", "0", "0", "1"]


def test_numpy_printout(pdfs):
    got = values_of(pdfs["numpy"])
    assert [[parse_number(v) for v in row] for row in got["R"]] == \
        [[float(v) for v in row] for row in R]
    assert got["P1.NC"] == ["-0.3794", "-0.1731", "0.2726", "1"]


def test_every_reading_keeps_its_page_box_and_words(pdfs):
    reading = read_report(pdfs["left"])
    for r in reading.readings:
        assert r.box.page == 0 and r.box.x0 < r.box.x1 and r.box.top < r.box.bottom
        assert r.evidence and r.words
        page = reading.pages[r.box.page]
        assert 0 <= r.box.x0 and r.box.x1 <= page.width and r.box.bottom <= page.height
        if r.item != "closest":
            assert r.label_box is not None and r.label_box.x1 <= r.box.x0 + 1


def _shuffled(seed: int):
    """The 'left' report with its numbers permuted across the report (same layout)."""
    rng = random.Random(seed)
    matrices = {"T": T, "R": R, "M_{WC,VC}": M, "M_{VC,PC}": MP}
    texts = [v for rows in matrices.values() for row in rows for v in row] + \
        [v for p in (P1, P2) for vals in p.values() for v in vals]
    rng.shuffle(texts)
    it = iter(texts)
    new_m = {k: [[next(it) for _ in row] for row in rows] for k, rows in matrices.items()}
    new_p = [{s: [next(it) for _ in vals] for s, vals in p.items()} for p in (P1, P2)]
    return new_m, new_p


def test_shuffled_numbers_are_read_as_the_same_items(tmp_path):
    """The identity of an item comes from its place, never from its numbers (READING.md)."""
    bodies, truth = {}, {}
    for seed in (1, 2):
        m, (p1, p2) = _shuffled(seed)
        bodies[f"s{seed}"] = left_labels(list(m.items())) + "\n\n" + points_left(p1, p2)
        names = dict(zip(m, ("T", "R", "WC_VC", "VC_PC")))
        truth[f"s{seed}"] = {names[k]: v for k, v in m.items()} | \
            {f"{n}.{s}": v for n, p in (("P1", p1), ("P2", p2)) for s, v in p.items()}
    for name, pdf in typeset(tmp_path, bodies).items():
        assert plain(values_of(pdf)) == truth[name]


def test_ocr_spacing_of_numpy_and_ipython_is_no_answer():
    """OCR reads ``Out[3]:`` as ``Out [3]`` and ``array([[`` as ``array( [[``: the prompt's
    number is text, and ``array(`` alone opens the matrix."""
    from viewcalc.reading.layout import is_delimiter, token
    from viewcalc.reading.model import Box, Word

    def word(text):
        return Word(Box(0, 0, 0, 10, 10), text, 0.99, "ocr")
    assert token(word("[3]")).numbers == () and token(word("[12]:")).numbers == ()
    assert token(word("[3.]")).numbers == ("3",)  # numpy's one-entry row stays a number
    assert is_delimiter("array(") and is_delimiter("array([[") and not is_delimiter("array")
