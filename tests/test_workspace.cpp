// Workspace (docs/MODEL.md §5): classification, the area against exact integrals where the
// boundary is known in closed form, convergence with its error estimate, and the paper's
// design and a spring too soft to keep the cables taut.
#include <gtest/gtest.h>

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>

#include "paper_fixture.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;
using springopt::testing::paper_choice;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;
using springopt::testing::paper_spring;

namespace {

// Integrates f over [a, b] to ~1e-13 with GSL's adaptive Gauss–Kronrod (QAGS), as an
// independent reference for the area along θ.
template <class F>
double integrate(F f, double a, double b) {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
  gsl_function g;
  g.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
  g.params = &f;
  double result = 0.0, err = 0.0;
  gsl_integration_qags(&g, a, b, 0.0, 1e-13, 1000, w, &result, &err);
  gsl_integration_workspace_free(w);
  return result;
}

// Limits that no spring can violate except through x: tensions, lengths unbounded.
Limits only_x_limits() {
  Limits lim = paper_limits();
  lim.T_min = -1e30;
  lim.T_max = 1e30;
  lim.l_min = 0.0;
  return lim;
}

}  // namespace

TEST(Workspace, ClassifyNamesTheFirstViolatedRule) {
  const Limits lim = paper_limits();
  PoseMechanics pm;
  pm.kin.pose = {0.06, -0.5};
  pm.kin.x = 0.02;
  pm.kin.l = {0.05, 0.05};
  pm.T = Vec2(10.0, 20.0);
  EXPECT_EQ(classify(lim, pm), Reason::feasible);
  auto with = [&](auto change) {
    PoseMechanics q = pm;
    change(q);
    return classify(lim, q);
  };
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.pose.y = 0.1; }), Reason::outside_range);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.pose.theta = 0.1; }), Reason::outside_range);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.singular = true; }), Reason::singular);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.x = -1e-9; }), Reason::x_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.x = 0.081; }), Reason::x_above_max);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.l[1] = 0.009; }), Reason::cable_too_short);
  EXPECT_EQ(with([](PoseMechanics& q) { q.T.x() = 0.5; }), Reason::tension_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.T.y() = -3.0; }), Reason::tension_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.T.y() = 301.0; }), Reason::tension_above_max);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.x = 0.09; q.T.x() = 400.0; }), Reason::x_above_max);
}

TEST(Workspace, AreaWithOnlyTheXLimitMatchesTheExactIntegral) {
  // Feasible where y − d ≤ x_max / tan|θ|: the section length is known in closed form,
  // with a kink where the boundary leaves the y range, so both areas have exact values.
  const Joint j = paper_joint();
  const Limits lim = only_x_limits();
  const double d = j.geometry.d;
  auto ytop = [&](double th) {
    const double t = -std::tan(th);
    return t <= 0.0 ? lim.y_max : std::clamp(d + lim.x_max / t, lim.y_min, lim.y_max);
  };
  const double exact_w = integrate([&](double th) { return ytop(th) - lim.y_min; }, lim.theta_min, lim.theta_max);
  const double exact_xy = integrate(
      [&](double th) {
        const double c = std::cos(th), yt = ytop(th);
        return ((yt - d) * (yt - d) - (lim.y_min - d) * (lim.y_min - d)) / (2 * c * c);
      },
      lim.theta_min, lim.theta_max);
  const WorkspaceResult r = analyse_workspace(j, paper_choice(), lim, {}, {});
  EXPECT_LE(std::abs(r.A_w - exact_w), r.A_w_error + 1e-12);
  EXPECT_LE(std::abs(r.A_xy - exact_xy), r.A_xy_error + 1e-12);
  EXPECT_LT(std::abs(r.A_w - exact_w) / exact_w, 1e-4);
  EXPECT_LT(std::abs(r.A_xy - exact_xy) / exact_xy, 1e-4);
}

TEST(Workspace, WholeDomainFeasibleGivesTheRectangle) {
  Limits lim = only_x_limits();
  lim.x_min = -1e3;
  lim.x_max = 1e3;
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_choice(), lim, {}, {});
  const double rect = (lim.theta_max - lim.theta_min) * (lim.y_max - lim.y_min);
  EXPECT_NEAR(r.A_w, rect, 1e-9 * rect);
  // A_xy = ∫∫ (y − d) sec²θ = (tan θ_max − tan θ_min) [(y − d)²/2]  (y > d throughout).
  const double d = 0.025;
  const double axy = (std::tan(lim.theta_max) - std::tan(lim.theta_min)) *
                     0.5 * ((lim.y_max - d) * (lim.y_max - d) - (lim.y_min - d) * (lim.y_min - d));
  EXPECT_NEAR(r.A_xy, axy, 1e-4 * axy);
  EXPECT_LE(std::abs(r.A_xy - axy), r.A_xy_error + 1e-12);
}

TEST(Workspace, SweptAreaCountsBothSidesOfThePivot) {
  // A domain reaching below the pivot (y_min < d): the platform centre sweeps
  // ∫∫ |y − d| sec²θ dθ dy = (tan θ_max − tan θ_min) [G(y_max) − G(y_min)] with
  // G(y) = (y − d)|y − d|/2. Bug caught: the weight (y − d)²/2, right only above the pivot.
  Limits lim = only_x_limits();
  lim.x_min = -1e3;
  lim.x_max = 1e3;
  lim.y_min = 0.015;
  const double d = paper_joint().geometry.d;
  ASSERT_LT(lim.y_min, d);
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_choice(), lim, {}, {});
  auto G = [&](double y) { return 0.5 * (y - d) * std::abs(y - d); };
  const double axy = (std::tan(lim.theta_max) - std::tan(lim.theta_min)) * (G(lim.y_max) - G(lim.y_min));
  EXPECT_LE(std::abs(r.A_xy - axy), r.A_xy_error + 1e-12 * axy);
}

TEST(Workspace, PaperDesignConvergesAndTheErrorEstimateBracketsAFineRun) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_choice();
  WorkspaceOptions fine;
  fine.ny = 192;
  fine.ntheta = 128;
  fine.area_rel_tol = 1e-8;
  fine.max_depth = 20;
  const WorkspaceResult ref = analyse_workspace(j, s, lim, {}, fine);
  ASSERT_GT(ref.A_w, 0.0);
  WorkspaceOptions coarse;
  double prev_err = 1e300;
  for (double tol : {1e-3, 1e-4, 1e-5, 1e-6}) {
    coarse.area_rel_tol = tol;
    const WorkspaceResult r = analyse_workspace(j, s, lim, {}, coarse);
    EXPECT_LE(std::abs(r.A_w - ref.A_w), r.A_w_error + ref.A_w_error) << tol;
    EXPECT_LE(std::abs(r.A_xy - ref.A_xy), r.A_xy_error + ref.A_xy_error) << tol;
    EXPECT_LE(r.A_w_error, tol * r.A_w * 1.5) << tol;
    EXPECT_LE(r.A_w_error, prev_err * 1.5);
    prev_err = r.A_w_error;
  }
  // Default settings meet the 1e-4 relative target against the fine run.
  const WorkspaceResult def = analyse_workspace(j, s, lim, {}, {});
  EXPECT_LT(std::abs(def.A_w - ref.A_w) / ref.A_w, 1e-4);
  EXPECT_LT(std::abs(def.A_xy - ref.A_xy) / ref.A_xy, 1e-4);
  // The result does not hinge on the y grid: the boundaries are roots, not grid lines.
  for (int ny : {16, 24, 96}) {
    WorkspaceOptions o;
    o.ny = ny;
    const WorkspaceResult r = analyse_workspace(j, s, lim, {}, o);
    EXPECT_LE(std::abs(r.A_w - ref.A_w), r.A_w_error + ref.A_w_error) << ny;
  }
}

TEST(Workspace, MinimumStiffnessIsAFeasibleMinimum) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_choice();
  const WorkspaceResult r = analyse_workspace(j, s, lim, {}, {});
  const PoseMechanics at = evaluate_pose(j, s, {}, r.min_fJ_pose);
  EXPECT_EQ(classify(lim, at), Reason::feasible);
  EXPECT_DOUBLE_EQ(at.joint.f, r.min_fJ);
  // No feasible pose of a map is stiffer-than-minimum violated.
  for (const MapRow& row : workspace_map(j, s, lim, {}, 30, 37))
    if (row.reason == Reason::feasible) EXPECT_GE(row.mech.joint.f, r.min_fJ);
}

TEST(Workspace, SoftSpringLeavesTheWorkspaceNearlyEmpty) {
  // n = 10, No. 4, R = 0.0325 m, r = 0.00075 m: too soft to keep both cables above T_min.
  // Its area is pinned by the oracle path (test_oracle.cpp, OracleWorkspace.SoftSpring…);
  // here: at θ = 0 the section is exactly where T = k_ax (H0 − y) l/(2y) >= T_min
  // (docs/MODEL.md §2), with k_ax = G r⁴/(4 n R³) and l = √((a − b)² + y²).
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_spring(10, 4, 0.0325, 0.00075);
  const WorkspaceResult soft = analyse_workspace(j, s, lim, {}, {});
  // "Nearly empty": below 5 % of the paper's choice's area, and an area only where a sample
  // is feasible (an area from nothing, or none from feasible samples, breaks this).
  EXPECT_LT(soft.A_w, 0.05 * analyse_workspace(j, paper_choice(), lim, {}, {}).A_w);
  EXPECT_EQ(soft.A_w > 0.0, soft.feasible_samples > 0);
  const double k = axial_rate(s), ab = j.geometry.a - j.geometry.b;
  auto margin = [&](double y) { return k * (s.H0 - y) * std::sqrt(ab * ab + y * y) / (2 * y) - lim.T_min; };
  // T falls with y (d/dy[(H0 − y) l/y] = l[(H0 − y)/l² − H0/y²] < 0 since l >= y), so the
  // section is [y_min, root] or empty. For this spring T < T_min already at y_min.
  EXPECT_LT(margin(lim.y_min), 0.0);
  EXPECT_TRUE(feasible_intervals(j, s, lim, {}, 0.0, 24).empty());
  // A stiffer wire (r = 1 mm) has the root inside the range: the section ends there.
  const Spring s1 = paper_spring(10, 4, 0.0325, 0.001);
  const double k1 = axial_rate(s1);
  auto margin1 = [&](double y) { return k1 * (s1.H0 - y) * std::sqrt(ab * ab + y * y) / (2 * y) - lim.T_min; };
  double lo = lim.y_min, hi = lim.y_max;
  ASSERT_GT(margin1(lo), 0.0);
  ASSERT_LT(margin1(hi), 0.0);
  while (hi - lo > 1e-13) (margin1(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const auto ivs = feasible_intervals(j, s1, lim, {}, 0.0, 24);
  ASSERT_EQ(ivs.size(), 1u);
  EXPECT_NEAR(ivs[0].lo, lim.y_min, 1e-12);
  EXPECT_NEAR(ivs[0].hi, lo, 1e-10 * (lim.y_max - lim.y_min));  // the model's root tolerance
}

TEST(Workspace, FeasibleIntervalsEndOnTheirBoundaries) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_choice();
  const SpringOptions so;
  for (double th : {-0.2, -0.6, -0.835, -0.9}) {
    const auto ivs = feasible_intervals(j, s, lim, so, th, 24);
    ASSERT_FALSE(ivs.empty()) << th;
    for (const Interval& iv : ivs) {
      EXPECT_EQ(classify(lim, evaluate_pose(j, s, so, {0.5 * (iv.lo + iv.hi), th})), Reason::feasible);
      for (double y : {iv.lo - 1e-7, iv.hi + 1e-7})
        if (y > lim.y_min && y < lim.y_max)
          EXPECT_NE(classify(lim, evaluate_pose(j, s, so, {y, th})), Reason::feasible) << th << " " << y;
    }
  }
  // θ = −0.835 holds a thin island where l_2 dips below l_min between grid nodes.
  EXPECT_EQ(feasible_intervals(j, s, lim, so, -0.835, 24).size(), 2u);
}

TEST(Workspace, IsDeterministic) {
  const WorkspaceResult a = analyse_workspace(paper_joint(), paper_choice(), paper_limits(), {}, {});
  const WorkspaceResult b = analyse_workspace(paper_joint(), paper_choice(), paper_limits(), {}, {});
  EXPECT_EQ(a.A_w, b.A_w);
  EXPECT_EQ(a.min_fJ, b.min_fJ);
  EXPECT_EQ(a.poses_evaluated, b.poses_evaluated);
}

// The smallest f_J on the boundary of the section at θ: the ends of its feasible intervals
// (f_J is smallest on the boundary for the springs of the paper's series, docs/MODEL.md §6).
double boundary_min_fJ(const Joint& j, const Spring& s, const Limits& lim, double theta) {
  double best = INFINITY;
  for (const Interval& iv : feasible_intervals(j, s, lim, {}, theta, 24))
    for (double y : {iv.lo, iv.hi}) {
      const PoseMechanics pm = evaluate_pose(j, s, {}, {y, theta});
      if (classify(lim, pm) == Reason::feasible) best = std::min(best, pm.joint.f);
    }
  return best;
}

TEST(Workspace, MinimumStiffnessMatchesAConvergedBoundaryMinimum) {
  // For a soft spring the minimum of f_J lies on the workspace boundary between samples,
  // at a cusp near θ = −0.846 rad where the boundary minimum rises by 8 % within 1e-4 rad.
  // Converged reference, independent of the compass search and of the area's θ sampling:
  // the boundary minimum on a 997-point θ grid (not nested in any power-of-two grid),
  // then golden-section search in θ over the two cells around its best point until the
  // bracket is below 1e-12 rad. Bound: the 1e-4 relative accuracy target the areas have
  // (docs/MODEL.md §6); the sampled minimum without the refinement is ~9 % too high.
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  for (const Spring& s : {paper_spring(10, 1, 0.0325, 0.00075), paper_spring(10, 4, 0.0225, 0.00075)}) {
    const int N = 997;
    const double h = (lim.theta_max - lim.theta_min) / N;
    double t_best = lim.theta_min, g_best = INFINITY;
    for (int i = 0; i <= N; ++i) {
      const double t = lim.theta_min + i * h, g = boundary_min_fJ(j, s, lim, t);
      if (g < g_best) g_best = g, t_best = t;
    }
    ASSERT_TRUE(std::isfinite(g_best));
    double a = std::max(lim.theta_min, t_best - h), b = std::min(lim.theta_max, t_best + h);
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    while (b - a > 1e-12) {
      const double c = b - phi * (b - a), d = a + phi * (b - a);
      if (boundary_min_fJ(j, s, lim, c) < boundary_min_fJ(j, s, lim, d)) b = d; else a = c;
    }
    const double ref = std::min(g_best, boundary_min_fJ(j, s, lim, 0.5 * (a + b)));
    for (const WorkspaceOptions& o : {WorkspaceOptions{}, WorkspaceOptions{29, 37, 1e-6, 14}}) {
      const WorkspaceResult r = analyse_workspace(j, s, lim, {}, o);
      EXPECT_NEAR(r.min_fJ, ref, 1e-4 * ref) << s.E << " " << s.R << " ny=" << o.ny;
      EXPECT_EQ(classify(lim, evaluate_pose(j, s, {}, r.min_fJ_pose)), Reason::feasible);
    }
  }
}
