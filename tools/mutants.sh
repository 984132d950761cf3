#!/usr/bin/env bash
# The mutation score (docs/TESTING.md): applies each single-point mutant of
# tools/mutants.txt to src/ in a COPY of the sources (the checkout is never touched),
# recompiles only the mutated file, links it with the checkout's other library objects
# and test objects into one test program, and runs the tests in three tiers, stopping
# after the first tier that fails: (1) the physics and search tests (all of them, so the
# report says which kill a mutant), (2) every other test not labelled slow, (3) the slow
# tests. A mutant is killed when some test fails, survives when all pass, is stillborn
# when it does not compile, and is n/a when its text no longer occurs exactly once.
#
#   tools/mutants.sh                 all mutants (on demand; not run by CI)
#   tools/mutants.sh --only 3,17     some of them (1-based numbers among the mutants)
#   tools/mutants.sh --work DIR      where the copy and the logs go (default: ../.mutants-NAME)
#   tools/mutants.sh --build DIR     the checkout's Release build to take objects from
#                                    (default: build; it must be up to date)
#
# Cheap on a shared machine: a mutant costs one compilation and one link (a few seconds
# when the machine is idle); everything runs under `nice`. The test objects are the
# checkout's, compiled with SPRINGOPT_SOURCE_DIR pointing at the checkout: tests read its
# problem files, and the CLI tests run its unmutated `springopt`, so they cannot kill a
# mutant (the library tests must). Output: one line a mutant, then the score;
# DIR/report.md holds the same as a table.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
list="$here/tools/mutants.txt"
only=""
work=""
build="$here/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --only) only="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --list) list="$2"; shift 2 ;;
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "tools/mutants.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ -n "$work" ] || work="$(dirname "$here")/.mutants-$(basename "$here")"
mkdir -p "$work"
tree="$work/tree"
libdir="$build/CMakeFiles/springopt_lib.dir"
# The objects of the library and of the report's own library (src/report/, target
# springopt_report), as CMake's archive commands list them: not every .o under the build
# folder, which may hold objects of sources that no longer exist.
lib_objects() {
  local t
  for t in springopt_lib springopt_report; do
    [ -f "$build/CMakeFiles/$t.dir/link.txt" ] || continue
    tr ' ' '\n' <"$build/CMakeFiles/$t.dir/link.txt" | grep '\.o$' | sed "s#^#$build/#"
  done
}
[ -f "$build/libspringopt.a" ] && [ -d "$libdir" ] ||
  { echo "tools/mutants.sh: no Release build in $build (cmake -S . -B build && cmake --build build)" >&2; exit 2; }
# Up to date: no library source newer than the library, no test source newer than its
# test program (the shared test headers: than every test program).
stale="$(cd "$here" && find src include -newer "$build/libspringopt.a" -type f | head -1)"
for src in "$here"/tests/test_*.cpp "$here"/tests/*.hpp "$here"/tests/oracle/* "$here"/tests/fe/*; do
  case "$src" in
    */tests/test_*.cpp) progs="$build/$(basename "$src" .cpp)" ;;
    */tests/oracle/*) progs="$build/test_oracle" ;;
    */tests/fe/*) progs="$build/test_fe" ;;
    *) progs="$(ls "$build"/test_* | grep -v '\.')" ;;
  esac
  for prog in $progs; do
    [ -x "$prog" ] && [ ! "$src" -nt "$prog" ] || stale="${stale:-$src}"
  done
done
if [ -n "$stale" ]; then
  echo "tools/mutants.sh: $build is not up to date ($stale is newer or has no program): build it first" >&2
  exit 2
fi

# The copy of the sources: every file git tracks, as it is in the working tree now.
rm -rf "$tree"
mkdir -p "$tree"
(cd "$here" && git ls-files -z | tar --null -T - -cf -) | tar -xf - -C "$tree"
echo "copy of $here in $tree ($(cd "$here" && git rev-parse --short HEAD)$(cd "$here" && git diff --quiet HEAD || echo ', with uncommitted changes'))"

# Compiler, flags and link line as CMake wrote them for the library and the tests.
flags="$(sed -n 's/^CXX_FLAGS = //p' "$libdir/flags.make")"
defines="$(sed -n 's/^CXX_DEFINES = //p' "$libdir/flags.make")"
includes="$(sed -n 's/^CXX_INCLUDES = //p' "$libdir/flags.make" | sed "s#-I$here/include#-I$tree/include#")"
cxx="$(awk '{print $1; exit}' "$build/CMakeFiles/test_spring.dir/link.txt")"
libs="$(tr ' ' '\n' <"$build/CMakeFiles/test_oracle.dir/link.txt" | grep -E '\.(a|so)|^-l' | grep -v -e libspringopt.a -e libspringopt_report.a | tr '\n' ' ')"
mapfile -t test_objects < <(find "$build/CMakeFiles" -path '*/CMakeFiles/test_*.dir/*' -name '*.o' | sort)
# The slow tests (ctest label `slow`): the gtest patterns of CMakeLists.txt.
slow="$(python3 - "$here/CMakeLists.txt" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r'set\(SPRINGOPT_SLOW_TESTS((?:\s*"[^"]*")+)\s*\)', text)
print("".join(re.findall(r'"([^"]*)"', m.group(1))))
EOF
)"
# The hostile-input table only runs the unmutated CLI (through SPRINGOPT_CLI), so it cannot
# kill a mutant; it is left out, as it takes minutes and its 10 s hang limit misfires on a
# loaded machine.
skip="Hostile.*"
quick="Spring.*:FractionalCoils.*:Joint.*:StiffnessIndex.*:Oracle.*:BeamFE.*:Workspace.*:SectionPrediction.*:CheaperPoses.*:WorkspaceStats.*:Select.*:ParseSelection.*:Dominates.*:NonDominatedFront.*:NonDominatedRanks.*:CrowdingDistance.*:SearchRules.*:Manufacturing.*:Figure*"

# One test program from the library objects, `$1` replacing its unmutated twin, the object
# of source `$2` (a path under the checkout: src/selection.cpp and src/io/selection.cpp share
# a basename, so the match is on the path).
link() {
  local mutated="$1" source="${2:-}" objs=() o
  while IFS= read -r o; do
    if [ -n "$mutated" ] && [[ "$o" == */"$source".o ]]; then objs+=("$mutated"); else objs+=("$o"); fi
  done < <(lib_objects)
  nice "$cxx" $flags "${test_objects[@]}" "${objs[@]}" -o "$work/tests" $libs -lpthread >"$work/link.log" 2>&1
}
# Runs the program with a gtest filter; prints the failing tests. Returns 1 if any fails.
run() {
  if (cd "$build" && nice timeout 1800 "$work/tests" --gtest_brief=1 --gtest_filter="$1" >"$work/run.log" 2>&1); then
    return 0
  fi
  local failed
  failed="$(sed -n 's/^\[  FAILED  \] \([A-Za-z0-9_]*\.[A-Za-z0-9_]*\).*/\1/p' "$work/run.log" | sort -u | tr '\n' ' ')"
  echo "${failed:-crashed or timed out}"
  return 1
}

link "" || { echo "the unmutated test program does not link: $work/link.log" >&2; exit 1; }
run "*-$skip" >/dev/null || { echo "the unmutated tests fail: $work/run.log" >&2; exit 1; }
echo "unmutated tests pass"

report="$work/report.md"
printf '| # | file | mutant | outcome | killed by |\n|---|---|---|---|---|\n' >"$report"
i=0 killed=0 survived=0 stillborn=0 na=0
while IFS=$'\t' read -r file from to what; do
  case "$file" in ''|'#'*) continue ;; esac
  i=$((i + 1))
  if [ -n "$only" ] && ! printf ',%s,' "$only" | grep -q ",$i,"; then continue; fi
  target="$tree/$file"
  cp -p "$target" "$work/original"
  outcome="" first=""
  object="$work/$(basename "$file").o"
  if ! python3 - "$target" "$from" "$to" <<'EOF'
import sys
path, old, new = sys.argv[1:4]
text = open(path, encoding="utf-8").read()
if text.count(old) != 1:
    sys.exit(1)
open(path, "w", encoding="utf-8").write(text.replace(old, new))
EOF
  then
    outcome="n/a"; na=$((na + 1))
  elif ! nice "$cxx" $defines $includes $flags -c "$target" -o "$object" >"$work/compile.log" 2>&1 || ! link "$object" "$file"; then
    outcome="stillborn"; stillborn=$((stillborn + 1))
  elif ! first="$(run "$quick")"; then
    outcome="killed"; killed=$((killed + 1))
  elif ! first="$(run "*-$quick:$slow:$skip")"; then
    outcome="killed"; killed=$((killed + 1))
  elif ! first="$(run "$slow-$skip")"; then
    outcome="killed (slow)"; killed=$((killed + 1))
  else
    outcome="SURVIVED"; survived=$((survived + 1)); first=""
  fi
  cp -p "$work/original" "$target"
  rm -f "$object"
  printf '%2d %-24s %-14s %s%s\n' "$i" "$file" "$outcome" "$what" "${first:+  [$first]}"
  printf '| %d | %s | %s | %s | %s |\n' "$i" "$file" "$what" "$outcome" "$first" >>"$report"
done <"$list"
counted=$((killed + survived))
score="n/a"
[ "$counted" -gt 0 ] && score="$(awk -v k="$killed" -v c="$counted" 'BEGIN { printf "%.1f", 100 * k / c }')"
summary="killed $killed of $counted ($score %); survived $survived; stillborn $stillborn; n/a $na"
echo "$summary"
printf '\n%s\n' "$summary" >>"$report"
echo "report: $report"
