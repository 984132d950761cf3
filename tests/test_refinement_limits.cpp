// Limits of the θ refinement of the area (docs/MODEL.md §6, "Limits of the refinement";
// issue 13): the round-off floor of the tolerance (a hand calculation of its rule), the
// section budget (counted, never timed) and the record of which limit stopped the refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "paper_fixture.hpp"
#include "springopt/detail/refinement_limits.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;
using springopt::testing::paper_spring;

namespace {

detail::RefinementScale paper_scale(double tol_w, double tol_xy) {
  detail::RefinementScale s;
  s.theta_span = 1.48, s.y_range = 0.06, s.y_abs_max = 0.095, s.max_intervals = 1;
  s.xy_weight = 0.07 / (std::cos(1.48) * std::cos(1.48));
  s.tol_w = tol_w, s.tol_xy = tol_xy;
  return s;
}

// The design of issue 13 whose refinement ran away at tolerance 1e-9 and depth 22.
Spring cliff_design() { return paper_spring(10, 4, 0.0325, 0.00075); }

}  // namespace

// Hand calculation of the rule: c = 8/3 · k · span = 8/3 · 1.48 = 3.9467 rad.
TEST(RefinementLimits, LooseToleranceKeepsTheNominalRootTolerance) {
  const auto t = detail::refinement_tolerances(paper_scale(1e-7, 1e-3));
  EXPECT_DOUBLE_EQ(t.y_root, 1e-10 * 0.06);  // 6e-12 m: 2c · 6e-12 = 4.7e-11 < 1e-7
  EXPECT_EQ(t.tol_w, 1e-7);
  EXPECT_FALSE(t.floor_w);
  EXPECT_FALSE(t.floor_xy);
}

TEST(RefinementLimits, TightToleranceTightensTheRootsUntilTheFloor) {
  const double c = 8.0 / 3.0 * 1.48;
  // 1e-12 m·rad asks y_root = 1e-12 / (2c) = 1.267e-13 m, above 64 ε · 0.095 = 1.35e-15 m.
  auto t = detail::refinement_tolerances(paper_scale(1e-12, 1.0));
  EXPECT_NEAR(t.y_root, 1e-12 / (2 * c), 1e-27);
  EXPECT_FALSE(t.floor_w);
  // 1e-16 m·rad would need 1.27e-17 m: the root tolerance stops at 64 ε · 0.095, and the
  // tolerance is raised to 2c times it (1.066e-14 m·rad).
  const double y_min = 64.0 * std::numeric_limits<double>::epsilon() * 0.095;
  t = detail::refinement_tolerances(paper_scale(1e-16, 1.0));
  EXPECT_DOUBLE_EQ(t.y_root, y_min);
  EXPECT_TRUE(t.floor_w);
  EXPECT_NEAR(t.tol_w, 2 * c * y_min, 1e-28);
  // Two intervals in a section double c.
  auto s = paper_scale(1e-16, 1.0);
  s.max_intervals = 2;
  EXPECT_NEAR(detail::refinement_tolerances(s).tol_w, 4 * c * y_min, 1e-28);
}

// Counting: with max_depth = 0 every initial panel is split once for its estimate and never
// again, so the sections are the 2·ntheta + 1 of the initial pass plus 2 per panel.
TEST(RefinementLimits, SectionsAreCountedExactly) {
  WorkspaceOptions wo;
  wo.max_depth = 0;
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_spring(10, 4, 0.015, 0.0015), paper_limits(), {}, wo);
  EXPECT_EQ(r.sections_evaluated, 4 * wo.ntheta + 1);
  EXPECT_EQ(r.panels_at_tolerance + r.panels_at_floor + r.panels_at_depth + r.panels_at_budget, wo.ntheta);
}

TEST(RefinementLimits, TheSectionBudgetIsNeverExceededAndIsRecorded) {
  WorkspaceOptions wo;
  wo.area_rel_tol = 1e-9;
  const WorkspaceResult free = analyse_workspace(paper_joint(), paper_spring(10, 4, 0.015, 0.0015), paper_limits(), {}, wo);
  ASSERT_GT(free.sections_evaluated, 400);  // the budget below must bind
  for (std::int64_t budget : {6 * wo.ntheta + 2, 250, 251, 399}) {
    wo.max_sections = budget;
    const WorkspaceResult r = analyse_workspace(paper_joint(), paper_spring(10, 4, 0.015, 0.0015), paper_limits(), {}, wo);
    EXPECT_LE(r.sections_evaluated, budget) << budget;
    EXPECT_GE(r.sections_evaluated, budget - 3) << budget;  // it stops only when 4 more do not fit
    EXPECT_GT(r.panels_at_budget, 0) << budget;
    EXPECT_STREQ(r.refinement_limit(), "budget");
    // The panels the budget ended still report their |S2 − S1|: the estimate grows.
    EXPECT_GT(r.A_w_error, free.A_w_error) << budget;
  }
  wo.max_sections = 6 * wo.ntheta + 1;  // below what the first estimate of every panel may need
  std::string why;
  EXPECT_FALSE(wo.valid(&why));
  EXPECT_NE(why.find("max_sections"), std::string::npos) << why;
}

// The cliff of issue 13: before the floor this design took 726 million poses at 1e-9 and
// depth 22. The budget here only turns a regression into a failure instead of a hang: with the
// floor the refinement ends by tolerance or floor long before it.
TEST(RefinementLimits, TheCliffDesignEndsAtTheFloorNotAtTheDepth) {
  WorkspaceOptions wo;
  wo.area_rel_tol = 1e-9;
  wo.max_depth = 22;
  wo.max_sections = 200000;
  const WorkspaceResult r = analyse_workspace(paper_joint(), cliff_design(), paper_limits(), {}, wo);
  EXPECT_EQ(r.panels_at_budget, 0);
  EXPECT_GT(r.panels_at_floor, 0);
  // Some panels hold a jump of the section length (an island opening between two
  // sections); they end at max_depth whatever the tolerance, and must stay few.
  EXPECT_LE(r.panels_at_depth, 16);
  EXPECT_LT(r.sections_evaluated, 20000);
  // The roots stopped at the floor, 64 ε · max|y| (here A_xy's tolerance is the one raised).
  EXPECT_DOUBLE_EQ(r.y_root_tol, 64.0 * std::numeric_limits<double>::epsilon() * 0.095);
  EXPECT_LE(r.A_w_error, 1e-3 * r.A_w);           // and it is still far below any tie
}

TEST(RefinementLimits, AToleranceAboveTheFloorIsMetWithoutIt) {
  WorkspaceOptions wo;  // defaults: 1e-5
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_spring(10, 4, 0.015, 0.0015), paper_limits(), {}, wo);
  EXPECT_EQ(r.panels_at_floor, 0);
  EXPECT_EQ(r.panels_at_budget, 0);
  EXPECT_NEAR(r.A_w_tol, 1e-5 * r.A_w, 1e-3 * 1e-5 * r.A_w);  // relative to the coarse estimate
  EXPECT_DOUBLE_EQ(r.y_root_tol, 1e-10 * 0.06);
}

// Hand calculations of the panel rule (detail::panel_estimate).
TEST(PanelEstimate, SmoothPanelIsSimpsonWithItsDifference) {
  // f = x³ on [0, 1]: Simpson is exact for cubics, so S1 = S2 = 1/4 and the difference is 0.
  const double f3[5] = {0.0, 1.0 / 64, 1.0 / 8, 27.0 / 64, 1.0};
  auto e = detail::panel_estimate(1.0, f3, true);
  EXPECT_NEAR(e.value, 0.25, 1e-15);
  EXPECT_NEAR(e.error, 0.0, 1e-15);
  // f = x⁴: exact 1/5; S1 = 1/6 (0 + 4/16 + 1) = 5/24; S2 = 1/12 (0 + 4/256 + 2/16 + 4·81/256 + 1) = 77/384.
  const double f4[5] = {0.0, 1.0 / 256, 1.0 / 16, 81.0 / 256, 1.0};
  e = detail::panel_estimate(1.0, f4, true);
  EXPECT_NEAR(e.value, 77.0 / 384, 1e-15);
  EXPECT_NEAR(e.error, 80.0 / 384 - 77.0 / 384, 1e-15);
}

TEST(PanelEstimate, PanelWithATopologyChangeGetsATrapezoidAndABoundThatHolds) {
  // A unit step between the first and second quarter point: the trapezoid is
  // 1/8 + 1/4 + 1/4 = 0.625 and the bound (1/4)·1/2 = 0.125; the true integral 1 − t for any
  // step position t in [1/4, 1/2] lies in [0.5, 0.75], inside 0.625 ± 0.125.
  const double step[5] = {0.0, 0.0, 1.0, 1.0, 1.0};
  const auto e = detail::panel_estimate(1.0, step, false);
  EXPECT_DOUBLE_EQ(e.value, 0.625);
  EXPECT_DOUBLE_EQ(e.error, 0.125);
  for (double t = 0.25; t <= 0.5; t += 0.01) EXPECT_LE(std::abs((1.0 - t) - e.value), e.error + 1e-15) << t;
  // An island opening like √(θ − θ0) at θ0 = 0.3 (the behaviour of docs/PERFORMANCE.md):
  // exact (2/3)(0.7)^1.5, covered by the bound.
  double f[5];
  for (int i = 0; i < 5; ++i) f[i] = std::sqrt(std::max(0.0, 0.25 * i - 0.3));
  const auto s = detail::panel_estimate(1.0, f, false);
  EXPECT_LE(std::abs(2.0 / 3.0 * std::pow(0.7, 1.5) - s.value), s.error);
}
