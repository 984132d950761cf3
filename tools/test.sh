#!/usr/bin/env bash
# Second README command (and CI): build and run the whole test suite.
#   tools/test.sh          everything (what CI runs)
#   tools/test.sh --fast   leave out the tests labelled `slow` (ctest -LE slow) and the
#                          sanitizer run, for quick iteration; docs/TESTING.md lists them
# After the suite (not with --fast): tools/sanitize.sh --ci, the hostile-input table, the
# NaN sweep, the output files and the fuzz regressions under ASan+UBSan (clang).
set -euo pipefail
cd "$(dirname "$0")/.."
fast=0
for arg in "$@"; do
  case "$arg" in
    --fast) fast=1 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "tools/test.sh: unknown option '$arg' (options: --fast, --help)" >&2; exit 2 ;;
  esac
done
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPRINGOPT_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$(nproc)"
if [ "$fast" = 1 ]; then
  (cd build && ctest --output-on-failure -j"$(nproc)" -LE slow)
else
  (cd build && ctest --output-on-failure -j"$(nproc)")
  bash tools/sanitize.sh --ci
fi
