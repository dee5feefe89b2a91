#!/usr/bin/env bash
# Sets viewcalc up on a fresh Debian 12 machine: the Debian packages (TeX Live, OSMesa, GLU,
# freeglut, Xvfb, poppler), a virtual environment in .venv/ and viewcalc in it, with its test
# dependencies. The README's two commands run a job after it.
# Safe to run twice: apt and pip skip what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(
  python3 python3-venv python3-pip
  libosmesa6 libglu1-mesa freeglut3-dev      # OpenGL: the referee, the wheel, the pictures
  xvfb xauth xdotool                         # a real GLUT window on a virtual screen (tests)
  texlive-latex-recommended texlive-lang-european
  texlive-fonts-recommended lmodern latexmk  # the answer sheets
  texlive-lang-cyrillic texlive-lang-greek cm-super  # names in Cyrillic (T2A) and Greek (LGR), Type 1 at every size
  poppler-utils imagemagick                  # pdftotext, pdftoppm; import (window screenshots in tests)
  tesseract-ocr tesseract-ocr-nld tesseract-ocr-eng  # scanned reports (OCR)
  libreoffice-writer-nogui                   # tests: a Writer report typeset by soffice, as students do
  libreoffice-math-nogui                     # tests: Word equations (OMML) in a .docx; without it blank
  util-linux mount                           # unshare, mount: broken-library and full-disk tests
)

source scripts/apt.sh
apt_install "${APT_PACKAGES[@]}"

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
.venv/bin/python -m pip install -q -e '.[test]'
