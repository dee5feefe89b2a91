#!/usr/bin/env bash
# Sets viewcalc up on a fresh Debian 12 machine and runs one job:
#   scripts/bootstrap.sh sheets   the whole class's answer sheets from students.csv (into out/)
#   scripts/bootstrap.sh test     the test suite, real OSMesa, TeX Live and Xvfb included
# Safe to run twice: apt and pip skip what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

job=${1:-sheets}
shift || true

APT_PACKAGES=(
  python3 python3-venv python3-pip
  libosmesa6 libglu1-mesa freeglut3-dev      # OpenGL: the referee, the wheel, the pictures
  xvfb xauth xdotool                         # a real GLUT window on a virtual screen (tests)
  texlive-latex-recommended texlive-lang-european
  texlive-fonts-recommended lmodern latexmk  # the answer sheets
  poppler-utils imagemagick                  # pdftotext, pdftoppm; import (window screenshots in tests)
)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
.venv/bin/python -m pip install -q -e '.[test]'

case "$job" in
  sheets) exec .venv/bin/viewcalc sheets --all --out out "$@" ;;
  test)   exec .venv/bin/python -m pytest "$@" ;;
  *)      echo "usage: scripts/bootstrap.sh sheets|test [args...]" >&2; exit 2 ;;
esac
