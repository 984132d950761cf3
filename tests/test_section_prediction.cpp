// Predicted sections (WorkspaceOptions::predicted_sections, docs/PERFORMANCE.md "Predicted
// sections"): the guess of a section's ends against hand-computed interpolation, a predicted
// section against the y-grid scan of the same θ, a wrong guess against the fallback it must
// take, and whole analyses with and without prediction against each other's error bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../src/section_scanner.hpp"
#include "paper_fixture.hpp"

using namespace springopt;
using springopt::detail::guess_section;
using springopt::detail::Section;
using springopt::detail::SectionGuess;
using springopt::detail::SectionScanner;
using springopt::testing::paper_choice;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;
using springopt::testing::paper_spring;

namespace {

// A section with one interval [lo, hi], bounded below by constraint 3 and above by 6.
Section one_interval(double lo, double hi) {
  Section s;
  s.intervals = {{lo, hi, 3, 6}};
  return s;
}

bool same_structure(const Section& a, const Section& b) {
  if (a.intervals.size() != b.intervals.size()) return false;
  for (std::size_t k = 0; k < a.intervals.size(); ++k)
    if (a.intervals[k].lo_by != b.intervals[k].lo_by || a.intervals[k].hi_by != b.intervals[k].hi_by) return false;
  return true;
}

}  // namespace

// Ends quadratic in θ: the quadratic through three sections reproduces them exactly at the
// quarter points, and the spread is the distance from the chord of the two nearest sections,
// computed here by hand. Catches wrong Lagrange weights or a wrong spread.
TEST(SectionPrediction, TheGuessIsExactForEndsQuadraticInTheta) {
  auto lo = [](double th) { return 0.05 + 0.01 * th + 0.03 * th * th; };
  auto hi = [](double th) { return 0.09 - 0.02 * th - 0.05 * th * th; };
  const double ta = -0.6, h = 0.2;
  const Section a = one_interval(lo(ta), hi(ta)), m = one_interval(lo(ta + h / 2), hi(ta + h / 2)),
                b = one_interval(lo(ta + h), hi(ta + h));
  for (double t : {0.25, 0.75}) {
    const SectionGuess g = guess_section(&a, m, &b, t);
    ASSERT_EQ(g.intervals.size(), 1u);
    EXPECT_EQ(g.intervals[0].lo_by, 3);
    EXPECT_EQ(g.intervals[0].hi_by, 6);
    const double th = ta + t * h;
    EXPECT_NEAR(g.intervals[0].lo, lo(th), 1e-15);
    EXPECT_NEAR(g.intervals[0].hi, hi(th), 1e-15);
    // The chord of the two nearest sections, halfway between them.
    const double t0 = t < 0.5 ? ta : ta + h / 2, t1 = t0 + h / 2;
    EXPECT_NEAR(g.spread[0], std::abs(lo(th) - 0.5 * (lo(t0) + lo(t1))), 1e-15);
    EXPECT_NEAR(g.spread[1], std::abs(hi(th) - 0.5 * (hi(t0) + hi(t1))), 1e-15);
  }
  // One-sided (the far section's structure differs): the chord, exact for linear ends.
  const Section a1 = one_interval(0.05, 0.08), m1 = one_interval(0.052, 0.079);
  const SectionGuess g = guess_section(&a1, m1, nullptr, 0.25);
  EXPECT_NEAR(g.intervals[0].lo, 0.051, 1e-15);
  EXPECT_NEAR(g.intervals[0].hi, 0.0795, 1e-15);
  EXPECT_NEAR(g.spread[0], 0.25 * 0.002, 1e-15);
}

// Across the θ range of the paper's design: wherever the three sections of a panel share one
// structure, the predicted quarter section holds, has that structure, and its ends are the
// grid scan's roots to within the root tolerance (the two searches bracket the same root of
// the same margin from different starts). Catches an end refined on the wrong constraint, a
// wrong feasible side, or ends in the wrong order.
TEST(SectionPrediction, APredictedSectionIsTheGridScanOfTheSameTheta) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_choice();
  const SpringOptions so;
  int checked = 0;
  for (double ta = lim.theta_min; ta + 0.04 <= lim.theta_max; ta += 0.07) {
    WorkspaceResult acc;
    SectionScanner scan(j, s, lim, so, 24, &acc);
    const double h = 0.04;
    const Section a = scan.section(ta), m = scan.section(ta + h / 2), b = scan.section(ta + h);
    if (m.intervals.empty() || !same_structure(a, m) || !same_structure(m, b)) continue;
    for (double t : {0.25, 0.75}) {
      const SectionGuess g = guess_section(&a, m, &b, t);
      WorkspaceResult pacc, gacc;
      SectionScanner pscan(j, s, lim, so, 24, &pacc), gscan(j, s, lim, so, 24, &gacc);
      const Section p = pscan.section(ta + t * h, &g);
      const Section q = gscan.section(ta + t * h);
      ASSERT_EQ(pacc.sections_predicted, 1) << ta;
      ASSERT_EQ(pacc.predictions_failed, 0) << ta;
      ASSERT_TRUE(same_structure(p, q)) << ta;
      const double tol = detail::kYTolRel * (lim.y_max - lim.y_min);
      for (std::size_t k = 0; k < p.intervals.size(); ++k) {
        EXPECT_NEAR(p.intervals[k].lo, q.intervals[k].lo, 2 * tol) << ta;
        EXPECT_NEAR(p.intervals[k].hi, q.intervals[k].hi, 2 * tol) << ta;
      }
      EXPECT_LT(pacc.poses_evaluated, gacc.poses_evaluated) << ta;
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);  // the design's sections mostly share a structure with their neighbours
}

// A guess that names the wrong constraint for an end fails its checks: the section is the
// grid scan's, bit for bit, and the failed attempt records no sample (the extremes and the
// sample count are those of the grid scan alone). Catches a fallback that keeps partial
// ends, or samples recorded from a prediction that did not hold.
TEST(SectionPrediction, AWrongGuessFallsBackToTheGridScanAndRecordsNothingOfItsOwn) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  const Spring s = paper_choice();
  const SpringOptions so;
  const double th = -0.5;
  WorkspaceResult gacc;
  SectionScanner gscan(j, s, lim, so, 24, &gacc);
  const Section q = gscan.section(th);
  ASSERT_FALSE(q.intervals.empty());
  int tried = 0;
  for (int wrong = 0; wrong < detail::kMargins; ++wrong) {
    if (wrong == q.intervals[0].lo_by) continue;
    SectionGuess g;
    g.intervals = q.intervals;
    g.intervals[0].lo_by = wrong;  // this constraint does not bound that end
    g.spread.assign(2 * q.intervals.size(), 1e-4);
    WorkspaceResult pacc;
    SectionScanner pscan(j, s, lim, so, 24, &pacc);
    const Section p = pscan.section(th, &g);
    // Some other constraint may happen to change sign near that end; then the midpoint
    // or end checks must still hold, so a prediction that holds must match the scan.
    if (pacc.sections_predicted == 1) {
      EXPECT_NEAR(p.len, q.len, 1e-9) << wrong;
      continue;
    }
    ++tried;
    EXPECT_EQ(pacc.predictions_failed, 1) << wrong;
    ASSERT_EQ(p.intervals.size(), q.intervals.size()) << wrong;
    for (std::size_t k = 0; k < p.intervals.size(); ++k) {
      EXPECT_EQ(p.intervals[k].lo, q.intervals[k].lo) << wrong;
      EXPECT_EQ(p.intervals[k].hi, q.intervals[k].hi) << wrong;
      EXPECT_EQ(p.intervals[k].lo_by, q.intervals[k].lo_by) << wrong;
      EXPECT_EQ(p.intervals[k].hi_by, q.intervals[k].hi_by) << wrong;
    }
    EXPECT_EQ(pacc.feasible_samples, gacc.feasible_samples) << wrong;
    EXPECT_EQ(pacc.min_fJ, gacc.min_fJ) << wrong;
    EXPECT_EQ(pacc.max_tension, gacc.max_tension) << wrong;
    EXPECT_EQ(pacc.max_compression_force, gacc.max_compression_force) << wrong;
  }
  EXPECT_GE(tried, 3);
}

// A guess whose ends are found but whose interior breaks a constraint the guess does not
// name: at θ = −0.5 the paper's design is feasible on one interval from about 40.4 mm
// (T_2 = T_max) to 85.8 mm (T_1 = T_min), with x rising from 8.4 to 33.2 mm. With x_max
// lowered to 20 mm the interval's ends are still where the guess says, but its midpoint
// (x ≈ 20.7 mm) is not feasible. The prediction must fail after its lo end was evaluated, and
// the section and its samples be the grid scan's under the lowered limit. Catches samples
// recorded before the whole section is checked.
TEST(SectionPrediction, AGuessWhoseInteriorFailsFallsBackWithNoSampleOfItsOwn) {
  const Joint j = paper_joint();
  const Spring s = paper_choice();
  const SpringOptions so;
  const double th = -0.5;
  const Limits lim = paper_limits();
  WorkspaceResult acc0;
  SectionScanner scan0(j, s, lim, so, 24, &acc0);
  const Section q0 = scan0.section(th);
  ASSERT_EQ(q0.intervals.size(), 1u);
  ASSERT_EQ(q0.intervals[0].lo_by, 7);
  ASSERT_EQ(q0.intervals[0].hi_by, 4);
  Limits low = lim;
  low.x_max = 0.020;
  SectionGuess g;
  g.intervals = q0.intervals;
  g.spread = {1e-5, 1e-5};
  WorkspaceResult pacc, gacc;
  SectionScanner pscan(j, s, low, so, 24, &pacc), gscan(j, s, low, so, 24, &gacc);
  const Section p = pscan.section(th, &g);
  const Section q = gscan.section(th);
  EXPECT_EQ(pacc.predictions_failed, 1);
  ASSERT_EQ(q.intervals.size(), 1u);
  EXPECT_EQ(q.intervals[0].hi_by, 1);  // x_max − x now bounds the upper end
  ASSERT_EQ(p.intervals.size(), 1u);
  EXPECT_EQ(p.intervals[0].lo, q.intervals[0].lo);
  EXPECT_EQ(p.intervals[0].hi, q.intervals[0].hi);
  EXPECT_EQ(p.intervals[0].hi_by, 1);
  EXPECT_EQ(pacc.feasible_samples, gacc.feasible_samples);
  EXPECT_EQ(pacc.min_fJ, gacc.min_fJ);
  EXPECT_EQ(pacc.max_tension, gacc.max_tension);
}

// Whole analyses, with and without prediction, over designs across the paper's series: the
// areas agree within the sum of their error estimates and the predicted run evaluates fewer
// poses. The run without prediction is the engine as it was (every section on the y grid).
TEST(SectionPrediction, AnalysesWithAndWithoutPredictionAgreeWithinTheirEstimates) {
  const Joint j = paper_joint();
  const Limits lim = paper_limits();
  int compared = 0;
  for (double n : {5.0, 10.0, 25.0})
    for (int mat : {1, 4, 5})
      for (double R : {0.015, 0.025, 0.0325})
        for (double r : {0.00075, 0.0015}) {
          const Spring s = paper_spring(n, mat, R, r);
          WorkspaceOptions grid;
          grid.predicted_sections = false;
          const WorkspaceResult a = analyse_workspace(j, s, lim, {}, grid);
          const WorkspaceResult b = analyse_workspace(j, s, lim, {}, {});
          if (!(a.A_w > 0.0)) continue;
          EXPECT_LE(std::abs(a.A_w - b.A_w), a.A_w_error + b.A_w_error) << n << " " << mat << " " << R << " " << r;
          EXPECT_LE(std::abs(a.A_xy - b.A_xy), a.A_xy_error + b.A_xy_error) << n << " " << mat << " " << R;
          EXPECT_LT(b.poses_evaluated, a.poses_evaluated) << n << " " << mat << " " << R << " " << r;
          EXPECT_GT(b.sections_predicted, 0);
          EXPECT_EQ(a.sections_predicted, 0);
          ++compared;
        }
  EXPECT_GE(compared, 40);
}
