// Benchmarks of the evaluator: one pose, one spring compliance, one workspace analysis
// of the paper's design, and a small product search. Run:
//   cmake -S . -B build-bench -DSPRINGOPT_BUILD_BENCH=ON -DSPRINGOPT_BUILD_TESTS=OFF
//   cmake --build build-bench -j2 && build-bench/bench_evaluator --benchmark_repetitions=5
// (quote medians: the machine is shared).
#include <benchmark/benchmark.h>

#include "../tests/paper_fixture.hpp"
#include "springopt/io/load.hpp"
#include "springopt/search.hpp"

using namespace springopt;

static void BM_CompliancePartsClosedForm(benchmark::State& st) {
  const Pose p{0.06, -0.6};
  const Vec2 end(-(p.y - 0.025) * std::tan(p.theta), p.y);
  PoseScratch scratch;  // holds (n, θ) fixed, as a section of the workspace scan does
  for (auto _ : st) benchmark::DoNotOptimize(compliance_parts(static_cast<int>(st.range(0)), 0.015, p, end, scratch));
}
BENCHMARK(BM_CompliancePartsClosedForm)->Arg(5)->Arg(10)->Arg(25);

// The same without a scratch: the coil sums of (n, θ) recomputed at every call.
static void BM_CompliancePartsFreshScratch(benchmark::State& st) {
  const Pose p{0.06, -0.6};
  const Vec2 end(-(p.y - 0.025) * std::tan(p.theta), p.y);
  for (auto _ : st) benchmark::DoNotOptimize(compliance_parts(static_cast<int>(st.range(0)), 0.015, p, end));
}
BENCHMARK(BM_CompliancePartsFreshScratch)->Arg(10);

static void BM_CompliancePartsQuadrature(benchmark::State& st) {
  const Pose p{0.06, -0.6};
  const Vec2 end(-(p.y - 0.025) * std::tan(p.theta), p.y);
  for (auto _ : st) benchmark::DoNotOptimize(compliance_parts_quadrature(10, 0.015, p, end, 24));
}
BENCHMARK(BM_CompliancePartsQuadrature);

static void BM_PoseFeasibility(benchmark::State& st) {
  const Joint j = springopt::testing::paper_joint();
  const Spring s = springopt::testing::paper_choice();
  PoseScratch scratch;
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_pose(j, s, {}, Pose{0.06, -0.6}, false, scratch));
}
BENCHMARK(BM_PoseFeasibility);

static void BM_PoseWithStiffness(benchmark::State& st) {
  const Joint j = springopt::testing::paper_joint();
  const Spring s = springopt::testing::paper_choice();
  PoseScratch scratch;
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_pose(j, s, {}, Pose{0.06, -0.6}, true, scratch));
}
BENCHMARK(BM_PoseWithStiffness);

static void BM_WorkspacePaperDesign(benchmark::State& st) {
  const Joint j = springopt::testing::paper_joint();
  const Limits lim = springopt::testing::paper_limits();
  const Spring s = springopt::testing::paper_choice();
  for (auto _ : st) benchmark::DoNotOptimize(analyse_workspace(j, s, lim, {}, {}));
}
BENCHMARK(BM_WorkspacePaperDesign)->Unit(benchmark::kMillisecond);

static void BM_FullProductSearch(benchmark::State& st) {
  const Problem p = load_problem(std::string(SPRINGOPT_SOURCE_DIR) + "/problems/zhang2020-full.json");
  const SearchSpec spec = parse_search(p);
  for (auto _ : st) benchmark::DoNotOptimize(run_search(p, spec, RunOptions{}));
}
BENCHMARK(BM_FullProductSearch)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
