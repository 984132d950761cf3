// The cheaper per-pose paths of issue 13 (docs/PERFORMANCE.md, "Cheaper poses") give bit for
// bit what the paths they replace give:
//   - compliance() of the closed form divides only the upper triangle of the compliance parts
//     and mirrors it; that is exact only because the closed form builds them symmetric bit for
//     bit, which is checked here, and the result is checked against combine() of the same
//     parts (the 18-division form), for the quadrature too (which keeps the full form: its
//     parts differ across the diagonal in the last bit, which this test found);
//   - coil_loads() gives every coil's law with one look-up of the coil frames and one pitch;
//     checked against coil_load() coil by coil (which computes its pitch afresh);
//   - compliance_parts() takes the pitch's θ/sin θ, ⌊n⌋ and the coil count from its (n, θ)
//     entry; checked against a fresh scratch after other angles and designs, and against the
//     independent Gauss–Legendre quadrature (which computes the pitch itself).
// Plausible bugs each would catch: mirroring the wrong triangle or dividing by the wrong
// modulus; a stale pitch after θ changes (a ratio kept by n alone); the partial coil left out
// of the batch or given a whole coil's frame; the straight-spring branch (|θ| < 1e-8) of the
// pitch lost in the cached ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <ios>
#include <string>
#include <vector>

#include "paper_fixture.hpp"
#include "springopt/joint.hpp"
#include "springopt/spring.hpp"

using namespace springopt;
using springopt::testing::paper_joint;
using springopt::testing::paper_spring;

namespace {

// Same bits (EXPECT_EQ on doubles would let −0 pass for +0), with both values when not.
void expect_same(double a, double b, const std::string& what) {
  EXPECT_TRUE(detail::same_bits(a, b)) << what << ": " << std::hexfloat << a << " against " << b;
}

void expect_bits(const Mat3& a, const Mat3& b, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) expect_same(a(i, j), b(i, j), what + ", entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
}

void expect_symmetric_bits(const Mat3& m, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) expect_same(m(i, j), m(j, i), what + ", entry (" + std::to_string(i) + ", " + std::to_string(j) + ")");
}

// Whole and fractional n (a short and a long partial coil), θ across the study's range, the
// straight branch (|θ| < 1e-8) and a positive bend, y across the range.
const std::vector<Spring>& springs() {
  static const std::vector<Spring> s = {paper_spring(10, 4, 0.015, 0.0015), paper_spring(7.25, 2, 0.012, 0.0013),
                                        paper_spring(3.9, 1, 0.018, 0.0016), paper_spring(1, 4, 0.011, 0.001)};
  return s;
}
const std::vector<double> kThetas = {-1.45, -0.6, -1e-3, -1e-9, 0.0, 0.3};
const std::vector<double> kYs = {0.036, 0.06, 0.094};

std::string name(const Spring& s, Pose p) {
  return "n = " + std::to_string(s.n) + ", y = " + std::to_string(p.y) + ", theta = " + std::to_string(p.theta);
}

}  // namespace

TEST(CheaperPoses, ComplianceEqualsCombineOfItsPartsBitForBitAndThePartsAreSymmetric) {
  const Joint j = paper_joint();
  int cases = 0;
  for (const Spring& s : springs())
    for (double th : kThetas)
      for (double y : kYs) {
        const Pose p{y, th};
        const Vec2 end(platform_x(j.geometry, p), y);
        for (CoilIntegral how : {CoilIntegral::closed_form, CoilIntegral::gauss_legendre}) {
          SpringOptions o;
          o.integral = how;
          const std::string what = name(s, p) + (how == CoilIntegral::closed_form ? " (closed form)" : " (quadrature)");
          const ComplianceParts parts = how == CoilIntegral::closed_form
                                            ? compliance_parts(s.n, s.R, p, end)
                                            : compliance_parts_quadrature(s.n, s.R, p, end, o.quadrature_nodes);
          if (how == CoilIntegral::closed_form) {
            expect_symmetric_bits(parts.bending, what + ", bending");
            expect_symmetric_bits(parts.torsion, what + ", torsion");
          }
          PoseScratch scratch;
          expect_bits(compliance(s, p, end, o, scratch), combine(parts, s), what);
          ++cases;
        }
      }
  EXPECT_EQ(cases, 4 * 6 * 3 * 2);
}

TEST(CheaperPoses, CoilLoadsEqualCoilLoadCoilByCoil) {
  const Joint j = paper_joint();
  const SpringForce f{-80.0, -30.0, -0.5};  // f_y, f_x [N], m [N·m]
  PoseScratch batch;  // one scratch over every design and angle, as the observer keeps one
  std::vector<CoilLoad> loads;
  for (const Spring& s : springs())
    for (double th : kThetas)
      for (double y : kYs) {
        const Pose p{y, th};
        const Vec2 end(platform_x(j.geometry, p), y);
        coil_loads(s.n, p, end, f, batch, &loads);
        ASSERT_EQ(static_cast<int>(loads.size()), coil_count(s.n)) << name(s, p);
        for (int k = 0; k < coil_count(s.n); ++k) {
          const CoilLoad one = coil_load(s.n, p, end, f, k);
          const std::string what = name(s, p) + ", coil " + std::to_string(k);
          expect_same(loads[k].Z0, one.Z0, what + ", Z0");
          expect_same(loads[k].F_cx, one.F_cx, what + ", F_cx");
          expect_same(loads[k].F_cy, one.F_cy, what + ", F_cy");
          expect_same(loads[k].s, one.s, what + ", s");
        }
      }
}

// The pitch θ/sin θ kept with the (n, θ) entry: after another angle and another design the
// parts equal a fresh scratch's, and they stay within round-off of the quadrature, which
// computes the pitch from sin θ itself (a stale pitch moves the c cᵀ terms by far more).
TEST(CheaperPoses, TheCachedPitchFollowsTheAngle) {
  const Joint j = paper_joint();
  PoseScratch used;
  for (const Spring& s : springs())
    for (double th : kThetas) {
      const Pose p{0.06, th};
      const Vec2 end(platform_x(j.geometry, p), p.y);
      compliance_parts(s.n, s.R, Pose{0.05, th == 0.0 ? -0.7 : 0.0}, end, used);  // another angle first
      const ComplianceParts a = compliance_parts(s.n, s.R, p, end, used);
      const ComplianceParts b = compliance_parts(s.n, s.R, p, end);
      expect_bits(a.bending, b.bending, name(s, p) + ", bending");
      expect_bits(a.torsion, b.torsion, name(s, p) + ", torsion");
      const ComplianceParts q = compliance_parts_quadrature(s.n, s.R, p, end, 24);
      const double scale = q.bending.norm() + q.torsion.norm();
      EXPECT_LT(((a.bending - q.bending).norm() + (a.torsion - q.torsion).norm()) / scale, 1e-12) << name(s, p);
    }
}
