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
#include "springopt/catalogue.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/problem.hpp"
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

// Issue 25: every options struct has valid(), and an entry point that takes one refuses an
// invalid one with its reason. Each rule is the problem parser's (docs/PROBLEM-FORMAT.md,
// docs/CATALOGUES.md, docs/TOLERANCES.md), so a struct built in code is held to it.
TEST(Valid, TheOptionsStructsOfTheChecksCataloguesTolerancesAndModelRefuseWithTheirReason) {
  EXPECT_TRUE(MakerOptions{}.valid());
  EXPECT_TRUE(StockListOptions{}.valid());
  EXPECT_TRUE(ToleranceSpec{}.valid());
  EXPECT_TRUE(ModelOptions{}.valid());
  MakerOptions mo;
  mo.end_coils = -1;
  refused(mo, "end_coils");
  mo = {};
  mo.seat_factor = 0;
  refused(mo, "seat_factor");
  mo = {};
  mo.min_natural_frequency = -5;
  refused(mo, "min_natural_frequency");
  mo = {};
  mo.required = {"solid_length", "no_such_check"};
  refused(mo, "required");
  mo.required = {"solid_length", "solid_length"};
  refused(mo, "required");
  StockListOptions so;
  so.delimiter = '|';
  refused(so, "delimiter");
  so = {};
  so.max_errors = 0;
  refused(so, "max_errors");
  so = {};
  so.rate_tolerance = 0;
  refused(so, "rate_tolerance");
  so = {};
  so.columns = {{"Outside Diameter (mm)", "diameter"}};
  refused(so, "columns");
  ToleranceSpec ts;
  ts.grade = 4;
  refused(ts, "grade");
  ModelOptions m;
  m.workspace.ntheta = 0;
  refused(m, "workspace");
  m = {};
  m.spring.quadrature_nodes = 0;
  refused(m, "spring");
  // The entry points.
  so = {};
  so.max_errors = 0;
  EXPECT_EQ(what([&] { parse_stock_list("part_id,material_id,d_m,D_m,n,L0_m\n", "s.csv", so); }),
            "parse_stock_list: StockListOptions: max_errors: must be >= 1 (value 0)");
  mo = {};
  mo.end_coils = -1;
  EXPECT_EQ(what([&] { spring_checks(paper_choice(), 4, mo, TensileTable{}, WorkspaceLoads{}); }),
            "spring_checks: maker's options: end_coils: must be in [0, 100] (value -1)");
}
