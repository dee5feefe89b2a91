"""Hostile submissions: links, pipes, devices, odd characters, duplicate keys, one student twice.

Each bad file gets its own row in ``klas.csv`` saying why; the good ones beside it are
graded; the exit status is 2; a bad file's content is never echoed.  Real CLI, real files.
"""
import csv
import io
import json
import os
import subprocess
import sys
import time

import pytest
import yaml

from grading_support import right_values, student
from viewcalc.cli import main
from viewcalc.grading.submission import to_form

SECRET = "geheim-sleutel-0123456789"


def good_form(path, nr=1):
    path.write_text(yaml.safe_dump(to_form(right_values(student(nr)), nr)), encoding="utf-8")
    return str(path)


def gradebook(outdir) -> list[dict]:
    text = (outdir / "klas.csv").read_text(encoding="utf-8")
    return list(csv.DictReader(io.StringIO(text, newline="")))


def grade(capsys, *argv):
    code = main(["grade", *map(str, argv), "--no-pdf"])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_symlinked_submission_is_refused_and_never_read(tmp_path, capsys):
    secret = tmp_path / "id_rsa"
    secret.write_text(f"student: 2\nclosest: {SECRET}\n")
    link = tmp_path / "02.yaml"
    link.symlink_to(secret)
    dangling = tmp_path / "03.yaml"
    dangling.symlink_to(tmp_path / "nowhere")
    outdir = tmp_path / "out"
    code, out, err = grade(capsys, good_form(tmp_path / "01.yaml"), link, dangling,
                           "--out", outdir)
    assert code == 2
    assert "symbolische koppeling" in err and "02.yaml" in err and "03.yaml" in err
    everything = out + err + "".join(p.read_text() for p in outdir.iterdir())
    assert SECRET not in everything
    rows = gradebook(outdir)
    assert rows[0]["score"] == "25" and rows[1]["score"] == "" and rows[2]["score"] == ""
    assert "symbolische koppeling" in rows[1]["opmerking"]


def test_fifo_and_devices_are_refused_at_once(tmp_path, capsys):
    fifo = tmp_path / "pijp.yaml"
    os.mkfifo(fifo)
    start = time.monotonic()
    code, out, err = grade(capsys, fifo, "/dev/zero", "/dev/null",
                           good_form(tmp_path / "01.yaml"), "--out", tmp_path / "out")
    assert time.monotonic() - start < 5
    assert code == 2
    assert err.count("geen gewoon bestand") == 3, err
    rows = gradebook(tmp_path / "out")
    assert [r["score"] for r in rows] == ["", "", "", "25"]


ODD = {
    "nul": "student: 2\nclosest: \"P1\x00\"\n",
    "esc": "student: 2\nclosest: \"P1\x1b[2J\"\n",
    "del": "student: 2\nclosest: P1\x7f\n",
    "form-feed": "student: 2\n\x0cclosest: P1\n",
    "surrogate": "student: \"\\ud800\"\nclosest: P1\n",
    "surrogate-json": "{\"student\": \"\\ud800\", \"closest\": \"P1\"}",
    "fffe": "student: 2\nclosest: \"P1\ufffe\"\n",
    "fffe-escaped": "student: 2\nclosest: \"\\uFFFE\"\n",
    "nul-escaped": "student: 2\nclosest: \"\\0\"\n",
    "esc-csv": "nr,closest\n2,P1\x1b[2J\n",
}


@pytest.mark.parametrize("fmt", ["text", "json"])
def test_odd_characters_cost_that_submission_only(tmp_path, capsys, fmt):
    paths = []
    for name, text in ODD.items():
        suffix = name.rpartition("-")[2] if name.endswith(("json", "csv")) else "yaml"
        path = tmp_path / f"{name}.{suffix}"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        paths.append(path)
    outdir = tmp_path / "out"
    code, out, err = grade(capsys, *paths, good_form(tmp_path / "01.yaml"), "--out", outdir,
                           "--format", fmt)
    assert code == 2, err
    assert "Traceback" not in err
    for stream in (out, err):
        stream.encode("utf-8")  # no lone surrogate reaches a stream
        assert "\x1b" not in stream and "\x00" not in stream
    rows = gradebook(outdir)
    assert len(rows) == len(ODD) + 1 and rows[-1]["score"] == "25"
    for row in rows[:-1]:
        assert row["score"] == "" and row["opmerking"].startswith("niet verbeterd"), row
    if fmt == "json":
        data = json.loads(out)
        assert [d.get("error") is not None for d in data] == [True] * len(ODD) + [False]


def test_duplicate_keys_are_refused_naming_the_field(tmp_path, capsys):
    yml = tmp_path / "dup.yaml"
    yml.write_text("student: 1\nmatrices:\n  T: [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n"
                   "  T: [[1,0,0,-5],[0,1,0,-3],[0,0,1,0],[0,0,0,1]]\n")
    js = tmp_path / "dup.json"
    js.write_text('{"student": 1, "closest": "P1", "closest": "P2"}')
    top = tmp_path / "dup2.yaml"
    top.write_text("student: 1\nstudent: 2\n")
    sheet = tmp_path / "dup.csv"
    sheet.write_text("nr,closest,P1.NC,Closest\n1,P1,,P2\n")
    code, out, err = grade(capsys, yml, js, top, sheet, good_form(tmp_path / "01.yaml"),
                           "--out", tmp_path / "out")
    assert code == 2
    assert "kolom 'Closest' komt twee keer voor" in err
    assert "dubbele sleutel 'T'" in err and "regel 4" in err
    assert "dubbele sleutel 'closest'" in err
    assert "dubbele sleutel 'student'" in err
    rows = gradebook(tmp_path / "out")
    assert [r["score"] for r in rows] == ["", "", "", "", "25"]


def test_two_submissions_for_one_student_are_flagged(tmp_path, capsys):
    first = good_form(tmp_path / "a.yaml", 1)
    second = good_form(tmp_path / "b.yaml", 1)
    sheet = tmp_path / "blad.csv"
    sheet.write_text("nr,closest\n1,P2\n2,P2\n")
    outdir = tmp_path / "out"
    code, out, err = grade(capsys, first, second, sheet, "--out", outdir)
    assert code == 0  # all graded; the teacher decides which counts
    assert err.count("meer dan één inzending") == 3, err
    rows = gradebook(outdir)
    assert [r["nr"] for r in rows] == ["1", "1", "1", "2"]
    for row in rows[:3]:
        assert "meer dan één inzending" in row["opmerking"], row
    assert "meer dan één" not in rows[3]["opmerking"]
    data = json.loads((outdir / "01-Beuselinck.json").read_text())
    assert data["duplicates"] == [first, second, f"{sheet}, rij 2"]
    code, out, err = grade(capsys, first, second, "--format", "json")
    data = json.loads(out)
    assert all(d["duplicates"] == [first, second] for d in data)


def test_report_that_is_a_link_or_a_fifo_is_refused_at_once(tmp_path):
    """A report (.pdf) that is a symbolic link is not followed, and a FIFO named .pdf is
    refused without waiting on it; the other reports are still graded."""
    target = tmp_path / "secret.pdf"
    target.write_bytes(b"%PDF-1.4 secret")
    (tmp_path / "link.pdf").symlink_to(target)
    os.mkfifo(tmp_path / "fifo.pdf")
    form = tmp_path / "ok.yaml"
    form.write_text("student: 1\nclosest: P1\n", encoding="utf-8")
    start = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "viewcalc.cli", "grade",
                           str(tmp_path / "link.pdf"), str(tmp_path / "fifo.pdf"), str(form),
                           "--format", "json"],
                          capture_output=True, text=True, timeout=60)
    assert time.monotonic() - start < 30
    assert done.returncode == 2
    assert "symbolische koppeling" in done.stderr and "FIFO" in done.stderr
    assert "secret" not in done.stdout
    graded = [r for r in json.loads(done.stdout) if "error" not in r]
    assert len(graded) == 1
