// design_maps (design_maps.hpp), the data of the report's design figures, against the
// model function it samples: every node of the map and every sample of the tension curve
// is the pose of the documented grid evaluated on its own by evaluate_pose and classify
// (so a chunk stitched at the wrong offset, a θ-chunk boundary written twice or not at all,
// swapped tensions, or an f_J kept at an infeasible pose are caught); the result does not
// depend on the thread count; the progress hook sees every chunk; the notes say when the
// design does not fit, when the problem's material data differ from the recorded spring
// and when the tension θ is outside the domain; invalid options are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "springopt/io/load.hpp"
#include "springopt/design_maps.hpp"
#include "springopt/joint.hpp"
#include "springopt/problem.hpp"

namespace springopt {
namespace {

const std::string kSource = SPRINGOPT_SOURCE_DIR;

const Problem& paper_problem() {
  static const Problem p = load_problem(kSource + "/problems/zhang2020.json");
  return p;
}

/// The paper's choice (n = 10, material 4, R = 15 mm, r = 1.5 mm) as a results file records it.
Evaluation recorded_paper_choice() {
  Evaluation e;
  e.design.n = 10;
  e.design.material = 4;
  e.design.R = 0.015;
  e.design.r = 0.0015;
  e.spring = make_spring(paper_problem(), e.design);
  return e;
}

DesignMapOptions small_grid() {
  DesignMapOptions o;
  o.ny = 12;
  o.ntheta = 24;  // 24 θ-chunks of one cell each (under 32 cells): many chunk boundaries
  o.tension_samples = 31;
  o.threads = 2;
  return o;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(DesignMaps, EveryNodeIsItsGridPoseEvaluatedOnItsOwn) {
  const Problem& p = paper_problem();
  const DesignMapOptions o = small_grid();
  const DesignMaps m = design_maps(p, recorded_paper_choice(), o, "design #0 (test)", "test");
  ASSERT_TRUE(m.drawn);
  ASSERT_EQ(m.map.size(), static_cast<std::size_t>((o.ny + 1) * (o.ntheta + 1)));
  const Limits& lim = p.limits;
  std::size_t feasible = 0, infeasible = 0;
  for (int i = 0; i <= o.ntheta; ++i) {
    for (int j = 0; j <= o.ny; ++j) {
      SCOPED_TRACE("node " + std::to_string(i) + ", " + std::to_string(j));
      const MapNode& n = m.map[static_cast<std::size_t>(i * (o.ny + 1) + j)];
      const double theta = lim.theta_min + (lim.theta_max - lim.theta_min) * i / o.ntheta;
      const double y = lim.y_min + (lim.y_max - lim.y_min) * j / o.ny;
      EXPECT_NEAR(n.theta, theta, 1e-12);
      EXPECT_NEAR(n.y, y, 1e-12);
      const PoseMechanics pm = evaluate_pose(p.joint, m.spring, p.model.spring, Pose{n.y, n.theta}, true);
      const Reason r = classify(lim, pm);
      EXPECT_EQ(n.reason, r);
      EXPECT_TRUE(same(n.T1, pm.T.x())) << n.T1 << " vs " << pm.T.x();
      EXPECT_TRUE(same(n.T2, pm.T.y())) << n.T2 << " vs " << pm.T.y();
      EXPECT_TRUE(same(n.f, pm.spring.f)) << n.f << " vs " << pm.spring.f;
      if (r == Reason::feasible) {
        ++feasible;
        EXPECT_TRUE(same(n.fJ, pm.joint.f)) << n.fJ << " vs " << pm.joint.f;
      } else {
        ++infeasible;
        EXPECT_TRUE(std::isnan(n.fJ)) << n.fJ;
      }
    }
  }
  // The check means something only if the grid crosses the workspace boundary.
  EXPECT_GT(feasible, 0u);
  EXPECT_GT(infeasible, 0u);
}

TEST(DesignMaps, TheTensionCurveIsSampledEvenlyAtTheRequestedTheta) {
  const Problem& p = paper_problem();
  const DesignMapOptions o = small_grid();
  const DesignMaps m = design_maps(p, recorded_paper_choice(), o, "design #0 (test)", "test");
  EXPECT_EQ(m.tension_theta, o.tension_theta);
  EXPECT_FALSE(m.tension_theta_moved);
  ASSERT_EQ(m.tensions.size(), static_cast<std::size_t>(o.tension_samples));
  const Limits& lim = p.limits;
  bool any_feasible = false;
  for (int k = 0; k < o.tension_samples; ++k) {
    const TensionSample& t = m.tensions[static_cast<std::size_t>(k)];
    EXPECT_DOUBLE_EQ(t.y, lim.y_min + (lim.y_max - lim.y_min) * k / (o.tension_samples - 1));
    const PoseMechanics pm = evaluate_pose(p.joint, m.spring, p.model.spring, Pose{t.y, o.tension_theta}, false);
    EXPECT_EQ(t.reason, classify(lim, pm));
    EXPECT_TRUE(same(t.T1, pm.T.x()));
    EXPECT_TRUE(same(t.T2, pm.T.y()));
    any_feasible = any_feasible || t.reason == Reason::feasible;
  }
  EXPECT_TRUE(any_feasible);
  for (const std::string& n : m.notes) EXPECT_EQ(n.find("Tension plot"), std::string::npos) << n;
}

TEST(DesignMaps, ATensionThetaOutsideTheDomainMovesToItsMiddleAndSaysSo) {
  const Problem& p = paper_problem();
  DesignMapOptions o = small_grid();
  o.tension_theta = 0.5;  // the paper's θ range is [−1.48, 0]
  const DesignMaps m = design_maps(p, recorded_paper_choice(), o, "design #0 (test)", "test");
  EXPECT_TRUE(m.tension_theta_moved);
  EXPECT_DOUBLE_EQ(m.tension_theta, 0.5 * (p.limits.theta_min + p.limits.theta_max));
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("Tension plot: θ = 0.5 rad is outside the domain; using -0.74 rad"), std::string::npos) << m.notes[0];
}

TEST(DesignMaps, TheSameForAnyThreadCountAndTheProgressSeesEveryChunk) {
  const Problem& p = paper_problem();
  DesignMapOptions o = small_grid();
  o.threads = 1;
  std::vector<std::size_t> done;
  std::size_t total = 0;
  std::string task;
  o.progress = [&](const std::string& t, std::size_t d, std::size_t n) {
    task = t;
    done.push_back(d);
    total = n;
  };
  const DesignMaps one = design_maps(p, recorded_paper_choice(), o, "design #7 (test)", "test");
  EXPECT_EQ(task, "workspace map of design #7 (test)");
  EXPECT_EQ(total, 24u);  // one chunk per θ cell on this grid
  ASSERT_EQ(done.size(), total);
  EXPECT_EQ(done.back(), total);
  o.threads = 3;
  o.progress = nullptr;
  const DesignMaps three = design_maps(p, recorded_paper_choice(), o, "design #7 (test)", "test");
  ASSERT_EQ(one.map.size(), three.map.size());
  for (std::size_t k = 0; k < one.map.size(); ++k) {
    const MapNode &a = one.map[k], &b = three.map[k];
    EXPECT_TRUE(a.theta == b.theta && a.y == b.y && a.reason == b.reason && same(a.f, b.f) && same(a.fJ, b.fJ) &&
                same(a.T1, b.T1) && same(a.T2, b.T2))
        << "node " << k;
  }
}

TEST(DesignMaps, ADesignThatDoesNotFitIsNotDrawnAndTheNoteSaysWhy) {
  Evaluation e = recorded_paper_choice();
  e.design.material = 99;  // the paper's catalogue has materials 1–6
  const DesignMaps m = design_maps(paper_problem(), e, small_grid(), "design #3 (test)", "results.json: design #3");
  EXPECT_FALSE(m.drawn);
  EXPECT_TRUE(m.map.empty());
  EXPECT_TRUE(m.tensions.empty());
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("Figures of design #3 (test): omitted, the design does not fit the problem: "), std::string::npos)
      << m.notes[0];
  EXPECT_NE(m.notes[0].find("results.json: design #3"), std::string::npos) << m.notes[0];
}

TEST(DesignMaps, OtherMaterialDataThanRecordedAreNotedAndTheProblemsAreUsed) {
  Evaluation e = recorded_paper_choice();
  const double E_problem = e.spring.E;
  e.spring.E = 1.1 * E_problem;
  const DesignMaps m = design_maps(paper_problem(), e, small_grid(), "design #3 (test)", "test");
  ASSERT_TRUE(m.drawn);
  EXPECT_EQ(m.spring.E, E_problem);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("For design #3 (test), the problem's material data differ from the results"), std::string::npos)
      << m.notes[0];
}

TEST(DesignMaps, InvalidOptionsAreRefusedWithTheirReason) {
  struct Case {
    const char* field;
    void (*spoil)(DesignMapOptions&);
  };
  const Case cases[] = {
      {"ny", [](DesignMapOptions& o) { o.ny = 1; }},
      {"ny", [](DesignMapOptions& o) { o.ny = 2001; }},
      {"ntheta", [](DesignMapOptions& o) { o.ntheta = 0; }},
      {"tension_theta", [](DesignMapOptions& o) { o.tension_theta = std::nan(""); }},
      {"tension_samples", [](DesignMapOptions& o) { o.tension_samples = 10; }},
      {"threads", [](DesignMapOptions& o) { o.threads = -1; }},
  };
  EXPECT_TRUE(DesignMapOptions{}.valid());
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    DesignMapOptions o = small_grid();
    c.spoil(o);
    std::string why;
    EXPECT_FALSE(o.valid(&why));
    EXPECT_EQ(why.rfind(std::string(c.field) + ": ", 0), 0u) << why;
    try {
      design_maps(paper_problem(), recorded_paper_choice(), o, "design #0 (test)", "test");
      ADD_FAILURE() << "not refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

// review_maps (review.html's maps): every design of a small outcome, only the marked ones
// and the front of a large one (max_designs), each on the grid coarsened to at most 40 × 48
// and equal, node by node, to design_maps of that design on that grid.
TEST(DesignMaps, ReviewMapsCoverEveryDesignOrOnlyTheMarkedOnesOnTheCoarseGrid) {
  const Problem& p = paper_problem();
  SearchOutcome out;
  for (double n : {5.0, 10.0, 15.0}) {
    Evaluation e = recorded_paper_choice();
    e.design.n = n;
    e.spring = make_spring(p, e.design);
    out.evaluations.push_back(e);
  }
  out.selected = 2;
  out.pareto_front = {1, 2};
  DesignMapOptions o;  // the paper's 120 × 148: coarsened
  o.threads = 2;
  const auto all = review_maps(p, out, o, 3);
  ASSERT_EQ(all.size(), 3u);
  const auto marked = review_maps(p, out, o, 2);
  ASSERT_EQ(marked.size(), 2u);
  EXPECT_EQ(marked[0].first, 1u);
  EXPECT_EQ(marked[1].first, 2u);
  DesignMapOptions coarse = o;
  coarse.ny = 40;
  coarse.ntheta = 48;
  coarse.tension_samples = 11;
  for (const auto& [id, m] : all) {
    EXPECT_EQ(m.ny, 40);
    EXPECT_EQ(m.ntheta, 48);
    const DesignMaps own = design_maps(p, out.evaluations[id], coarse, "t", "t");
    ASSERT_EQ(m.map.size(), own.map.size());
    for (std::size_t k = 0; k < own.map.size(); ++k) ASSERT_EQ(m.map[k].reason, own.map[k].reason) << id << " " << k;
  }
  o.ny = 1;
  EXPECT_THROW(review_maps(p, out, o), std::invalid_argument);
}

}  // namespace
}  // namespace springopt
