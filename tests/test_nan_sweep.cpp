// No NaN through a feasibility test (issue 15): absurd inputs given straight to the
// evaluator (bypassing the parser's bounds) must never yield a feasible pose whose figures
// are not finite, nor a non-finite reported area. Before the fix, R = 1e300 gave NaN
// tensions that `min(T) < T_min` let through: thousands of "feasible" samples with
// A_w = 0 and min_fJ null.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "paper_fixture.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;
using springopt::testing::paper_choice;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(const PoseMechanics& pm) {
  return std::isfinite(pm.kin.x) && std::isfinite(pm.kin.l[0]) && std::isfinite(pm.kin.l[1]) && pm.T.allFinite() &&
         pm.f.vec().allFinite();
}

struct Case {
  std::string name;
  Joint joint;
  Spring spring;
  bool refused = false;  // the library refuses it (std::invalid_argument) instead
};

std::vector<Case> absurd_cases() {
  std::vector<Case> out;
  auto add = [&](const std::string& name, auto edit) {
    Case c{name, paper_joint(), paper_choice()};
    edit(c);
    out.push_back(c);
  };
  add("R=1e300", [](Case& c) { c.spring.R = 1e300; });
  add("r=1e-300", [](Case& c) { c.spring.r = 1e-300; });
  add("r=1e300", [](Case& c) { c.spring.r = 1e300; });
  add("n=1e300", [](Case& c) { c.spring.n = 1e300, c.refused = true; });  // the coil index would overflow
  add("n=NaN", [](Case& c) { c.spring.n = kNaN, c.refused = true; });
  add("E=1e300", [](Case& c) { c.spring.E = 1e300; });
  add("G=1e-300", [](Case& c) { c.spring.G = 1e-300; });
  add("H0=1e300", [](Case& c) { c.spring.H0 = 1e300; });
  add("a=1e300", [](Case& c) { c.joint.geometry.a = 1e300; });
  add("b=1e300", [](Case& c) { c.joint.geometry.b = 1e300; });
  add("d=1e300", [](Case& c) { c.joint.geometry.d = 1e300; });
  add("a=1e-300", [](Case& c) { c.joint.geometry.a = 1e-300; });
  add("E_c=1e300", [](Case& c) { c.joint.cable.E_c = 1e300; });
  add("wrench=1e300", [](Case& c) { c.joint.external_wrench = Vec3(1e300, -1e300, 1e300); });
  add("R=NaN", [](Case& c) { c.spring.R = kNaN; });
  add("a=NaN", [](Case& c) { c.joint.geometry.a = kNaN; });
  return out;
}

}  // namespace

// The classification itself: a pose whose tensions (or x, or lengths) are NaN is never
// feasible. Each line is one comparison that a NaN used to pass.
TEST(NanFeasibility, ClassifyRefusesEveryNaNFigure) {
  const Limits lim = paper_limits();
  PoseMechanics pm;
  pm.kin.pose = {0.06, -0.6};
  pm.kin.singular = false;
  pm.kin.x = 0.04;
  pm.kin.l[0] = pm.kin.l[1] = 0.05;
  pm.T = Vec2(10.0, 10.0);
  ASSERT_EQ(classify(lim, pm), Reason::feasible);
  auto with = [&](auto edit) {
    PoseMechanics q = pm;
    edit(q);
    return classify(lim, q);
  };
  EXPECT_EQ(with([](PoseMechanics& q) { q.T = Vec2(kNaN, kNaN); }), Reason::tension_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.T.y() = kNaN; }), Reason::tension_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.x = kNaN; }), Reason::x_below_min);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.l[1] = kNaN; }), Reason::cable_too_short);
  EXPECT_EQ(with([](PoseMechanics& q) { q.kin.pose.y = kNaN; }), Reason::outside_range);
  EXPECT_EQ(with([](PoseMechanics& q) { q.T.x() = std::numeric_limits<double>::infinity(); }), Reason::tension_above_max);
}

// A NaN determinant counts as singular.
TEST(NanFeasibility, NaNKinematicsAreSingular) {
  JointGeometry g = paper_joint().geometry;
  g.a = kNaN;
  EXPECT_TRUE(kinematics(g, {0.06, -0.6}).singular);
}

// The sweep: every absurd case, on a coarse grid and through the whole workspace analysis.
TEST(NanFeasibility, AbsurdInputsGiveNoNonFiniteFeasiblePoseOrFigure) {
  const Limits lim = paper_limits();
  WorkspaceOptions wo;
  wo.ny = 8;
  wo.ntheta = 4;
  wo.max_depth = 3;
  int through = 0;  // cases that reach the model rather than its validity rules
  for (const Case& c : absurd_cases()) {
    std::string why;
    if (c.refused || !c.spring.valid(&why) || !c.joint.valid(&why)) {  // valid.cpp refuses most of them
      EXPECT_THROW(analyse_workspace(c.joint, c.spring, lim, {}, wo), std::invalid_argument) << c.name;
      EXPECT_THROW(workspace_map(c.joint, c.spring, lim, {}, 2, 2), std::invalid_argument) << c.name;
      continue;
    }
    ++through;
    int bad = 0;
    for (const MapRow& row : workspace_map(c.joint, c.spring, lim, {}, 12, 12))
      if (row.reason == Reason::feasible && !finite(row.mech)) ++bad;
    EXPECT_EQ(bad, 0) << c.name << ": feasible map poses with non-finite figures";
    int observed_bad = 0;
    const WorkspaceResult w = analyse_workspace(c.joint, c.spring, lim, {}, wo, [&](const PoseMechanics& pm) {
      if (!finite(pm) || !std::isfinite(pm.joint.f)) ++observed_bad;
    });
    EXPECT_EQ(observed_bad, 0) << c.name << ": feasible samples with non-finite figures";
    for (double v : {w.A_w, w.A_w_error, w.A_xy, w.A_xy_error})
      EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << c.name << ": " << v;
    // min_fJ is null (NaN) exactly when no feasible sample exists, and finite otherwise.
    EXPECT_EQ(std::isfinite(w.min_fJ), w.feasible_samples > 0) << c.name << ": " << w.min_fJ << ", " << w.feasible_samples;
    // (A_w may be positive with no sample: E_c = 1e300 leaves the tensions, hence the
    // workspace, as they are, while f_J is no number anywhere; such a design then has no
    // min_fJ and cannot satisfy a constraint on it.)
  }
  EXPECT_GE(through, 2) << "G=1e-300 and a=1e-300 pass the validity rules and must reach the model";
}
