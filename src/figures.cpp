#include "springopt/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "springopt/text.hpp"
#include "springopt/vendor.hpp"

namespace springopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// value / limit of a maker's check, NaN when it is absent or not evaluable.
double check_ratio(const Evaluation& e, const char* name) {
  for (const CheckResult& c : e.checks)
    if (c.name == name)
      return c.status == CheckResult::Status::not_evaluable || !(c.limit > 0.0) ? kNaN : c.value / c.limit;
  return kNaN;
}

double check_value(const Evaluation& e, const char* name) {
  for (const CheckResult& c : e.checks)
    if (c.name == name) return c.value;
  return kNaN;
}

double zero(const Evaluation&) { return 0.0; }

// Tolerance bounds (docs/TOLERANCES.md): NaN for a design evaluated without /tolerances.
const FigureInterval kNoInterval;
const FigureInterval& tol_A_w(const Evaluation& e) { return e.tolerance ? e.tolerance->A_w : kNoInterval; }
const FigureInterval& tol_A_xy(const Evaluation& e) { return e.tolerance ? e.tolerance->A_xy : kNoInterval; }
const FigureInterval& tol_min_fJ(const Evaluation& e) { return e.tolerance ? e.tolerance->min_fJ : kNoInterval; }
std::array<double, 2> interval(const FigureInterval& i) { return {i.lo, i.hi}; }

}  // namespace

// One row per figure: name, unit, definition, value, error (nullptr: no estimate).
const std::vector<FigureDef>& figure_table() {
  static const std::vector<FigureDef> table = [] {
    std::vector<FigureDef> t = {
      {"A_w", "m*rad", "area of the wrench-feasible workspace in the (theta, y) plane",
       [](const Evaluation& e) { return e.workspace.A_w; }, [](const Evaluation& e) { return e.workspace.A_w_error; },
       [](const Evaluation& e) { return interval(tol_A_w(e)); }},
      {"A_xy", "m^2", "area swept by the platform centre O2 in the x-y plane",
       [](const Evaluation& e) { return e.workspace.A_xy; }, [](const Evaluation& e) { return e.workspace.A_xy_error; },
       [](const Evaluation& e) { return interval(tol_A_xy(e)); }},
      {"min_fJ", "f_J", "smallest joint stiffness index f_J over the workspace (sampled, then a local search)",
       [](const Evaluation& e) { return e.workspace.min_fJ; }, nullptr,
       [](const Evaluation& e) { return interval(tol_min_fJ(e)); }},
      {"fJ_mean", "f_J", "area-weighted mean of f_J over the workspace (column scan)",
       [](const Evaluation& e) { return e.stats.fJ_mean; }, [](const Evaluation& e) { return e.stats.fJ_mean_error; }},
      {"fJ_p10", "f_J", "10th percentile of f_J by area: f_J is at least this on 90 % of the workspace",
       [](const Evaluation& e) { return e.stats.fJ_p10; }, nullptr},
      {"theta_range", "rad", "max theta - min theta over the workspace (ends bisected)",
       [](const Evaluation& e) { return e.stats.theta_range; }, [](const Evaluation& e) { return e.stats.theta_range_error; }},
      {"y_range", "m", "max y - min y over the workspace",
       [](const Evaluation& e) { return e.stats.y_range; }, [](const Evaluation& e) { return e.stats.y_range_error; }},
      {"A_w_error", "m*rad", "error estimate of A_w", [](const Evaluation& e) { return e.workspace.A_w_error; }, nullptr},
      {"A_xy_error", "m^2", "error estimate of A_xy", [](const Evaluation& e) { return e.workspace.A_xy_error; }, nullptr},
      {"y_feasible_min", "m", "smallest y of a feasible sample",
       [](const Evaluation& e) { return e.workspace.y_feasible_min; }, nullptr},
      {"max_compression_force", "N", "largest spring compression -f_y over the feasible samples",
       [](const Evaluation& e) { return e.workspace.max_compression_force; }, nullptr},
      {"max_tension", "N", "peak cable tension over the feasible samples (sizes the motors)",
       [](const Evaluation& e) { return e.workspace.max_tension; }, nullptr},
      {"stress_utilisation", "1",
       "tau_k / tau_zul: EN 13906-1 corrected shear stress at the largest compression over the workspace, over 0.5 R_m",
       [](const Evaluation& e) { return check_ratio(e, "shear_stress_en"); }, nullptr},
      {"stress_utilisation_model", "1",
       "k tau_eq / tau_zul: largest per-coil model stress over the workspace (Bergstraesser-corrected) over 0.5 R_m",
       [](const Evaluation& e) { return check_ratio(e, "shear_stress_model"); }, nullptr},
      {"solid_margin", "m", "smallest inner-side length of the spring over the workspace minus the solid length L_c",
       [](const Evaluation& e) { return check_value(e, "working_length_inner") - check_value(e, "solid_length"); },
       nullptr},
      {"mass", "kg", "rho pi r^2 2 pi R n_t with n_t = n + end coils (wire volume times density)",
       [](const Evaluation& e) { return e.mass; }, zero},
      {"n", "1", "active coils", [](const Evaluation& e) { return static_cast<double>(e.design.n); }, zero},
      {"R", "m", "mean coil radius", [](const Evaluation& e) { return e.design.R; }, zero},
      {"r", "m", "wire radius", [](const Evaluation& e) { return e.design.r; }, zero},
      {"material", "1", "material id", [](const Evaluation& e) { return static_cast<double>(e.design.material); }, zero},
      {"A_w_tol_lo", "m*rad", "least A_w over the manufacturing-tolerance box (worst case; needs /tolerances)",
       [](const Evaluation& e) { return tol_A_w(e).lo; }, [](const Evaluation& e) { return tol_A_w(e).error; }},
      {"A_w_tol_hi", "m*rad", "greatest A_w over the manufacturing-tolerance box (needs /tolerances)",
       [](const Evaluation& e) { return tol_A_w(e).hi; }, [](const Evaluation& e) { return tol_A_w(e).error; }},
      {"A_xy_tol_lo", "m^2", "least A_xy over the tolerance box (needs /tolerances)",
       [](const Evaluation& e) { return tol_A_xy(e).lo; }, [](const Evaluation& e) { return tol_A_xy(e).error; }},
      {"A_xy_tol_hi", "m^2", "greatest A_xy over the tolerance box (needs /tolerances)",
       [](const Evaluation& e) { return tol_A_xy(e).hi; }, [](const Evaluation& e) { return tol_A_xy(e).error; }},
      {"min_fJ_tol_lo", "f_J", "least min_fJ over the tolerance box (needs /tolerances)",
       [](const Evaluation& e) { return tol_min_fJ(e).lo; }, nullptr},
      {"min_fJ_tol_hi", "f_J", "greatest min_fJ over the tolerance box (needs /tolerances)",
       [](const Evaluation& e) { return tol_min_fJ(e).hi; }, nullptr},
    };
    // The geometry a designer thinks in, and a stock list's vendor figures (vendor.cpp).
    const std::vector<FigureDef>& vendor = vendor_figures();
    t.insert(t.end(), vendor.begin(), vendor.end());
    return t;
  }();
  return table;
}

const FigureDef* find_figure(const std::string& name) {
  const auto& t = figure_table();
  const auto it = std::find_if(t.begin(), t.end(), [&](const FigureDef& f) { return name == f.name; });
  return it == t.end() ? nullptr : &*it;
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = names_of(figure_table(), [](const FigureDef& f) { return f.name; });
  return names;
}

namespace {
const FigureDef& row(const std::string& name) {
  const FigureDef* f = find_figure(name);
  if (!f) throw std::invalid_argument("unknown figure " + name);
  return *f;
}
}  // namespace

double figure(const Evaluation& e, const std::string& name) { return row(name).value(e); }

bool figure_has_error(const std::string& name) { return row(name).error != nullptr; }

double figure_error(const Evaluation& e, const std::string& name) {
  const FigureDef& f = row(name);
  return f.error ? f.error(e) : 0.0;
}

std::array<double, 2> figure_interval(const Evaluation& e, const std::string& name) {
  const FigureDef& f = row(name);
  if (f.interval) return f.interval(e);
  const double v = f.value(e);
  return {v, v};
}

}  // namespace springopt
