// Joint kinematics, statics and stiffness (docs/MODEL.md §1, §2, §4) against finite
// differences and closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_fixture.hpp"
#include "springopt/joint.hpp"

using namespace springopt;
using springopt::testing::paper_choice;
using springopt::testing::paper_joint;

namespace {

// Central differences with step h have truncation error O(h²) and round-off O(ε/h);
// h = 1e-6 on unit-scale quantities gives ~1e-9 relative, so 1e-7 leaves margin.
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-7;

const Pose kPoses[] = {{0.06, -0.6}, {0.04, -0.2}, {0.09, -0.1}, {0.05, -0.9}, {0.07, 0.0}};

Vec2 lengths(const JointGeometry& g, Pose p) {
  const Kinematics k = kinematics(g, p);
  return Vec2(k.l[0], k.l[1]);
}

}  // namespace

TEST(Joint, KinematicsGeometry) {
  const JointGeometry g = paper_joint().geometry;
  const Kinematics k = kinematics(g, Pose{0.06, 0.0});
  EXPECT_DOUBLE_EQ(k.x, 0.0);
  EXPECT_NEAR(k.l[0], std::hypot(g.a - g.b, 0.06), 1e-15);
  EXPECT_NEAR(k.l[1], k.l[0], 1e-15);
  // Cable vector = O2 + Rot(θ) B_m − A_m.
  const Pose p{0.06, -0.6};
  const Kinematics kb = kinematics(g, p);
  const double x = -(p.y - g.d) * std::tan(p.theta);
  EXPECT_NEAR(kb.L[0].x(), x - g.b * std::cos(p.theta) + g.a, 1e-15);
  EXPECT_NEAR(kb.L[1].y(), p.y + g.b * std::sin(p.theta), 1e-15);
}

TEST(Joint, InverseJacobianMatchesFiniteDifferencesOfCableLengths) {
  const JointGeometry g = paper_joint().geometry;
  for (Pose p : kPoses) {
    const Mat2 Jinv = inverse_jacobian(kinematics(g, p));
    Mat2 fd;
    fd.col(0) = (lengths(g, {p.y + kFdStep, p.theta}) - lengths(g, {p.y - kFdStep, p.theta})) / (2 * kFdStep);
    fd.col(1) = (lengths(g, {p.y, p.theta + kFdStep}) - lengths(g, {p.y, p.theta - kFdStep})) / (2 * kFdStep);
    EXPECT_LT((Jinv - fd).norm(), kFdTol * Jinv.norm()) << p.y << " " << p.theta;
  }
}

TEST(Joint, StructureMatrixDerivativesMatchFiniteDifferences) {
  const JointGeometry g = paper_joint().geometry;
  for (Pose p : kPoses) {
    const StructureDerivatives dS = structure_matrix_derivatives(g, kinematics(g, p));
    auto S = [&](double y, double th) { return structure_matrix(g, kinematics(g, {y, th})); };
    const Mat32 fdy = (S(p.y + kFdStep, p.theta) - S(p.y - kFdStep, p.theta)) / (2 * kFdStep);
    const Mat32 fdt = (S(p.y, p.theta + kFdStep) - S(p.y, p.theta - kFdStep)) / (2 * kFdStep);
    EXPECT_LT((dS.dy - fdy).norm(), kFdTol * dS.dy.norm());
    EXPECT_LT((dS.dtheta - fdt).norm(), kFdTol * dS.dtheta.norm());
  }
}

TEST(Joint, TensionsSatisfyVirtualWork) {
  // Equilibrium in the generalised coordinates: (∂l/∂X)ᵀ T + Pᵀ f − Pᵀ w_ext = 0, with
  // ∂l/∂X taken by finite differences (independent of A and B).
  Joint j = paper_joint();
  j.external_wrench = Vec3(1.5, -4.0, 0.2);
  const Spring s = paper_choice();
  for (Pose p : kPoses) {
    const PoseMechanics pm = evaluate_pose(j, s, {}, p);
    const Mat2 Jinv = inverse_jacobian(pm.kin);
    const Mat32 P = displacement_map(p, j.geometry.d);
    const Vec3& we = j.external_wrench;  // (F_x, F_y, M_z), here in the spring's (y, x, θ) order
    const Vec3 w = SpringForce{we(wrench_axis::y), we(wrench_axis::x), we(wrench_axis::m)}.vec();
    const Vec3 f = pm.f.vec();
    const Vec2 residual = Jinv.transpose() * pm.T + P.transpose() * (f - w);
    EXPECT_LT(residual.norm(), 1e-12 * (P.transpose() * f).norm());
    Mat2 fd;
    fd.col(0) = (lengths(j.geometry, {p.y + kFdStep, p.theta}) - lengths(j.geometry, {p.y - kFdStep, p.theta})) / (2 * kFdStep);
    fd.col(1) = (lengths(j.geometry, {p.y, p.theta + kFdStep}) - lengths(j.geometry, {p.y, p.theta - kFdStep})) / (2 * kFdStep);
    const Vec2 fd_residual = fd.transpose() * pm.T + P.transpose() * (f - w);
    EXPECT_LT(fd_residual.norm(), 1e-6 * (P.transpose() * f).norm());
  }
}

TEST(Joint, StraightSpringTensionIsHalfTheAxialForceAlongEachCable) {
  const Joint j = paper_joint();
  const Spring s = paper_choice();
  for (double y : {0.035, 0.06, 0.095}) {
    const PoseMechanics pm = evaluate_pose(j, s, {}, Pose{y, 0.0});
    const double expect = -pm.f.y * pm.kin.l[0] / (2.0 * y);
    EXPECT_GT(expect, 0.0);  // compression keeps both cables taut
    EXPECT_NEAR(pm.T.x(), expect, 1e-12 * expect);
    EXPECT_NEAR(pm.T.y(), expect, 1e-12 * expect);
    // f_y is the axial rate times the compression.
    EXPECT_NEAR(pm.f.y, axial_rate(s) * (y - s.H0), 1e-9 * std::abs(pm.f.y));
  }
}

TEST(Joint, ExternalWrenchSuperposes) {
  Joint j = paper_joint();
  const Spring s = paper_choice();
  const Pose p{0.06, -0.5};
  const Vec2 T0 = evaluate_pose(j, s, {}, p).T;
  j.external_wrench = Vec3(0.0, -10.0, 0.0);  // a 10 N load pressing down on the platform
  const PoseMechanics pm = evaluate_pose(j, s, {}, p);
  const Vec2 dT = cable_tensions(pm.kin, generalised_load(p, j.geometry.d, SpringForce{}, j.external_wrench));
  EXPECT_LT((pm.T - (T0 + dT)).norm(), 1e-12 * T0.norm());
  // Pressing down relieves the cables in sum (they pull the platform down too).
  EXPECT_LT(pm.T.sum(), T0.sum());
}

TEST(Joint, CartesianStiffnessMatchesFiniteDifferenceOfTheCableWrench) {
  // K_J δX = −δ(S T) with T changing by the cables' stretch K_l δl (eq. 21).
  const Joint j = paper_joint();
  const Spring s = paper_choice();
  const double eac = j.cable.E_c * j.cable.A_c;
  for (Pose p : kPoses) {
    const PoseMechanics pm = evaluate_pose(j, s, {}, p);
    const Kinematics k0 = pm.kin;
    const Vec2 kl(eac / (k0.l[0] + j.cable.l_cw), eac / (k0.l[1] + j.cable.l_cw));
    auto wrench = [&](Pose q) {
      const Kinematics k = kinematics(j.geometry, q);
      const Vec2 dl(k.l[0] - k0.l[0], k.l[1] - k0.l[1]);
      const Vec2 T = pm.T + kl.cwiseProduct(dl);
      return Vec3(structure_matrix(j.geometry, k) * T);
    };
    Mat32 fd;
    fd.col(0) = -(wrench({p.y + kFdStep, p.theta}) - wrench({p.y - kFdStep, p.theta})) / (2 * kFdStep);
    fd.col(1) = -(wrench({p.y, p.theta + kFdStep}) - wrench({p.y, p.theta - kFdStep})) / (2 * kFdStep);
    EXPECT_LT((pm.KJ - fd).norm(), 1e-6 * pm.KJ.norm()) << p.y << " " << p.theta;
  }
}

TEST(Joint, TensionsAndStiffnessAreContinuousAsThetaTendsToZero) {
  const Joint j = paper_joint();
  const Spring s = paper_choice();
  const PoseMechanics at0 = evaluate_pose(j, s, {}, Pose{0.06, 0.0});
  for (double th : {-1e-4, -1e-6, -1e-9}) {
    const PoseMechanics pm = evaluate_pose(j, s, {}, Pose{0.06, th});
    EXPECT_LT((pm.T - at0.T).norm(), 1e3 * std::abs(th) * at0.T.norm());
    EXPECT_LT(std::abs(pm.joint.f - at0.joint.f), 1e3 * std::abs(th) * at0.joint.f);
    EXPECT_LT(std::abs(pm.spring.f - at0.spring.f), 1e3 * std::abs(th) * at0.spring.f);
  }
}

TEST(Joint, SingularPoseIsFlagged) {
  // At θ = −0.83 the determinant of A changes sign between y = 0.051 and 0.052 (found by
  // scanning); bisect it and check the flag and the NaN tensions.
  const Joint j = paper_joint();
  double lo = 0.051, hi = 0.052;
  const double th = -0.83;
  auto det = [&](double y) { return kinematics(j.geometry, {y, th}).A.determinant(); };
  ASSERT_LT(det(lo) * det(hi), 0.0);
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (det(mid) * det(lo) > 0 ? lo : hi) = mid;
  }
  const PoseMechanics pm = evaluate_pose(j, paper_choice(), {}, Pose{lo, th});
  EXPECT_TRUE(pm.kin.singular);
  EXPECT_TRUE(std::isnan(pm.T.x()));
  EXPECT_FALSE(evaluate_pose(j, paper_choice(), {}, Pose{0.06, th}).kin.singular);
}
