"""Output paths a careless teacher gives: a file for a directory, a directory for a file, a
device, a link, a read-only or a full file system, missing parents.  Each: a message naming
the path, exit 2, nothing half-written, nothing replaced.  The read-only and full file
systems are real (tmpfs mounts: the tests run as root, as CI does)."""
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from grading_support import right_values, student
from viewcalc.cli import main
from viewcalc.grading.submission import to_form

TABLE = "nr,naam,b,h,x,y,z,xwmin,xwmax,ywmin,ywmax,near,far\n" \
        "1,Beuselinck,500,500,5.0,3.0,0.0,-2.0,3.0,-1.5,2.5,2.0,15.0\n"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return code, captured.err


def submission(tmp_path) -> str:
    path = tmp_path / "01.yaml"
    path.write_text(yaml.safe_dump(to_form(right_values(student(1)), 1)))
    return str(path)


def no_leftovers(directory: Path) -> None:
    assert not [p for p in directory.rglob("*") if p.name.endswith(".part")]


@pytest.fixture
def mount(tmp_path):
    """``mount(options)``: a fresh tmpfs at a new directory, unmounted after the test."""
    made = []

    def make(options: str) -> Path:
        where = tmp_path / f"mnt{len(made)}"
        where.mkdir()
        done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(where)],
                              capture_output=True, text=True)
        if done.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs (needs root): {done.stderr.strip()}")
        made.append(where)
        return where

    yield make
    for where in made:
        subprocess.run(["umount", "-l", str(where)], check=False)


def fill(disk: Path) -> None:
    """Leaves the tmpfs with no free block."""
    fd = os.open(disk / "ballast", os.O_WRONLY | os.O_CREAT)
    try:
        while os.write(fd, b"\0" * 4096):
            pass
    except OSError:
        pass
    finally:
        os.close(fd)


# ---------------------------------------------------------------- a file where a dir is meant
def test_out_that_is_a_file(tmp_path, capsys):
    file = tmp_path / "bestaat.txt"
    file.write_text("blijft")
    table = tmp_path / "t.csv"
    table.write_text(TABLE)
    for argv in (["sheets", "--table", table, "--out", file],
                 ["sheets", "--table", table, "--out", file / "sub"],
                 ["grade", submission(tmp_path), "--out", file, "--no-pdf"],
                 ["form", "--all", "--table", table, "--out", file / "x"]):
        code, err = run(capsys, *argv)
        assert code == 2 and str(file) in err, (argv, err)
        assert file.read_text() == "blijft"


def test_a_directory_where_a_file_is_meant(tmp_path, capsys):
    folder = tmp_path / "map"
    folder.mkdir()
    code, err = run(capsys, "form", "--format", "csv", "--out", folder)
    assert code == 2 and "een map" in err
    done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel", "--offscreen", str(folder),
                           "--size", "8x8"], capture_output=True, text=True)
    assert done.returncode == 2 and "een map" in done.stderr and "Traceback" not in done.stderr
    assert list(folder.iterdir()) == []


def test_form_all_into_a_directory_with_one_student(tmp_path, capsys):
    table = tmp_path / "t.csv"
    table.write_text(TABLE)
    for out in (tmp_path / "forms", str(tmp_path / "nieuw") + os.sep):
        code, _ = run(capsys, "form", "--all", "--table", table, "--out", out)
        assert code == 0
        assert [p.name for p in Path(out).iterdir()] == ["01-Beuselinck.yaml"]
    code, _ = run(capsys, "form", "--student", "1", "--out", tmp_path / "forms")  # existing dir
    assert code == 0 and [p.name for p in (tmp_path / "forms").iterdir()] == ["01-Beuselinck.yaml"]


def test_missing_parents_are_made(tmp_path, capsys):
    deep = tmp_path / "a" / "b" / "c"
    assert run(capsys, "form", "--student", "1", "--out", deep / "1.yaml")[0] == 0
    assert run(capsys, "grade", submission(tmp_path), "--out", deep / "fb", "--no-pdf")[0] == 0
    assert (deep / "1.yaml").is_file() and (deep / "fb" / "klas.csv").is_file()


# ---------------------------------------------------------------- devices and links
def test_devices_and_links_to_them_are_refused_not_replaced(tmp_path, capsys):
    link = tmp_path / "stdout"
    link.symlink_to("/dev/null")
    fifo = tmp_path / "pijp"
    os.mkfifo(fifo)
    for target in ("/dev/null", link, fifo):
        code, err = run(capsys, "form", "--student", "1", "--out", target)
        assert code == 2 and "niet vervangen" in err, (target, err)
        done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel", "--offscreen",
                               str(target), "--size", "8x8"], capture_output=True, text=True)
        assert done.returncode == 2 and "niet vervangen" in done.stderr, done.stderr
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert link.is_symlink() and os.readlink(link) == "/dev/null"
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    code, err = run(capsys, "sheets", "--student", "1", "--out", "/dev/null")
    assert code == 2 and "/dev/null" in err
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


# ---------------------------------------------------------------- read-only and full disks
def test_read_only_file_system(mount, tmp_path, capsys):
    ro = mount("ro,size=1m")
    for argv in (["form", "--student", "1", "--out", ro / "1.yaml"],
                 ["form", "--all", "--out", ro / "forms"],
                 ["grade", submission(tmp_path), "--out", ro / "fb", "--no-pdf"],
                 ["sheets", "--student", "1", "--out", ro / "sheets"]):
        code, err = run(capsys, *argv)
        assert code == 2 and str(ro) in err, (argv, err)
    done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel", "--offscreen",
                           str(ro / "w.png"), "--size", "8x8"], capture_output=True, text=True)
    assert done.returncode == 2 and str(ro) in done.stderr, done.stderr
    assert list(ro.iterdir()) == []


def test_full_disk(mount, tmp_path, capsys):
    disk = mount("size=256k")
    fill(disk)
    code, err = run(capsys, "form", "--all", "--out", disk / "forms")
    assert code == 2 and "No space left on device" in err, err
    code, err = run(capsys, "grade", submission(tmp_path), "--out", disk / "fb", "--no-pdf")
    assert code == 2 and "No space left on device" in err, err
    done = subprocess.run([sys.executable, "-m", "viewcalc", "wheel", "--offscreen",
                           str(disk / "w.png"), "--size", "64x64"], capture_output=True,
                          text=True)
    assert done.returncode == 2 and "No space left on device" in done.stderr, done.stderr
    code, err = run(capsys, "sheets", "--student", "1", "--out", disk / "sheets")
    assert code == 2 and "No space left on device" in err and ".pdf" in err, err
    no_leftovers(disk)
    for path in disk.rglob("*"):  # only whole files: no empty or cut-off output
        if path.is_file() and path.name != "ballast":
            assert path.stat().st_size > 0, path
