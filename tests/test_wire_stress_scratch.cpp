// The wire-stress search's scratch (manufacturing.hpp, WireStressScratch) holds no result:
// one scratch reused across springs whose coil counts differ (whole and fractional n, so
// the per-coil arrays grow and shrink and the partial coil's α grid changes span) gives bit
// for bit what a fresh scratch gives. Catches a stale partial-coil grid or per-coil entry
// carried from one call into the next (what the thread_local caches it replaces risked).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "paper_fixture.hpp"
#include "springopt/manufacturing.hpp"

using namespace springopt;
using springopt::testing::paper_spring;

namespace {

Vec2 end_of(Pose p) { return Vec2(-(p.y - 0.025) * std::tan(p.theta), p.y); }

void expect_same(const WireStress& a, const WireStress& b, const std::string& what) {
  EXPECT_EQ(a.tau_eq, b.tau_eq) << what;
  EXPECT_EQ(a.tau_torsion, b.tau_torsion) << what;
  EXPECT_EQ(a.sigma_bending, b.sigma_bending) << what;
  EXPECT_EQ(a.coil, b.coil) << what;
  EXPECT_EQ(a.alpha, b.alpha) << what;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.moments(k), b.moments(k)) << what;
}

}  // namespace

TEST(WireStressScratch, AReusedScratchGivesWhatAFreshOneGives) {
  WireStressScratch reused;
  // Large n, then a fractional n (partial coil of span 2π·0.25), a smaller fractional n
  // (another span), whole n (no partial coil), and the first again.
  for (double n : {14.0, 7.25, 3.5, 10.0, 7.25, 14.0}) {
    const Spring s = paper_spring(n, 4, 0.015, 0.0015);
    for (double th : {-1.2, -0.4, 0.3}) {
      const Pose p{0.05, th};
      const SpringForce f{-80.0, -30.0, -0.5};  // f_y, f_x [N], m [N·m]
      WireStressScratch fresh;
      const std::string what = "n = " + std::to_string(n) + ", theta = " + std::to_string(th);
      expect_same(max_wire_stress(s, p, end_of(p), f, reused), max_wire_stress(s, p, end_of(p), f, fresh), what);
      expect_same(max_wire_stress(s, p, end_of(p), f, reused), max_wire_stress(s, p, end_of(p), f), what + " (own scratch)");
    }
  }
}
