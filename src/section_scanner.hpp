// The constant-θ sections of the workspace (docs/MODEL.md §6): the feasible y-intervals of
// one section, found constraint by constraint on a y grid with bracketing roots, and the
// feasible samples they record. Internal to the library: src/workspace.cpp integrates the
// sections over θ.
#pragma once

#include "springopt/detail/refinement_limits.hpp"
#include "springopt/workspace.hpp"

#include <array>
#include <vector>

namespace springopt::detail {

// Roots are located to this fraction of the y range: 1e-10 of 60 mm is 6 pm, far below
// any area error that matters; analyse_workspace tightens it where a tight tolerance needs
// it (detail::refinement_tolerances).
constexpr double kYTolRel = detail::kYRootTolRel;

// Every figure a feasible sample contributes to the results is a finite number.
bool finite_figures(const PoseMechanics& pm);

// The eight constraint margins of eqs. (15–17), feasible when ≥ 0:
// x − x_min, x_max − x, l_1 − l_min, l_2 − l_min, T_1 − T_min, T_2 − T_min, T_max − T_1,
// T_max − T_2. At a singular pose the tension margins are −∞ (a singular pose is infeasible).
constexpr int kMargins = 8;
using Margins = std::array<double, kMargins>;

// One constant-θ section of the workspace.
struct Section {
  double len = 0.0;  // Σ (hi − lo) [m]
  double xy = 0.0;   // sec²θ Σ ∫ |y − d| dy over the intervals [m²/rad]
  std::vector<Interval> intervals;
};

// Finds the feasible y-intervals of one section constraint by constraint: each margin is
// sampled on the y grid; every sign change is refined by a bracketing root finder, and
// every interior extremum that the parabola through its three nodes predicts may cross
// zero between nodes is minimised (golden section) to catch thin islands that no grid
// node hits (e.g. where l_2(y) dips just below l_min). The feasible set is the
// intersection of the eight constraint sets. Every feasible pose it meets (grid nodes and
// interval ends) is recorded into the accumulator: min f_J, the extremes, the observer.
class SectionScanner {
 public:
  // The references must outlive the scanner; acc is the accumulator the poses count into.
  SectionScanner(const Joint& j, const Spring& s, const Limits& lim, const SpringOptions& so, int ny,
                 WorkspaceResult* acc, const FeasibleObserver* observer = nullptr)
      : j_(j), s_(s), lim_(lim), so_(so), ny_(ny), acc_(acc), observer_(observer) {}

  // Tolerance of the boundary roots [m]; nominal kYTolRel of the y range until set.
  void set_root_tol(double t) { tol_ = t; }

  // The feasible intervals of the section at θ [rad], sorted and disjoint.
  std::vector<Interval> intervals(double theta);
  // The same with the section's length and first moment; counts one section.
  Section section(double theta);

 private:
  Margins eval(double y);
  double margin(int c, double y);
  std::vector<Interval> constraint_set(int c, const std::vector<double>& ys, const std::vector<Margins>& g,
                                       const std::vector<Interval>& within);
  template <class F>
  double root(F&& fn, double a, double fa, double b, double fb);
  void extremum_roots(int c, double y0, double g0, double y1, double g1, double y2, double g2,
                      std::vector<double>* roots);
  void record(double y);
  void record(const Pose& p, const PoseMechanics& pm);

  const Joint& j_;
  const Spring& s_;
  const Limits& lim_;
  const SpringOptions& so_;
  int ny_;
  WorkspaceResult* acc_;
  const FeasibleObserver* observer_;
  double theta_ = 0.0, tol_ = 0.0;
  std::vector<PoseMechanics> nodes_;  // the section's nodes (parallel to its ys), reused
  PoseScratch scratch_;               // the trigonometry and coil sums of the section's θ (spring.hpp)
};

}  // namespace springopt::detail
