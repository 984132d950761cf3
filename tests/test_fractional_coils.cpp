// Fractional active coils (docs/MODEL.md §3.5): an integer n gives the former figures bit
// for bit, the partial last coil's closed form agrees with direct quadrature, the axial rate
// is G d⁴/(8 D³ n) for any n, and the compliance and A_w are continuous in n.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_fixture.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/spring.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;
using springopt::testing::paper_spring;

namespace {

double rel(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

Vec2 platform_centre(Pose p) { return Vec2(-(p.y - 0.025) * std::tan(p.theta), p.y); }

// Upper triangles (00, 01, 02, 11, 12, 22) of bending then torsion.
struct SnapshotCase {
  int n;
  double R, y, theta;
  double closed[12];
  double quadrature[12];  // 24 nodes
};

// REGRESSION SNAPSHOT (labelled as such): compliance parts printed with %a by the code before
// fractional n was introduced (commit d6b2ccb, src/spring.cpp with `int n`), at the poses
// (0.06, −0.6), (0.035, −1.4), (0.095, 0), (0.05, −1e-9) for n = 10 and two bent poses of
// n = 5 and 25. An integer n must reproduce them exactly: the partial-coil code must add
// nothing and the whole-coil arithmetic must be unchanged.
const SnapshotCase kSnapshot[] = {
    {10, 0x1.eb851eb851eb8p-7, 0x1.eb851eb851eb8p-5, -0x1.3333333333333p-1, {0x1.6af784456c304p-13, -0x1.47ae1b1da0298p-12, 0x1.11fb494db7ff7p-7, 0x1.4dc659bb7a59ap-11, -0x1.c08eaffce2265p-7, 0x1.e28c731eb695p-2, 0x1.73d0094567c9cp-12, -0x1.ee21a0ecc56bp-13, 0x1.11fb494db7ff7p-7, 0x1.26744666945b6p-11, -0x1.c08eaffce2265p-7, 0x1.e28c731eb695p-2}, {0x1.6af784456c2fdp-13, -0x1.47ae1b1da0299p-12, 0x1.11fb494db7ff2p-7, 0x1.4dc659bb7a58fp-11, -0x1.c08eaffce2263p-7, 0x1.e28c731eb6933p-2, 0x1.73d0094567c96p-12, -0x1.ee21a0ecc56abp-13, 0x1.11fb494db7ffp-7, 0x1.26744666945b2p-11, -0x1.c08eaffce225ep-7, 0x1.e28c731eb6943p-2}},
    {10, 0x1.eb851eb851eb8p-7, 0x1.1eb851eb851ecp-5, -0x1.6666666666666p+0, {0x1.2c3891bdc27aep-10, -0x1.978fe5197b764p-12, 0x1.6f17d1a98d5d7p-6, 0x1.b4afa7aa533e9p-13, -0x1.ac8fa1d78e017p-8, 0x1.e28c731eb695p-2, 0x1.432720e7c3bc9p-10, -0x1.27896e734846p-12, 0x1.6f17d1a98d5d7p-6, 0x1.dc35609d4c7f3p-13, -0x1.ac8fa1d78e017p-8, 0x1.e28c731eb695p-2}, {0x1.2c3891bdc27abp-10, -0x1.978fe5197b765p-12, 0x1.6f17d1a98d5dp-6, 0x1.b4afa7aa533e5p-13, -0x1.ac8fa1d78e01p-8, 0x1.e28c731eb6933p-2, 0x1.432720e7c3bc3p-10, -0x1.27896e7348467p-12, 0x1.6f17d1a98d5d3p-6, 0x1.dc35609d4c7f3p-13, -0x1.ac8fa1d78e01p-8, 0x1.e28c731eb6943p-2}},
    {10, 0x1.eb851eb851eb8p-7, 0x1.851eb851eb852p-4, 0x0p+0, {0x0p+0, 0x0p+0, 0x0p+0, 0x1.8f47c761c139p-10, -0x1.6ebca9694315p-6, 0x1.e28c731eb695p-2, 0x1.bcb7817117adbp-13, 0x0p+0, 0x0p+0, 0x1.73c49ad25317p-10, -0x1.6ebca9694315p-6, 0x1.e28c731eb695p-2}, {0x1.5c54f4031e1b8p-123, 0x1.402a067df8271p-69, -0x1.9e6150c63e2fdp-65, 0x1.8f47c761c138ap-10, -0x1.6ebca9694314dp-6, 0x1.e28c731eb6933p-2, 0x1.bcb7817117ad2p-13, 0x1.96bbcp-65, -0x1.37p-60, 0x1.73c49ad25317p-10, -0x1.6ebca9694314dp-6, 0x1.e28c731eb6943p-2}},
    {10, 0x1.eb851eb851eb8p-7, 0x1.999999999999ap-5, -0x1.12e0be826d695p-30, {0x1.c7d0b54adb689p-73, -0x1.4b0829f8b0aafp-42, 0x1.15b816e36f69ap-37, 0x1.056617252a436p-11, -0x1.8209f5b22baa7p-7, 0x1.e28c731eb695p-2, 0x1.bcb7817117adbp-13, -0x1.540bd476cb0bbp-43, 0x1.15b816e36f69ap-37, 0x1.9bee68e35f9cbp-12, -0x1.8209f5b22baa7p-7, 0x1.e28c731eb695p-2}, {0x1.c7d0b597e5317p-73, -0x1.4b082a127404p-42, 0x1.15b8170ee880ap-37, 0x1.056617252a435p-11, -0x1.8209f5b22ba98p-7, 0x1.e28c731eb6933p-2, 0x1.bcb7817117ad8p-13, -0x1.540bd1441d2p-43, 0x1.15b8156ap-37, 0x1.9bee68e35f9cap-12, -0x1.8209f5b22baap-7, 0x1.e28c731eb6943p-2}},
    {5, 0x1.47ae147ae147bp-6, 0x1.eb851eb851eb8p-5, -0x1.3333333333333p-1, {0x1.fa88498b5162cp-14, -0x1.ccee3a56adf65p-13, 0x1.710de8e2d5ea8p-8, 0x1.f219fadbc6e64p-12, -0x1.2a87aec2c7345p-7, 0x1.41b2f769cf0ep-2, 0x1.66026bbd5d8a3p-12, -0x1.21529a15c3a99p-13, 0x1.710de8e2d5ea8p-8, 0x1.8fd98f446a152p-12, -0x1.2a87aec2c7345p-7, 0x1.41b2f769cf0ep-2}, {0x1.fa88498b51623p-14, -0x1.ccee3a56adf61p-13, 0x1.710de8e2d5e9dp-8, 0x1.f219fadbc6e6p-12, -0x1.2a87aec2c7343p-7, 0x1.41b2f769cf0dbp-2, 0x1.66026bbd5d89cp-12, -0x1.21529a15c3a97p-13, 0x1.710de8e2d5ea2p-8, 0x1.8fd98f446a14fp-12, -0x1.2a87aec2c733ep-7, 0x1.41b2f769cf0dbp-2}},
    {25, 0x1.0a3d70a3d70a4p-5, 0x1.eb851eb851eb8p-5, -0x1.3333333333333p-1, {0x1.309358dfbf314p-10, -0x1.25d8b9c9a5d49p-9, 0x1.71f51a6415896p-5, 0x1.5e3401b376e84p-8, -0x1.2fdd6abf9ce55p-4, 0x1.46b9c347764a4p+1, 0x1.75b0ac9a456f6p-8, -0x1.620d3f3b9e744p-13, 0x1.71f51a6415896p-5, 0x1.cac16128fe989p-9, -0x1.2fdd6abf9ce55p-4, 0x1.46b9c347764a4p+1}, {0x1.309358dfbf30ep-10, -0x1.25d8b9c9a5d4bp-9, 0x1.71f51a6415884p-5, 0x1.5e3401b376e8bp-8, -0x1.2fdd6abf9ce4ap-4, 0x1.46b9c347764a6p+1, 0x1.75b0ac9a456f6p-8, -0x1.620d3f3b9e73ep-13, 0x1.71f51a6415892p-5, 0x1.cac16128fe98ap-9, -0x1.2fdd6abf9ce5dp-4, 0x1.46b9c347764aap+1}},
    {25, 0x1.0a3d70a3d70a4p-5, 0x1.851eb851eb852p-4, 0x0p+0, {0x0p+0, 0x0p+0, 0x0p+0, 0x1.53f42053ea87ep-7, -0x1.f09f7abe8ad73p-4, 0x1.46b9c347764a4p+1, 0x1.6162ee3f5df21p-8, 0x0p+0, 0x0p+0, 0x1.f746737f23149p-8, -0x1.f09f7abe8ad73p-4, 0x1.46b9c347764a4p+1}, {0x1.3971115a61fd4p-119, 0x1.49cf0f9cdca26p-65, -0x1.afd5886807457p-61, 0x1.53f42053ea86cp-7, -0x1.f09f7abe8ad74p-4, 0x1.46b9c347764a6p+1, 0x1.6162ee3f5df31p-8, 0x1.fd1528p-63, -0x1.08p-62, 0x1.f746737f23147p-8, -0x1.f09f7abe8ad6dp-4, 0x1.46b9c347764aap+1}},
};

void expect_bits(const ComplianceParts& p, const double (&want)[12], const char* what, int n) {
  int k = 0;
  for (const Mat3* m : {&p.bending, &p.torsion})
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j, ++k) EXPECT_EQ((*m)(i, j), want[k]) << what << " n=" << n << " entry " << k;
}

WorkspaceResult workspace_of(double n, WorkspaceLoads* loads = nullptr) {
  const Spring s = paper_spring(n, 4, 0.015, 0.0015);
  return loads ? analyse_workspace(paper_joint(), s, paper_limits(), {}, {}, make_loads_observer(s, loads))
               : analyse_workspace(paper_joint(), s, paper_limits(), {}, {});
}

}  // namespace

TEST(FractionalCoils, IntegerNReproducesTheFormerComplianceBitForBit) {
  for (const SnapshotCase& c : kSnapshot) {
    const Pose p{c.y, c.theta};
    expect_bits(compliance_parts(c.n, c.R, p, platform_centre(p)), c.closed, "closed form", c.n);
    expect_bits(compliance_parts_quadrature(c.n, c.R, p, platform_centre(p), 24), c.quadrature, "quadrature", c.n);
  }
}

TEST(FractionalCoils, IntegerNReproducesTheFormerPaperDesignFiguresBitForBit) {
  // REGRESSION SNAPSHOT (same origin as above): the paper's design at default options.
  // A_w, A_xy and feasible_samples retaken for issue 13 (panels with a change of topology
  // are refined by their trapezoid bound: A_w moved by 1.6e-11 relative, within its 4.9e-9
  // estimate; min_fJ and the stress are unchanged). Retaken again for issue 13's structure
  // signature (a panel is smooth only if each interval end keeps its bounding constraint):
  // A_w moved by 8.7e-11 (2.2e-9 relative) within its 4.7e-9 estimate, more panels are
  // refined, so there are 4670 feasible samples instead of 3861 and the largest model
  // stress over them rose by 4.6e-6 relative; min_fJ is unchanged. Retaken for issue 13's
  // predicted sections (a refined section between sections of one structure is found from
  // its neighbours' ends, without the y grid, and so is an initial panel's midpoint between
  // ends of one structure; a section still on the grid warm-starts its roots): A_w moved by
  // 3.5e-13 (9.0e-12 relative) within its 4.7e-9 estimate, the grid nodes of predicted
  // sections are no longer samples (2120 instead of 4670); min_fJ is bit for bit unchanged,
  // the largest model stress (at an interval end, a root) moved by 9.0e-14 relative.
  WorkspaceLoads loads;
  const WorkspaceResult w = workspace_of(10, &loads);
  EXPECT_EQ(w.A_w, 0x1.3fdf3acc29178p-5);
  EXPECT_EQ(w.min_fJ, 0x1.d7d9a3645d8c3p+30);
  EXPECT_EQ(w.A_xy, 0x1.e345bcda74ec4p-10);
  EXPECT_EQ(loads.max_stress.tau_eq, 0x1.9cd557d0d366ap+28);
  EXPECT_EQ(w.feasible_samples, 2120);
}

TEST(FractionalCoils, TheEngineBeforePredictedSectionsIsKeptBitForBit) {
  // REGRESSION SNAPSHOT: the figures of the test above as they were before issue 13's
  // predicted sections (commit b6c47b1). WorkspaceOptions::predicted_sections = false is
  // documented as that engine, bit for bit (the benchmarks' reference path); this pins it.
  const Spring s = paper_spring(10, 4, 0.015, 0.0015);
  WorkspaceOptions grid;
  grid.predicted_sections = false;
  WorkspaceLoads loads;
  const WorkspaceResult w = analyse_workspace(paper_joint(), s, paper_limits(), {}, grid, make_loads_observer(s, &loads));
  EXPECT_EQ(w.A_w, 0x1.3fdf3acc356d3p-5);
  EXPECT_EQ(w.min_fJ, 0x1.d7d9a3645d8c3p+30);
  EXPECT_EQ(w.A_xy, 0x1.e345bcda84d9ap-10);
  EXPECT_EQ(loads.max_stress.tau_eq, 0x1.9cd557d0d38f9p+28);
  EXPECT_EQ(w.feasible_samples, 4670);
  EXPECT_EQ(w.poses_evaluated, 20782);
  EXPECT_EQ(w.sections_predicted, 0);
}

TEST(FractionalCoils, CoilCountAndSpans) {
  const double two_pi = 2.0 * M_PI;
  EXPECT_EQ(coil_count(10.0), 10);
  EXPECT_EQ(coil_count(10.5), 11);
  EXPECT_EQ(coil_count(1.0), 1);
  EXPECT_EQ(coil_span(10.0, 9), two_pi);
  EXPECT_EQ(coil_span(10.5, 9), two_pi);
  EXPECT_DOUBLE_EQ(coil_span(10.5, 10), 0.5 * two_pi);
  EXPECT_DOUBLE_EQ(coil_span(7.25, 7), 0.25 * two_pi);
  // The spans add up to 2π n.
  for (double n : {1.5, 3.01, 9.99, 10.0, 10.75}) {
    double sum = 0.0;
    for (int k = 0; k < coil_count(n); ++k) sum += coil_span(n, k);
    EXPECT_NEAR(sum, two_pi * n, 1e-12) << n;
  }
}

// The closed form of the partial coil (its own α integrals over [0, 2πf]) against direct
// Gauss–Legendre quadrature over the same angle, which builds the element geometry itself.
TEST(FractionalCoils, PartialCoilClosedFormMatchesQuadrature) {
  for (double n : {1.5, 3.01, 7.25, 9.99, 10.5, 24.75})
    for (double R : {0.015, 0.0325})
      for (double y : {0.035, 0.07})
        for (double th : {-1.4, -0.6, -1e-5, 0.0}) {
          const Pose p{y, th};
          const ComplianceParts a = compliance_parts(n, R, p, platform_centre(p));
          const ComplianceParts b = compliance_parts_quadrature(n, R, p, platform_centre(p), 24);
          EXPECT_LT(rel(a.bending, b.bending), 1e-12) << n << " " << R << " " << y << " " << th;
          EXPECT_LT(rel(a.torsion, b.torsion), 1e-12) << n << " " << R << " " << y << " " << th;
        }
}

// Straight spring under an axial force: every element carries the torsion −R F (a partial
// turn too), so the axial rate is G d⁴/(8 D³ n) for any real n, in both integral paths.
TEST(FractionalCoils, AxialRateIsTheClassicalClosedFormForNonIntegerN) {
  for (double n : {1.5, 3.01, 7.25, 10.5, 24.75})
    for (int material : {1, 4, 5})
      for (CoilIntegral how : {CoilIntegral::closed_form, CoilIntegral::gauss_legendre}) {
        const Spring s = paper_spring(n, material, 0.015, 0.0015);
        SpringOptions opt;
        opt.integral = how;
        const Mat3 D = compliance(s, Pose{0.07, 0.0}, Vec2(0.0, 0.07), opt);
        const double d = 2.0 * s.r, Dm = 2.0 * s.R;
        const double hand = s.G * std::pow(d, 4) / (8.0 * std::pow(Dm, 3) * n);
        EXPECT_NEAR(1.0 / D(yxt::y, yxt::y) / hand, 1.0, 1e-12) << n << " " << material;
        EXPECT_NEAR(axial_rate(s) / hand, 1.0, 1e-12);
      }
}

// The compliance is continuous in n at a whole number from both sides: the partial coil
// vanishes as f → 0 (n → 10⁺) and becomes the whole tenth coil as f → 1 (n → 10⁻). The
// one-sided difference quotients at δ = 1e-3 and 1e-6 agree to 1 % (a jump J would make
// the second 1000 times larger than the first); no numerical noise enters the compliance.
TEST(FractionalCoils, ComplianceIsContinuousAtAWholeNumberOfCoils) {
  const Spring base = paper_spring(10, 4, 0.015, 0.0015);
  for (double th : {-1.0, -0.3, 0.0}) {
    const Pose p{0.06, th};
    const Mat3 D10 = compliance(base, p, platform_centre(p));
    for (double side : {-1.0, 1.0}) {
      auto quotient = [&](double delta) {
        Spring s = base;
        s.n = 10.0 + side * delta;
        return ((compliance(s, p, platform_centre(p)) - D10) / delta).eval();
      };
      const Mat3 q3 = quotient(1e-3), q6 = quotient(1e-6);
      EXPECT_LT(rel(q6, q3), 1e-2) << "theta " << th << " side " << side;
    }
  }
}

// A_w is continuous at n = 10: the change over δ = 1e-3 and 1e-4 is bounded by δ times the
// one-sided derivative measured at δ = 1e-2 (with 10 % for curvature) plus the two areas'
// error estimates. A jump of more than ~2e-8 m·rad (a few error estimates) fails it.
TEST(FractionalCoils, WorkspaceAreaIsContinuousInN) {
  const WorkspaceResult w10 = workspace_of(10.0);
  for (double side : {-1.0, 1.0}) {
    const WorkspaceResult coarse = workspace_of(10.0 + side * 1e-2);
    const double slope = std::abs(coarse.A_w - w10.A_w) / 1e-2;
    for (double delta : {1e-3, 1e-4}) {
      const WorkspaceResult w = workspace_of(10.0 + side * delta);
      const double bound = 1.1 * slope * delta + w.A_w_error + w10.A_w_error;
      EXPECT_LE(std::abs(w.A_w - w10.A_w), bound) << "side " << side << " delta " << delta;
    }
    // And the derivative itself is bounded: the change over one hundredth of a coil is
    // below a hundredth of the largest change between neighbouring whole numbers, 9 → 10 → 11.
    const double coil_step = std::max(std::abs(workspace_of(11.0).A_w - w10.A_w), std::abs(w10.A_w - workspace_of(9.0).A_w));
    EXPECT_LE(slope * 1e-2, coil_step) << "side " << side;
  }
}

// The wire-stress search covers the partial coil over its own angle: the fast search and
// the reference (internal_moments on a 720-point grid per coil) agree for fractional n.
TEST(FractionalCoils, WireStressSearchCoversThePartialCoil) {
  for (double n : {1.5, 7.25, 10.5}) {
    const Spring s = paper_spring(n, 4, 0.015, 0.0015);
    for (double th : {-1.2, -0.4, 0.0}) {
      const Pose p{0.05, th};
      const SpringForce f{-80.0, -30.0, -0.5};  // f_y, f_x [N], m [N·m]
      const WireStress a = max_wire_stress(s, p, platform_centre(p), f);
      const WireStress b = max_wire_stress_reference(s, p, platform_centre(p), f, 720);
      EXPECT_NEAR(a.tau_eq / b.tau_eq, 1.0, 1e-10) << n << " " << th;
      EXPECT_LT(a.coil, coil_count(n));
      EXPECT_LE(a.alpha, coil_span(n, a.coil) + 1e-12);
    }
  }
}
