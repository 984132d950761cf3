// Manufacturing tolerances (docs/TOLERANCES.md): the box read from the tables (hand
// look-ups in catalogs/tolerances-en15800.json), the perturbed spring (closed-form axial
// rate), the sensitivity intervals against a brute-force sweep of every corner of the box
// written here independently of tolerance_intervals(), and the tolerance tie rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "springopt/evaluate.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/search.hpp"
#include "springopt/selection.hpp"
#include "springopt/tolerance.hpp"
#include "springopt/io/values.hpp"
#include "test_support.hpp"

using namespace springopt;

namespace {

const std::string kSource = SPRINGOPT_SOURCE_DIR;

Problem paper_problem(int grade = 2) {
  nlohmann::json doc = read_json_file(kSource + "/problems/zhang2020.json");
  doc["tolerances"] = {{"grade", grade}};
  Problem p = parse_problem(doc, kSource + "/problems/zhang2020.json", kSource + "/problems");
  return p;
}

Design design(int n, int m, double R, double r) {
  Design d;
  d.n = n, d.material = m, d.R = R, d.r = r;
  return d;
}

}  // namespace

// The paper's design: D = 30 mm, d = 3 mm, w = 10, L0 = 105 mm. By hand from the catalogue:
// D row 25-31.5 mm, column w 8-14: 0.30 / 0.50 / 1.00 mm for grades 1/2/3; L0 row
// 100-160 mm, column w 8-20: 2.40 mm at grade 2, times Q_g/Q_2 = 0.63, 1, 1.6; wire row
// 2.78-4.00 mm: 0.030 mm; rate 1.5 % · Q_g/Q_2.
TEST(ToleranceBox, PapersDesignFromTheTablesByHand) {
  const Problem p = paper_problem();
  const Spring s = make_spring(p, design(10, 4, 0.015, 0.0015));
  const double dD[] = {0.30e-3, 0.50e-3, 1.00e-3}, q[] = {0.63, 1.0, 1.6};
  for (int g = 1; g <= 3; ++g) {
    const ToleranceBox b = tolerance_box(p.tolerances->tables, g, s);
    EXPECT_NEAR(b.dD, dD[g - 1], 1e-15) << g;
    EXPECT_NEAR(b.dL0, 2.40e-3 * q[g - 1], 1e-15) << g;
    EXPECT_NEAR(b.dd, 0.030e-3, 1e-15) << g;
    EXPECT_NEAR(b.rate, 0.015 * q[g - 1], 1e-15) << g;
    EXPECT_EQ(b.extrapolated, "");
  }
  EXPECT_THROW(tolerance_box(p.tolerances->tables, 4, s), std::invalid_argument);
  // w = 0.0325 / 0.00075 = 43 is outside EN 15800's 4-20: the last column, and said so.
  const ToleranceBox far = tolerance_box(p.tolerances->tables, 2, make_spring(p, design(10, 4, 0.0325, 0.00075)));
  EXPECT_NE(far.extrapolated.find("spring index outside 4-20"), std::string::npos) << far.extrapolated;
  EXPECT_NEAR(far.dD, 1.40e-3, 1e-15);  // D = 65 mm: row 63-80 (unconfirmed), grade 2, column 14-20
}

// The rate coordinate scales every stiffness: the axial rate G r^4 / (4 n R^3) by 1 + rate.
TEST(ToleranceBox, PerturbedSpringMovesEachParameterByItsHalfWidth) {
  const Problem p = paper_problem();
  const Spring s = make_spring(p, design(10, 4, 0.015, 0.0015));
  const ToleranceBox b = tolerance_box(p.tolerances->tables, 2, s);
  const Spring k = perturbed(s, b, {0, 0, 0, 1});
  EXPECT_NEAR(axial_rate(k) / axial_rate(s), 1.0 + b.rate, 1e-14);
  const Spring g = perturbed(s, b, {1, -1, 1, 0});
  EXPECT_NEAR(2 * g.R, 2 * s.R + b.dD, 1e-15);
  EXPECT_NEAR(2 * g.r, 2 * s.r - b.dd, 1e-15);
  EXPECT_NEAR(g.H0, s.H0 + b.dL0, 1e-15);
  EXPECT_EQ(g.E, s.E);
}

// The sensitivity intervals against every corner of the box, swept here by hand. The
// sensitivity method neglects the parameters' interactions (cross terms, second order in
// the box's half-widths), so it may differ from the corners by a small fraction of the
// interval's width; 5 % of the width bounds it (measured: well below 1 % for A_w, see
// docs/TOLERANCES.md). The library's corner method must equal the sweep exactly.
TEST(ToleranceIntervals, SensitivityAgreesWithABruteForceCornerSweep) {
  Problem p = paper_problem();
  for (const Design& d : {design(10, 4, 0.015, 0.0015), design(13, 6, 0.015, 0.00125), design(5, 1, 0.02, 0.0015),
                          design(25, 4, 0.015, 0.00175)}) {
    const Spring s = make_spring(p, d);
    const WorkspaceResult w0 = analyse_workspace(p.joint, s, p.limits, p.model.spring, p.model.workspace);
    const ToleranceBox b = tolerance_box(p.tolerances->tables, 2, s);
    double lo = w0.A_w, hi = w0.A_w, flo = w0.min_fJ, fhi = w0.min_fJ;
    for (int c = 0; c < 16; ++c) {
      const std::array<double, 4> u = {c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0, c & 8 ? 1.0 : -1.0};
      const WorkspaceResult w = analyse_workspace(p.joint, perturbed(s, b, u), p.limits, p.model.spring, p.model.workspace);
      lo = std::min(lo, w.A_w), hi = std::max(hi, w.A_w);
      flo = std::min(flo, w.min_fJ), fhi = std::max(fhi, w.min_fJ);
    }
    ToleranceSpec spec = *p.tolerances;
    const ToleranceResult sens = tolerance_intervals(p.joint, p.limits, p.model.spring, p.model.workspace, s, w0, spec);
    EXPECT_EQ(sens.evaluations, 8);
    const double width = hi - lo;
    ASSERT_GT(width, 0.0);
    EXPECT_NEAR(sens.A_w.lo, lo, 0.05 * width) << d.n << " " << d.material << " " << d.r;
    EXPECT_NEAR(sens.A_w.hi, hi, 0.05 * width) << d.n << " " << d.material << " " << d.r;
    EXPECT_LE(sens.A_w.lo, w0.A_w);
    EXPECT_GE(sens.A_w.hi, w0.A_w);
    spec.method = ToleranceMethod::corners;
    const ToleranceResult corners = tolerance_intervals(p.joint, p.limits, p.model.spring, p.model.workspace, s, w0, spec);
    EXPECT_EQ(corners.evaluations, 16);
    EXPECT_EQ(corners.A_w.lo, lo);
    EXPECT_EQ(corners.A_w.hi, hi);
    EXPECT_EQ(corners.min_fJ.lo, flo);
    EXPECT_EQ(corners.min_fJ.hi, fhi);
  }
}

TEST(ToleranceIntervals, OnlyAProblemWithTolerancesPaysForThem) {
  const Problem with = paper_problem();
  nlohmann::json doc = read_json_file(kSource + "/problems/zhang2020.json");
  const Problem without = parse_problem(doc, kSource + "/problems/zhang2020.json", kSource + "/problems");
  const Evaluation a = evaluate_design(with, design(10, 4, 0.015, 0.0015));
  const Evaluation b = evaluate_design(without, design(10, 4, 0.015, 0.0015));
  ASSERT_TRUE(a.tolerance.has_value());
  EXPECT_FALSE(b.tolerance.has_value());
  EXPECT_EQ(a.workspace.A_w, b.workspace.A_w);
  EXPECT_EQ(figure(a, "A_w_tol_lo"), a.tolerance->A_w.lo);
  EXPECT_TRUE(std::isnan(figure(b, "A_w_tol_lo")));
  // JSON round trip.
  const ToleranceResult back = tolerance_from_json(to_json(*a.tolerance));
  EXPECT_EQ(back.A_w.lo, a.tolerance->A_w.lo);
  EXPECT_EQ(back.min_fJ.hi, a.tolerance->min_fJ.hi);
  EXPECT_EQ(back.box.dL0, a.tolerance->box.dL0);
}

TEST(ToleranceIntervals, BadBlocksAreInputErrors) {
  nlohmann::json doc = read_json_file(kSource + "/problems/zhang2020.json");
  const std::string f = kSource + "/problems/zhang2020.json";
  doc["tolerances"] = {{"grade", 4}};
  EXPECT_THROW_MSG(parse_problem(doc, f, kSource + "/problems"),
                   f + ": /tolerances/grade: value 4: must be 1, 2 or 3 (EN 15800 tolerance grades)");
  doc["tolerances"] = {{"grade", 2}, {"catalog", "nope.json"}};
  EXPECT_NE(springopt::testing::error_of([&] { parse_problem(doc, f, kSource + "/problems"); }).find("/tolerances/catalog"),
            std::string::npos);
  doc.erase("tolerances");
  doc["selection"]["criteria"][0]["tie"] = {{"kind", "tolerance"}};
  Problem p = parse_problem(doc, f, kSource + "/problems");
  p.file = f;
  EXPECT_THROW_MSG(parse_search(p), f + ": /selection/criteria/0/tie/kind: value \"tolerance\": a \"tolerance\" tie needs the problem's /tolerances block (docs/TOLERANCES.md)");
}

// The tie rule by hand: intervals [9, 11], [8.5, 9.5], [7, 8.9] around 10, 9, 8: the
// second overlaps the leader's, the third overlaps only the second's (not chained).
TEST(ToleranceTie, IntervalsThatOverlapTheLeadersTieAndNoChain) {
  SelectionRule rule;
  rule.criteria = {{"A_w", true, {TieRule::Kind::tolerance, 0.0}}};
  const SelectionResult r = select(rule, {{10.0, 9.0, 8.0}}, {}, {{{9.0, 11.0}, {8.5, 9.5}, {7.0, 8.9}}});
  EXPECT_EQ(r.optimal_set, (std::vector<std::size_t>{0, 1}));
  EXPECT_NE(r.explanation.find("tolerance intervals overlap"), std::string::npos) << r.explanation;
  EXPECT_THROW(select(rule, {{10.0, 9.0}}, {}, {}), std::invalid_argument);                       // no intervals
  EXPECT_THROW(select(rule, {{10.0, 9.0}}, {}, {{{10.5, 11.0}, {8.0, 9.5}}}), std::invalid_argument);  // value outside
  EXPECT_TRUE(overlaps(1, 2, 2, 3));
  EXPECT_FALSE(overlaps(1, 2, 2.0000001, 3));
}
