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

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
[ -x .venv/bin/python ] || bash scripts/bootstrap.sh
.venv/bin/python -m pip install -q "${PIP_PACKAGES[@]}"
