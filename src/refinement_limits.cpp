#include "springopt/detail/refinement_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace springopt::detail {

RefinementTolerances refinement_tolerances(const RefinementScale& s) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double c = 8.0 / 3.0 * std::max(1, s.max_intervals) * s.theta_span;  // [rad]
  const double cxy = c * s.xy_weight;                                       // [rad·m]
  const double y_min_tol = kYRootTolEps * eps * s.y_abs_max;
  double y = kYRootTolRel * s.y_range;
  if (c > 0.0) y = std::min(y, s.tol_w / (2.0 * c));
  if (cxy > 0.0) y = std::min(y, s.tol_xy / (2.0 * cxy));
  RefinementTolerances t;
  t.y_root = std::max(y, y_min_tol);
  // The floor binds only when y_root was clamped at y_min_tol; the factor keeps the rounding
  // of tol/(2c)·2c from counting as a floor.
  const double w_floor = 2.0 * c * t.y_root, xy_floor = 2.0 * cxy * t.y_root;
  t.floor_w = w_floor > s.tol_w * (1.0 + 1e-9);
  t.floor_xy = xy_floor > s.tol_xy * (1.0 + 1e-9);
  t.tol_w = t.floor_w ? w_floor : s.tol_w;
  t.tol_xy = t.floor_xy ? xy_floor : s.tol_xy;
  return t;
}

PanelEstimate panel_estimate(double h, const double (&f)[5], bool smooth) {
  PanelEstimate e;
  if (smooth) {
    auto simpson = [](double w, double f0, double f1, double f2) { return w / 6.0 * (f0 + 4.0 * f1 + f2); };
    const double whole = simpson(h, f[0], f[2], f[4]);
    e.value = simpson(h / 2, f[0], f[1], f[2]) + simpson(h / 2, f[2], f[3], f[4]);
    e.error = std::abs(e.value - whole);
    return e;
  }
  const double q = 0.25 * h;
  for (int i = 0; i < 4; ++i) {
    e.value += 0.5 * q * (f[i] + f[i + 1]);
    e.error += 0.5 * q * std::abs(f[i + 1] - f[i]);
  }
  return e;
}

}  // namespace springopt::detail
