#!/usr/bin/env bash
# Peak memory (maximum resident set size, GNU time's -v) of springopt commands, median of
# REPS runs each (docs/PERFORMANCE.md, "Memory"). Usage:
#   bench/memory.sh [BUILD_DIR] [REPS] [PROBLEM]   (defaults: build 3 problems/zhang2020-full.json)
# Prints one line per command: the peak RSS of every run in kB, their median in kB and MiB,
# and the median user + system CPU time. The optimise run also checks that its results file
# is byte-identical from run to run (cmp), and that the run record's digest is the file's.
set -euo pipefail
build=${1:-build}
reps=${2:-3}
problem=${3:-problems/zhang2020-full.json}
bin="$build/springopt"
[[ -x "$bin" ]] || { echo "bench/memory.sh: $bin: not built" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bench/memory.sh: needs GNU time (/usr/bin/time, Debian package time)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

# measure NAME COMMAND...: runs COMMAND reps times under GNU time and prints the line.
measure() {
  local name=$1
  shift
  local rss=() cpu=()
  for ((i = 0; i < reps; i++)); do
    /usr/bin/time -f "%M %U %S" -o "$tmp/time" nice "$@" > /dev/null
    read -r m u s < "$tmp/time"
    rss+=("$m")
    cpu+=("$(awk -v u="$u" -v s="$s" 'BEGIN {print u + s}')")
  done
  local med
  med=$(printf '%s\n' "${rss[@]}" | median)
  printf '%-34s peak RSS %s kB; median %s kB = %.1f MiB; CPU median %s s\n' "$name" "${rss[*]}" "$med" \
    "$(awk -v k="$med" 'BEGIN {print k / 1024}')" "$(printf '%s\n' "${cpu[@]}" | median)"
}

measure "springopt --help" "$bin" --help
measure "evaluate problems/zhang2020.json" "$bin" evaluate problems/zhang2020.json
measure "optimise $(basename "$problem")" "$bin" optimise "$problem" --threads 2 --quiet --out "$tmp/r.json"
cp "$tmp/r.json" "$tmp/first.json"
"$bin" optimise "$problem" --threads 2 --quiet --out "$tmp/r.json" > /dev/null
cmp "$tmp/first.json" "$tmp/r.json"
want=$(sha256sum "$tmp/r.json" | cut -d' ' -f1)
grep -q "\"results_sha256\": \"$want\"" "$tmp/r.json.run" || { echo "bench/memory.sh: the run record's digest is not the file's" >&2; exit 1; }
printf '%-34s %s bytes, sha256 %s (identical from run to run; the run record names it)\n' "results file" \
  "$(stat -c %s "$tmp/r.json")" "$want"
