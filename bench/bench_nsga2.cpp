// NSGA-II against enumeration on the 1764-design product (problems/zhang2020-tradeoff.json):
// the hypervolume of the admissible front among the designs NSGA-II evaluated, as a
// fraction of the true front's (enumeration), against the unique evaluations, over 10
// seeds. Not a timed benchmark: it prints a table (docs/SEARCH.md, "NSGA-II").
//   bench_nsga2 [problem.json] [budget] [population]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "springopt/io/load.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/pareto.hpp"
#include "springopt/pareto_metrics.hpp"
#include "springopt/search.hpp"

using namespace springopt;

namespace {
// Hypervolume of the admissible front of the first `count` evaluations.
double front_hv(const SearchSpec& s, const SearchOutcome& o, std::size_t count, const std::vector<double>& ref) {
  std::vector<std::vector<double>> pts;
  for (std::size_t i = 0; i < count; ++i) {
    if (!o.admissible[i]) continue;
    const std::vector<double> v = objective_vector(s, o.evaluations[i]);
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) pts.push_back(v);
  }
  std::vector<std::vector<double>> f;
  for (std::size_t k : non_dominated_front(pts)) f.push_back(pts[k]);
  return hypervolume(f, ref);
}
}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : std::string(SPRINGOPT_SOURCE_DIR) + "/problems/zhang2020-tradeoff.json";
  const Problem p = load_problem(file);
  SearchSpec s = parse_search(p);
  const StrategySettings as_declared = s.strategy;
  s.strategy = EnumerateSettings{};
  const SearchOutcome truth = run_search(p, s, RunOptions{});
  const std::size_t N = truth.evaluations.size();
  std::vector<std::vector<double>> tf;
  for (std::size_t i : truth.pareto_front) tf.push_back(objective_vector(s, truth.evaluations[i]));
  bool declared = false;
  const std::vector<double> ref = hypervolume_reference(s, tf, &declared);
  if (!declared) std::printf("warning: reference point derived from the true front, not declared\n");
  const double hv_true = hypervolume(tf, ref);
  std::printf("problem %s: %zu designs, true front %zu designs, HV %.9g (reference %s)\n", p.name.c_str(), N,
              truth.pareto_front.size(), hv_true, declared ? "declared" : "derived");
  Nsga2Spec g = std::holds_alternative<Nsga2Spec>(as_declared) ? std::get<Nsga2Spec>(as_declared) : Nsga2Spec{};
  g.max_evaluations = argc > 2 ? std::atoi(argv[2]) : static_cast<int>(N / 5);
  g.population = argc > 3 ? std::atoi(argv[3]) : g.population;
  const std::vector<int> marks = {50, 100, 150, 200, 250, 300, g.max_evaluations};
  std::vector<std::vector<double>> ratio(marks.size());
  std::vector<int> final_unique, final_calls;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    g.seed = seed;
    s.strategy = g;
    const SearchOutcome o = run_search(p, s, RunOptions{});
    const std::vector<std::pair<int, int>>& history = o.record_as<Nsga2Record>()->history;
    for (std::size_t m = 0; m < marks.size(); ++m) {
      std::size_t count = 0;  // the last generation within the mark
      for (const auto& [u, c] : history)
        if (u <= marks[m]) count = static_cast<std::size_t>(u);
      ratio[m].push_back(front_hv(s, o, count, ref) / hv_true);
    }
    final_unique.push_back(history.back().first);
    final_calls.push_back(history.back().second);
    std::printf("seed %2u: %d unique evaluations (%d fitness calls), %zu generations, HV ratio %.5f\n", seed,
                final_unique.back(), final_calls.back(), history.size() - 1, ratio.back().back());
  }
  std::printf("\n| unique evaluations <= | min | median | max HV ratio (10 seeds) |\n|---|---|---|---|\n");
  for (std::size_t m = 0; m < marks.size(); ++m) {
    std::vector<double> r = ratio[m];
    std::sort(r.begin(), r.end());
    std::printf("| %d | %.4f | %.4f | %.4f |\n", marks[m], r.front(), 0.5 * (r[4] + r[5]), r.back());
  }
  return 0;
}
