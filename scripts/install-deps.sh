#!/usr/bin/env bash
# Installs the Debian 12 packages tptdg builds, tests and renders with. Run as root; safe to run
# twice (apt-get only installs what is missing, and the index is refreshed only when needed).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev coinor-libipopt-dev libginac-dev
  libyaml-cpp-dev nlohmann-json3-dev libcxxopts-dev libmstch-dev
  libcairo2-dev libpango1.0-dev libosmesa6-dev libgif-dev libpng-dev zlib1g-dev
  libgl-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  fonts-texgyre fonts-stix fonts-dejavu-core fonts-dejavu-extra  # the styles' fonts, italics included
  doctest-dev libbenchmark-dev
  chromium poppler-utils  # the report: HTML printed to PDF and checked headless; pdftotext/pdfinfo in its tests
  texlive-latex-base texlive-pictures texlive-latex-recommended  # pdflatex with pgf: the PGF/TikZ output tests compile the figures
  ghostscript  # the EPS output tests open the .eps files and check their bounding boxes
  clang-14 libclang-rt-14-dev  # the fuzzers: clang with libFuzzer and its sanitizer runtimes
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python package tptdg (python/) and its pytest suites
  libhdf5-dev libmatio-dev  # grid and compare: value arrays as HDF5 and MATLAB files
  python3-h5py python3-scipy python3-distributed  # the grid tests read files back with h5py/scipy.io; tptdg.dask on dask.distributed
  libboost-graph-dev coinor-libcbc-dev  # teams: the assignment (maximum matching; the set-packing integer program)
)

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (it calls apt-get); e.g. sudo bash scripts/install-deps.sh" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

export DEBIAN_FRONTEND=noninteractive
echo "install-deps.sh: installing ${missing[*]}"
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
