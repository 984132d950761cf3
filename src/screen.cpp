#include "springopt/screen.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "springopt/figures.hpp"

namespace springopt {
namespace {

using D = Dependence;

// What each figure is (src/figures.cpp). A minimum over the feasible samples can only fall
// as samples are added, a maximum only rise. The stats (fJ_mean, fJ_p10, θ and y range)
// are not computed by the coarse pass (they cost more than it), so they are unordered.
const std::map<std::string, D>& figure_dependences() {
  static const std::map<std::string, D> m = {
      {"min_fJ", D::sample_min},  // the coarse pass has no local search: the smallest sample
      {"y_feasible_min", D::sample_min},
      {"solid_margin", D::sample_min},  // smallest inner-side length − L_c
      {"max_compression_force", D::sample_max},
      {"max_tension", D::sample_max},
      {"stress_utilisation", D::sample_max},        // τ_k / τ_zul at the largest compression
      {"stress_utilisation_model", D::sample_max},  // largest model stress / τ_zul
      {"mass", D::exact},
      {"n", D::exact},
      {"R", D::exact},
      {"r", D::exact},
      {"material", D::exact},
      {"OD", D::exact},
      {"ID", D::exact},
      {"D", D::exact},
      {"d", D::exact},
      {"L0", D::exact},
      {"price", D::exact},
      {"stock", D::exact},
      {"rate_published", D::exact},
      {"rate_model", D::exact},
      {"rate_deviation", D::exact},
  };
  return m;
}

// What each maker's check's value is (src/manufacturing.cpp, spring_checks).
const std::map<std::string, D>& check_dependences() {
  static const std::map<std::string, D> m = {
      {"spring_index_min", D::exact},       {"spring_index_max", D::exact},
      {"wire_diameter_min", D::exact},      {"wire_diameter_max", D::exact},
      {"mean_diameter_min", D::exact},      {"mean_diameter_max", D::exact},
      {"free_length_max", D::exact},        {"active_coils_min", D::exact},
      {"solid_length", D::exact},           {"pitch", D::exact},
      {"natural_frequency", D::exact},      {"solid_stress", D::exact},
      {"working_length_axial", D::sample_min},  // smallest centre-line length ≥ L_n
      {"working_length_inner", D::sample_min},  // smallest inner-side length ≥ L_n
      {"buckling", D::sample_max},              // L0 − smallest centre-line length ≤ s_K
      {"shear_stress_en", D::sample_max},       // at the largest compression
      {"shear_stress_model", D::sample_max},    // the largest model stress
  };
  return m;
}

D lookup(const std::map<std::string, D>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? D::unordered : it->second;
}

// A check's verdict is certain when its value is exact, or when it fails in the direction
// more samples can only worsen: a minimum below its "≥" limit, a maximum above its "≤" limit.
bool certain(const CheckResult& c) {
  const bool fail = c.status == CheckResult::Status::fail;
  switch (check_dependence(c.name)) {
    case D::exact: return true;
    case D::sample_min: return fail && (c.relation == ">=" || c.relation == ">");
    case D::sample_max: return fail && (c.relation == "<=" || c.relation == "<");
    case D::unordered: return false;
  }
  return false;
}

// A figure constraint's verdict: certain when the figure is exact, or when the full value is
// on the same side of the limit as the coarse one by the order of the two (a minimum can
// only fall: a fail of "≥" and a pass of "≤" stay).
bool certain(const FigureConstraint& c, const Evaluation& e) {
  const double v = figure(e, c.figure);
  const D dep = figure_dependence(c.figure);
  if (dep == D::exact) return true;
  if (!std::isfinite(v) || dep == D::unordered) return false;
  const bool pass = c.at_least ? v >= c.value : v <= c.value;
  const bool falls = dep == D::sample_min;  // the full value is ≤ v (else ≥ v)
  return c.at_least ? (falls ? !pass : pass) : (falls ? pass : !pass);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Dependence figure_dependence(const std::string& figure) { return lookup(figure_dependences(), figure); }
Dependence check_dependence(const std::string& check) { return lookup(check_dependences(), check); }

bool excluded_for_certain(const SearchSpec& s, const Evaluation& coarse) {
  if (!coarse.workspace.coarse || !coarse.workspace.nominal_roots) return false;
  bool fails = false;
  for (const FigureConstraint& c : s.constraints) {
    if (!c.check.empty()) {
      for (const CheckResult& r : coarse.checks) {
        if (c.check != "all" ? r.name != c.check : r.advisory) continue;
        if (!certain(r)) return false;
        fails = fails || r.status != CheckResult::Status::pass;
      }
      continue;
    }
    if (!certain(c, coarse)) return false;
    const double v = figure(coarse, c.figure);
    fails = fails || !(c.at_least ? v >= c.value : v <= c.value);
  }
  return fails;
}

std::vector<Evaluation> evaluate_screened(const Problem& p, const SearchSpec& s, const std::vector<Design>& designs,
                                          const std::vector<bool>& keep, int threads, const ProgressFn& progress,
                                          const std::function<bool()>& cancel, ScreenReport* report) {
  if (p.model.workspace.ntheta % kCoarseDivisor != 0)
    throw std::invalid_argument("evaluate_screened: the problem's ntheta (" + std::to_string(p.model.workspace.ntheta) +
                                ") must be a multiple of " + std::to_string(kCoarseDivisor) + " for the coarse pass");
  if (!keep.empty() && keep.size() != designs.size())
    throw std::invalid_argument("evaluate_screened: keep must be empty or hold one flag per design");
  Problem coarse_problem = p;
  coarse_problem.model.workspace.coarse = true;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Evaluation> out = evaluate_designs(coarse_problem, designs, threads, progress, cancel);
  ScreenReport r;
  r.designs = designs.size();
  r.coarse_s = seconds_since(t0);
  std::vector<std::size_t> again;
  std::vector<Design> full;
  for (std::size_t i = 0; i < out.size(); ++i)
    if ((!keep.empty() && keep[i]) || !excluded_for_certain(s, out[i])) again.push_back(i), full.push_back(designs[i]);
  t0 = std::chrono::steady_clock::now();
  std::vector<Evaluation> refined = evaluate_designs(p, full, threads, progress, cancel);
  for (std::size_t k = 0; k < again.size(); ++k) out[again[k]] = std::move(refined[k]);
  r.refined = again.size();
  r.refine_s = seconds_since(t0);
  if (report) *report = r;
  return out;
}

}  // namespace springopt
