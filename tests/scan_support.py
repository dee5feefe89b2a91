"""Typed test pages and their scans, made by the real tools (pdflatex, pdftoppm, Pillow)."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from PIL import Image, ImageFilter
from reading_support import pdflatex

needs_tesseract = pytest.mark.skipif(shutil.which("tesseract") is None,
                                     reason="tesseract-ocr not installed")
needs_latex = pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex missing")

REPORT_TEX = r"""\documentclass[a4paper,11pt]{article}
\usepackage{amsmath}
\pagestyle{empty}
\begin{document}
\section*{Verslag Deel 1 -- %(naam)s}
Student: %(naam)s, nr %(nr)s.

\[ T = \begin{bmatrix} 1 & 0 & 0 & -4\\ 0 & 1 & 0 & -3 \\ 0 & 0 & 1 & 0\\ 0&0&0&1\end{bmatrix}
\qquad R = \begin{bmatrix} 0.6 & -0.8 & 0 & 0\\ 0 & 0 & 1 & 0 \\ -0.8 & -0.6 & 0 & 0\\
0&0&0&1\end{bmatrix}\]

$P1_{VC} = (-0.2, 1, 3.6, 1)$ en $P2_{VC} = (0.4472, -1.2, 0.8, 1)$

$P1_{NC} = (-0.375, 0.125, 0.9876, 1)$

\vfill\centering %(pagenr)s
\end{document}
"""


def typeset(tmp: Path, name: str, nr: str = "12", naam: str = "Jan Kindt",
            pagenr: str = "1") -> Path:
    """A one-page typed report (pdflatex), ``tmp/name.pdf``."""
    tex = tmp / f"{name}.tex"
    tex.write_text(REPORT_TEX % {"nr": nr, "naam": naam, "pagenr": pagenr})
    return pdflatex(tex)


def scan_image(pdf: Path, dpi: int = 200, angle: float = 0.0, blur: float = 0.6,
               page: int = 1) -> Image.Image:
    """One page of ``pdf`` as a copier scans it: grey, at ``dpi``, turned ``angle``°, blurred."""
    stem = pdf.with_name(f"{pdf.stem}-r{dpi}-{page}")
    subprocess.run(["pdftoppm", "-f", str(page), "-l", str(page), "-r", str(dpi), "-gray",
                    "-png", "-singlefile", str(pdf), str(stem)], check=True, timeout=60)
    img = Image.open(stem.with_suffix(".png")).convert("L")
    if angle:
        img = img.rotate(angle, resample=Image.BICUBIC, fillcolor=255)
    return img.filter(ImageFilter.GaussianBlur(blur)) if blur else img


def scan_pdf(images, target: Path, dpi: int = 200) -> Path:
    """Page images → an image-only PDF (grey JPEG pages, no text layer)."""
    first, *rest = [im.convert("L") for im in images]
    first.save(target, resolution=dpi, save_all=True, append_images=rest, quality=80)
    return target
