#!/usr/bin/env bash
# Build the libFuzzer harnesses of tests/fuzz with clang and run them ONE AT A TIME
# (docs/TESTING.md, "Fuzzing"), each seeded from the shipped files:
#   tools/fuzz.sh [SECONDS] [NAME...]   default 600 s each, all seven: problem stock design results
#                                       expect tolerances space
# Build dir build-fuzz/; corpora build-fuzz/corpus/NAME (kept between runs); logs
# build-fuzz/logs/NAME.log; a crash, leak or timeout input goes to build-fuzz/artifacts/NAME/
# (copy it into tests/fuzz/regressions/NAME/ once the cause is fixed). Every run is under
# `nice`: the machine may be shared. Exit status: the number of harnesses that failed.
set -uo pipefail
cd "$(dirname "$0")/.."
secs=600
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then secs=$1; shift; fi
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(problem stock design results expect tolerances space)
for n in "${names[@]}"; do
  case "$n" in problem|stock|design|results|expect|tolerances|space) ;;
    *) echo "tools/fuzz.sh: unknown harness '$n' (problem, stock, design, results, expect, tolerances, space)" >&2; exit 2 ;;
  esac
done
B=build-fuzz
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSPRINGOPT_FUZZ=ON -DSPRINGOPT_BUILD_TESTS=OFF >/dev/null || exit 2
targets=()
for n in "${names[@]}"; do targets+=("fuzz_$n"); done
nice cmake --build "$B" -j2 --target "${targets[@]}" || exit 2

# Seeds: the shipped files of each input kind (copied into the corpus, whose first run
# then starts from them; libFuzzer takes folders only).
seed() {
  case "$1" in
    problem) echo problems/*.json catalogs/*.json ;;
    stock)   echo catalogs/*.csv ;;
    design)  echo tests/fuzz/seeds/design/* ;;
    results) echo tests/fuzz/seeds/results/*.json ;;  # small: results/ is 0.7 MB, 0.3 s a run under ASan
    expect)  echo tests/fuzz/seeds/expect/* ;;
    tolerances) echo catalogs/tolerances-en15800.json ;;
    space)   echo tests/fuzz/seeds/space/* ;;
  esac
}
failed=0
mkdir -p "$B/logs"
for n in "${names[@]}"; do
  mkdir -p "$B/corpus/$n" "$B/artifacts/$n"
  # shellcheck disable=SC2046
  cp -n $(seed "$n") "$B/corpus/$n/"
  [ -d "tests/fuzz/regressions/$n" ] && cp -n "tests/fuzz/regressions/$n"/* "$B/corpus/$n/" 2>/dev/null
  echo "== fuzz_$n: ${secs} s, corpus $(ls "$B/corpus/$n" | wc -l) files"
  nice "$B/tests/fuzz/fuzz_$n" -max_total_time="$secs" -timeout=1 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$B/artifacts/$n/" "$B/corpus/$n" \
    >"$B/logs/$n.log" 2>&1
  rc=$?
  grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb|stat::slowest_unit_time_sec)' \
    "$B/logs/$n.log"
  echo "   exit $rc, corpus now $(ls "$B/corpus/$n" | wc -l) files, artifacts: $(ls "$B/artifacts/$n" | wc -l)"
  [ $rc -ne 0 ] && failed=$((failed + 1))
done
exit $failed
