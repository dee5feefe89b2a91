"""Reading submissions: numbers as students write them, bounded YAML/JSON, every bad field named."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from grading_support import right_values, student
from viewcalc.grading.form import form_text
from viewcalc.grading.items import ITEMS
from viewcalc.grading.numbers_text import NumberError, parse_number, split_numbers
from viewcalc.grading.safe_load import MAX_BYTES, LoadError, load_json, load_yaml
from viewcalc.grading.submission import SubmissionError, parse_form, read_form, to_form

SQRT34 = math.sqrt(34)


@pytest.mark.parametrize("text, value", [
    ("0,5571", 0.5571), ("0.5571", 0.5571), ("-0,5571", -0.5571), ("\u22120.5", -0.5),
    ("5/34", 5 / 34), ("sqrt(34)", SQRT34), ("√34", SQRT34), ("5√34/34", 5 * SQRT34 / 34),
    ("5*sqrt(34)/34", 5 * SQRT34 / 34), ("-2·√29/29", -2 * math.sqrt(29) / 29),
    ("2 sqrt(29)", 2 * math.sqrt(29)), ("1.2e-3", 0.0012), ("1,2E-3", 0.0012),
    ("3×10^-2", 0.03), ("(1+2)/3", 1.0), (".5", 0.5), ("√(2)·√(2)", 2.0), ("7", 7.0),
    (7, 7.0), (2.5, 2.5), ("  250 ", 250.0), ("200/√21 + 200", 200 / math.sqrt(21) + 200),
])
def test_numbers_as_students_write_them(text, value):
    assert parse_number(text) == pytest.approx(value, rel=1e-12)


@pytest.mark.parametrize("text", [
    "1e999999", "1e31", "9" * 25, "abc", "2**9", "2 3", "", "1/0", "sqrt(-1)", "√", "5√",
    "((((((((((1))))))))))", "__import__('os')", "10^99", "1,2,3", "0x10", "50%", "nan", "inf",
    "x" * 1000, True, None, [1], float("inf"), float("nan"), 10 ** 400,
])
def test_what_is_not_a_number_is_refused(text):
    with pytest.raises(NumberError) as info:
        parse_number(text)
    assert len(str(info.value)) < 200  # a short, clear message, never the whole input


@settings(max_examples=200, deadline=None)
@given(st.floats(min_value=-1e6, max_value=1e6).map(lambda x: round(x, 6)))
def test_decimal_comma_and_fraction_forms_round_trip(x):
    assert parse_number(repr(x).replace(".", ",")) == pytest.approx(x, rel=1e-12, abs=1e-300)
    n = 34
    assert parse_number(f"{x!r}/{n}") == pytest.approx(x / n, rel=1e-12, abs=1e-300)
    assert parse_number(f"-({x!r})") == pytest.approx(-x, rel=1e-12, abs=1e-300)


def test_cells_split_on_semicolons_commas_or_spaces():
    assert split_numbers("0,5571; 0,1364; 1") == ["0,5571", "0,1364", "1"]
    assert split_numbers("(1, 0.5571, -4.0853, 1)") == ["1", "0.5571", "-4.0853", "1"]
    assert split_numbers("1 0 0 -2") == ["1", "0", "0", "-2"]
    assert split_numbers("[5√34/34 ; 1]") == ["5√34/34", "1"]
    assert split_numbers("(1)/(3)") == ["(1)/(3)"]


# ---------------------------------------------------------------- hostile files
BILLION_LAUGHS = """\
a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
student: [*g,*g,*g,*g,*g,*g,*g,*g,*g]
"""


HOSTILE_YAML = [
    (BILLION_LAUGHS, "aliassen"),
    ("student: 12\nmatrices:\n  T: &t [[1,0,0,0]]\n  R: *t\n", "aliassen"),
    ("<<: *base\nstudent: 12\n", "aliassen"),
    ("[" * 100_000 + "]" * 100_000, "genest"),
    ("a:\n" + "".join("  " * i + f"k{i}:\n" for i in range(1, 50)), "genest"),
    ("student: !!python/object/apply:os.system ['echo hacked']\n", "constructor"),
    ("student: 12\nmatrices: [1, 2\n", "ongeldige YAML"),
    ("x: [" + ", ".join(["1"] * 6000) + "]\n", "elementen"),
]
FORM = ("student: 12\nmatrices:\n  T: [[1, 0, 0, -4], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n"
        "points:\n  P1:\n    VC: ['0,4472', 1, -2]\nclosest: P1\n")


@pytest.mark.parametrize("text, words", HOSTILE_YAML)
def test_hostile_yaml_is_refused_with_a_clear_message(text, words):
    with pytest.raises(LoadError) as info:
        load_yaml(text, "inzending.yaml")
    message = str(info.value)
    assert message.startswith("inzending.yaml: ") and words in message
    assert len(message) < 400


def test_huge_numbers_in_yaml_become_field_problems_not_crashes():
    text = "student: 12\npoints:\n  P1:\n    VC: [1e999999, 1, 1, 1]\n    NC: [" + "9" * 5000 + \
           ", 0, 0]\n    PC: [1.0e+999999, 0, 0]\n"
    sub = parse_form(load_yaml(text, "f.yaml"), "f.yaml")
    fields = {p.field: p.message for p in sub.problems}
    assert set(fields) == {"P1.VC", "P1.NC", "P1.PC"}
    assert "exponent" in fields["P1.VC"] and "component 1" in fields["P1.VC"]
    assert sub.values == {}


@pytest.mark.parametrize("text, words", [
    ("[" * 10_000 + "]" * 10_000, "genest"),
    ('{"student": 12, "closest": NaN}', "NaN"),
    ('{"student": 12, "x": Infinity}', "Infinity"),
    ('{"student": 12,', "ongeldige JSON"),
])
def test_hostile_json_is_refused(text, words):
    with pytest.raises(LoadError) as info:
        load_json(text, "f.json")
    assert words in str(info.value)


def test_oversized_file_is_refused_before_parsing(tmp_path):
    path = tmp_path / "groot.yaml"
    path.write_text("student: 12\n# " + "x" * MAX_BYTES + "\n")
    with pytest.raises(SubmissionError, match="groter dan"):
        read_form(path)


def test_json_numbers_stay_exact_text():
    data = load_json('{"a": 123456789012345678901234567890, "b": 1e999999}', "f.json")
    assert data == {"a": "123456789012345678901234567890", "b": "1e999999"}


# ---------------------------------------------------------------- forms
@pytest.mark.parametrize("lang", ["nl", "en"])
def test_blank_form_has_every_item_empty_and_reads_back(lang):
    st = student(12)
    text = form_text(st, lang)
    data = load_yaml(text, "form.yaml")
    sub = parse_form(data, "form.yaml")
    assert sub.student == "12" and sub.values == {} and sub.problems == ()
    assert set(data["matrices"]) | {f"{p}.{s}" for p, d in data["points"].items() for s in d} | \
        {"closest"} == set(ITEMS)
    assert all(v is None for v in data["matrices"].values())
    assert "#" in text and ("Getallen" in text if lang == "nl" else "Numbers" in text)


def test_filled_form_in_every_number_style_reads_the_same_values(tmp_path):
    st = student(1)
    right = right_values(st)
    vc_x = repr(float(right["P1.VC"][0])).replace(".", ",")  # a decimal comma, quoted
    text = f"""\
student: Beuselinck
matrices:
  T: "1 0 0 -5; 0 1 0 -3; 0 0 1 0; 0 0 0 1"
  R: [[0, 0, -1], ["-3/sqrt(34)", "5/√34", 0], ["5√34/34", "3*sqrt(34)/34", 0]]
  NC_DC: [[250, 0, 250], [0, 250, 250], [0, 0, 1]]
points:
  P1:
    VC: ["{vc_x}", {float(right['P1.VC'][1])!r}, {float(right['P1.VC'][2])!r}]
    DC: "{right['P1.DC'][0]:.2f}; {right['P1.DC'][1]:.2f}"
closest: p_1
"""
    path = tmp_path / "form.yaml"
    path.write_text(text)
    sub = read_form(path)
    assert sub.problems == () and sub.student == "Beuselinck"
    assert np.allclose(sub.values["T"], right["T"])
    assert np.allclose(sub.values["R"], right["R"][:3, :3])
    assert np.allclose(sub.values["P1.VC"], right["P1.VC"][:3])
    assert np.allclose(sub.values["P1.DC"], right["P1.DC"][:2], atol=0.01)
    assert sub.values["closest"] == "P1"


@pytest.mark.parametrize("field, raw, words", [
    ("T", [[1, 0, 0], [0, 1, 0]], "vorm 2×3/3"),
    ("WC_VC", [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "verwacht 4×4"),
    ("NC_DC", "1 2 3 4 5", "5 getallen"),
    ("R", {"a": 1}, "verwacht een matrix"),
])
def test_matrix_of_the_wrong_shape_is_named_and_the_rest_graded(field, raw, words):
    sub = parse_form({"student": "1",
                      "matrices": {field: raw, "S_n": "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"}},
                     "f.yaml")
    (problem,) = sub.problems
    assert problem.field == field and words in problem.message
    assert "S_n" in sub.values


def test_unknown_fields_and_non_forms():
    sub = parse_form({"student": "1", "P3.NC": [1, 2, 3], "points": {"P1": {"XY": [1]}}}, "f")
    assert {p.field for p in sub.problems} == {"P3.NC", "P1.XY"}
    with pytest.raises(SubmissionError, match="f.yaml"):
        parse_form(["not", "a", "form"], "f.yaml")


def test_form_mapping_round_trip():
    st = student(22)
    right = right_values(st, "kijkrichting")
    sub = parse_form(to_form(right, "Vastmans"), "f")
    assert sub.problems == () and sub.student == "Vastmans" and set(sub.values) == set(ITEMS)
    assert all(np.array_equal(sub.values[i], right[i]) for i in ITEMS if i != "closest")


def test_every_named_mistake_has_words_in_both_languages():
    from viewcalc.grading.diagnose import ALL
    from viewcalc.grading.texts import MISTAKES

    assert set(MISTAKES) == set(ALL)
    for code in ALL:
        for lang in ("nl", "en"):
            title, text = MISTAKES[code][lang]
            assert title and len(text) > 60


def test_without_libyaml_the_same_refusals_and_the_same_form():
    """A PyYAML built without libyaml (``yaml.cyaml`` missing): PyYAML's own scanner, same bounds."""
    cases = [text for text, _ in HOSTILE_YAML] + [FORM]
    script = (
        "import json, sys\n"
        "sys.modules['yaml.cyaml'] = None\n"   # import yaml.cyaml raises ImportError
        "from viewcalc.grading import safe_load\n"
        "assert safe_load._EventParser.__module__ == 'viewcalc.grading.safe_load'\n"
        "out = []\n"
        "for text in json.load(sys.stdin):\n"
        "    try:\n"
        "        out.append(['ok', safe_load.load_yaml(text, 'inzending.yaml')])\n"
        "    except safe_load.LoadError as e:\n"
        "        out.append(['refused', str(e)])\n"
        "print(json.dumps(out))\n")
    done = subprocess.run([sys.executable, "-c", script], input=json.dumps(cases),
                          capture_output=True, text=True, timeout=120, check=True)
    results = json.loads(done.stdout)
    for (kind, message), (_, words) in zip(results, HOSTILE_YAML):
        assert kind == "refused" and message.startswith("inzending.yaml: ") and words in message
    assert results[-1] == ["ok", load_yaml(FORM, "inzending.yaml")]
