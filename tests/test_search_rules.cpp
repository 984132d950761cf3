// The search's use of the selection rule, checked against hand-made truths
// (issue 12, "tests for the survivors"):
//  - the error-estimate tie of A_w uses each design's own error estimate: the tie set is
//    recomputed by hand from the evaluated figures (|A − A_leader| <= e + e_leader);
//  - two stock parts of equal geometry are two designs: both are evaluated, both are in
//    the optimal set (they tie exactly), each once.
// Each test names the bug it would catch.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

#include "springopt/io/problem.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"

namespace springopt {
namespace {

using nlohmann::json;
using springopt::testing::TempDir;

const std::string kProblems = std::string(SPRINGOPT_SOURCE_DIR) + "/problems";
const std::string kWhere = kProblems + "/t.json";

/// A coarse workspace model (large error estimates), so that near-equal designs tie.
const json kCoarse = {{"ny", 8}, {"ntheta", 4}, {"area_rel_tol", 0.01}, {"max_depth", 3}};

Problem problem_of(const json& doc) {
  Problem p = parse_problem(doc, kWhere, kProblems);
  p.file = kWhere;
  return p;
}

RunOptions quiet() {
  RunOptions o;
  o.threads = 2;
  return o;
}

/// The paper's problem, coarse model, one selection criterion: A_w within the error
/// estimates; enumeration of the designs the paper reports as sharing the maximum A_w
/// (n × material at R = 0.02 m, r = 0.0015 m), which lie within 0.5 % of each other.
json near_equal_doc() {
  json doc = read_json_file(kProblems + "/zhang2020-as-published.json");  // the paper's procedure: tie mechanics
  doc["model"]["workspace"] = kCoarse;
  doc["search"] = {{"space", {{"kind", "product"},
                              {"series", {{"n", {5, 8, 10, 13, 16}}, {"material", {4, 6}},
                                          {"R", {0.02}}, {"r", {0.0015}}}}}},
                   {"method", "enumerate"}};
  doc["selection"] = {{"rule", "lexicographic"},
                      {"criteria", {{{"figure", "A_w"}, {"sense", "max"}, {"tie", {{"kind", "error_estimate"}}}}}}};
  doc.erase("constraints");
  return doc;
}

}  // namespace

TEST(SearchRules, ErrorEstimateTieUsesEachDesignsOwnErrorEstimate) {
  // Bug caught: the search passing 0 (or any wrong figure) as the A_w error, which turns
  // the documented tie |a − b| <= err_a + err_b into exact equality.
  const Problem p = problem_of(near_equal_doc());
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.evaluations.size(), 10u);
  // Only admissible designs compete (a problem may declare default constraints).
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i)
    if (out.admissible[i]) cand.push_back(i);
  ASSERT_FALSE(cand.empty());
  std::size_t leader = cand.front();
  for (std::size_t i : cand)
    if (out.evaluations[i].workspace.A_w > out.evaluations[leader].workspace.A_w) leader = i;
  const WorkspaceResult& L = out.evaluations[leader].workspace;
  std::set<std::size_t> by_hand;
  for (std::size_t i : cand) {
    const WorkspaceResult& w = out.evaluations[i].workspace;
    if (std::abs(w.A_w - L.A_w) <= w.A_w_error + L.A_w_error) by_hand.insert(i);
  }
  // The test means something only if the coarse errors make some distinct designs tie.
  ASSERT_GE(by_hand.size(), 2u) << "the coarse model no longer produces ties: choose a coarser one";
  EXPECT_EQ(std::set<std::size_t>(out.optimal_set.begin(), out.optimal_set.end()), by_hand);
  ASSERT_TRUE(out.selected);
  EXPECT_EQ(*out.selected, leader);
}

TEST(SearchRules, TwoStockPartsOfEqualGeometryAreTwoDesigns) {
  // Bug caught: a design key that ignores the part id, so one part silently disappears
  // and the other is listed twice in the optimal set.
  TempDir dir("search_rules");
  const std::string csv = dir.write("twins.csv",
                                    "part_id,material_id,d_mm,D_mm,n,L0_mm\n"
                                    "TWIN-A,4,3,30,10,105\n"
                                    "OTHER,1,3,40,8,105\n"
                                    "TWIN-B,4,3,30,10,105\n");
  json doc = read_json_file(kProblems + "/zhang2020-as-published.json");  // the paper's procedure: tie mechanics
  doc["model"]["workspace"] = kCoarse;
  doc["search"] = {{"space", {{"kind", "stock"}, {"file", csv}}}, {"method", "enumerate"}};
  doc.erase("constraints");
  const Problem p = problem_of(doc);
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.evaluations.size(), 3u);
  std::multiset<std::string> parts;
  for (const Evaluation& e : out.evaluations) parts.insert(e.design.part);
  EXPECT_EQ(parts, (std::multiset<std::string>{"OTHER", "TWIN-A", "TWIN-B"}));
  // Equal geometry gives bit-identical figures, and equal values always tie, so both
  // twins or neither are in the optimal set, each exactly once.
  std::multiset<std::string> optimal;
  for (std::size_t i : out.optimal_set) optimal.insert(out.evaluations[i].design.part);
  EXPECT_EQ(optimal.count("TWIN-A"), optimal.count("TWIN-B"));
  EXPECT_LE(optimal.count("TWIN-A"), 1u);
  EXPECT_EQ(std::set<std::size_t>(out.optimal_set.begin(), out.optimal_set.end()).size(), out.optimal_set.size());
  Design a = out.evaluations[0].design, b = a;
  b.part = a.part + "-other";
  EXPECT_NE(design_key(a), design_key(b));
}

}  // namespace springopt
