// Bounded work for valid input (issue 30, item 6; work_budget.hpp): options whose first
// pass alone would exceed the documented limit are refused before any work, and an
// analysis that the limit binds stays within its section budget, counted in sections and
// poses, not seconds. The limit's arithmetic is checked against a hand calculation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "paper_fixture.hpp"
#include "springopt/work_budget.hpp"
#include "springopt/workspace.hpp"

using namespace springopt;
using springopt::testing::paper_choice;
using springopt::testing::paper_joint;
using springopt::testing::paper_limits;

// By hand: the defaults (ny 24, closed form) at n = 10 declare 25 poses x (10 + 4) = 350
// a section; the limit 2.5e8 gives floor(2.5e8 / 350) = 714285 sections. With 200
// Gauss-Legendre nodes at n = 2000: 25 x 400004 = 1.0e7 a section, 24 sections, below the
// first pass's 6 x 32 + 2 = 194: refused (before: 73 s of CPU for one design).
TEST(WorkBudget, TheBudgetIsTheLimitOverTheDeclaredWorkOfASection) {
  SpringOptions closed;
  WorkspaceOptions w;
  EXPECT_EQ(work_per_pose(closed, 10), 14.0);
  EXPECT_EQ(section_budget(closed, w, 10), 714285);
  EXPECT_EQ(section_budget(closed, w, 9.5), 714285) << "a fractional n counts its last coil whole";
  WorkspaceOptions capped = w;
  capped.max_sections = 1000;
  EXPECT_EQ(section_budget(closed, capped, 10), 1000) << "the problem's own budget, when smaller";
  EXPECT_EQ(work_rule(closed, w, 10), "");
  SpringOptions gauss;
  gauss.integral = CoilIntegral::gauss_legendre;
  gauss.quadrature_nodes = 200;
  EXPECT_EQ(section_budget(gauss, w, 2000), 24);
  EXPECT_NE(work_rule(gauss, w, 2000).find("more than the limit 2.5e+08"), std::string::npos) << work_rule(gauss, w, 2000);
  // Every workspace option at its maximum (before: 52 s of CPU and 442 MB for one design).
  WorkspaceOptions top;
  top.ny = top.ntheta = 4096;
  top.max_depth = 30;
  top.area_rel_tol = 1e-12;
  EXPECT_NE(work_rule(closed, top, 10), "");
  EXPECT_THROW(analyse_workspace(paper_joint(), paper_choice(), paper_limits(), closed, top), std::invalid_argument);
}

// The paper's studies are far inside the budget: it never binds them (their golden
// outputs are unchanged), n up to 25 at the defaults.
TEST(WorkBudget, ThePapersDesignsAreFarInsideTheBudget) {
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_choice(), paper_limits(), SpringOptions{}, WorkspaceOptions{});
  EXPECT_GT(section_budget(SpringOptions{}, WorkspaceOptions{}, 25), 100 * r.sections_evaluated);
  EXPECT_EQ(r.panels_at_budget, 0);
}

// Whatever the options, an accepted analysis declares at most the limit: the budget
// times a section's declared work never exceeds kWorkLimit (a grid of n, nodes and ny up
// to their bounds), and the first pass fits whenever work_rule accepts.
TEST(WorkBudget, EveryAcceptedAnalysisDeclaresAtMostTheLimit) {
  for (double n : {1.0, 2.5, 25.0, 250.0, 2000.0, 10000.0})
    for (int nodes : {0, 2, 24, 200})
      for (int ny : {4, 24, 400, 4096}) {
        SpringOptions s;
        if (nodes) s.integral = CoilIntegral::gauss_legendre, s.quadrature_nodes = nodes;
        WorkspaceOptions w;
        w.ny = ny;
        const double declared = static_cast<double>(section_budget(s, w, n)) * (ny + 1) * work_per_pose(s, n);
        EXPECT_LE(declared, kWorkLimit) << n << " " << nodes << " " << ny;
        if (work_rule(s, w, n).empty()) EXPECT_GE(section_budget(s, w, n), 6 * w.ntheta + 2) << n << " " << nodes << " " << ny;
      }
}

// A binding budget is kept, counted in sections and poses, not seconds: the integrator
// splits a panel only while its children fit, and the poses stay within the declared
// (ny + 1) a section with room for the roots (1.5 allowed). The budget here is the
// problem's own max_sections (the limit's budget binds only an analysis that spends the
// whole limit, ~30 CPU-seconds, too long for a test; both go through section_budget).
TEST(WorkBudget, ABindingBudgetIsKeptInSectionsAndPoses) {
  WorkspaceOptions w;
  w.area_rel_tol = 1e-9;
  w.max_depth = 30;
  w.max_sections = 6 * w.ntheta + 2 + 40;
  const SpringOptions s;
  const std::int64_t budget = section_budget(s, w, 10);
  ASSERT_EQ(budget, w.max_sections);
  const WorkspaceResult r = analyse_workspace(paper_joint(), paper_choice(), paper_limits(), s, w);
  EXPECT_GT(r.panels_at_budget, 0) << "the budget binds this analysis";
  EXPECT_LE(r.sections_evaluated, budget);
  EXPECT_LE(static_cast<double>(r.poses_evaluated), 1.5 * static_cast<double>(budget) * (w.ny + 1));
  EXPECT_TRUE(std::isfinite(r.A_w) && r.A_w > 0.0);
}

// map (before: 4096 x 4096 allowed, about 73 s and 10.5 GB): refused above 1 GiB.
TEST(WorkBudget, AMapAboveTheMemoryLimitIsRefused) {
  EXPECT_EQ(map_rule(1024, 1024), "") << "1025^2 poses x " << map_cell_bytes() << " bytes";
  EXPECT_NE(map_rule(4096, 4096), "");
  EXPECT_THROW(workspace_map(paper_joint(), paper_choice(), paper_limits(), SpringOptions{}, 4096, 4096), std::invalid_argument);
}
