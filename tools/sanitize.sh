#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (SPRINGOPT_SANITIZE;
# every UB report is fatal). docs/TESTING.md, "Sanitizers".
#   tools/sanitize.sh           the whole suite, built in build-asan/, without the Python module
#                               (a sanitized extension needs a sanitized interpreter) and the
#                               install consumer test (a consumer does not link the sanitizer runtime)
#   tools/sanitize.sh --subset  a larger subset (about 8 min on 2 free cores): the hostile-input
#                               table, the loaders (problem, stock list, catalogues, strict
#                               JSON, bounds), the NaN sweep, the atomic output files and the
#                               fuzz regressions; builds only the programs it needs, in
#                               build-asan-subset/
#   tools/sanitize.sh --ci      what CI runs (tools/test.sh, about 4 min on 2 free cores): the
#                               hostile-input table against a sanitized CLI, the NaN sweep, the
#                               atomic output files and the fuzz regressions, built with clang
#                               in build-asan-ci/: the physics sources at -O2 (they are what
#                               runs), everything else at -O0 (it is what compiles slowly)
# The whole suite and --subset: any compiler CMake finds (gcc on Debian; CXX=clang++ works
# too). Exit status: ctest's.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=all
for arg in "$@"; do
  case "$arg" in
    --subset) mode=subset ;;
    --ci) mode=ci ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "tools/sanitize.sh: unknown option '$arg' (options: --subset, --ci, --help)" >&2; exit 2 ;;
  esac
done
# A leak or an error report ends the process with a failure status, which the test sees.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
jobs="$(nproc)"
if [ "$mode" = ci ]; then
  B=build-asan-ci
  targets=(springopt test_hostile test_nan_sweep test_output_file fuzz_regress_problem fuzz_regress_stock
           fuzz_regress_design fuzz_regress_results fuzz_regress_expect fuzz_regress_tolerances fuzz_regress_space)
  pattern='^(Hostile|NanFeasibility|OutputFile|FuzzRegression)\.'
  cmake -S . -B "$B" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g0" \
    -DSPRINGOPT_HOT_FLAGS=-O2 -DSPRINGOPT_SANITIZE=ON -DSPRINGOPT_BUILD_TESTS=ON -DSPRINGOPT_PYTHON=OFF >/dev/null
  cmake --build "$B" -j"$jobs" --target "${targets[@]}"
  cd "$B"
  # The hostile table is one test that runs ~280 processes one after another: two shards of
  # it run side by side (SPRINGOPT_HOSTILE_SHARD), beside the other tests.
  status=0 pids=()
  for k in 0 1; do
    SPRINGOPT_HOSTILE_SHARD=$k/2 ./test_hostile --gtest_brief=1 >"hostile-$k.log" 2>&1 &
    pids+=($!)
  done
  ctest --output-on-failure -j1 -R "$pattern" -E '^Hostile\.' || status=1
  for k in 0 1; do
    if wait "${pids[$k]}"; then
      echo "Hostile.EveryCaseOfTheTableEndsAsItSays, shard $k/2: passed"
    else
      echo "Hostile.EveryCaseOfTheTableEndsAsItSays, shard $k/2: FAILED"; cat "hostile-$k.log"; status=1
    fi
  done
  exit $status
elif [ "$mode" = subset ]; then
  B=build-asan-subset
  # The programs of the subset, and the test-name pattern of their tests.
  targets=(springopt test_hostile test_hostile_input test_nan_sweep test_output_file test_stock_list
           test_catalogue test_problem fuzz_regress_problem fuzz_regress_stock fuzz_regress_design
           fuzz_regress_results fuzz_regress_expect fuzz_regress_tolerances fuzz_regress_space)
  pattern='^(Hostile|StrictJson|Bounds|Digest|NanFeasibility|OutputFile|Materials|VendorList|Series|Stock|Design|Problem|ProblemErrors|ProblemFiles|FuzzRegression)\.'
  # -O1: the subset is dominated by compilation, not by the run.
  cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DSPRINGOPT_SANITIZE=ON -DSPRINGOPT_BUILD_TESTS=ON >/dev/null
  cmake --build "$B" -j"$jobs" --target "${targets[@]}"
  cd "$B" && ctest --output-on-failure -j"$jobs" -R "$pattern"
else
  B=build-asan
  # -O1 -g1: line tables for the reports' stack traces, at less compile time than -O2 -g.
  cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DSPRINGOPT_SANITIZE=ON -DSPRINGOPT_BUILD_TESTS=ON -DSPRINGOPT_PYTHON=OFF >/dev/null
  cmake --build "$B" -j"$jobs"
  cd "$B" && ctest --output-on-failure -j"$jobs"
fi
