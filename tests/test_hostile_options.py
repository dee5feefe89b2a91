"""Absurd options are refused by the parser, naming the option and the allowed range; exit 2,
nothing run, nothing written."""
import pytest

from viewcalc.cli import main

ABSURD = [
    ("grade", "--rel-tol", "nan"), ("grade", "--rel-tol", "inf"), ("grade", "--rel-tol", "-1"),
    ("grade", "--rel-tol", "1"), ("grade", "--rel-tol", "1e999"), ("grade", "--abs-tol", "-0.1"),
    ("grade", "--abs-tol", "nan"), ("grade", "--abs-tol", "-inf"), ("grade", "--pixel-tol", "-1"),
    ("grade", "--pixel-tol", "inf"), ("grade", "--pixel-tol", "x"),
    ("sheets", "--jobs", "-1"), ("sheets", "--jobs", "0"), ("sheets", "--jobs", "100000"),
    ("sheets", "--jobs", "1.5"), ("sheet", "--jobs", "0"),
]


def test_option_values_are_shown_escaped(capsys):
    for argv in (["sheets", "--jobs=\x1b[2J"], ["grade", "x.yaml", "--rel-tol=\x1b[2J"]):
        with pytest.raises(SystemExit):
            main(argv)
        err = capsys.readouterr().err
        assert "\x1b" not in err and "\\x1b[2J" in err


@pytest.mark.parametrize("command,option,value", ABSURD)
def test_absurd_option_is_refused(tmp_path, capsys, command, option, value):
    out = tmp_path / "out"
    argv = [command, f"{option}={value}", "--out", str(out)]  # = : argparse reads -1 as a value
    if command == "grade":
        sub = tmp_path / "s.yaml"
        sub.write_text("student: 1\n")
        argv.insert(1, str(sub))
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert option in err and value in err and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("option,value", [("--rel-tol", "0"), ("--abs-tol", "0"),
                                          ("--pixel-tol", "2"), ("--rel-tol", "0.01")])
def test_sane_tolerances_still_grade(tmp_path, capsys, option, value):
    sub = tmp_path / "s.yaml"
    sub.write_text("student: 1\nclosest: P2\n")
    assert main(["grade", str(sub), option, value, "--format", "json"]) == 0
