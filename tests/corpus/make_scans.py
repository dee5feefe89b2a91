"""Make scanned versions of the typed reports: pages rasterised by poppler (``pdftoppm``),
then treated as a copier or a phone treats paper, as grey JPEG pages in a PDF without a text
layer (img2pdf: the JPEGs go in unchanged).

    .venv/bin/python tests/corpus/make_scans.py          # everything (a few minutes)

Writes ``tests/corpus/scans/``:
- ``<id>-200dpi.pdf`` for every typed report; ``<id>-150dpi.pdf``, ``<id>-300dpi.pdf`` for a
  few: each page turned by 0.3–1.5° (either way), blurred a little, speckled, lit a little
  unevenly; in one report one page is upside down (fed the wrong way round);
- ``<id>-foto.jpg``: a phone photo of a one-page report (perspective, uneven light, soft);
- ``stapel.pdf``: a class's pile scanned as one PDF (a cover page no one can be given, then
  six students' reports);
and beside each a ``.truth.json``: ``of`` (the typed report), ``dpi``, what was done, and the
typed report's ``items`` (the same numbers); for the pile ``pages``: page → student nr or null.
Random but seeded: the same files every run.
"""
from __future__ import annotations

import io
import json
import os
import random
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFilter, ImageFont

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_corpus import REPORTS, write_json  # noqa: E402

SCANS = HERE / "scans"
JPEG_QUALITY = 50
EXTRA_DPI = {150: ["02-latex-pmatrix", "06-docx-caption", "18-octave-short"],
             300: ["01-latex-bmatrix", "12-docx-tabs"]}
UPSIDE_DOWN = ("10-latex-chain", 1)  # report, page (from 0) fed the wrong way round
PHOTO = "07-latex-compact"
PILE = ["03-docx-above", "04-latex-array", "08-latex-frac", "13-latex-english",
        "20-octave-long", "23-numpy-repr"]


def rasterise(pdf: Path, dpi: int) -> list[Image.Image]:
    """Every page of ``pdf`` as a grey image at ``dpi`` (pdftoppm)."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(["pdftoppm", "-gray", "-r", str(dpi), str(pdf), f"{tmp}/p"], check=True,
                       timeout=300)
        return [Image.open(p).copy() for p in sorted(Path(tmp).glob("p-*.pgm"))]


def copier(page: Image.Image, rng: random.Random, dpi: int, upside_down: bool = False):
    """A copier's scan: turned slightly, soft, speckled, a little uneven; ``(image, angle)``."""
    angle = rng.choice((-1, 1)) * rng.uniform(0.3, 1.5)
    img = page.rotate(angle, resample=Image.BICUBIC, fillcolor=255)
    img = img.filter(ImageFilter.GaussianBlur(rng.uniform(0.4, 0.8) * dpi / 200))
    a = np.asarray(img, dtype=np.float32)
    h, w = a.shape
    # uneven light: a soft gradient across the page, paper a little grey
    ramp = np.linspace(rng.uniform(-18, 0), rng.uniform(0, 12), w, dtype=np.float32)
    a = a * rng.uniform(0.9, 0.97) + ramp[None, :]
    # speckles: dust and toner dots of 1–3 pixels
    nprng = np.random.default_rng(rng.randrange(1 << 30))
    n = int(w * h * 2e-5)
    ys, xs = nprng.integers(0, h - 3, n), nprng.integers(0, w - 3, n)
    size = nprng.integers(1, 4, n)
    for y, x, s in zip(ys, xs, size):
        a[y:y + s, x:x + s] = nprng.uniform(0, 90)
    a += nprng.normal(0, 2.5, a.shape).astype(np.float32)
    img = Image.fromarray(np.clip(a, 0, 255).astype(np.uint8), "L")
    if upside_down:
        img = img.rotate(180)
    return img, angle


def phone_photo(page: Image.Image, rng: random.Random) -> Image.Image:
    """A phone photo of a page on a desk: perspective, light falling off, warm light, soft."""
    w, h = page.size
    canvas_w, canvas_h = int(w * 1.12), int(h * 1.1)
    desk = Image.new("L", (canvas_w, canvas_h), 95)
    desk.paste(page, ((canvas_w - w) // 2, (canvas_h - h) // 2))
    # the four page corners move: the phone was held a little tilted
    dx, dy = canvas_w * 0.05, canvas_h * 0.04
    src = [(0, 0), (canvas_w, 0), (canvas_w, canvas_h), (0, canvas_h)]
    dst = [(rng.uniform(0, dx), rng.uniform(0, dy)),
           (canvas_w - rng.uniform(0, dx * 0.3), rng.uniform(0, dy * 0.5)),
           (canvas_w - rng.uniform(0, dx * 0.5), canvas_h - rng.uniform(0, dy * 0.3)),
           (rng.uniform(0, dx * 0.8), canvas_h - rng.uniform(0, dy))]
    coeffs = _perspective_coefficients(dst, src)
    img = desk.transform((canvas_w, canvas_h), Image.PERSPECTIVE, coeffs, Image.BICUBIC,
                         fillcolor=70)
    a = np.asarray(img, dtype=np.float32)
    yy, xx = np.mgrid[0:canvas_h, 0:canvas_w].astype(np.float32)
    cx, cy = canvas_w * rng.uniform(0.3, 0.5), canvas_h * rng.uniform(0.2, 0.4)
    falloff = 1 - 0.35 * np.hypot((xx - cx) / canvas_w, (yy - cy) / canvas_h)
    a = a * falloff + np.random.default_rng(7).normal(0, 5, a.shape)
    grey = np.clip(a, 0, 255)
    # a phone sees colour: warm indoor light, blue weakest
    rgb = np.stack([grey, grey * 0.95, grey * 0.82], axis=-1).astype(np.uint8)
    return Image.fromarray(rgb, "RGB").filter(ImageFilter.GaussianBlur(0.9))


def _perspective_coefficients(dst, src):
    """PIL's 8 coefficients mapping output points ``dst`` back to input points ``src``."""
    rows, rhs = [], []
    for (x, y), (u, v) in zip(dst, src):
        rows.append([x, y, 1, 0, 0, 0, -u * x, -u * y])
        rows.append([0, 0, 0, x, y, 1, -v * x, -v * y])
        rhs.extend([u, v])
    return np.linalg.solve(np.array(rows), np.array(rhs)).tolist()


def jpeg(img: Image.Image, dpi: int) -> bytes:
    buf = io.BytesIO()
    img.save(buf, "JPEG", quality=JPEG_QUALITY, dpi=(dpi, dpi), optimize=True)
    return buf.getvalue()


def write_pdf(path: Path, pages: list[bytes]) -> None:
    import img2pdf
    tmp = path.with_suffix(".pdf.tmp")
    # img2pdf's own writer: pikepdf's would give the PDF another /ID every run
    tmp.write_bytes(img2pdf.convert(pages, nodate=True, engine=img2pdf.Engine.internal))
    os.replace(tmp, path)


def typed_truth(rid: str) -> dict:
    return json.loads((REPORTS / f"{rid}.truth.json").read_text(encoding="utf-8"))


def scan(rid: str, dpi: int, rng: random.Random) -> None:
    truth = typed_truth(rid)
    pages, angles, flipped = [], [], None
    for k, page in enumerate(rasterise(REPORTS / f"{rid}.pdf", dpi)):
        upside = (rid, k) == UPSIDE_DOWN
        img, angle = copier(page, rng, dpi, upside)
        pages.append(jpeg(img, dpi))
        angles.append(round(angle, 2))
        flipped = k if upside else flipped
    sid = f"{rid}-{dpi}dpi"
    write_pdf(SCANS / f"{sid}.pdf", pages)
    write_json(SCANS / f"{sid}.truth.json",
               {"id": sid, "of": rid, "style": truth["style"], "dpi": dpi,
                "rotation_degrees": angles, "upside_down_page": flipped,
                "student": truth["student"], "naam": truth["naam"],
                "convention": truth["convention"], "mistakes": truth["mistakes"],
                "items": truth["items"]})


def photo(rid: str, rng: random.Random) -> None:
    truth = typed_truth(rid)
    (page,) = rasterise(REPORTS / f"{rid}.pdf", 160)
    sid = f"{rid}-foto"
    tmp = SCANS / f"{sid}.jpg.tmp"
    tmp.write_bytes(jpeg(phone_photo(page, rng), 160))
    os.replace(tmp, SCANS / f"{sid}.jpg")
    write_json(SCANS / f"{sid}.truth.json",
               {"id": sid, "of": rid, "style": truth["style"], "dpi": None,
                "photo": "perspective, uneven light, soft", "student": truth["student"],
                "naam": truth["naam"], "convention": truth["convention"],
                "mistakes": truth["mistakes"], "items": truth["items"]})


def cover_page(dpi: int) -> Image.Image:
    """The pile's first page: the teacher's cover sheet, no student on it."""
    w, h = int(8.27 * dpi), int(11.69 * dpi)
    img = Image.new("L", (w, h), 255)
    draw = ImageDraw.Draw(img)
    font = ImageFont.load_default(size=int(dpi * 0.3))
    small = ImageFont.load_default(size=int(dpi * 0.18))
    draw.text((w * 0.15, h * 0.3), "Computergrafieken - verslagen Deel 1", fill=0, font=font)
    draw.text((w * 0.15, h * 0.36), "Groep B, ingediend op papier (6 verslagen)", fill=0,
              font=small)
    draw.text((w * 0.15, h * 0.40), "Scan: kopieerlokaal C2", fill=0, font=small)
    return img


def pile(rng: random.Random, dpi: int = 200) -> None:
    pages, owners = [], []
    img, _ = copier(cover_page(dpi), rng, dpi)
    pages.append(jpeg(img, dpi))
    owners.append(None)
    for rid in PILE:
        nr = typed_truth(rid)["student"]
        for page in rasterise(REPORTS / f"{rid}.pdf", dpi):
            img, _ = copier(page, rng, dpi)
            pages.append(jpeg(img, dpi))
            owners.append(nr)
    write_pdf(SCANS / "stapel.pdf", pages)
    write_json(SCANS / "stapel.truth.json",
               {"id": "stapel", "dpi": dpi, "reports": PILE, "pages": owners,
                "note": "pages numbered from 0; null: a page that belongs to no student"})


def main(argv=None) -> int:
    SCANS.mkdir(exist_ok=True)
    rng = random.Random(2026)
    typed = sorted(p.name[:-len(".truth.json")] for p in REPORTS.glob("*.truth.json"))
    for rid in typed:
        scan(rid, 200, rng)
        print(f"{rid} 200 dpi", flush=True)
    for dpi, rids in EXTRA_DPI.items():
        for rid in rids:
            scan(rid, dpi, rng)
            print(f"{rid} {dpi} dpi", flush=True)
    photo(PHOTO, rng)
    pile(rng)
    return 0


if __name__ == "__main__":
    sys.exit(main())
