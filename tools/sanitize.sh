#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (SPRINGOPT_SANITIZE;
# every UB report is fatal). docs/TESTING.md, "Sanitizers".
#   tools/sanitize.sh           the whole suite, built in build-asan/
#   tools/sanitize.sh --subset  a fast subset (not run by CI: about 8 min on 2 free cores): the hostile-input
#                               table, the loaders (problem, stock list, catalogues, strict
#                               JSON, bounds), the NaN sweep, the atomic output files and the
#                               fuzz regressions; builds only the programs it needs, in
#                               build-asan-ci/
# Any compiler CMake finds (gcc on Debian; CXX=clang++ works too). Exit status: ctest's.
set -euo pipefail
cd "$(dirname "$0")/.."
subset=0
for arg in "$@"; do
  case "$arg" in
    --subset) subset=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "tools/sanitize.sh: unknown option '$arg' (options: --subset, --help)" >&2; exit 2 ;;
  esac
done
# A leak or an error report ends the process with a failure status, which the test sees.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
jobs="$(nproc)"
if [ "$subset" = 1 ]; then
  B=build-asan-ci
  # The programs of the subset, and the test-name pattern of their tests.
  targets=(springopt test_hostile test_hostile_input test_nan_sweep test_output_file test_stock_list
           test_catalogue test_problem fuzz_regress_problem fuzz_regress_stock fuzz_regress_design
           fuzz_regress_results)
  pattern='^(Hostile|StrictJson|Bounds|Digest|NanFeasibility|OutputFile|Materials|VendorList|Series|Stock|Design|Problem|ProblemErrors|ProblemFiles|FuzzRegression)\.'
  # -O1: the subset is dominated by compilation, not by the run.
  cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
    -DSPRINGOPT_SANITIZE=ON -DSPRINGOPT_BUILD_TESTS=ON >/dev/null
  cmake --build "$B" -j"$jobs" --target "${targets[@]}"
  cd "$B" && ctest --output-on-failure -j"$jobs" -R "$pattern"
else
  B=build-asan
  cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPRINGOPT_SANITIZE=ON -DSPRINGOPT_BUILD_TESTS=ON >/dev/null
  cmake --build "$B" -j"$jobs"
  cd "$B" && ctest --output-on-failure -j"$jobs"
fi
