#!/usr/bin/env bash
# Builds the Debian package in one command (docs/INSTALL.md, "The Debian package"):
#   bash tools/make-deb.sh [BUILD_DIR]     (default build-deb; the .deb is written there)
# Release, no tests, the Python module on, the prefix /usr; then cpack -G DEB.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$src/build-deb}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src" -B "$dir" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release -DSPRINGOPT_BUILD_TESTS=OFF -DSPRINGOPT_PYTHON=ON \
      -DCMAKE_INSTALL_PREFIX=/usr -DPython3_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build "$dir" -j"$(nproc)"
(cd "$dir" && cpack -G DEB)
ls "$dir"/springopt_*.deb
