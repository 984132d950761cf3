#!/usr/bin/env bash
# Report.NoGnuplotWarningOnAShippedProblem (docs/TESTING.md): every shipped problem but the two
# scale benchmarks is optimised and reported; the test fails on any gnuplot warning, in the
# report's notes (printed by the CLI as "note: gnuplot, FIGURE.gp: ...") or on its output.
# scale-20k and scale-100k (20,000 and 100,000 designs, benchmarks of docs/PERFORMANCE.md) are
# left out: optimising them takes 2 and more than 5 minutes on one core, and their report draws
# the figures of the same kinds (a 2-objective front, stages) as the problems run here.
# Usage: report_warnings.sh CLI SRC WORK
set -euo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$src"
bad=0
for p in problems/*.json; do
  n=$(basename "$p" .json)
  [[ $n == scale-* ]] && continue
  "$cli" optimise "$p" --out "$work/$n.json" --threads 2 --quiet > /dev/null 2>&1
  "$cli" report "$work/$n.json" --out "$work/$n-report" --threads 2 --quiet > "$work/$n.out" 2>&1
  if grep -Ei 'gnuplot,|^warning|[^:] warning:' "$work/$n.out" | grep -vq 'springopt report: warning'; then
    echo "FAILED: $p: gnuplot warns:" >&2
    grep -Ei 'gnuplot,|warning' "$work/$n.out" | grep -v 'springopt report: warning' >&2
    bad=1
  else
    echo "ok: $p ($(ls "$work/$n-report"/*.gp | wc -l) figures)"
  fi
done
exit $bad
