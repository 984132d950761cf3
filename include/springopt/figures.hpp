// The figure table: every scalar figure of an evaluation that a problem can use as an
// objective, a constraint or a selection criterion, with its unit, its definition and its
// error estimate where it has one (docs/FIGURES.md). Adding a figure is one row of the
// table in src/figures.cpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "springopt/evaluate.hpp"

namespace springopt {

struct FigureDef {
  const char* name;
  const char* unit;        ///< SI unit; "1" for ratios and counts
  const char* definition;  ///< one line (docs/FIGURES.md gives the full text)
  double (*value)(const Evaluation&);  ///< NaN where undefined (e.g. an empty workspace)
  /// Absolute error estimate of value (≥ 0), or nullptr when the figure has none: it
  /// then cannot be used in an error-estimate tie or an ε-dominance test.
  double (*error)(const Evaluation&);
  /// The figure's manufacturing-tolerance interval {lo, hi} (docs/TOLERANCES.md), or nullptr
  /// for a figure without one (figure_interval then gives {value, value}).
  std::array<double, 2> (*interval)(const Evaluation&) = nullptr;
};

/// All figures, in a fixed order.
const std::vector<FigureDef>& figure_table();
/// The row of `name`, or nullptr.
const FigureDef* find_figure(const std::string& name);

/// Names of the figures of figure_table(), in its order.
const std::vector<std::string>& figure_names();
/// The figure's value; NaN where undefined. Throws std::invalid_argument for an unknown name.
double figure(const Evaluation& e, const std::string& name);
/// Whether the figure has an error estimate.
bool figure_has_error(const std::string& name);
/// The figure's error estimate; 0 for a figure without one (exact comparison), which is
/// how error-estimate ties treated such figures before the table. Throws for an unknown name.
double figure_error(const Evaluation& e, const std::string& name);
/// The figure's manufacturing-tolerance interval {lo, hi} (docs/TOLERANCES.md): for A_w,
/// A_xy and min_fJ of a design evaluated with /tolerances, {X_tol_lo, X_tol_hi}; NaN for
/// them without; {value, value} for every other figure. Used by the "tolerance" tie.
std::array<double, 2> figure_interval(const Evaluation& e, const std::string& name);

}  // namespace springopt
