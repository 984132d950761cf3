// Shared pieces of the search tests (test_search*.cpp): the paper's problem with a coarse
// workspace model, small spaces over it, and comparisons of evaluations.
//
// Speed: most runs use a coarse workspace model (kCoarse, ~3 ms per design instead of
// ~30 ms); the figures are then less accurate but every property tested with it is a
// property of the search, not of the accuracy of the area.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include <unistd.h>

#include "springopt/catalogue.hpp"
#include "springopt/evaluate.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/pareto.hpp"
#include "springopt/problem.hpp"
#include "results_support.hpp"
#include "springopt/io/results.hpp"
#include "springopt/search.hpp"
#include "springopt/selection.hpp"
#include "springopt/types.hpp"
#include "springopt/io/values.hpp"

namespace springopt::search_testing {

using nlohmann::json;

inline const std::string kSource = SPRINGOPT_SOURCE_DIR;
inline const std::string kProblems = kSource + "/problems";
inline const std::string kCatalogs = kSource + "/catalogs";
/// The name the in-memory test problems go by: a file in problems/, so that relative
/// catalogue paths resolve as they do for the shipped problems (the file need not exist).
inline const std::string kWhere = kProblems + "/t.json";
// The message lists the figure table (figures.hpp), which other figures join: taken from it.
inline const std::string kFigures = [] {
  std::string list;
  for (const std::string& f : springopt::figure_names()) list += (list.empty() ? "" : ", ") + f;
  return list;
}();

/// A coarse workspace model: ~10x faster evaluations, for tests of search logic.
inline const json kCoarse = {{"ny", 8}, {"ntheta", 4}, {"area_rel_tol", 0.01}, {"max_depth", 3}};

using springopt::testing::error_of;
using springopt::testing::TempDir;
using springopt::testing::results_json;

// The paper's procedure (no maker's check as a constraint): these tests are about the search
// mechanics; tests/test_reasons.cpp covers the default constraints of problems/zhang2020.json.
inline json zhang_doc() { return read_json_file(kProblems + "/zhang2020-as-published.json"); }

/// The paper's problem with the coarse model.
inline json coarse_doc() {
  json doc = zhang_doc();
  doc["model"]["workspace"] = kCoarse;
  return doc;
}

/// A small product enumeration (2 n x 2 materials x 2 R x 1 r = 8 designs).
inline json small_product_doc() {
  json doc = coarse_doc();
  doc["search"] = {{"space", {{"kind", "product"},
                              {"series", {{"n", {5, 10}}, {"material", {1, 4}}, {"R", {0.015, 0.02}}, {"r", {0.0015}}}}}},
                   {"method", "enumerate"}};
  return doc;
}

/// A continuous search with tiny budgets over the paper's bounds, snapping to its series.
inline json continuous_doc(int global_evals = 3, int local_evals = 2) {
  json doc = coarse_doc();
  doc["search"] = {{"space",
                    {{"kind", "continuous"},
                     {"materials", {4}},
                     {"n", {5, 25}},
                     {"R", {0.015, 0.0325}},
                     {"r", {0.00075, 0.002}},
                     {"snap_series", "../catalogs/zhang2020-series.json"}}},
                   {"method", "nlopt"},
                   {"nlopt", {{"max_evals_global", global_evals}, {"max_evals_local", local_evals}}}};
  return doc;
}

inline Problem problem_of(const json& doc) {
  Problem p = parse_problem(doc, kWhere, kProblems);
  p.file = kWhere;  // parse_problem names it "<memory>"; parse_search resolves against it
  return p;
}

inline SearchSpec spec_of(const json& doc) { return parse_search(problem_of(doc)); }

/// parse_search of `doc` with the value at `pointer` replaced.
inline SearchSpec spec_with(json doc, const std::string& pointer, const json& value) {
  doc[json::json_pointer(pointer)] = value;
  return spec_of(doc);
}

/// parse_search of `doc` with the key at `pointer` removed.
inline SearchSpec spec_without(json doc, const std::string& pointer) {
  const json::json_pointer p(pointer);
  doc[p.parent_pointer()].erase(p.back());
  return spec_of(doc);
}

inline RunOptions quiet(int threads = 2) {
  RunOptions o;
  o.threads = threads;
  o.progress = {};  // no progress calls
  return o;
}

inline bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Every figure and every count of two evaluations is bit-identical (timing aside).
inline void expect_identical(const Evaluation& a, const Evaluation& b, const std::string& what) {
  EXPECT_EQ(to_json(a.design), to_json(b.design)) << what;
  for (const std::string& f : figure_names())
    EXPECT_TRUE(same(figure(a, f), figure(b, f))) << what << ": " << f << " " << figure(a, f) << " vs " << figure(b, f);
  EXPECT_EQ(a.workspace.poses_evaluated, b.workspace.poses_evaluated) << what;
  EXPECT_EQ(a.workspace.feasible_samples, b.workspace.feasible_samples) << what;
  EXPECT_TRUE(same(a.workspace.min_fJ_pose.y, b.workspace.min_fJ_pose.y)) << what;
  EXPECT_TRUE(same(a.workspace.min_fJ_pose.theta, b.workspace.min_fJ_pose.theta)) << what;
  EXPECT_EQ(a.spring.n, b.spring.n) << what;
  EXPECT_EQ(a.spring.R, b.spring.R) << what;
  EXPECT_EQ(a.spring.r, b.spring.r) << what;
  EXPECT_EQ(a.spring.E, b.spring.E) << what;
  EXPECT_EQ(a.spring.G, b.spring.G) << what;
  EXPECT_EQ(a.spring.H0, b.spring.H0) << what;
}

/// A two-stage search over the coarse paper problem (stage 2 varies R and r from stage 1).
inline json staged_doc() {
  json doc = coarse_doc();
  doc["search"]["space"]["series"] = {
      {"n", {5, 10}}, {"material", {1, 4}}, {"R", {0.015, 0.02}}, {"r", {0.001, 0.0015}}};
  doc["search"]["stages"] = json::parse(R"([
    {"name": "s1", "vary": ["n", "material"], "fixed": {"R": 0.02, "r": 0.0015}},
    {"name": "s2", "vary": ["R", "r"]}])");
  doc.erase("reference");
  return doc;
}

inline std::set<std::string> keys_of(const SearchOutcome& out) {
  std::set<std::string> k;
  for (const Evaluation& e : out.evaluations) k.insert(to_json(e.design).dump());
  return k;
}

}  // namespace springopt::search_testing
