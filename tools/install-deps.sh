#!/usr/bin/env bash
# Installs the Debian packages springopt needs, only those missing (idempotent, as root).
set -euo pipefail
pkgs=(cmake g++ make libeigen3-dev libnlopt-cxx-dev libgsl-dev nlohmann-json3-dev
      libgtest-dev libbenchmark-dev gnuplot-nox parallel
      libpagmo-dev
      libfmt-dev
      clang libclang-rt-14-dev
      pybind11-dev python3-dev python3-numpy python3-pytest
      chromium python3-websocket
      python3-venv python3-setuptools python3-wheel python3-pip help2man dpkg-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
