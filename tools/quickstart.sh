#!/usr/bin/env bash
# First README command: install what is missing, build in Release only what the main job
# needs (the library and the CLI: no tests, no benchmarks, no other tools), and run the main
# job on the paper's problem. Everything it writes goes to out/ (untracked, in .gitignore),
# so rerunning it leaves `git status` clean; results/zhang2020.json is the tracked record.
#   out/zhang2020.json            the paper's two-stage study (summary on stdout)
#   out/zhang2020-evaluate.json   the evaluation of the paper's chosen design
#   out/zhang2020-report/         the design-review report of the study
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPRINGOPT_BUILD_TESTS=OFF -DSPRINGOPT_BUILD_BENCH=OFF >/dev/null
cmake --build build -j"$(nproc)" --target springopt
mkdir -p out
./build/springopt evaluate problems/zhang2020.json --out out/zhang2020-evaluate.json
./build/springopt optimise problems/zhang2020.json --out out/zhang2020.json
if ./build/springopt report out/zhang2020.json --out out/zhang2020-report; then
  echo "report: out/zhang2020-report/index.html"
fi
