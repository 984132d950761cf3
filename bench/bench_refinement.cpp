// Time of the area computation per design at each supported tolerance, for the paper's design
// (close to the median cost of the 1764-design product: 9.3k poses against a median of 9.3k
// at 1e-5, bench_coverage, with predicted sections) and for the design of issue 13 whose refinement ran away
// (n = 10, No. 4, R = 32.5 mm, r = 0.75 mm) at max_depth 14 and 22. The counters give poses,
// sections and which limit ended the refinement; docs/PERFORMANCE.md has the ratios. The
// paper's design also with the y grid in every section (no predicted sections), the old
// engine kept as the reference. Run:
//   nice build/bench_refinement --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstring>

#include "../tests/paper_fixture.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;

namespace {

const double kTols[] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};

// predict = false: the y grid in every section (the engine before predicted sections).
void run(benchmark::State& st, const Spring& s, bool predict = true) {
  WorkspaceOptions wo;
  wo.predicted_sections = predict;
  wo.area_rel_tol = kTols[st.range(0)];
  wo.max_depth = static_cast<int>(st.range(1));
  const Joint j = springopt::testing::paper_joint();
  const Limits lim = springopt::testing::paper_limits();
  WorkspaceResult r;
  for (auto _ : st) benchmark::DoNotOptimize(r = analyse_workspace(j, s, lim, {}, wo));
  st.counters["poses"] = static_cast<double>(r.poses_evaluated);
  st.counters["sections"] = static_cast<double>(r.sections_evaluated);
  st.counters["floor"] = std::strcmp(r.refinement_limit(), "floor") == 0;
  st.counters["depth_panels"] = static_cast<double>(r.panels_at_depth);
  st.SetLabel(std::string("tol=") + std::to_string(wo.area_rel_tol) + " limit=" + r.refinement_limit());
}

void BM_PaperDesign(benchmark::State& st) { run(st, springopt::testing::paper_choice()); }
void BM_CliffDesign(benchmark::State& st) { run(st, springopt::testing::paper_spring(10, 4, 0.0325, 0.00075)); }
void BM_PaperDesignGridEverywhere(benchmark::State& st) { run(st, springopt::testing::paper_choice(), false); }

void args(benchmark::internal::Benchmark* b) {
  for (int depth : {14, 22})
    for (int t = 0; t < 7; ++t) b->Args({t, depth});
  b->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
}

}  // namespace

BENCHMARK(BM_PaperDesign)->Apply(args);
BENCHMARK(BM_CliffDesign)->Apply(args);
BENCHMARK(BM_PaperDesignGridEverywhere)->Apply(args);

BENCHMARK_MAIN();
