"""``viewcalc grade --scan stapel.pdf``: a scanned pile through the real CLI (pdflatex,
pdftoppm, tesseract), split per student, graded, marked copies written, leftovers listed."""
from __future__ import annotations

import csv
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import pytest

from process_support import alive, children, descendants
from scan_support import needs_latex, needs_tesseract, scan_image, scan_pdf, typeset
from viewcalc.cli import main
from viewcalc.neutralise import markdown


@pytest.fixture(scope="module")
def pile(tmp_path_factory):
    """Kindt's two numbered pages, a loose unnamed page, DeWit's page — scanned at 200 dpi."""
    tmp = tmp_path_factory.mktemp("pile")
    kindt = typeset(tmp, "kindt", nr="12", naam="Jan Kindt", pagenr="1")
    # the second page: no name, numbered 2 (the template's heading names the student,
    # so a page of plain numbers is typeset on its own)
    tex = tmp / "vervolg.tex"
    tex.write_text(r"\documentclass[a4paper,11pt]{article}\pagestyle{empty}\begin{document}"
                   r"Vervolg van de berekening: $P2_{VC} = (0.4472, -1.2, 0.8, 1)$"
                   r"\vfill\centering 2\end{document}")
    subprocess.run(["pdflatex", "-interaction=nonstopmode", tex.name], cwd=tmp, check=True,
                   capture_output=True, timeout=60)
    loose = tmp / "los.tex"
    loose.write_text(r"\documentclass[a4paper,11pt]{article}\pagestyle{empty}\begin{document}"
                     r"Kladblad zonder naam.\end{document}")
    subprocess.run(["pdflatex", "-interaction=nonstopmode", loose.name], cwd=tmp, check=True,
                   capture_output=True, timeout=60)
    dewit = typeset(tmp, "dewit", nr="9", naam="Eva DeWit", pagenr="1")
    images = [scan_image(kindt, angle=0.7), scan_image(tmp / "vervolg.pdf", angle=-0.5),
              scan_image(tmp / "los.pdf"), scan_image(dewit, angle=0.4)]
    return scan_pdf(images, tmp / "stapel.pdf")


@needs_tesseract
@needs_latex
def test_pile_split_graded_and_marked(pile, tmp_path, capsys):
    out = tmp_path / "uit"
    code = main(["grade", "--scan", str(pile), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2, err  # the loose page is listed, the others graded
    assert "pagina (page) 3" in err and "aan geen student" in err
    rows = list(csv.DictReader((out / "klas.csv").open()))
    assert {r["nr"] for r in rows if r["score"]} == {"12", "9"}
    assert any("pagina (page) 3" in r["opmerking"] for r in rows if not r["score"])
    for stem, pages in (("12-Kindt", 2), ("09-DeWit", 1)):
        marked = out / f"{stem}.nagekeken.pdf"
        assert marked.exists() and (out / f"{stem}.md").exists()
        feedback = _pages(out / f"{stem}.pdf")
        assert _pages(marked) == feedback + pages  # the feedback, then the student's pages
    md = (out / "12-Kindt.md").read_text()
    assert markdown("pagina's (pages) 1, 2") in md
    assert not list(out.glob(".*part"))


def _pages(pdf) -> int:
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True).stdout
    return int(next(line.split()[-1] for line in info.splitlines() if line.startswith("Pages")))


@needs_latex
def test_no_tesseract_is_exit_3_with_the_apt_line(pile, tmp_path, capsys):
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("pdftoppm",):
        os.symlink(shutil.which(tool), bin_dir / tool)
    old = os.environ["PATH"]
    os.environ["PATH"] = str(bin_dir)
    try:
        code = main(["grade", "--scan", str(pile), "--out", str(tmp_path / "uit")])
    finally:
        os.environ["PATH"] = old
    assert code == 3
    assert "apt-get install tesseract-ocr tesseract-ocr-nld" in capsys.readouterr().err
    assert not (tmp_path / "uit").exists()  # nothing written


def test_grade_without_anything_is_bad_input(capsys):
    assert main(["grade"]) == 2
    assert "--scan" in capsys.readouterr().err


@needs_tesseract
@pytest.mark.parametrize("sig,group", [(signal.SIGINT, True), (signal.SIGTERM, False)])
def test_a_stop_signal_ends_the_pages_ocr_workers_and_their_tesseracts(pile, tmp_path, sig,
                                                                      group):
    """Ctrl-C (SIGINT to the terminal's process group) or a SIGTERM to viewcalc alone, while
    two pages are OCR'd side by side: exit 128 + signal, no worker or tesseract left, no
    temporary directory, nothing written."""
    temp, out = tmp_path / "tmp", tmp_path / "uit"
    temp.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "viewcalc", "grade", "--scan", str(pile),
                             "--out", str(out)], env=dict(os.environ, TMPDIR=str(temp)),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    while list(descendants(proc.pid).values()).count("tesseract") < 2:
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.02)
    below = descendants(proc.pid)
    os.killpg(proc.pid, sig) if group else proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + sig, err
    assert signal.Signals(sig).name in err and "Traceback" not in err
    deadline = time.monotonic() + 15
    while any(alive(p) for p in below) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not [p for p in below if alive(p)]
    assert list(temp.iterdir()) == []
    assert not out.exists() or not list(out.iterdir())



@needs_tesseract
def test_a_worker_killed_with_its_page_is_an_error_not_a_hang(pile):
    """A page's worker killed outright (SIGKILL, the OOM killer): its page is an OcrError
    naming the file and page, the other workers are ended, nothing waits for ever."""
    from viewcalc.reading.document import ocr_pages
    from viewcalc.reading.ocr import OcrError

    killed = []

    def kill_a_worker():
        deadline = time.monotonic() + 120
        while not killed and time.monotonic() < deadline:
            for worker in children(os.getpid()):
                if "tesseract" in descendants(worker).values():
                    os.kill(worker, signal.SIGKILL)
                    killed.append(worker)
                    return
            time.sleep(0.02)

    killer = threading.Thread(target=kill_a_worker)
    killer.start()
    try:
        with pytest.raises(OcrError, match=r"stapel\.pdf, pagina \(page\) \d: de OCR stopte"):
            ocr_pages(pile, [0, 1, 2, 3], workers=2)
    finally:
        killer.join()
    assert killed and not [w for w in children(os.getpid()) if alive(w)]


@pytest.mark.parametrize("pages, workers, most_at_once", [
    (1, 2, 1), (2, 2, 2), (3, 2, 3), (4, 2, 3), (5, 2, 3), (16, 2, 3), (4, 4, 4), (5, 4, 5), (3, 1, 1)])
def test_the_last_pages_share_the_cores_rather_than_one_running_alone(pages, workers,
                                                                      most_at_once):
    """``ocr_pages``' schedule, the pages taking equal time: at most ``workers`` at a time,
    and the last ones all at once when they are one more than the cores; every page runs,
    and never more than ``workers`` + 1 at a time (a 200-page PDF: not 200 processes)."""
    from viewcalc.reading.document import may_start

    waiting, running, peak, started = pages, [], 0, 0
    while waiting or running:
        while waiting and may_start(len(running), waiting, workers):
            waiting -= 1
            started += 1
            running.append(started)
        peak = max(peak, len(running))
        running.pop(0)  # the oldest page ends first
    assert started == pages and peak == most_at_once
