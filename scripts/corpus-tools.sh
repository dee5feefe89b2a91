#!/usr/bin/env bash
# Installs what regenerating the report corpus needs beyond scripts/bootstrap.sh: LibreOffice
# (Writer and Math, for the .docx/.odt reports and their Word equations), Octave, and the pip
# packages that write .docx/.odt, run IPython cells and put scans into PDFs. Only needed to
# change the corpus (tests/corpus/make_corpus.py, make_scans.py); the committed PDFs are enough
# to run the tests and the benchmark. Safe to run twice.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(
  libreoffice-writer-nogui   # soffice --headless --convert-to pdf
  libreoffice-math-nogui     # Word equations (OMML) in a .docx; without it they come out blank
  octave                     # real octave-cli output in the Octave reports
)
PIP_PACKAGES=(python-docx odfpy img2pdf ipython)

source scripts/apt.sh
apt_install "${APT_PACKAGES[@]}"
[ -x .venv/bin/python ] || bash scripts/bootstrap.sh
.venv/bin/python -m pip install -q "${PIP_PACKAGES[@]}"
