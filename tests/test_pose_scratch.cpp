// The per-pose scratch (spring.hpp, PoseScratch) holds no result: a call with a scratch that
// has seen other designs and angles gives bit for bit what it gives with a fresh scratch.
// Its entries are keyed by θ (the trigonometry) and by (n, θ) (the coil frames and sums);
// the cases below change one key component at a time, so a key that omitted n or θ, compared
// θ with == (−0 = +0), or looked at ⌊n⌋ or the coil count instead of n would serve a stale
// entry and fail. Each case first checks that the two calls do differ when computed fresh,
// so that a stale entry could not go unseen.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "paper_fixture.hpp"
#include "springopt/joint.hpp"
#include "springopt/manufacturing.hpp"

using namespace springopt;
using springopt::testing::paper_joint;
using springopt::testing::paper_spring;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof v);
  return u;
}

// Every double of a pose evaluation, in a fixed order.
std::vector<double> figures(const PoseMechanics& pm) {
  std::vector<double> v = {pm.kin.x, pm.kin.l[0], pm.kin.l[1], pm.spring.f, pm.joint.f, pm.T.x(), pm.T.y()};
  for (const auto* m : {&pm.kin.A, &pm.kin.B}) v.insert(v.end(), m->data(), m->data() + m->size());
  v.insert(v.end(), pm.Kp.data(), pm.Kp.data() + pm.Kp.size());
  v.insert(v.end(), pm.K.data(), pm.K.data() + pm.K.size());
  v.insert(v.end(), pm.KJ.data(), pm.KJ.data() + pm.KJ.size());
  const Vec3 f = pm.f.vec();
  v.insert(v.end(), f.data(), f.data() + 3);
  return v;
}

std::vector<double> figures(const ComplianceParts& c) {
  std::vector<double> v(c.bending.data(), c.bending.data() + 9);
  v.insert(v.end(), c.torsion.data(), c.torsion.data() + 9);
  return v;
}

std::vector<double> figures(const CoilLoad& c) { return {c.Z0, c.F_cx, c.F_cy, c.s}; }

// Same bits in every entry (EXPECT_EQ on doubles would let −0 pass for +0).
template <class A, class B>
void expect_bits(const A& a, const B& b, const std::string& what) {
  const std::vector<double> x = figures(a), y = figures(b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(bits(x[i]), bits(y[i])) << what << ", entry " << i;
}

template <class A, class B>
bool differ(const A& a, const B& b) {
  const std::vector<double> x = figures(a), y = figures(b);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (bits(x[i]) != bits(y[i])) return true;
  return false;
}

PoseMechanics fresh(const Joint& j, const Spring& s, Pose p) {
  PoseScratch own;
  return evaluate_pose(j, s, {}, p, true, own);
}

struct Call {
  Spring s;
  Pose p;
};

std::string name(const Call& c) {
  return "n = " + std::to_string(c.s.n) + ", R = " + std::to_string(c.s.R) + ", y = " + std::to_string(c.p.y) +
         ", theta = " + std::to_string(c.p.theta);
}

}  // namespace

TEST(PoseScratch, AReusedScratchGivesWhatAFreshOneGivesOverInterleavedDesignsAndAngles) {
  const Joint j = paper_joint();
  // Designs whose whole and partial coils differ (whole n, fractional n with another
  // span, the same n with another radius), visited in an order that returns to earlier
  // (n, θ) after others: every entry is replaced and refilled several times.
  const std::vector<Spring> springs = {paper_spring(10, 4, 0.015, 0.0015), paper_spring(7.25, 2, 0.012, 0.0013),
                                       paper_spring(3.5, 4, 0.015, 0.0015), paper_spring(10, 1, 0.011, 0.0015),
                                       paper_spring(14, 4, 0.018, 0.0016)};
  const std::vector<double> thetas = {-1.2, -0.6, 0.0, -0.6, 0.3, -1e-9};
  const std::vector<double> ys = {0.045, 0.06, 0.08};
  PoseScratch reused;
  int calls = 0;
  for (int round = 0; round < 2; ++round)
    for (std::size_t t = 0; t < thetas.size(); ++t)
      for (std::size_t i = 0; i < springs.size(); ++i) {
        // Interleave: the design changes fastest in the first round, y in the second.
        const Spring& s = springs[(i + t) % springs.size()];
        for (double y : ys) {
          const Pose p{round == 0 ? ys[(t + i) % ys.size()] : y, thetas[t]};
          expect_bits(evaluate_pose(j, s, {}, p, true, reused), fresh(j, s, p), name({s, p}));
          expect_bits(evaluate_pose(j, s, {}, p, true), fresh(j, s, p), name({s, p}) + " (own scratch)");
          ++calls;
        }
      }
  EXPECT_EQ(calls, 2 * 6 * 5 * 3);
}

// One key component changed at a time, the rest equal: same θ and another n (whole,
// fractional with the same ⌊n⌋ and coil count, fractional with another coil count), same
// n and another θ, and θ = −0 after +0. The second call of each pair uses the scratch the
// first filled.
TEST(PoseScratch, EveryKeyComponentIsPartOfTheKey) {
  const Joint j = paper_joint();
  auto spring = [](double n) { return paper_spring(n, 4, 0.015, 0.0015); };
  const std::vector<std::pair<Call, Call>> pairs = {
      {{spring(10), {0.06, -0.6}}, {spring(8), {0.06, -0.6}}},      // same θ, another n
      {{spring(7.25), {0.06, -0.6}}, {spring(7.5), {0.06, -0.6}}},  // same ⌊n⌋ and coil count
      {{spring(7.0), {0.06, -0.6}}, {spring(7.25), {0.06, -0.6}}},  // same ⌊n⌋, a partial coil more
      {{spring(10), {0.06, -0.6}}, {spring(10), {0.06, -0.3}}},     // same n, another θ
      {{spring(10), {0.06, 0.0}}, {spring(10), {0.06, -0.0}}},      // θ = +0, then −0
  };
  for (const auto& [first, second] : pairs) {
    const std::string what = name(first) + " then " + name(second);
    ASSERT_TRUE(differ(fresh(j, first.s, first.p), fresh(j, second.s, second.p))) << what;
    PoseScratch scratch;
    evaluate_pose(j, first.s, {}, first.p, true, scratch);
    expect_bits(evaluate_pose(j, second.s, {}, second.p, true, scratch), fresh(j, second.s, second.p), what);
    // The coil sums and frames alone, through the functions that read them.
    const Vec2 end(platform_x(j.geometry, second.p), second.p.y);
    PoseScratch own, used;
    compliance_parts(first.s.n, first.s.R, first.p, end, used);
    expect_bits(compliance_parts(second.s.n, second.s.R, second.p, end, used),
                compliance_parts(second.s.n, second.s.R, second.p, end, own), what + " (compliance_parts)");
    const SpringForce f{-80.0, -30.0, -0.5};  // f_y, f_x [N], m [N·m]
    for (int k = 0; k < coil_count(second.s.n); ++k) {
      coil_load(first.s.n, first.p, end, f, std::min(k, coil_count(first.s.n) - 1), used);
      expect_bits(coil_load(second.s.n, second.p, end, f, k, used), coil_load(second.s.n, second.p, end, f, k),
                  what + " (coil_load, coil " + std::to_string(k) + ")");
    }
  }
}

// A call that throws (n out of range) leaves no half-filled entry behind.
TEST(PoseScratch, ACallThatThrowsLeavesNoStaleEntry) {
  const Joint j = paper_joint();
  const Pose p{0.06, -0.6};
  const Vec2 end(platform_x(j.geometry, p), p.y);
  PoseScratch scratch;
  compliance_parts(10, 0.015, p, end, scratch);
  EXPECT_THROW(compliance_parts(-1.0, 0.015, p, end, scratch), std::invalid_argument);
  expect_bits(compliance_parts(10, 0.015, p, end, scratch), compliance_parts(10, 0.015, p, end), "after a throw");
  expect_bits(compliance_parts(7.25, 0.015, p, end, scratch), compliance_parts(7.25, 0.015, p, end),
              "another n after a throw");
}

// The workspace analysis owns its scratch: a design analysed after others gives what it
// gave first (the former per-thread caches were shared by every analysis of a thread).
TEST(PoseScratch, AnAnalysisDoesNotDependOnTheAnalysesBeforeIt) {
  const Joint j = paper_joint();
  const Limits lim = springopt::testing::paper_limits();
  WorkspaceOptions wo;
  wo.ntheta = 8;
  wo.area_rel_tol = 1e-3;
  const Spring a = paper_spring(10, 4, 0.015, 0.0015), b = paper_spring(7.25, 2, 0.012, 0.0013);
  const WorkspaceResult first = analyse_workspace(j, a, lim, {}, wo);
  analyse_workspace(j, b, lim, {}, wo);
  const WorkspaceResult again = analyse_workspace(j, a, lim, {}, wo);
  EXPECT_EQ(bits(first.A_w), bits(again.A_w));
  EXPECT_EQ(bits(first.A_xy), bits(again.A_xy));
  EXPECT_EQ(bits(first.min_fJ), bits(again.min_fJ));
  EXPECT_EQ(first.poses_evaluated, again.poses_evaluated);
  EXPECT_GT(first.A_w, 0.0);
}
