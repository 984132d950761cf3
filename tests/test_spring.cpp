// Spring model (docs/MODEL.md §3): closed form against quadrature, the straight-spring
// closed forms, continuity at θ → 0⁻, and the structure of D and K.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "paper_fixture.hpp"
#include "springopt/spring.hpp"

using namespace springopt;

namespace {
// Rows and columns of D in the spring's (y, x, θ) order (types.hpp, yxt).
constexpr int Y = yxt::y, X = yxt::x, T = yxt::theta;
}  // namespace
using springopt::testing::paper_spring;

namespace {

// Closed form and quadrature are independent implementations of the same integral:
// they must agree to round-off (the integrand is a trigonometric polynomial times a
// quadratic in α, which 24 Gauss–Legendre nodes integrate to ~1e-15).
constexpr double kRoundOff = 1e-12;
// The acceptance tolerance for classical closed forms.
constexpr double kClosedForm = 1e-6;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
double rel(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

struct Case {
  double n;
  double R, r, E, G;
};
const Case kCases[] = {{5, 0.02, 0.0015, 206e9, 78.5e9},  {10, 0.015, 0.0015, 93.1e9, 40.2e9},
                       {25, 0.0325, 0.002, 129.4e9, 42.1e9}, {8, 0.0175, 0.00075, 195e9, 81.5e9},
                       {13, 0.025, 0.001, 185e9, 70e9}};

Spring spring_of(const Case& c, double H0 = 0.105) { return Spring{c.n, c.R, c.r, c.E, c.G, H0}; }

}  // namespace

TEST(Spring, ClosedFormMatchesQuadratureOnBentPoses) {
  for (const Case& c : kCases)
    for (double y : {0.035, 0.06, 0.095})
      for (double th : {-1.4, -0.6, -0.05, -1e-5}) {
        const Pose p{y, th};
        const Vec2 end(-(y - 0.025) * std::tan(th), y);
        const ComplianceParts a = compliance_parts(c.n, c.R, p, end);
        const ComplianceParts b = compliance_parts_quadrature(c.n, c.R, p, end, 24);
        EXPECT_LT(rel(a.bending, b.bending), kRoundOff) << c.n << " " << y << " " << th;
        EXPECT_LT(rel(a.torsion, b.torsion), kRoundOff) << c.n << " " << y << " " << th;
      }
}

TEST(Spring, StraightSpringReproducesClassicalClosedForms) {
  for (const Case& c : kCases)
    for (double L : {0.035, 0.07, 0.105}) {
      const Spring s = spring_of(c);
      for (CoilIntegral how : {CoilIntegral::closed_form, CoilIntegral::gauss_legendre}) {
        SpringOptions opt;
        opt.integral = how;
        const Mat3 D = compliance(s, Pose{L, 0.0}, Vec2(0.0, L), opt);
        const Mat3 H = haringx_compliance(s, L);
        EXPECT_LT(rel(1.0 / D(Y, Y), axial_rate(s)), kClosedForm);
        EXPECT_LT(rel(1.0 / D(Y, Y), s.G * std::pow(s.r, 4) / (4 * s.n * std::pow(s.R, 3))), kClosedForm);
        EXPECT_LT(rel(D(T, T), H(T, T)), kClosedForm);
        EXPECT_LT(rel(D(X, T), H(X, T)), kClosedForm);
        EXPECT_LT(rel(D(T, X), H(T, X)), kClosedForm);
        // The discrete helix has an exact excess over the column's D_xx (its pitch makes
        // ∫(L − y)² sin²α differ from ½∫(L − y)²); docs/MODEL.md §3.3 derives it.
        EXPECT_LT(rel(D(X, X), H(X, X) + helix_dxx_excess(s, L)), kClosedForm);
        // Lateral/axial and axial/rotation decouple in a straight spring.
        EXPECT_LT(std::abs(D(Y, X)), 1e-12 * D.norm());
        EXPECT_LT(std::abs(D(Y, T)), 1e-12 * D.norm());
      }
    }
}

TEST(Spring, HelixExcessIsSmallAndVanishesLikeOneOverNSquared) {
  // The Haringx column is the limit n → ∞: the excess falls as 1/n² and is below
  // the 1e-6 acceptance for n = 100.
  Spring s{5, 0.02, 0.0015, 206e9, 78.5e9, 0.105};
  const double L = 0.07;
  double prev = 0.0;
  for (int n : {5, 10, 20, 40}) {
    s.n = n;
    const double ratio = helix_dxx_excess(s, L) / haringx_compliance(s, L)(X, X);
    EXPECT_GT(ratio, 0.0);
    EXPECT_LT(ratio, 0.04 / (n * n));
    if (prev > 0.0) EXPECT_NEAR(prev / ratio, 4.0, 1e-9);
    prev = ratio;
  }
  s.n = 100;
  const Mat3 D = compliance(s, Pose{L, 0.0}, Vec2(0.0, L));
  EXPECT_LT(rel(D(X, X), haringx_compliance(s, L)(X, X)), kClosedForm);
}

TEST(Spring, ComplianceIsContinuousAsThetaTendsToZeroFromBelow) {
  const Spring s = paper_spring(10, 4, 0.015, 0.0015);
  const double y = 0.06, d = 0.025;
  auto D = [&](double th) { return compliance(s, Pose{y, th}, Vec2(-(y - d) * std::tan(th), y)); };
  const Mat3 D0 = D(0.0);
  // D is smooth in θ: the difference shrinks linearly, and across the straight branch's
  // threshold (|θ| = 1e-8) there is no jump.
  for (double th : {-1e-3, -1e-5, -1e-7}) EXPECT_LT(rel(D(th), D0), 50.0 * std::abs(th));
  EXPECT_LT(rel(D(-1.0001e-8), D(-0.9999e-8)), 1e-12);
  EXPECT_LT(rel(D(-1e-12), D0), 1e-10);
}

TEST(Spring, ComplianceIsSymmetricPositiveDefiniteAndLinearInMaterial) {
  const Spring s = paper_spring(13, 1, 0.02, 0.0015);
  const Pose p{0.05, -0.9};
  const Vec2 end(-(p.y - 0.025) * std::tan(p.theta), p.y);
  const ComplianceParts parts = compliance_parts(s.n, s.R, p, end);
  const Mat3 D = combine(parts, s);
  EXPECT_LT((D - D.transpose()).norm(), 1e-14 * D.norm());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(D);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  Spring t = s;
  t.E *= 2.0;
  t.G *= 2.0;
  EXPECT_LT(rel(combine(parts, t), 0.5 * D), 1e-14);
}

TEST(Spring, DisplacementMapAndForms) {
  const Pose p{0.06, -0.6};
  const double d = 0.025, H0 = 0.105;
  const Mat32 P = displacement_map(p, d);
  const double t = std::tan(p.theta);
  EXPECT_DOUBLE_EQ(P(yxt::x, pose_axis::y), -t);
  EXPECT_DOUBLE_EQ(P(yxt::x, pose_axis::theta), -(p.y - d) * (1 + t * t));
  const SpringDisplacement paper = spring_displacement(p, H0, d, DxForm::paper);
  EXPECT_DOUBLE_EQ(paper.y, p.y - H0);
  // The two terms nearly cancel (-0.030786 and +0.030829 here, the sum 4.3e-5: ~3 digits
  // lost), so the sum's round-off is set by the terms, not by the result: each term takes
  // at most 4 roundings on either side (the library may use another angle routine for
  // tan θ), so the two evaluations may differ by 8 eps (|term 1| + |term 2|). A tolerance
  // on the result alone (EXPECT_DOUBLE_EQ, 4 ULP) passed with gcc by chance.
  const double term1 = -t * (p.y - H0), term2 = -(p.y - d) * (1 + t * t) * p.theta;
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(paper.x, term1 + term2, 8.0 * eps * (std::abs(term1) + std::abs(term2)));
  const SpringDisplacement exact = spring_displacement(p, H0, d, DxForm::exact);
  EXPECT_DOUBLE_EQ(exact.x, -(p.y - d) * t);
  // At θ = 0 both forms agree: Δx = 0.
  EXPECT_EQ(spring_displacement({0.06, 0.0}, H0, d, DxForm::paper).vec(),
            spring_displacement({0.06, 0.0}, H0, d, DxForm::exact).vec());
}
