"""Hypothesis strategies: random valid students, built through the real table parser."""
from hypothesis import strategies as st

from viewcalc.table import COLUMNS, parse_table

# one decimal, as the course's table writes them
coord = st.integers(min_value=5, max_value=90).map(lambda i: i / 10)
signed = st.integers(min_value=-90, max_value=90).filter(lambda i: i != 0).map(lambda i: i / 10)


@st.composite
def student_rows(draw, positive: bool = True) -> dict:
    plane_zero = draw(st.sampled_from([0, 1, 2]))
    cam = [draw(coord if positive else signed) for _ in range(3)]
    cam[plane_zero] = 0.0
    xwmin = draw(st.integers(-40, 30)) / 10
    ywmin = draw(st.integers(-40, 30)) / 10
    near = draw(st.integers(1, 50)) / 10
    return {
        "nr": "1", "naam": "Test", "b": str(draw(st.integers(1, 1000))),
        "h": str(draw(st.integers(1, 1000))),
        "x": str(cam[0]), "y": str(cam[1]), "z": str(cam[2]),
        "xwmin": str(xwmin), "xwmax": str(xwmin + draw(st.integers(1, 60)) / 10),
        "ywmin": str(ywmin), "ywmax": str(ywmin + draw(st.integers(1, 60)) / 10),
        "near": str(near), "far": str(near + draw(st.integers(1, 200)) / 10),
    }


def to_student(row: dict):
    header = ",".join(COLUMNS)
    line = ",".join(row[c] for c in COLUMNS)
    return parse_table(f"{header}\n{line}\n", "<hypothesis>").students[0]


students = student_rows().map(to_student)
any_sign_students = student_rows(positive=False).map(to_student)
