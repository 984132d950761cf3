// The fast path (closed-form compliance with O(1) coil sums, cached trigonometry) against
// the straightforward reference path (direct Gauss–Legendre quadrature of the energy
// density per coil, coil_integral = gauss_legendre): issue "Performance", no regression.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_fixture.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/search.hpp"

using namespace springopt;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;
using springopt::testing::paper_spring;

namespace {

// Pose quantities must agree to 1e-9 relative (the acceptance); they agree to ~1e-13.
constexpr double kPoseTol = 1e-9;

SpringOptions reference() {
  SpringOptions o;
  o.integral = CoilIntegral::gauss_legendre;
  o.quadrature_nodes = 24;
  return o;
}

template <class M>
double rel(const M& a, const M& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace

TEST(FastPath, PoseQuantitiesMatchTheQuadraturePath) {
  const Joint j = paper_joint();
  for (const Spring& s : {paper_spring(10, 4, 0.015, 0.0015), paper_spring(25, 1, 0.0325, 0.002),
                          paper_spring(5, 5, 0.02, 0.00075)})
    for (Pose p : {Pose{0.06, -0.6}, Pose{0.04, -0.2}, Pose{0.09, -1.1}, Pose{0.05, 0.0}, Pose{0.07, -1e-9}}) {
      const PoseMechanics a = evaluate_pose(j, s, {}, p);
      const PoseMechanics b = evaluate_pose(j, s, reference(), p);
      EXPECT_LT(rel(a.Kp, b.Kp), kPoseTol);
      EXPECT_LT(rel(a.K, b.K), kPoseTol);
      EXPECT_LT(rel(a.f.vec(), b.f.vec()), kPoseTol);
      EXPECT_LT(rel(a.T, b.T), kPoseTol);
      EXPECT_LT(rel(a.KJ, b.KJ), kPoseTol);
      // f = k_t k_r can sit at a zero of k_t (at θ = 0, y ≈ 0.05 m: docs/MODEL.md §8 row 7),
      // so compare it on the scale of ‖K‖ k_r rather than relative to itself.
      EXPECT_NEAR(a.spring.f, b.spring.f, kPoseTol * b.K.norm() * b.spring.k_r);
      EXPECT_NEAR(a.joint.f, b.joint.f, kPoseTol * std::abs(b.joint.f));
    }
}

TEST(FastPath, AreaMatchesTheQuadraturePathWithinItsError) {
  const Spring s = springopt::testing::paper_choice();
  const WorkspaceResult a = analyse_workspace(paper_joint(), s, paper_limits(), {}, {});
  const WorkspaceResult b = analyse_workspace(paper_joint(), s, paper_limits(), reference(), {});
  EXPECT_LE(std::abs(a.A_w - b.A_w), a.A_w_error + b.A_w_error);
  EXPECT_LE(std::abs(a.A_xy - b.A_xy), a.A_xy_error + b.A_xy_error);
  EXPECT_NEAR(a.min_fJ, b.min_fJ, 1e-9 * b.min_fJ);
}

TEST(FastPath, SmallProductGivesTheSameFrontAndOptimalSet) {
  const std::string root = SPRINGOPT_SOURCE_DIR;
  const Problem base = load_problem(root + "/problems/zhang2020-full.json");
  nlohmann::json doc = problem_document(base);
  doc["search"]["space"]["series"] = {{"n", {10, 25}}, {"material", {4, 6}}, {"R", {0.015}}, {"r", {0.00125, 0.0015}}};
  SearchOutcome out[2];
  for (int k = 0; k < 2; ++k) {
    if (k == 1) doc["model"]["coil_integral"] = "gauss_legendre";
    Problem p = parse_problem(doc, base.file, root + "/problems");
    p.file = base.file;
    out[k] = run_search(p, parse_search(p), RunOptions{});
  }
  ASSERT_EQ(out[0].evaluations.size(), 8u);
  EXPECT_EQ(out[0].pareto_front, out[1].pareto_front);
  EXPECT_EQ(out[0].optimal_set, out[1].optimal_set);
  EXPECT_EQ(out[0].selected, out[1].selected);
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_LE(std::abs(out[0].evaluations[i].workspace.A_w - out[1].evaluations[i].workspace.A_w),
              out[0].evaluations[i].workspace.A_w_error + out[1].evaluations[i].workspace.A_w_error);
}
