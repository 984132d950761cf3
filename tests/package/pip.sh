#!/usr/bin/env bash
# Package.PipInstallsIntoAVenv (docs/INSTALL.md, "pip"): a venv of Debian's python3 with its
# system site packages (numpy, wheel), `pip install --no-build-isolation --no-index .` (offline,
# through setup.py and CMake; SPRINGOPT_CMAKE_BUILD_DIR=BUILD reuses the suite's build of the
# module), then the module, its stub and the data are the venv's, and README's five Python
# lines, read from README.md, run there from the installed data and print README's figures.
# Usage: pip.sh SRC BUILD WORK
set -euo pipefail
src=$1 build=$2 work=$3
fail() { echo "FAILED: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
venv="$work/venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
unset PYTHONPATH
export PYTHONNOUSERSITE=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_CACHE_DIR=1
SPRINGOPT_CMAKE_BUILD_DIR="$build" "$venv/bin/python" -m pip install --no-build-isolation --no-index --no-deps -q "$src" \
  > "$work/pip.log" 2>&1 || { cat "$work/pip.log" >&2; fail "pip install"; }
share="$venv/share/springopt"
[[ -f $share/problems/zhang2020.json && -f $share/catalogs/zhang2020-series.json ]] || fail "no data under $share"
# README's five lines, as README.md has them, from the installed data.
sed -n '/^```python$/,/^```$/p' "$src/README.md" | sed '1d;$d' | head -5 > "$work/readme.py"
[[ $(wc -l < "$work/readme.py") == 5 ]] || fail "README.md has no five-line Python block"
cat > "$work/check.py" <<'PY'
import os, sys, springopt
venv = sys.argv[1]
assert os.path.realpath(springopt.__file__).startswith(os.path.realpath(venv)), "module from " + springopt.__file__
stub = os.path.join(os.path.dirname(springopt.__file__), "springopt.pyi")
assert os.path.isfile(stub), "no stub " + stub
print("module", springopt.__file__)
PY
(cd "$share" && "$venv/bin/python" "$work/check.py" "$venv" && "$venv/bin/python" "$work/readme.py") > "$work/out.txt" 2>&1 ||
  { cat "$work/out.txt" >&2; fail "the module in the venv"; }
cat "$work/out.txt"
# README's figures of the paper's design (its "From Python" block prints them).
grep -q '^A_w = 0.0390469 m rad' "$work/out.txt" || fail "README's A_w = 0.0390469 not printed"
grep -q 'of the grid is feasible$' "$work/out.txt" || fail "the map line is not printed"
