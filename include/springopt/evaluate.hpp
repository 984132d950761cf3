// One design in one problem: the figures a designer decides by (the `evaluate` command,
// and every design a search evaluates).
#pragma once

#include <limits>
#include <optional>


#include "springopt/problem.hpp"
#include "springopt/workspace.hpp"
#include "springopt/workspace_stats.hpp"

namespace springopt {

struct Evaluation {
  Design design;
  Spring spring;
  WorkspaceResult workspace;
  WorkspaceLoads loads;             ///< extremes over the workspace for the maker's checks
  std::vector<CheckResult> checks;  ///< EN 13906-1 / EN 15800 checks (docs/MANUFACTURABILITY.md)
  std::optional<ToleranceResult> tolerance;  ///< intervals over the tolerance box, if the problem has /tolerances
  WorkspaceStats stats;             ///< f_J mean and percentile, θ and y range (docs/FIGURES.md)
  /// Stock-list parts: the vendor's published figures checked against the model
  /// (published_rate, docs/CATALOGUES.md); empty for other designs.
  std::vector<CheckResult> vendor_checks;
  /// [kg]; NaN without a density. n_t is the row's total coils where a stock list gives
  /// them, else n + checks.end_coils (spring_mass).
  double mass = std::numeric_limits<double>::quiet_NaN();
  double timing_s = -1.0;  ///< wall time of the evaluation [s]
};

/// Validates the design against the problem (InputError naming `where`), then analyses
/// the workspace with the problem's model options.
Evaluation evaluate_design(const Problem& p, const Design& d, const std::string& where = "--design");

/// Wire mass ρ π r² · 2π R · n_t [kg], n_t = n + checks.end_coils, or `n_total` where a
/// stock list gives the part's total coils; the density is the material catalogue's, else the
/// tensile-strength table's; NaN when neither gives one.
double spring_mass(const Problem& p, const Spring& s, int material_id,
                   std::optional<double> n_total = std::nullopt);


}  // namespace springopt
