"""Phone photos and image files through the real CLI (pdflatex, pdftoppm, tesseract):
``viewcalc grade verslagen/*.jpg`` and ``viewcalc form --from foto.jpg`` with a clear outcome
for each file — graded, or not graded and why."""
from __future__ import annotations

import csv

import pytest
from PIL import Image

from scan_support import needs_latex, needs_tesseract, scan_image, typeset
from viewcalc.cli import main
from viewcalc.grading.items import ITEMS
from viewcalc.reading import read_report


@pytest.fixture(scope="module")
def photos(tmp_path_factory):
    """Kindt's report as a JPEG (turned, soft, at a phone's 150 dpi), DeWit's as a PNG, and a
    page of prose that names Lerner (nr 13) but shows no number."""
    tmp = tmp_path_factory.mktemp("photos")
    folder = tmp / "verslagen"
    folder.mkdir()
    scan_image(typeset(tmp, "kindt", nr="12", naam="Jan Kindt"), dpi=150, angle=1.2,
               blur=0.8).save(folder / "kindt.jpg", quality=70, dpi=(150, 150))
    scan_image(typeset(tmp, "dewit", nr="9", naam="Eva DeWit"), angle=-0.6).save(
        folder / "dewit.png", dpi=(200, 200))
    Image.new("L", (1240, 1754), 255).save(folder / "leeg.jpg", dpi=(150, 150))
    return folder


@needs_tesseract
@needs_latex
def test_grade_a_folder_of_photos(photos, tmp_path, capsys):
    out = tmp_path / "uit"
    code = main(["grade", *sorted(str(p) for p in photos.iterdir()), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2, err  # the empty photo is not graded, the others are
    assert "leeg.jpg" in err and "geen naam of nr" in err
    rows = {r["nr"]: r for r in csv.DictReader((out / "klas.csv").open())}
    assert len(rows) == 3 and "leeg.jpg" in rows[""]["opmerking"]
    for nr, stem, name in (("12", "12-Kindt", "kindt.jpg"), ("09", "09-DeWit", "dewit.png")):
        row = rows[nr.lstrip("0")]
        assert row["score"] != ""  # graded: what OCR read, or nothing and a note saying so
        assert all(row[i] != "" for i in ITEMS)
        # the note (first in the remark, and on stderr) exactly when OCR read no item
        nothing = not read_report(photos / name).readings
        assert (f"{name}: OCR las geen enkel item" in err) == nothing
        assert row["opmerking"].startswith("items: OCR las geen enkel item") == nothing
        # feedback, and the photo marked up
        assert (out / f"{stem}.md").exists() and (out / f"{stem}.nagekeken.pdf").exists()


@needs_tesseract
def test_form_from_a_photo_accounts_for_every_item_and_what_was_seen(photos, capsys):
    assert main(["form", "--from", str(photos / "kindt.jpg")]) == 0
    captured = capsys.readouterr()
    assert "\nstudent: 12" in captured.out, captured.out[:400]
    lines = captured.out.splitlines()
    placed = [line for line in lines if " pt, " in line]  # an item read: its page and box
    assert all("p. 1, (" in line for line in placed)
    missing = next((line.split(": ")[1].split(", ") for line in lines
                    if line.startswith("# Niet gevonden")), [])
    assert len(placed) + len(missing) == 20  # every item accounted for
    seen = lines[lines.index("# Gezien maar niet geplaatst (niets geraden; vul zelf in wat "
                             "klopt):") + 1:]
    assert seen and all(line.startswith("#   p. 1: ") for line in seen)  # the rest, with its page


@needs_tesseract
def test_a_photo_of_which_nothing_is_read_says_so(tmp_path, capsys):
    """A photo that names its student but shows no number: graded as empty, and the run says
    so on stderr and in ``klas.csv`` (a 0 that is not the student's)."""
    from PIL import ImageDraw, ImageFont

    img = Image.new("L", (1240, 1754), 255)
    draw = ImageDraw.Draw(img)
    font = ImageFont.load_default(size=40)
    draw.text((150, 200), "Verslag Deel 1 - Lerner, nr 13", fill=0, font=font)
    draw.text((150, 300), "De berekeningen staan op het volgende blad.", fill=0, font=font)
    photo = tmp_path / "lerner.jpg"
    img.save(photo, dpi=(150, 150))
    assert main(["grade", str(photo), "--no-pdf", "--out", str(tmp_path / "uit")]) == 0
    assert "lerner.jpg: OCR las geen enkel item" in capsys.readouterr().err
    rows = list(csv.DictReader((tmp_path / "uit" / "klas.csv").open()))
    assert rows[0]["nr"] == "13" and "geen enkel item" in rows[0]["opmerking"]
