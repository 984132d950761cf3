// Every option struct refuses an invalid value with its reason (src/valid.cpp), and every
// library entry point refuses an invalid struct with std::invalid_argument instead of
// returning NaN, or zero dressed as a result (the two the typed-study issue found:
// ntheta = 0 gave A_w = 0 ± 0, n = 0 gave min_fJ = -nan).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "paper_fixture.hpp"
#include "springopt/search.hpp"
#include "springopt/workspace.hpp"
#include "springopt/workspace_stats.hpp"

using namespace springopt;
using namespace springopt::testing;

namespace {

// x.valid() is false, and its reason names `field`.
template <class T>
void refused(const T& x, const std::string& field) {
  std::string why;
  EXPECT_FALSE(x.valid(&why)) << field;
  EXPECT_EQ(why.rfind(field + ": ", 0), 0u) << why;
  EXPECT_FALSE(x.valid());  // a null `why` is allowed
}

std::string what(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Valid, ThePapersValuesAndTheDefaultsAreValid) {
  EXPECT_TRUE(paper_choice().valid());
  EXPECT_TRUE(paper_joint().valid());
  EXPECT_TRUE(paper_limits().valid());
  EXPECT_TRUE(SpringOptions{}.valid());
  EXPECT_TRUE(WorkspaceOptions{}.valid());
  EXPECT_TRUE(NloptSpec{}.valid());
  EXPECT_TRUE(Nsga2Spec{}.valid());
  EXPECT_TRUE(RunOptions{}.valid());
}

TEST(Valid, EachStructNamesTheFieldThatBreaksItsRule) {
  auto spring = [](auto edit) { Spring s = paper_choice(); edit(s); return s; };
  refused(spring([](Spring& s) { s.n = 0; }), "n");
  refused(spring([](Spring& s) { s.n = NAN; }), "n");
  refused(spring([](Spring& s) { s.R = 15; }), "R");  // 15 m: millimetres read as metres
  refused(spring([](Spring& s) { s.r = s.R; }), "R");
  refused(spring([](Spring& s) { s.H0 = 0.01; }), "H0");  // shorter than 10 coils of 3 mm
  refused(spring([](Spring& s) { s.G = 0; }), "G");
  refused(spring([](Spring& s) { s.E = INFINITY; }), "E");
  SpringOptions so;
  so.quadrature_nodes = 1;
  refused(so, "quadrature_nodes");
  WorkspaceOptions wo;
  wo.ntheta = 0;
  refused(wo, "ntheta");
  wo = {};
  wo.area_rel_tol = 0;
  refused(wo, "area_rel_tol");
  wo = {};
  wo.max_depth = 31;
  refused(wo, "max_depth");
  Limits lim = paper_limits();
  lim.theta_min = -1.6;  // beyond -pi/2
  refused(lim, "theta_min");
  lim = paper_limits();
  lim.y_max = lim.y_min;
  refused(lim, "y_min");
  lim = paper_limits();
  lim.T_max = NAN;
  refused(lim, "T_max");
  Joint j = paper_joint();
  j.geometry.d = -0.01;
  refused(j, "d");
  j = paper_joint();
  j.cable.A_c = 0;
  refused(j, "A_c");
  NloptSpec nl;
  nl.xtol_rel = 0;
  refused(nl, "xtol_rel");
  Nsga2Spec ns;
  ns.population = 30;  // not a multiple of 4
  refused(ns, "population");
  ns = {};
  ns.cr = 1.0;
  refused(ns, "cr");
  RunOptions ro;
  ro.shard_count = 2;
  ro.shard_index = 2;
  refused(ro, "shard_index");
  ro = {};
  ro.threads = -1;
  refused(ro, "threads");
}

TEST(Valid, TheEntryPointsRefuseAnInvalidStructWithItsReason) {
  WorkspaceOptions wo;
  wo.ntheta = 0;
  EXPECT_EQ(what([&] { analyse_workspace(paper_joint(), paper_choice(), paper_limits(), {}, wo); }),
            "analyse_workspace: workspace options: ntheta: must be in [2, 4096] (value 0)");
  Spring s = paper_choice();
  s.n = 0;
  EXPECT_EQ(what([&] { analyse_workspace(paper_joint(), s, paper_limits(), {}, {}); }),
            "analyse_workspace: spring: n: must be in [1, 10000] (value 0)");
  EXPECT_NE(what([&] { workspace_map(paper_joint(), s, paper_limits(), {}, 4, 4); }).find("workspace_map: spring: n:"), std::string::npos);
  EXPECT_NE(what([&] { workspace_stats(paper_joint(), s, paper_limits(), {}, 24, 32); }).find("workspace_stats: spring: n:"),
            std::string::npos);
  Limits lim = paper_limits();
  lim.x_max = lim.x_min;
  EXPECT_NE(what([&] { analyse_workspace(paper_joint(), paper_choice(), lim, {}, {}); }).find("limits: x_max"), std::string::npos);
}
