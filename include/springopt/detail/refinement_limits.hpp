// Limits of the adaptive θ refinement of the area (docs/MODEL.md §6, "Limits of the
// refinement"): the round-off floor of the absolute tolerance and the root tolerance that
// goes with it. Pure functions; used by src/workspace.cpp.
#pragma once

namespace springopt::detail {

/// Inputs, all from the initial pass of the area computation.
struct RefinementScale {
  double theta_span = 0.0;   ///< θ_max − θ_min [rad]
  double y_range = 0.0;      ///< y_max − y_min [m]
  double y_abs_max = 0.0;    ///< max(|y_min|, |y_max|) [m]
  int max_intervals = 1;     ///< most feasible intervals in one initial section (≥ 1)
  double xy_weight = 0.0;    ///< max over the domain of sec²θ · |y − d| [m]
  double tol_w = 0.0;        ///< absolute tolerance asked of A_w [m·rad]
  double tol_xy = 0.0;       ///< absolute tolerance asked of A_xy [m²]
};

struct RefinementTolerances {
  double y_root = 0.0;    ///< tolerance of every boundary root [m]
  double tol_w = 0.0;     ///< absolute tolerance of A_w after the floor [m·rad]
  double tol_xy = 0.0;    ///< absolute tolerance of A_xy after the floor [m²]
  bool floor_w = false;   ///< tol_w was raised to the floor
  bool floor_xy = false;
};

/// Nominal root tolerance, as a fraction of the y range.
constexpr double kYRootTolRel = 1e-10;
/// Smallest root tolerance, in units of ε·max|y|: Brent's method stops at 4ε|y|, and the
/// margins themselves carry round-off of a few ε of their terms near a root.
constexpr double kYRootTolEps = 64.0;

/// A boundary root is returned within y_root of the true root, so a section length with k
/// intervals (2k ends) is off by at most 2k·y_root, and the Simpson comparison of a panel of
/// width h, |S₂ − S₁| = h/12 |−f_a + 4f_l − 6f_m + 4f_r − f_b|, is then off by at most
/// (16/12)·h·2k·y_root. A panel passes when |S₂ − S₁| ≤ tol·h/span, so round-off alone
/// keeps it from passing unless tol ≥ c·y_root with c = (8/3)·k·span. The root tolerance is
/// therefore the nominal one, tightened where needed so that c·y_root ≤ tol/2 (half the
/// tolerance is left to the rule's own error), but not below kYRootTolEps·ε·max|y|; and the
/// tolerance is raised to 2c·y_root where that floor binds (A_xy alike, with the weight
/// sec²θ·|y − d| on each end).
RefinementTolerances refinement_tolerances(const RefinementScale& s);

/// The integral of one θ panel of width h from its five equally spaced samples f[0..4]
/// (ends, quarter points, midpoint) and its error.
struct PanelEstimate {
  double value = 0.0;
  double error = 0.0;
};
/// smooth (the five sections have one structure): Simpson on the two halves, error
/// |S₂ − S₁|. Otherwise (a change of topology inside the panel, docs/PERFORMANCE.md): the
/// trapezoid over the four sub-intervals, error Σ (h/4)·|f[i+1] − f[i]|/2, a bound whenever f
/// is monotone between neighbouring samples.
PanelEstimate panel_estimate(double h, const double (&f)[5], bool smooth);

}  // namespace springopt::detail
