#include "springopt/workspace.hpp"
#include "springopt/valid.hpp"
#include "springopt/detail/refinement_limits.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace springopt {

// Every test is written so that a NaN fails it (`!(v >= lo)`): a pose whose figures are not
// numbers is never feasible (issue 15: absurd inputs gave NaN tensions called feasible).
Reason classify(const Limits& lim, const PoseMechanics& pm) {
  const Pose p = pm.kin.pose;
  if (!(p.y >= lim.y_min && p.y <= lim.y_max && p.theta >= lim.theta_min && p.theta <= lim.theta_max))
    return Reason::outside_range;
  if (pm.kin.singular) return Reason::singular;
  if (!(pm.kin.x >= lim.x_min)) return Reason::x_below_min;
  if (!(pm.kin.x <= lim.x_max)) return Reason::x_above_max;
  if (!(pm.kin.l[0] >= lim.l_min && pm.kin.l[1] >= lim.l_min)) return Reason::cable_too_short;
  if (!(pm.T.x() >= lim.T_min && pm.T.y() >= lim.T_min)) return Reason::tension_below_min;
  if (!(pm.T.x() <= lim.T_max && pm.T.y() <= lim.T_max)) return Reason::tension_above_max;
  return Reason::feasible;
}

namespace {

// Roots are located to this fraction of the y range: 1e-10 of 60 mm is 6 pm, far below
// any area error that matters; analyse_workspace tightens it where a tight tolerance needs
// it (detail::refinement_tolerances).
constexpr double kYTolRel = detail::kYRootTolRel;

double abs_moment(double y, double d) { return 0.5 * (y - d) * std::abs(y - d); }  // ∫|y−d| dy

// The eight constraint margins of eqs. (15–17), feasible when ≥ 0:
// x − x_min, x_max − x, l_1 − l_min, l_2 − l_min, T_1 − T_min, T_2 − T_min, T_max − T_1,
// T_max − T_2. At a singular pose the tension margins are −∞ (a singular pose is infeasible).
constexpr int kMargins = 8;
using Margins = std::array<double, kMargins>;

constexpr int kKinematicMargins = 4;  // the first four need the kinematics only

// Margin c < kKinematicMargins of a kinematic state.
double kinematic_margin(const Limits& lim, const Kinematics& k, int c) {
  switch (c) {
    case 0: return k.x - lim.x_min;
    case 1: return lim.x_max - k.x;
    case 2: return k.l[0] - lim.l_min;
    default: return k.l[1] - lim.l_min;
  }
}

Margins margins(const Limits& lim, const PoseMechanics& pm) {
  const double inf = std::numeric_limits<double>::infinity();
  const bool sing = pm.kin.singular;
  Margins m;
  for (int c = 0; c < kKinematicMargins; ++c) m[c] = kinematic_margin(lim, pm.kin, c);
  m[4] = sing ? -inf : pm.T.x() - lim.T_min;
  m[5] = sing ? -inf : pm.T.y() - lim.T_min;
  m[6] = sing ? -inf : lim.T_max - pm.T.x();
  m[7] = sing ? -inf : lim.T_max - pm.T.y();
  return m;
}

// Every figure a feasible sample contributes to the results is a finite number.
bool finite_figures(const PoseMechanics& pm) {
  return std::isfinite(pm.kin.x) && std::isfinite(pm.kin.l[0]) && std::isfinite(pm.kin.l[1]) && pm.T.allFinite() &&
         pm.f.vec().allFinite() && std::isfinite(pm.joint.f) && std::isfinite(pm.spring.f);
}

// Sorted intersection of two sorted lists of disjoint intervals.
std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> out;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Interval& lo = b[j].lo > a[i].lo ? b[j] : a[i];  // the later end bounds the intersection
    const Interval& hi = b[j].hi < a[i].hi ? b[j] : a[i];
    if (hi.hi > lo.lo) out.push_back({lo.lo, hi.hi, lo.lo_by, hi.hi_by});
    (a[i].hi < b[j].hi ? i : j)++;
  }
  return out;
}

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
// intersection of the eight constraint sets.
class SectionScanner {
 public:
  SectionScanner(const Joint& j, const Spring& s, const Limits& lim, const SpringOptions& so,
                 int ny, WorkspaceResult* acc, const FeasibleObserver* observer = nullptr)
      : j_(j), s_(s), lim_(lim), so_(so), ny_(ny), acc_(acc), observer_(observer) {}

  // Tolerance of the boundary roots [m]; nominal kYTolRel of the y range until set.
  void set_root_tol(double t) { tol_ = t; }

  std::vector<Interval> intervals(double theta) {
    theta_ = theta;
    const double h = (lim_.y_max - lim_.y_min) / ny_;
    if (!(tol_ > 0.0)) tol_ = kYTolRel * (lim_.y_max - lim_.y_min);
    std::vector<double> ys;
    std::vector<Margins> g;
    ys.reserve(ny_ + 8);
    g.reserve(ny_ + 8);
    nodes_.clear();  // the nodes' mechanics: a feasible node's sample needs only its stiffness
    double det_prev = 0.0;
    for (int i = 0; i <= ny_; ++i) {
      const double y = i == ny_ ? lim_.y_max : lim_.y_min + i * h;
      const PoseMechanics pm = evaluate_pose(j_, s_, so_, Pose{y, theta}, false, scratch_);
      ++acc_->poses_evaluated;
      const double det = pm.kin.A.determinant();
      if (i > 0 && (det >= 0.0) != (det_prev >= 0.0)) {
        // A singular pose between the nodes is a pole of the tensions: the tension margins
        // change sign there without a root. Nodes just either side of it keep every sign
        // change visible to the scan below.
        const double yp =
            root([&](double yy) { return kinematics(j_.geometry, {yy, theta}, scratch_).A.determinant(); },
                 ys.back(), det_prev, y, det);
        const double delta = 1e3 * tol_;
        for (double yy : {yp - delta, yp + delta})
          if (yy > ys.back() && yy < y) {
            ys.push_back(yy);
            nodes_.push_back(evaluate_pose(j_, s_, so_, Pose{yy, theta}, false, scratch_));
            ++acc_->poses_evaluated;
            g.push_back(margins(lim_, nodes_.back()));
          }
      }
      ys.push_back(y);
      nodes_.push_back(pm);
      g.push_back(margins(lim_, pm));
      det_prev = det;
    }
    std::vector<Interval> feasible{{lim_.y_min, lim_.y_max}};
    for (int c = 0; c < kMargins && !feasible.empty(); ++c)
      feasible = intersect(feasible, constraint_set(c, ys, g, feasible));
    for (const Interval& iv : feasible) {  // the extremes of the feasible set count too
      record(iv.lo);
      record(iv.hi);
    }
    for (size_t i = 0; i < ys.size(); ++i)  // all_of, not min_element: NaN compares false
      if (std::all_of(g[i].begin(), g[i].end(), [](double v) { return v >= 0.0; })) {
        add_joint_stiffness(j_, Pose{ys[i], theta}, &nodes_[i], scratch_);
        record(Pose{ys[i], theta}, nodes_[i]);
      }
    return feasible;
  }

  Section section(double theta) {
    ++acc_->sections_evaluated;
    Section sec;
    sec.intervals = intervals(theta);
    const double c = std::cos(theta);
    for (const Interval& iv : sec.intervals) {
      sec.len += iv.hi - iv.lo;
      sec.xy += (abs_moment(iv.hi, j_.geometry.d) - abs_moment(iv.lo, j_.geometry.d)) / (c * c);
    }
    return sec;
  }

 private:
  Margins eval(double y) {
    ++acc_->poses_evaluated;
    return margins(lim_, evaluate_pose(j_, s_, so_, Pose{y, theta_}, false, scratch_));
  }
  // One margin at (y, θ). The x and cable-length margins need the kinematics only.
  double margin(int c, double y) {
    if (c >= kKinematicMargins) return eval(y)[c];
    return kinematic_margin(lim_, kinematics(j_.geometry, Pose{y, theta_}, scratch_), c);
  }
  auto margin_fn(int c) {
    return [this, c](double y) { return margin(c, y); };
  }

  // {y : g_c(y) ≥ 0} over the domain, from the samples g[i][c] at ys[i].
  // Only what lies inside `within` (the set of the constraints before c) matters: a sign
  // change outside it gets a stand-in root at its bracket's midpoint (keeping the parity of
  // the crossings) instead of being refined.
  std::vector<Interval> constraint_set(int c, const std::vector<double>& ys,
                                       const std::vector<Margins>& g, const std::vector<Interval>& within) {
    auto overlaps = [&](double a, double b) {
      for (const Interval& iv : within)
        if (iv.lo < b && iv.hi > a) return true;
      return false;
    };
    std::vector<double> roots;
    const int n = static_cast<int>(ys.size());
    for (int i = 1; i < n; ++i) {
      const double g0 = g[i - 1][c], g1 = g[i][c];
      if ((g0 >= 0.0) != (g1 >= 0.0))
        roots.push_back(overlaps(ys[i - 1], ys[i]) ? root(margin_fn(c), ys[i - 1], g0, ys[i], g1)
                                                   : 0.5 * (ys[i - 1] + ys[i]));
      if (i + 1 < n && overlaps(ys[i - 1], ys[i + 1]))
        extremum_roots(c, ys[i - 1], g0, ys[i], g1, ys[i + 1], g[i + 1][c], &roots);
    }
    std::sort(roots.begin(), roots.end());
    std::vector<Interval> out;
    bool inside = g[0][c] >= 0.0;
    double start = ys[0];
    int start_by = -1;  // the domain edge
    for (double r : roots) {
      if (inside) out.push_back({start, r, start_by, c});
      inside = !inside;
      start = r;
      start_by = c;
    }
    if (inside) out.push_back({start, ys[n - 1], start_by, -1});
    return out;
  }

  // Brent's method (inverse quadratic interpolation, secant and bisection steps; Brent
  // 1973, ch. 4) on a bracket [a, b] where g changes sign, with g ≥ 0 counted as the
  // feasible sign. Robust at the poles of the tension margins next to a singular pose:
  // a non-finite value forces a bisection step. Returns the bracket end where g ≥ 0,
  // within tol_ of the root.
  template <class F>
  double root(F&& fn, double a, double fa, double b, double fb) {
    auto pos = [](double v) { return v >= 0.0; };
    double c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < 200; ++it) {
      if (pos(fb) == pos(fc)) {
        c = a, fc = fa;
        d = e = b - a;
      }
      if (std::abs(fc) < std::abs(fb)) {
        a = b, b = c, c = a;
        fa = fb, fb = fc, fc = fa;
      }
      const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * tol_;
      const double xm = 0.5 * (c - b);
      if (std::abs(xm) <= tol1 || fb == 0.0) break;
      const bool finite = std::isfinite(fa) && std::isfinite(fb) && std::isfinite(fc);
      if (finite && std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
        const double s = fb / fa;
        double p, q;
        if (a == c) {
          p = 2.0 * xm * s;
          q = 1.0 - s;
        } else {
          const double qq = fa / fc, r = fb / fc;
          p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
          q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
        }
        if (p > 0.0) q = -q;
        p = std::abs(p);
        if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
          e = d;
          d = p / q;
        } else {
          d = xm;
          e = d;
        }
      } else {
        d = xm;
        e = d;
      }
      a = b, fa = fb;
      b += std::abs(d) > tol1 ? d : std::copysign(tol1, xm);
      fb = fn(b);
    }
    return pos(fb) ? b : c;  // the end on the feasible side of this constraint
  }

  // An interior discrete minimum with all three samples ≥ 0 (or maximum with all < 0)
  // may hide two roots between the nodes; the parabola through the three samples says
  // whether that is plausible, and a golden-section search settles it.
  void extremum_roots(int c, double y0, double g0, double y1, double g1, double y2, double g2,
                      std::vector<double>* roots) {
    const bool low = g0 >= 0.0 && g1 >= 0.0 && g2 >= 0.0 && g1 < g0 && g1 <= g2;
    const bool high = g0 < 0.0 && g1 < 0.0 && g2 < 0.0 && g1 > g0 && g1 >= g2;
    if (!(low || high) || !std::isfinite(g0 + g1 + g2)) return;
    const double s = low ? 1.0 : -1.0;  // minimise s·g
    // Newton form p(y) = g0 + d1 (y − y0) + curv (y − y0)(y − y1), vertex where p' = 0.
    const double d1 = (g1 - g0) / (y1 - y0), d2 = (g2 - g1) / (y2 - y1);
    const double curv = (d2 - d1) / (y2 - y0);
    if (!(s * curv > 0.0)) return;
    const double yv = 0.5 * (y0 + y1) - d1 / (2.0 * curv);
    const double pred = s * (g0 + d1 * (yv - y0) + curv * (yv - y0) * (yv - y1));
    if (pred > 0.5 * s * g1) return;  // the extremum stays well clear of zero
    // Golden section on s·g over [y0, y2].
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = y0, b = y2;
    double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
    double f1 = s * margin(c, x1), f2 = s * margin(c, x2);
    for (int it = 0; it < 200 && b - a > 1e-6 * (y2 - y0); ++it) {
      if (f1 < 0.0 || f2 < 0.0) break;  // crossed: a bracket exists
      if (f1 < f2) {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - phi * (b - a), f1 = s * margin(c, x1);
      } else {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + phi * (b - a), f2 = s * margin(c, x2);
      }
    }
    const double xm = f1 < f2 ? x1 : x2, fm = std::min(f1, f2);
    if (fm >= 0.0) return;
    roots->push_back(root(margin_fn(c), y0, g0, xm, s * fm));
    roots->push_back(root(margin_fn(c), xm, s * fm, y2, g2));
  }

  // A feasible pose: updates min f_J and the extremes over the workspace.
  void record(double y) {
    const Pose p{y, theta_};
    const PoseMechanics pm = evaluate_pose(j_, s_, so_, p, true, scratch_);
    ++acc_->poses_evaluated;
    record(p, pm);
  }
  // The same for a pose already evaluated with its stiffness (a grid node: not counted again).
  void record(const Pose& p, const PoseMechanics& pm) {
    // An interval end is feasible by construction up to the root tolerance; a pose whose
    // figures are not all finite is not a sample of the workspace at all.
    if (pm.kin.singular || !finite_figures(pm)) return;
    ++acc_->feasible_samples;
    if (!(pm.joint.f >= acc_->min_fJ)) {  // also replaces the initial NaN
      acc_->min_fJ = pm.joint.f;
      acc_->min_fJ_pose = p;
    }
    acc_->y_feasible_min = std::fmin(acc_->y_feasible_min, p.y);
    acc_->max_compression_force = std::fmax(acc_->max_compression_force, -pm.f.y);
    acc_->max_tension = std::fmax(acc_->max_tension, pm.T.maxCoeff());
    if (observer_ && *observer_) (*observer_)(pm);
  }

  const Joint& j_;
  const Spring& s_;
  const Limits& lim_;
  const SpringOptions& so_;
  int ny_;
  WorkspaceResult* acc_;
  const FeasibleObserver* observer_;
  double theta_ = 0.0, tol_ = 0.0;
  std::vector<PoseMechanics> nodes_;  // the section's nodes (parallel to its ys), reused
  PoseScratch scratch_;  // the trigonometry and coil sums of the section's θ (spring.hpp)
};

// The structure of a section: how many feasible intervals, and which constraint (or the
// domain edge) bounds each end. Where it changes along θ an island opens or closes, or the
// active constraint of an end changes: the section length has a kink, a jump or an infinite
// slope there, and Simpson's error model does not hold (docs/PERFORMANCE.md, issue 13).
bool same_structure(const Section& a, const Section& b) {
  if (a.intervals.size() != b.intervals.size()) return false;
  for (std::size_t i = 0; i < a.intervals.size(); ++i)
    if (a.intervals[i].lo_by != b.intervals[i].lo_by || a.intervals[i].hi_by != b.intervals[i].hi_by) return false;
  return true;
}

// Adaptive Simpson over θ for both section integrands. The error of a panel is taken as
// |S_2 − S_1| itself, not a Richardson fraction of it: sections have kinks where the
// active constraint changes and square-root behaviour where an island opens, so the
// rule's order is not known there and /15 (or /3 for O(h²)) would be optimistic. A panel
// whose sections differ in their number of intervals holds such a change of topology and
// gets the trapezoid with a bound instead (docs/PERFORMANCE.md, issue 13).
class ThetaIntegrator {
 public:
  // floor: the tolerances were raised to the round-off floor; budget: the most sections
  // the design may use (0 = none); res counts sections and final panels.
  ThetaIntegrator(SectionScanner& scan, double tol_w, double tol_xy, bool floor, double span, int max_depth,
                  std::int64_t budget, WorkspaceResult* res)
      : scan_(scan), tol_w_(tol_w), tol_xy_(tol_xy), floor_(floor), span_(span), max_depth_(max_depth),
        budget_(budget), res_(res) {}

  // The two sections of a panel's children are reserved when the panel splits, so the
  // budget is never exceeded: a panel splits only if its children's four sections fit
  // besides those still reserved for panels waiting their turn.
  void panel(double a, double b, const Section& fa, const Section& fm, const Section& fb,
             int depth) {
    reserved_ -= 2;  // this panel's two sections, reserved by its parent or by start()
    const double m = 0.5 * (a + b);
    const Section fl = scan_.section(0.5 * (a + m));
    const Section fr = scan_.section(0.5 * (m + b));
    const double h = b - a;
    // One structure in all five sections (the same intervals, each end bounded by the same
    // constraint): Simpson and |S2 − S1|; else the trapezoid and its monotone bound
    // (detail::panel_estimate).
    const bool smooth = same_structure(fa, fl) && same_structure(fa, fm) && same_structure(fa, fr) &&
                        same_structure(fa, fb);
    const auto w = detail::panel_estimate(h, {fa.len, fl.len, fm.len, fr.len, fb.len}, smooth);
    const auto xy = detail::panel_estimate(h, {fa.xy, fl.xy, fm.xy, fr.xy, fb.xy}, smooth);
    const double two_w = w.value, err_w = w.error, two_xy = xy.value, err_xy = xy.error;
    const double share = h / span_;
    const bool met = err_w <= tol_w_ * share && err_xy <= tol_xy_ * share;
    const bool over = budget_ > 0 && res_->sections_evaluated + reserved_ + 4 > budget_;
    if (met || depth >= max_depth_ || over) {
      area_w += two_w;
      area_xy += two_xy;
      error_w += err_w;
      error_xy += err_xy;
      ++(met ? (floor_ ? res_->panels_at_floor : res_->panels_at_tolerance)
             : depth >= max_depth_ ? res_->panels_at_depth : res_->panels_at_budget);
      return;
    }
    reserved_ += 4;
    panel(a, m, fa, fl, fm, depth + 1);
    panel(m, b, fm, fr, fb, depth + 1);
  }

  // Reserves the two sections of each of the `panels` initial panels.
  void start(int panels) { reserved_ = 2LL * panels; }

  double area_w = 0.0, area_xy = 0.0, error_w = 0.0, error_xy = 0.0;

 private:
  SectionScanner& scan_;
  double tol_w_, tol_xy_;
  bool floor_;
  double span_;
  int max_depth_;
  std::int64_t budget_;
  WorkspaceResult* res_;
  std::int64_t reserved_ = 0;
};

// Local refinement of the sampled minimum of f_J: a compass search in (y, θ) from the best
// sample over the eight neighbours at the grid's step, halving the step when none is a
// feasible improvement, down to the root tolerance. Moves only to feasible poses with a
// lower f_J, so it can only lower the minimum (it finds minima between samples, e.g. along
// a slanted boundary); a minimum at a corner of the domain stays where it is.
void refine_min_fJ(const Joint& j, const Spring& s, const Limits& lim, const SpringOptions& so,
                   const WorkspaceOptions& wo, WorkspaceResult* res) {
  if (!std::isfinite(res->min_fJ)) return;
  const double yr = lim.y_max - lim.y_min, tr = lim.theta_max - lim.theta_min;
  double sy = yr / wo.ny, st = tr / (2.0 * wo.ntheta);
  Pose best = res->min_fJ_pose;
  double f_best = res->min_fJ;
  const int dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  PoseScratch scratch;  // neighbours share y or θ with the pose before them
  for (int guard = 0; guard < 2000 && sy > kYTolRel * yr; ++guard) {
    bool moved = false;
    for (const auto& d : dirs) {
      const Pose q{std::clamp(best.y + d[0] * sy, lim.y_min, lim.y_max),
                   std::clamp(best.theta + d[1] * st, lim.theta_min, lim.theta_max)};
      const PoseMechanics pm = evaluate_pose(j, s, so, q, true, scratch);
      ++res->poses_evaluated;
      // An improvement must exceed round-off, or the search would wander along a plateau.
      if (classify(lim, pm) == Reason::feasible && finite_figures(pm) && pm.joint.f < f_best * (1.0 - 1e-12)) {
        best = q, f_best = pm.joint.f, moved = true;
        break;
      }
    }
    if (!moved) sy *= 0.5, st *= 0.5;
  }
  res->min_fJ = f_best;
  res->min_fJ_pose = best;
}

// The inputs of the round-off floor of the tolerance and of the root tolerance
// (detail/refinement_limits.hpp), from estimates of A_w and A_xy; a floor of 1e-9 of the
// domain keeps an empty workspace from demanding infinite refinement.
detail::RefinementScale refinement_scale(const Joint& j, const Limits& lim, double rel_tol, double est_w,
                                         double est_xy, std::size_t most_intervals) {
  detail::RefinementScale sc;
  sc.theta_span = lim.theta_max - lim.theta_min;
  sc.y_range = lim.y_max - lim.y_min;
  sc.y_abs_max = std::max(std::abs(lim.y_min), std::abs(lim.y_max));
  sc.max_intervals = static_cast<int>(std::min<std::size_t>(most_intervals, 1 << 20));
  const double c_min = std::cos(std::max(std::abs(lim.theta_min), std::abs(lim.theta_max)));
  sc.xy_weight = std::max(std::abs(lim.y_min - j.geometry.d), std::abs(lim.y_max - j.geometry.d)) / (c_min * c_min);
  const double floor = 1e-9 * sc.theta_span * sc.y_range;
  sc.tol_w = rel_tol * std::max(est_w, floor);
  sc.tol_xy = rel_tol * std::max(est_xy, floor);
  return sc;
}

// The coarse pass (WorkspaceOptions::coarse): the sections of ntheta/kCoarseDivisor initial
// panels, their θ computed as analyse_workspace computes its own (i·h and (i + ½)·h with h a
// power-of-2 multiple of its step, so bit for bit the same), the trapezoid over them and
// the monotone bound Σ g·|Δf|/2 as the error.
WorkspaceResult coarse_pass(const Joint& j, const Limits& lim, const WorkspaceOptions& wopt, SectionScanner& scan,
                            WorkspaceResult& res) {
  res.coarse = true;
  const double span = lim.theta_max - lim.theta_min;
  const int np = wopt.ntheta / kCoarseDivisor;
  const double h = span / np;
  std::vector<Section> secs(2 * np + 1);
  for (int i = 0; i <= np; ++i) secs[2 * i] = scan.section(i == np ? lim.theta_max : lim.theta_min + i * h);
  for (int i = 0; i < np; ++i) secs[2 * i + 1] = scan.section(lim.theta_min + (i + 0.5) * h);
  double area_w = 0.0, area_xy = 0.0, err_w = 0.0, err_xy = 0.0;
  std::size_t most_intervals = 1;
  for (std::size_t i = 0; i + 1 < secs.size(); ++i) {
    const double g = 0.5 * h;
    area_w += 0.5 * g * (secs[i].len + secs[i + 1].len);
    area_xy += 0.5 * g * (secs[i].xy + secs[i + 1].xy);
    err_w += 0.5 * g * std::abs(secs[i + 1].len - secs[i].len);
    err_xy += 0.5 * g * std::abs(secs[i + 1].xy - secs[i].xy);
  }
  for (const Section& sec : secs) most_intervals = std::max(most_intervals, sec.intervals.size());
  res.A_w = area_w, res.A_xy = area_xy, res.A_w_error = err_w, res.A_xy_error = err_xy;
  // Would the full analysis tighten its roots? Its rule at these areas and 4× the intervals
  // (its initial pass has 4× the sections).
  const detail::RefinementTolerances tt = detail::refinement_tolerances(
      refinement_scale(j, lim, wopt.area_rel_tol, area_w, area_xy, 4 * most_intervals));
  res.nominal_roots = !(tt.y_root < kYTolRel * (lim.y_max - lim.y_min));
  res.A_w_tol = err_w;  // what this pass delivers: it aims at no tolerance
  res.y_root_tol = kYTolRel * (lim.y_max - lim.y_min);
  return res;
}

}  // namespace

std::vector<Interval> feasible_intervals(const Joint& j, const Spring& s, const Limits& lim,
                                         const SpringOptions& sopt, double theta, int ny,
                                         std::int64_t* poses) {
  WorkspaceResult acc;
  SectionScanner scan(j, s, lim, sopt, ny, &acc);
  auto out = scan.intervals(theta);
  if (poses) *poses += acc.poses_evaluated;
  return out;
}

WorkspaceResult analyse_workspace(const Joint& j, const Spring& s, const Limits& lim,
                                  const SpringOptions& sopt, const WorkspaceOptions& wopt,
                                  const FeasibleObserver& observer) {
  require_valid(j, "analyse_workspace", "joint");
  require_valid(s, "analyse_workspace", "spring");
  require_valid(lim, "analyse_workspace", "limits");
  require_valid(sopt, "analyse_workspace", "spring options");
  require_valid(wopt, "analyse_workspace", "workspace options");
  WorkspaceResult res;
  SectionScanner scan(j, s, lim, sopt, wopt.ny, &res, &observer);
  if (wopt.coarse) return coarse_pass(j, lim, wopt, scan, res);
  const double span = lim.theta_max - lim.theta_min;
  const int np = wopt.ntheta;
  const double h = span / np;
  std::vector<Section> ends(np + 1), mids(np);
  auto initial_pass = [&] {
    for (int i = 0; i <= np; ++i) ends[i] = scan.section(i == np ? lim.theta_max : lim.theta_min + i * h);
    for (int i = 0; i < np; ++i) mids[i] = scan.section(lim.theta_min + (i + 0.5) * h);
  };
  initial_pass();
  // Coarse Simpson estimate sets the absolute tolerances; a floor of 1e-9 of the domain
  // keeps an empty workspace from demanding infinite refinement.
  double est_w = 0.0, est_xy = 0.0;
  std::size_t most_intervals = 1;
  for (int i = 0; i < np; ++i) {
    est_w += h / 6.0 * (ends[i].len + 4.0 * mids[i].len + ends[i + 1].len);
    est_xy += h / 6.0 * (ends[i].xy + 4.0 * mids[i].xy + ends[i + 1].xy);
  }
  for (const auto* v : {&ends, &mids})
    for (const Section& sec : *v) most_intervals = std::max(most_intervals, sec.intervals.size());
  const detail::RefinementScale sc = refinement_scale(j, lim, wopt.area_rel_tol, est_w, est_xy, most_intervals);
  const detail::RefinementTolerances tt = detail::refinement_tolerances(sc);
  if (tt.y_root < kYTolRel * sc.y_range) {  // the initial pass again, at the tighter roots
    scan.set_root_tol(tt.y_root);
    initial_pass();
  }
  res.A_w_tol = tt.tol_w;
  res.y_root_tol = tt.y_root;
  ThetaIntegrator integ(scan, tt.tol_w, tt.tol_xy, tt.floor_w || tt.floor_xy, span, wopt.max_depth,
                        wopt.max_sections, &res);
  integ.start(np);
  for (int i = 0; i < np; ++i) {
    const double a = lim.theta_min + i * h, b = i + 1 == np ? lim.theta_max : a + h;
    integ.panel(a, b, ends[i], mids[i], ends[i + 1], 0);
  }
  res.A_w = integ.area_w;
  res.A_xy = integ.area_xy;
  res.A_w_error = integ.error_w;
  res.A_xy_error = integ.error_xy;
  refine_min_fJ(j, s, lim, sopt, wopt, &res);
  return res;
}

std::vector<MapRow> workspace_map(const Joint& j, const Spring& s, const Limits& lim,
                                  const SpringOptions& sopt, int ny, int ntheta) {
  require_valid(j, "workspace_map", "joint");
  require_valid(s, "workspace_map", "spring");
  require_valid(lim, "workspace_map", "limits");
  require_valid(sopt, "workspace_map", "spring options");
  if (ny < 1 || ntheta < 1 || ny > 100000 || ntheta > 100000)
    throw std::invalid_argument("workspace_map: ny and ntheta must be in [1, 100000]");
  std::vector<MapRow> rows;
  rows.reserve(static_cast<size_t>(ny + 1) * (ntheta + 1));
  PoseScratch scratch;  // y fastest: one θ per row of the grid
  for (int it = 0; it <= ntheta; ++it) {
    const double th = lim.theta_min + (lim.theta_max - lim.theta_min) * it / ntheta;
    for (int iy = 0; iy <= ny; ++iy) {
      const double y = lim.y_min + (lim.y_max - lim.y_min) * iy / ny;
      MapRow row{Pose{y, th}, evaluate_pose(j, s, sopt, Pose{y, th}, true, scratch), Reason::feasible};
      row.reason = classify(lim, row.mech);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace springopt
