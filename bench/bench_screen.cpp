// The 1764-design product (problems/zhang2020-full.json), exhaustive against screen-then-refine
// (issue 13, docs/PERFORMANCE.md), each with and without predicted sections: the same binary, the
// old paths kept as the references. Process
// CPU time and wall time, 1 and 2 threads; the selection of both is checked by
// tests/test_screen.cpp, not here.
//   nice build/bench_screen --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "springopt/io/load.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"

using namespace springopt;

namespace {

// predict = false: the y grid in every section (WorkspaceOptions::predicted_sections), the
// engine before predicted sections, kept as the reference.
void product(benchmark::State& st, bool screen, bool predict = true) {
  Problem p = load_problem(std::string(SPRINGOPT_SOURCE_DIR) + "/problems/zhang2020-full.json");
  p.model.workspace.predicted_sections = predict;
  const SearchSpec spec = parse_search(p);
  RunOptions o;
  o.threads = static_cast<int>(st.range(0));
  o.screen = screen;
  std::size_t out = 0;
  for (auto _ : st) {
    const SearchOutcome r = run_search(p, spec, o);
    out = r.screened_out;
    benchmark::DoNotOptimize(r.selected);
  }
  st.counters["screened_out"] = static_cast<double>(out);
}

void BM_ProductExhaustive(benchmark::State& st) { product(st, false); }
void BM_ProductScreened(benchmark::State& st) { product(st, true); }
void BM_ProductExhaustiveGridEverywhere(benchmark::State& st) { product(st, false, false); }
void BM_ProductScreenedGridEverywhere(benchmark::State& st) { product(st, true, false); }

}  // namespace

BENCHMARK(BM_ProductExhaustive)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_ProductScreened)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

BENCHMARK(BM_ProductExhaustiveGridEverywhere)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_ProductScreenedGridEverywhere)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

BENCHMARK_MAIN();
