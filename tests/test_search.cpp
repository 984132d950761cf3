// The search layer (docs/SEARCH.md) and its results file (docs/RESULTS-FORMAT.md): the
// shipped problems parse; every bad search input is rejected with the exact message
// (file, JSON path, value, rule); parallel evaluation is deterministic; constraints,
// the Pareto front, the staged search, deduplication, NLopt snapping and exception
// survival behave as documented; the results document has every documented field and
// round-trips.
//
// Speed: most runs use a coarse workspace model (kCoarse, ~3 ms per design instead of
// ~30 ms); the figures are then less accurate but every property tested here is a
// property of the search, not of the accuracy of the area.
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

namespace springopt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSource = SPRINGOPT_SOURCE_DIR;
const std::string kProblems = kSource + "/problems";
const std::string kCatalogs = kSource + "/catalogs";
/// The name the in-memory test problems go by: a file in problems/, so that relative
/// catalogue paths resolve as they do for the shipped problems (the file need not exist).
const std::string kWhere = kProblems + "/t.json";
// The message lists the figure table (figures.hpp), which other figures join: taken from it.
const std::string kFigures = [] {
  std::string list;
  for (const std::string& f : springopt::figure_names()) list += (list.empty() ? "" : ", ") + f;
  return list;
}();

/// A coarse workspace model: ~10x faster evaluations, for tests of search logic.
const json kCoarse = {{"ny", 8}, {"ntheta", 4}, {"area_rel_tol", 0.01}, {"max_depth", 3}};

using springopt::testing::error_of;
using springopt::testing::TempDir;
using springopt::testing::results_json;

// The paper's procedure (no maker's check as a constraint): these tests are about the search
// mechanics; tests/test_reasons.cpp covers the default constraints of problems/zhang2020.json.
json zhang_doc() { return read_json_file(kProblems + "/zhang2020-as-published.json"); }

/// The paper's problem with the coarse model.
json coarse_doc() {
  json doc = zhang_doc();
  doc["model"]["workspace"] = kCoarse;
  return doc;
}

/// A small product enumeration (2 n x 2 materials x 2 R x 1 r = 8 designs).
json small_product_doc() {
  json doc = coarse_doc();
  doc["search"] = {{"space", {{"kind", "product"},
                              {"series", {{"n", {5, 10}}, {"material", {1, 4}}, {"R", {0.015, 0.02}}, {"r", {0.0015}}}}}},
                   {"method", "enumerate"}};
  return doc;
}

/// A continuous search with tiny budgets over the paper's bounds, snapping to its series.
json continuous_doc(int global_evals = 3, int local_evals = 2) {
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

Problem problem_of(const json& doc) {
  Problem p = parse_problem(doc, kWhere, kProblems);
  p.file = kWhere;  // parse_problem names it "<memory>"; parse_search resolves against it
  return p;
}

SearchSpec spec_of(const json& doc) { return parse_search(problem_of(doc)); }

/// parse_search of `doc` with the value at `pointer` replaced.
SearchSpec spec_with(json doc, const std::string& pointer, const json& value) {
  doc[json::json_pointer(pointer)] = value;
  return spec_of(doc);
}

/// parse_search of `doc` with the key at `pointer` removed.
SearchSpec spec_without(json doc, const std::string& pointer) {
  const json::json_pointer p(pointer);
  doc[p.parent_pointer()].erase(p.back());
  return spec_of(doc);
}

RunOptions quiet(int threads = 2) {
  RunOptions o;
  o.threads = threads;
  o.progress = {};  // no progress calls
  return o;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Every figure and every count of two evaluations is bit-identical (timing aside).
void expect_identical(const Evaluation& a, const Evaluation& b, const std::string& what) {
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


// ---- The shipped problems ---------------------------------------------------------------

TEST(ParseSearch, PaperStagedStudy) {
  const SearchSpec s = parse_search(load_problem(kProblems + "/zhang2020.json"));
  EXPECT_EQ(s.kind, SpaceKind::product);
  EXPECT_EQ(s.method, Method::staged);
  EXPECT_EQ(s.space_source, kProblems + "/../catalogs/zhang2020-series.json");
  EXPECT_EQ(expand(s.series).size(), 1764u);
  ASSERT_EQ(s.stages.size(), 2u);
  EXPECT_EQ(s.stages[0].vary, (std::vector<std::string>{"n", "material"}));
  EXPECT_EQ(s.stages[0].fixed, (std::map<std::string, double>{{"R", 0.02}, {"r", 0.0015}}));
  EXPECT_EQ(s.stages[1].vary, (std::vector<std::string>{"R", "r"}));
  EXPECT_TRUE(s.stages[1].fixed.empty());
  ASSERT_EQ(s.objectives.size(), 2u);
  EXPECT_EQ(s.objectives[0].figure, "A_w");
  EXPECT_EQ(s.objectives[1].figure, "min_fJ");
  ASSERT_EQ(s.selection.criteria.size(), 2u);
  EXPECT_EQ(s.selection.criteria[0].tie.kind, TieRule::Kind::error_estimate);
  EXPECT_EQ(s.selection.criteria[1].tie.kind, TieRule::Kind::none);
  ASSERT_TRUE(s.reference.has_value());
  EXPECT_EQ(s.reference_label, "the paper's choice");
  EXPECT_EQ(to_json(*s.reference), (json{{"n", 10}, {"material", 4}, {"R", 0.015}, {"r", 0.0015}}));
  EXPECT_EQ(s.threads, 0);
}

TEST(ParseSearch, FullEnumeration) {
  const SearchSpec s = parse_search(load_problem(kProblems + "/zhang2020-full.json"));
  EXPECT_EQ(s.kind, SpaceKind::product);
  EXPECT_EQ(s.method, Method::enumerate);
  EXPECT_TRUE(s.stages.empty());
  EXPECT_EQ(expand(s.series).size(), 1764u);
}

TEST(ParseSearch, ExampleStock) {
  const SearchSpec s = parse_search(load_problem(kProblems + "/example-stock.json"));
  EXPECT_EQ(s.kind, SpaceKind::stock);
  EXPECT_EQ(s.method, Method::enumerate);
  EXPECT_EQ(s.space_source, kProblems + "/../catalogs/example-stock.csv");
  EXPECT_EQ(s.stock.size(), 14u);
  // The problem's own constraint, then the three default check constraints.
  ASSERT_EQ(s.constraints.size(), 4u);
  EXPECT_EQ(s.constraints[0].figure, "min_fJ");
  EXPECT_TRUE(s.constraints[0].at_least);
  EXPECT_EQ(s.constraints[0].value, 1.5e9);
  EXPECT_EQ(s.constraints[0].source, "/constraints/0");
  EXPECT_FALSE(s.constraints[0].is_default);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(s.constraints[i].check, default_constraint_checks()[i - 1]);
    EXPECT_TRUE(s.constraints[i].is_default);
    EXPECT_EQ(s.constraints[i].source, "/checks/default_constraints");
  }
  ASSERT_EQ(s.objectives.size(), 2u);
  EXPECT_EQ(to_json(s.selection), to_json(parse_search(load_problem(kProblems + "/zhang2020.json")).selection));
}

TEST(ParseSearch, ExampleContinuous) {
  const SearchSpec s = parse_search(load_problem(kProblems + "/example-continuous.json"));
  EXPECT_EQ(s.kind, SpaceKind::continuous);
  EXPECT_EQ(s.method, Method::nlopt);
  EXPECT_EQ(s.continuous.materials, (std::vector<int>{4}));
  EXPECT_EQ(s.continuous.n_lo, 5.0);
  EXPECT_EQ(s.continuous.n_hi, 25.0);
  EXPECT_EQ(s.continuous.R_lo, 0.015);
  EXPECT_EQ(s.continuous.R_hi, 0.0325);
  EXPECT_EQ(s.continuous.r_lo, 0.00075);
  EXPECT_EQ(s.continuous.r_hi, 0.002);
  EXPECT_EQ(s.continuous.snap.n.size(), 7u);
  EXPECT_EQ(s.space_source, kProblems + "/../catalogs/zhang2020-series.json");
  EXPECT_EQ(s.nlopt.global, "GN_DIRECT_L");
  EXPECT_EQ(s.nlopt.local, "LN_COBYLA");
  // Small budgets: the example is meant to run in seconds.
  EXPECT_LE(s.nlopt.max_evals_global, 50);
  EXPECT_LE(s.nlopt.max_evals_local, 30);
}

TEST(ParseSearch, Defaults) {
  json doc = small_product_doc();
  doc.erase("objectives");
  doc.erase("selection");
  doc.erase("reference");
  doc["search"].erase("method");
  const SearchSpec s = spec_of(doc);
  EXPECT_EQ(s.method, Method::enumerate);
  EXPECT_EQ(s.space_source, "inline");
  ASSERT_EQ(s.objectives.size(), 2u);
  EXPECT_EQ(s.objectives[0].figure, "A_w");
  EXPECT_TRUE(s.objectives[0].maximise);
  EXPECT_EQ(s.objectives[1].figure, "min_fJ");
  EXPECT_TRUE(s.objectives[1].maximise);
  EXPECT_TRUE(s.constraints.empty());
  // The paper's rule: larger A_w first (tied within the error estimates), then min_fJ.
  EXPECT_EQ(to_json(s.selection), to_json(parse_search(load_problem(kProblems + "/zhang2020.json")).selection));
  EXPECT_FALSE(s.reference.has_value());
  const NloptSpec n;
  EXPECT_EQ(s.nlopt.global, n.global);
  EXPECT_EQ(s.nlopt.max_evals_global, n.max_evals_global);
}

// ---- Bad search input: exact messages -----------------------------------------------------

TEST(ParseSearchErrors, SearchObject) {
  const json doc = zhang_doc();
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(doc, "/search/foo", 1),
                   W + "/search/foo: value 1: unknown key \"foo\" (allowed: space, method, stages, nlopt, nsga2, threads)");
  EXPECT_THROW_MSG(spec_without(doc, "/search"), W + "/search: value (missing): required field is missing");
  EXPECT_THROW_MSG(spec_with(doc, "/search", json::array()), W + "/search: value []: must be a JSON object");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/kind", "grid"),
                   W + "/search/space/kind: value \"grid\": must be one of \"product\", \"stock\", \"continuous\"");
  EXPECT_THROW_MSG(spec_without(doc, "/search/space/kind"),
                   W + "/search/space/kind: value (missing): required: \"product\", \"stock\" or \"continuous\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/file", "x.csv"),
                   W + "/search/space/file: value \"x.csv\": unknown key \"file\" (allowed: kind, series)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/method", "random"),
                   W + "/search/method: value \"random\": must be one of \"enumerate\", \"staged\", \"nlopt\", \"nsga2\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/threads", -1),
                   W + "/search/threads: value -1: must be in [0, 1024] (0 = all cores)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/threads", 1025),
                   W + "/search/threads: value 1025: must be in [0, 1024] (0 = all cores)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/threads", 2.5), W + "/search/threads: value 2.5: must be an integer");
}

TEST(ParseSearchErrors, MethodAndSpaceMustMatch) {
  const std::string W = kWhere + ": ";
  const std::string rule = "\"nlopt\" goes with a continuous space, and a continuous space needs \"nlopt\"";
  json product = small_product_doc();
  EXPECT_THROW_MSG(spec_with(product, "/search/method", "nlopt"), W + "/search/method: value \"nlopt\": " + rule);
  json cont = continuous_doc();
  EXPECT_THROW_MSG(spec_with(cont, "/search/method", "enumerate"), W + "/search/method: value \"enumerate\": " + rule);
  EXPECT_THROW_MSG(spec_without(cont, "/search/method"), W + "/search/method: value (missing): " + rule);
  json stock = zhang_doc();
  stock["search"]["space"] = {{"kind", "stock"}, {"file", "../catalogs/example-stock.csv"}};
  EXPECT_THROW_MSG(spec_of(stock),
                   W + "/search/method: value \"staged\": \"staged\" needs a product space (the series gives each "
                       "stage's values)");
}

TEST(ParseSearchErrors, Stages) {
  const json doc = zhang_doc();
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_without(doc, "/search/stages"), W + "/search/stages: value (missing): required field is missing");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages", json::array()),
                   W + "/search/stages: value []: must be a non-empty array of stages");
  // Stages with a method that is not "staged".
  json enumerate = doc;
  enumerate["search"]["method"] = "enumerate";
  enumerate["search"]["stages"] = json::parse(R"([{"name": "x", "vary": ["n"]}])");
  EXPECT_THROW_MSG(spec_of(enumerate),
                   W + "/search/stages: value [{\"name\":\"x\",\"vary\":[\"n\"]}]: only a \"staged\" search has stages");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/0/when", 1),
                   W + "/search/stages/0/when: value 1: unknown key \"when\" (allowed: name, vary, fixed)");
  EXPECT_THROW_MSG(spec_without(doc, "/search/stages/1/name"),
                   W + "/search/stages/1/name: value (missing): required field is missing");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/1/vary", json::array()),
                   W + "/search/stages/1/vary: value []: must be a non-empty array of parameter names (n, material, R, r)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/1/vary", json::parse(R"(["R", "H0"])")),
                   W + "/search/stages/1/vary: value [\"R\",\"H0\"]: each entry must be one of \"n\", \"material\", \"R\", \"r\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/1/vary", json::parse(R"(["R", 1])")),
                   W + "/search/stages/1/vary: value [\"R\",1]: each entry must be one of \"n\", \"material\", \"R\", \"r\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/1/vary", json::parse(R"(["R", "r", "R"])")),
                   W + "/search/stages/1/vary: value [\"R\",\"r\",\"R\"]: lists R twice");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/0/fixed/n", 10),
                   W + "/search/stages/0/fixed/n: value 10: is also in /vary");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/0/fixed/H0", 0.1),
                   W + "/search/stages/0/fixed/H0: value 0.1: unknown key \"H0\" (allowed: n, material, R, r)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/0/fixed/R", -0.02),
                   W + "/search/stages/0/fixed/R: value -0.02: must be > 0");
  EXPECT_THROW_MSG(spec_with(doc, "/search/stages/1/fixed", json{{"n", 10.5}}),
                   W + "/search/stages/1/fixed/n: value 10.5: must be an integer");
}

TEST(ParseSearchErrors, UnknownFigureListsTheFigures) {
  const json doc = zhang_doc();
  const std::string W = kWhere + ": ";
  const std::string rule = "unknown figure (figures: " + kFigures + ")";
  EXPECT_THROW_MSG(spec_with(doc, "/objectives/1/figure", "stiffness"),
                   W + "/objectives/1/figure: value \"stiffness\": " + rule);
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"figure": "fJ", "op": ">=", "value": 1}])")),
                   W + "/constraints/0/figure: value \"fJ\": " + rule);
  EXPECT_THROW_MSG(spec_with(doc, "/selection/criteria/1/figure", "min_f"),
                   W + "/selection/criteria/1/figure: value \"min_f\": " + rule);
}

TEST(ParseSearchErrors, ObjectivesAndConstraints) {
  const json doc = zhang_doc();
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(doc, "/objectives", json::array()), W + "/objectives: value []: must be a non-empty array");
  EXPECT_THROW_MSG(spec_with(doc, "/objectives/0/sense", "up"),
                   W + "/objectives/0/sense: value \"up\": must be one of \"max\", \"min\"");
  EXPECT_THROW_MSG(spec_with(doc, "/objectives/0/weight", 1),
                   W + "/objectives/0/weight: value 1: unknown key \"weight\" (allowed: figure, sense, reference)");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json{{"figure", "A_w"}}),
                   W + "/constraints: value {\"figure\":\"A_w\"}: must be an array");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"figure": "A_w", "op": "=>", "value": 1}])")),
                   W + "/constraints/0/op: value \"=>\": must be one of \">=\", \"<=\"");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"figure": "A_w", "value": 1}])")),
                   W + "/constraints/0/op: value (missing): required: \">=\" or \"<=\"");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"figure": "A_w", "op": ">="}])")),
                   W + "/constraints/0/value: value (missing): required field is missing");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"figure": "A_w", "op": ">=", "value": "big"}])")),
                   W + "/constraints/0/value: value \"big\": must be a number");
  // The selection rule's own checks come from parse_selection (docs/SELECTION.md).
  EXPECT_THROW_MSG(spec_with(doc, "/selection/rule", "pareto"),
                   W + "/selection/rule: value \"pareto\": must be one of \"lexicographic\", \"knee\", \"compromise\"");
}

TEST(ParseSearchErrors, CheckConstraints) {
  const json doc = zhang_doc();
  const std::string W = kWhere + ": ";
  std::string list = "all";
  for (const std::string& n : check_names()) list += ", " + n;
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"check": "colour"}])")),
                   W + "/constraints/0/check: value \"colour\": unknown check (checks: " + list + ")");
  EXPECT_THROW_MSG(spec_with(doc, "/constraints", json::parse(R"([{"check": "pitch", "op": ">="}])")),
                   W + "/constraints/0/op: value \">=\": unknown key \"op\" (allowed: check)");
  const SearchSpec s = spec_with(doc, "/constraints", json::parse(R"([{"check": "all"}, {"check": "pitch"}])"));
  ASSERT_EQ(s.constraints.size(), 2u);
  EXPECT_EQ(s.constraints[0].check, "all");
  EXPECT_EQ(s.constraints[1].check, "pitch");
}

TEST(ParseSearchErrors, MissingCatalogueFiles) {
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(zhang_doc(), "/search/space/series", "../catalogs/nope.json"),
                   W + "/search/space/series: value \"../catalogs/nope.json\": cannot open series file " + kProblems +
                       "/../catalogs/nope.json");
  json stock = zhang_doc();
  stock["search"] = {{"space", {{"kind", "stock"}, {"file", "nope.csv"}}}};
  EXPECT_THROW_MSG(spec_of(stock),
                   W + "/search/space/file: value \"nope.csv\": cannot open stock list " + kProblems + "/nope.csv");
  EXPECT_THROW_MSG(spec_with(continuous_doc(), "/search/space/snap_series", "nope.json"),
                   W + "/search/space/snap_series: value \"nope.json\": cannot open series file " + kProblems +
                       "/nope.json");
  // A file that exists but is broken is reported by the catalogue reader, naming that file.
  TempDir dir("search");
  const std::string bad = dir.write("s.json", R"({"format": "springopt-series/1", "n": [5], "material": [1], "R": [0.02, 0.02], "r": [0.001]})");
  EXPECT_THROW_MSG(spec_with(zhang_doc(), "/search/space/series", bad),
                   bad + ": /R/1: value 0.02: duplicate value (already at /R/0)");
}

TEST(ParseSearchErrors, UnknownMaterials) {
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(small_product_doc(), "/search/space/series/material", json{1, 9}),
                   W + "/search/space/series: material=9: unknown material id 9 (known ids: 1, 2, 3, 4, 5, 6, 101, 102, 103, 104, 105, 111, 112, 113, 114, 115, 116, 117, 121, 122, 123, 131, 132)");
  EXPECT_THROW_MSG(spec_with(continuous_doc(), "/search/space/materials", json{4, 9}),
                   W + "/search/space/materials: value [4,9]: each entry must be a known material id");
  EXPECT_THROW_MSG(spec_with(continuous_doc(), "/search/space/materials", json::array()),
                   W + "/search/space/materials: value []: must be a non-empty array of material ids");
  EXPECT_THROW_MSG(spec_with(zhang_doc(), "/reference/design/material", 9),
                   W + "/reference/design/material: value 9: unknown material id 9 (known ids: 1, 2, 3, 4, 5, 6, 101, 102, 103, 104, 105, 111, 112, 113, 114, 115, 116, 117, 121, 122, 123, 131, 132)");
  EXPECT_THROW_MSG(spec_with(zhang_doc(), "/reference/design/r", 0.02),
                   W + "/reference/design/r: value 0.02: must be < R = 0.015 (the wire radius must be below the mean "
                       "coil radius)");
  EXPECT_THROW_MSG(spec_with(zhang_doc(), "/reference/design/size", 1),
                   W + "/reference/design/size: value 1: unknown key \"size\" (allowed: n, material, R, r, H0, part)");
}

TEST(ParseSearchErrors, ContinuousBounds) {
  const json doc = continuous_doc();
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/n", json{5}),
                   W + "/search/space/n: value [5]: must be [lower, upper], two numbers");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/R", json{"a", 0.02}),
                   W + "/search/space/R: value [\"a\",0.02]: must be [lower, upper], two numbers");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/R", json{0.03, 0.02}),
                   W + "/search/space/R: value [0.03,0.02]: must satisfy 0 < lower < upper");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/R", json{0.02, 0.02}),
                   W + "/search/space/R: value [0.02,0.02]: must satisfy 0 < lower < upper");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/r", json{0.0, 0.002}),
                   W + "/search/space/r: value [0.0,0.002]: must satisfy 0 < lower < upper");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/n", json{0.5, 25}),
                   W + "/search/space/n: value [0.5,25]: lower bound must be >= 1 coil");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/r", json{0.00075, 0.015}),
                   W + "/search/space/r: value [0.00075,0.015]: upper bound must be below the lower bound of R (wire "
                       "radius < coil radius)");
  EXPECT_THROW_MSG(spec_without(doc, "/search/space/snap_series"),
                   W + "/search/space/snap_series: value (missing): required field is missing");
  EXPECT_THROW_MSG(spec_with(doc, "/search/space/series", "x.json"),
                   W + "/search/space/series: value \"x.json\": unknown key \"series\" (allowed: kind, materials, n, R, r, "
                       "snap_series)");
}

TEST(ParseSearchErrors, Nlopt) {
  const json doc = continuous_doc();
  const std::string W = kWhere + ": ";
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/global", "GN_FOO"),
                   W + "/search/nlopt/global: unknown NLopt algorithm \"GN_FOO\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/local", "LD_LBFGS"),
                   W + "/search/nlopt/local: unknown NLopt algorithm \"LD_LBFGS\"");
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/global", "LN_COBYLA"),
                   W + "/search/nlopt/global: value \"LN_COBYLA\": must be a global derivative-free method (GN_...)");
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/local", "GN_DIRECT"),
                   W + "/search/nlopt/local: value \"GN_DIRECT\": must be a local derivative-free method (LN_...)");
  for (const char* key : {"max_evals_global", "max_evals_local"})
    for (int bad : {0, -5, 100001})
      EXPECT_THROW_MSG(spec_with(doc, std::string("/search/nlopt/") + key, bad),
                       W + "/search/nlopt/" + key + ": value " + std::to_string(bad) + ": must be in [1, 100000]");
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/xtol_rel", 0), W + "/search/nlopt/xtol_rel: value 0: must be > 0");
  EXPECT_THROW_MSG(spec_with(doc, "/search/nlopt/popsize", 10),
                   W + "/search/nlopt/popsize: value 10: unknown key \"popsize\" (allowed: global, local, "
                       "max_evals_global, max_evals_local, xtol_rel)");
  // Accepted at the limits.
  EXPECT_EQ(spec_with(doc, "/search/nlopt/max_evals_local", 100000).nlopt.max_evals_local, 100000);
  EXPECT_EQ(spec_with(doc, "/search/nlopt/max_evals_global", 1).nlopt.max_evals_global, 1);
}

// ---- Parallel evaluation ------------------------------------------------------------------

TEST(EvaluateDesigns, IdenticalForOneTwoAndThreeThreads) {
  // The paper's model (not the coarse one): 8 designs x 3 runs at ~30 ms each.
  const Problem p = load_problem(kProblems + "/zhang2020.json");
  Series s;
  s.n = {5, 10};
  s.material = {1, 4};
  s.R = {0.015, 0.02};
  s.r = {0.0015};
  const std::vector<Design> designs = expand(s);
  ASSERT_EQ(designs.size(), 8u);
  const std::vector<Evaluation> one = evaluate_designs(p, designs, 1);
  ASSERT_EQ(one.size(), designs.size());
  for (std::size_t i = 0; i < designs.size(); ++i) {
    EXPECT_EQ(to_json(one[i].design), to_json(designs[i])) << "results are in input order";
    EXPECT_GT(one[i].workspace.A_w, 0.0) << "design " << i;
  }
  for (int threads : {2, 3}) {
    const std::vector<Evaluation> other = evaluate_designs(p, designs, threads);
    ASSERT_EQ(other.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i)
      expect_identical(one[i], other[i], std::to_string(threads) + " threads, design " + std::to_string(i));
  }
}

TEST(EvaluateDesigns, ValidatesEveryDesignBeforeAnyWork) {
  const Problem p = problem_of(coarse_doc());
  const std::vector<Design> designs = {Design{10, 4, 0.015, 0.0015, std::nullopt, ""},
                                       Design{10, 4, 0.015, 0.02, std::nullopt, "P-2"}};
  EXPECT_THROW_MSG(evaluate_designs(p, designs, 2),
                   "design 1 (part P-2): r=0.02: must be < R = 0.015 (the wire radius must be below the mean coil "
                   "radius)");
  EXPECT_TRUE(evaluate_designs(p, {}, 2).empty());
}

// ---- Constraints and the Pareto front -------------------------------------------------------

TEST(RunSearch, ConstraintsDecideAdmissibility) {
  json doc = small_product_doc();
  const Problem p0 = problem_of(doc);
  const SearchOutcome free = run_search(p0, parse_search(p0), quiet());
  ASSERT_EQ(free.evaluations.size(), 8u);
  EXPECT_TRUE(std::all_of(free.admissible.begin(), free.admissible.end(), [](bool a) { return a; }));
  std::vector<double> areas;
  for (const Evaluation& e : free.evaluations) areas.push_back(figure(e, "A_w"));
  std::sort(areas.begin(), areas.end());
  const double threshold = areas[4];  // the four largest areas pass

  doc["constraints"] = {{{"figure", "A_w"}, {"op", ">="}, {"value", threshold}},
                        {{"figure", "r"}, {"op", "<="}, {"value", 0.0015}}};  // met by all
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  const SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.evaluations.size(), 8u);
  int count = 0;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) {
    const bool expected = figure(out.evaluations[i], "A_w") >= threshold;
    EXPECT_EQ(out.admissible[i], expected) << "design " << i;
    count += expected;
    if (!expected) {
      EXPECT_EQ(out.pareto_rank[i], -1) << "design " << i;
      EXPECT_TRUE(std::isnan(out.crowding[i])) << "design " << i;
    } else {
      EXPECT_GE(out.pareto_rank[i], 0) << "design " << i;
    }
  }
  EXPECT_EQ(count, 4);
  ASSERT_TRUE(out.selected.has_value());
  EXPECT_TRUE(out.admissible[*out.selected]);
  for (std::size_t i : out.optimal_set) EXPECT_TRUE(out.admissible[i]);
  for (std::size_t i : out.pareto_front) EXPECT_TRUE(out.admissible[i]);
  ASSERT_TRUE(out.runner_up.has_value());
  EXPECT_TRUE(out.admissible[*out.runner_up]) << "the runner-up is chosen among admissible designs";
  // The largest area is admissible, so the constrained and free runs select the same design.
  EXPECT_EQ(out.selected, free.selected);
}

TEST(RunSearch, ConstraintNoDesignMeetsGivesNoSelection) {
  json doc = small_product_doc();
  doc["constraints"] = {{{"figure", "A_w"}, {"op", ">="}, {"value", 1.0}}};  // ~0.04 m·rad at best
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.evaluations.size(), 8u);
  EXPECT_TRUE(std::none_of(out.admissible.begin(), out.admissible.end(), [](bool a) { return a; }));
  EXPECT_TRUE(out.optimal_set.empty());
  EXPECT_FALSE(out.selected.has_value());
  EXPECT_FALSE(out.runner_up.has_value());
  EXPECT_TRUE(out.pareto_front.empty());
  for (int r : out.pareto_rank) EXPECT_EQ(r, -1);
  EXPECT_EQ(out.explanation, "no admissible design in this stage");
  const auto ref = report_reference(p, s, &out);
  const json j = results_json(p, s, out, ref, quiet());
  EXPECT_TRUE(j.at("selected").is_null());
  EXPECT_TRUE(j.at("runner_up").is_null());
  EXPECT_EQ(j.at("optimal_set"), json::array());
  EXPECT_EQ(j.at("pareto_front"), json::array());
  EXPECT_TRUE(j.at("stages").at(0).at("selected").is_null());
  ASSERT_TRUE(ref.has_value());
  EXPECT_FALSE(j.at("reference").contains("margin_of_selected"));
  const std::string text = summary(make_results(p, s, out, ref, quiet()));
  EXPECT_NE(text.find("no admissible design"), std::string::npos) << text;
}

TEST(RunSearch, UndefinedFigureFailsEveryConstraintAndRanksWorst) {
  // An empty workspace (n = 1, r = 3 mm) has min_fJ and max_tension undefined (NaN).
  TempDir dir("search");
  const std::string csv = dir.write("two.csv",
                                    "part_id,material_id,d_mm,D_mm,n,L0_mm\n"
                                    "EMPTY,1,6,20,1,105\n"
                                    "PAPER,4,3,30,10,105\n");
  json doc = coarse_doc();
  doc["search"] = {{"space", {{"kind", "stock"}, {"file", csv}}}, {"method", "enumerate"}};
  doc["objectives"] = {{{"figure", "min_fJ"}, {"sense", "min"}}};
  const Problem p0 = problem_of(doc);
  const SearchOutcome free = run_search(p0, parse_search(p0), quiet());
  ASSERT_EQ(free.evaluations.size(), 2u);
  ASSERT_EQ(free.evaluations[0].design.part, "EMPTY");
  EXPECT_EQ(free.evaluations[0].workspace.A_w, 0.0);
  EXPECT_TRUE(std::isnan(figure(free.evaluations[0], "min_fJ")));
  // Minimised, a NaN would beat every number if it were not made the worst value.
  EXPECT_EQ(free.pareto_front, (std::vector<std::size_t>{1}));
  EXPECT_EQ(free.pareto_rank, (std::vector<int>{1, 0}));
  EXPECT_EQ(free.selected, std::optional<std::size_t>(1));

  doc["constraints"] = {{{"figure", "min_fJ"}, {"op", "<="}, {"value", 1e300}},
                        {{"figure", "max_tension"}, {"op", "<="}, {"value", 1e300}}};
  const Problem p = problem_of(doc);
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  EXPECT_EQ(out.admissible, (std::vector<bool>{false, true}));
}

TEST(RunSearch, CheckConstraintAdmitsTheDesignsThatPassTheCheck) {
  json doc = small_product_doc();
  doc["search"]["space"]["series"]["r"] = {0.00075, 0.0015};  // thin wires fail the spring index
  doc["constraints"] = json::parse(R"([{"check": "spring_index_max"}])");
  const Problem p = problem_of(doc);
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.evaluations.size(), 16u);
  int admitted = 0;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) {
    EXPECT_EQ(out.admissible[i], passes(out.evaluations[i].checks, {"spring_index_max"})) << "design " << i;
    admitted += out.admissible[i];
  }
  EXPECT_GT(admitted, 0);
  EXPECT_LT(admitted, 16);
}

TEST(RunSearch, ParetoFrontIsTheNonDominatedFrontOfTheAdmissibleDesigns) {
  json doc = small_product_doc();
  doc["search"]["space"]["series"]["r"] = {0.001, 0.0015};  // 16 designs
  doc["objectives"] = {{{"figure", "A_w"}, {"sense", "max"}},
                       {{"figure", "min_fJ"}, {"sense", "max"}},
                       {{"figure", "n"}, {"sense", "min"}}};
  doc["constraints"] = {{{"figure", "R"}, {"op", "<="}, {"value", 0.015}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  const SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.evaluations.size(), 16u);
  std::vector<std::size_t> adm;
  std::vector<std::vector<double>> pts;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) {
    const Evaluation& e = out.evaluations[i];
    EXPECT_EQ(out.admissible[i], e.design.R <= 0.015);
    if (!out.admissible[i]) continue;
    adm.push_back(i);
    pts.push_back({figure(e, "A_w"), figure(e, "min_fJ"), -figure(e, "n")});
  }
  ASSERT_EQ(adm.size(), 8u);
  std::vector<std::size_t> front;
  for (std::size_t k : non_dominated_front(pts)) front.push_back(adm[k]);
  EXPECT_EQ(out.pareto_front, front);
  EXPECT_FALSE(front.empty());
  const std::vector<int> ranks = non_dominated_ranks(pts);
  for (std::size_t k = 0; k < adm.size(); ++k) EXPECT_EQ(out.pareto_rank[adm[k]], ranks[k]) << "design " << adm[k];
  // Crowding distance within the first front.
  std::vector<std::vector<double>> first;
  for (std::size_t k = 0; k < adm.size(); ++k)
    if (ranks[k] == 0) first.push_back(pts[k]);
  const std::vector<double> cd = crowding_distance(first);
  for (std::size_t k = 0; k < front.size(); ++k) EXPECT_EQ(out.crowding[front[k]], cd[k]) << "design " << front[k];
}

TEST(RunSearch, ShardsPartitionAnEnumeration) {
  const Problem p = problem_of(small_product_doc());
  const SearchSpec s = parse_search(p);
  const std::vector<Design> all = expand(s.series);
  const SearchOutcome whole = run_search(p, s, quiet());
  std::size_t total = 0;
  for (int k = 0; k < 3; ++k) {
    RunOptions o = quiet();
    o.shard_index = k;
    o.shard_count = 3;
    const SearchOutcome part = run_search(p, s, o);
    std::vector<std::string> got, want;
    for (const Evaluation& e : part.evaluations) got.push_back(to_json(e.design).dump());
    for (std::size_t i = k; i < all.size(); i += 3) want.push_back(to_json(all[i]).dump());
    EXPECT_EQ(got, want) << "shard " << k;
    for (std::size_t i = 0; i < part.evaluations.size(); ++i)
      expect_identical(part.evaluations[i], whole.evaluations[k + 3 * i], "shard " + std::to_string(k));
    total += part.evaluations.size();
    const json j = results_json(p, s, part, std::nullopt, o);
    EXPECT_EQ(j.at("search").at("shard"), (json{{"index", k}, {"count", 3}}));
  }
  EXPECT_EQ(total, all.size());
}

// ---- The staged search ----------------------------------------------------------------------

json staged_doc() {
  json doc = coarse_doc();
  doc["search"]["space"]["series"] = {
      {"n", {5, 10}}, {"material", {1, 4}}, {"R", {0.015, 0.02}}, {"r", {0.001, 0.0015}}};
  doc["search"]["stages"] = json::parse(R"([
    {"name": "s1", "vary": ["n", "material"], "fixed": {"R": 0.02, "r": 0.0015}},
    {"name": "s2", "vary": ["R", "r"]}])");
  doc.erase("reference");
  return doc;
}

std::set<std::string> keys_of(const SearchOutcome& out) {
  std::set<std::string> k;
  for (const Evaluation& e : out.evaluations) k.insert(to_json(e.design).dump());
  return k;
}

TEST(StagedSearch, StageTwoStartsFromStageOnesSelection) {
  const Problem p = problem_of(staged_doc());
  const SearchSpec s = parse_search(p);
  const SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].name, "s1");
  EXPECT_EQ(out.stages[1].name, "s2");
  const StageOutcome& s1 = out.stages[0];
  const StageOutcome& s2 = out.stages[1];
  ASSERT_EQ(s1.members.size(), 4u);
  ASSERT_EQ(s2.members.size(), 4u);
  for (std::size_t i : s1.members) {
    EXPECT_EQ(out.evaluations[i].design.R, 0.02);
    EXPECT_EQ(out.evaluations[i].design.r, 0.0015);
  }
  // Stage 1's selection is the selection rule applied to stage 1's designs.
  std::vector<std::vector<double>> values(2), errors(2);
  for (std::size_t i : s1.members) {
    values[0].push_back(figure(out.evaluations[i], "A_w"));
    errors[0].push_back(figure_error(out.evaluations[i], "A_w"));
    values[1].push_back(figure(out.evaluations[i], "min_fJ"));
    errors[1].push_back(0.0);
  }
  const SelectionResult r1 = select(s.selection, values, errors);
  ASSERT_NE(s1.selection.selected, SelectionResult::npos);
  EXPECT_EQ(s1.selection.selected, s1.members[r1.selected]);
  const Design& chosen = out.evaluations[s1.selection.selected].design;
  // Stage 2 takes n and material from it and varies R x r.
  std::set<std::pair<double, double>> radii;
  for (std::size_t i : s2.members) {
    EXPECT_EQ(out.evaluations[i].design.n, chosen.n);
    EXPECT_EQ(out.evaluations[i].design.material, chosen.material);
    radii.insert({out.evaluations[i].design.R, out.evaluations[i].design.r});
  }
  EXPECT_EQ(radii.size(), 4u);
  // The final selection is over the last stage.
  ASSERT_TRUE(out.selected.has_value());
  EXPECT_EQ(*out.selected, s2.selection.selected);
  EXPECT_TRUE(std::count(s2.members.begin(), s2.members.end(), *out.selected));
  for (std::size_t i : out.optimal_set) EXPECT_TRUE(std::count(s2.members.begin(), s2.members.end(), i));
}

TEST(StagedSearch, DesignInTwoStagesIsEvaluatedOnce) {
  // Stage 1's choice (R = 0.02, r = 0.0015) is one of stage 2's R x r combinations.
  const Problem p = problem_of(staged_doc());
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.evaluations.size(), 7u);  // 4 + 4 − 1
  EXPECT_EQ(keys_of(out).size(), out.evaluations.size()) << "every evaluated design is unique";
  const std::size_t chosen = out.stages[0].selection.selected;
  const auto& m2 = out.stages[1].members;
  EXPECT_EQ(std::count(m2.begin(), m2.end(), chosen), 1) << "stage 2 reuses stage 1's evaluation";
}

TEST(StagedSearch, FixedOverridesThePreviousSelection) {
  json doc = staged_doc();
  doc["search"]["stages"][1]["fixed"] = {{"n", 5}};
  const Problem p = problem_of(doc);
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.stages.size(), 2u);
  const Design& chosen = out.evaluations[out.stages[0].selection.selected].design;
  ASSERT_EQ(out.stages[1].members.size(), 4u);
  for (std::size_t i : out.stages[1].members) {
    EXPECT_EQ(out.evaluations[i].design.n, 5) << "fixed n";
    EXPECT_EQ(out.evaluations[i].design.material, chosen.material) << "material from stage 1";
  }
}

TEST(StagedSearch, ParameterWithoutASource) {
  json doc = staged_doc();
  doc["search"]["stages"][0] = {{"name", "s1"}, {"vary", {"n"}}, {"fixed", {{"R", 0.02}, {"r", 0.0015}}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  EXPECT_THROW_MSG(run_search(p, s, quiet()),
                   kWhere + ": /search/stages: stage \"s1\" neither varies nor fixes material and has no previous "
                            "stage to take it from");
}

TEST(StagedSearch, FirstStageWithoutAdmissibleDesign) {
  json doc = staged_doc();
  doc["constraints"] = {{{"figure", "A_w"}, {"op", ">="}, {"value", 1.0}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  EXPECT_THROW_MSG(run_search(p, s, quiet()),
                   kWhere + ": /search/stages: stage \"s1\" has no admissible design, so the next stage has no design to "
                            "start from");
}

TEST(StagedSearch, ExplanationNamesDesignsByTheirIds) {
  // select() numbers designs by position among the stage's admissible candidates; the
  // stage's explanation must name them by evaluation id, as every other field does.
  const Problem p = problem_of(staged_doc());
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_TRUE(out.selected.has_value());
  ASSERT_GE(*out.selected, 4u) << "a stage-2 design";
  EXPECT_NE(out.explanation.find("Selected design " + std::to_string(*out.selected) + ";"), std::string::npos)
      << out.explanation;
  EXPECT_EQ(out.explanation, out.stages.back().selection.explanation);
  const std::size_t s1 = out.stages[0].selection.selected;
  EXPECT_NE(out.stages[0].selection.explanation.find("Selected design " + std::to_string(s1) + ";"), std::string::npos);
}

TEST(StagedSearch, ThePapersStudyWithTheCoarseModel) {
  // problems/zhang2020.json as shipped, with a coarse model: 42 + 42 designs, one shared.
  json doc = zhang_doc();
  doc["model"]["workspace"] = kCoarse;
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.stages.size(), 2u);
  EXPECT_EQ(out.stages[0].members.size(), 42u);
  EXPECT_EQ(out.stages[1].members.size(), 42u);
  EXPECT_EQ(out.evaluations.size(), 83u);
  const auto ref = report_reference(p, s, &out);
  ASSERT_TRUE(ref.has_value());
  // Regression snapshot (problems/zhang2020.json with kCoarse, taken when this test was
  // written): the coarse model's error estimates tie two designs with the selected one.
  EXPECT_EQ(ref->ties_selected.size(), 2u);
  EXPECT_EQ(to_json(out.evaluations[ref->id].design), to_json(*s.reference));
}

// ---- NLopt ----------------------------------------------------------------------------------

/// The series values next to x: the largest <= x and the smallest >= x (one if equal or
/// outside the range).
std::vector<double> neighbours(const std::vector<double>& values, double x) {
  std::set<double> out;
  double below = -INFINITY, above = INFINITY;
  for (double v : values) {
    if (v <= x) below = std::max(below, v);
    if (v >= x) above = std::min(above, v);
  }
  if (std::isfinite(below)) out.insert(below);
  if (std::isfinite(above)) out.insert(above);
  return {out.begin(), out.end()};
}

TEST(NloptSearch, SnapsToEveryCombinationOfNeighboursInTheSeries) {
  json doc = continuous_doc(3, 2);
  doc["search"]["space"]["materials"] = {1, 4};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.nlopt.size(), 2u);
  std::vector<std::size_t> all_snapped;
  for (std::size_t m = 0; m < 2; ++m) {
    const NloptOutcome& no = out.nlopt[m];
    EXPECT_EQ(no.material, m == 0 ? 1 : 4);
    EXPECT_EQ(no.global_algorithm, "GN_DIRECT_L");
    EXPECT_EQ(no.local_algorithm, "LN_COBYLA");
    EXPECT_FALSE(no.global_result_name.empty());
    EXPECT_FALSE(no.local_result_name.empty());
    EXPECT_GT(no.global_result, 0) << no.global_result_name << ": a positive nlopt::result is a success code";
    EXPECT_GT(no.local_result, 0) << no.local_result_name;
    EXPECT_GE(no.evaluations, 3);
    EXPECT_LE(no.evaluations, 1 + 3 + 2 + 4) << "budgets are 3 + 2 (plus the penalty-scale call, slack for NLopt)";
    EXPECT_TRUE(no.n >= 5 && no.n <= 25) << no.n;
    EXPECT_TRUE(no.R >= 0.015 && no.R <= 0.0325) << no.R;
    EXPECT_TRUE(no.r >= 0.00075 && no.r <= 0.002) << no.r;
    // Every combination of the nearest series values (with r < R) is evaluated exactly.
    std::set<std::string> want;
    for (double n : neighbours({5, 8, 10, 13, 16, 20, 25}, no.n))
      for (double R : neighbours(s.continuous.snap.R, no.R))
        for (double r : neighbours(s.continuous.snap.r, no.r))
          if (r < R) want.insert(to_json(Design{std::floor(n), no.material, R, r, std::nullopt, ""}).dump());
    std::set<std::string> got;
    for (std::size_t i : no.snapped) {
      ASSERT_LT(i, out.evaluations.size());
      got.insert(to_json(out.evaluations[i].design).dump());
      expect_identical(out.evaluations[i], evaluate_design(p, out.evaluations[i].design), "snapped design");
    }
    EXPECT_EQ(got, want);
    EXPECT_EQ(no.snapped.size(), want.size());
    // The continuous objective: A_w interpolated linearly between whole coil counts.
    const int lo = static_cast<int>(std::floor(no.n));
    const double t = no.n - lo;
    const double a = evaluate_design(p, Design{static_cast<double>(lo), no.material, no.R, no.r, std::nullopt, ""}).workspace.A_w;
    const double b = t > 0.0 ? evaluate_design(p, Design{lo + 1.0, no.material, no.R, no.r, std::nullopt, ""}).workspace.A_w : a;
    EXPECT_DOUBLE_EQ(no.objective, (1.0 - t) * a + t * b);
    all_snapped.insert(all_snapped.end(), no.snapped.begin(), no.snapped.end());
  }
  // Only the snapped designs are kept, as the one stage; the selection is among them.
  EXPECT_EQ(out.evaluations.size(), keys_of(out).size());
  EXPECT_EQ(out.evaluations.size(), std::set<std::size_t>(all_snapped.begin(), all_snapped.end()).size());
  ASSERT_EQ(out.stages.size(), 1u);
  EXPECT_EQ(out.stages[0].name, "snapped");
  EXPECT_EQ(out.stages[0].members, all_snapped);
  ASSERT_TRUE(out.selected.has_value());
  EXPECT_TRUE(std::count(all_snapped.begin(), all_snapped.end(), *out.selected));
  // The results file records both runs.
  const json j = results_json(p, s, out, report_reference(p, s, &out), quiet());
  ASSERT_TRUE(j.at("nlopt").is_array());
  ASSERT_EQ(j.at("nlopt").size(), 2u);
  for (const json& n : j.at("nlopt")) {
    for (const char* k : {"material", "global_algorithm", "local_algorithm", "global_result", "global_result_name",
                          "local_result", "local_result_name", "evaluations", "continuous_optimum", "snapped"})
      EXPECT_TRUE(n.contains(k)) << k;
    for (const char* k : {"n", "R", "r", "objective"}) EXPECT_TRUE(n.at("continuous_optimum").contains(k)) << k;
  }
  EXPECT_EQ(j.at("search").at("space"), "continuous");
  EXPECT_EQ(j.at("search").at("method"), "nlopt");
}

TEST(NloptSearch, ConstraintsReachTheContinuousRunAndTheSnappedDesigns) {
  json doc = continuous_doc(3, 3);
  doc["constraints"] = {{{"figure", "A_w"}, {"op", "<="}, {"value", 0.035}}};
  const Problem p = problem_of(doc);
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.nlopt.size(), 1u);
  EXPECT_FALSE(out.nlopt[0].snapped.empty());
  for (std::size_t i = 0; i < out.evaluations.size(); ++i)
    EXPECT_EQ(out.admissible[i], figure(out.evaluations[i], "A_w") <= 0.035) << "design " << i;
  if (out.selected) EXPECT_TRUE(out.admissible[*out.selected]);
}

TEST(NloptSearch, TheShippedExampleWithSmallBudgets) {
  Problem p = load_problem(kProblems + "/example-continuous.json");
  p.model.workspace = WorkspaceOptions{8, 4, 0.01, 3};
  // The mechanics with tiny budgets: 7 evaluations cannot be expected to reach a design that
  // passes the default checks, so they are switched off (the shipped budgets do reach one).
  p.checks.default_constraints = false;
  SearchSpec s = parse_search(p);
  s.nlopt.max_evals_global = 4;
  s.nlopt.max_evals_local = 3;
  const SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.nlopt.size(), 1u);
  EXPECT_EQ(out.nlopt[0].material, 4);
  EXPECT_FALSE(out.nlopt[0].snapped.empty());
  EXPECT_TRUE(out.selected.has_value());
}

/// run_search's exception, as the test sees it: {type, message}.
std::pair<std::string, std::string> thrown_by(const Problem& p, const SearchSpec& s) {
  try {
    run_search(p, s, quiet());
  } catch (const InputError& e) {
    return {"InputError", e.what()};
  } catch (const std::exception& e) {
    return {"std::exception", e.what()};
  }
  return {"none", ""};
}

TEST(NloptSearch, ExceptionInsideTheObjectiveKeepsItsTypeAndMessage) {
  // parse_search forbids bounds that let r reach R (ContinuousBounds above), so widen r in
  // the spec itself: the starting point (the centre: R = 0.02375, r = 0.015375) is valid,
  // but DIRECT's first trisection of r samples r = 0.025125 > R inside the NLopt callback,
  // where make_spring throws an InputError that NLopt's C++ wrapper would otherwise turn
  // into a bare "nlopt failure".
  // The free height is raised to 2.5 m so that no sampled point breaks n·2r < H0
  // (bounds.hpp) before one reaches r >= R.
  json doc = continuous_doc(50, 10);
  doc["spring"]["free_height"] = 2.5;
  const Problem p = problem_of(doc);
  SearchSpec s = parse_search(p);
  s.continuous.r_hi = 0.03;
  const auto [type, message] = thrown_by(p, s);
  EXPECT_EQ(type, "InputError") << message;
  EXPECT_EQ(message.rfind("nlopt: r=", 0), 0u) << message;
  EXPECT_NE(message.find(": must be < R = "), std::string::npos) << message;
  EXPECT_NE(message.find("(the wire radius must be below the mean coil radius)"), std::string::npos) << message;
  EXPECT_EQ(message.find("nlopt failure"), std::string::npos) << message;
}

TEST(NloptSearch, ExceptionInTheLocalPhaseKeepsItsTypeAndMessage) {
  // One global evaluation (the valid centre: R = 0.02375, r = 0.022875), then COBYLA's
  // initial simplex steps a quarter of the r range (0.011) from it, to r >= R.
  json doc = continuous_doc(1, 60);
  doc["spring"]["free_height"] = 2.5;  // as above: n·2r < H0 holds up to r = 0.045
  const Problem p = problem_of(doc);
  SearchSpec s = parse_search(p);
  s.continuous.r_hi = 0.045;
  const auto [type, message] = thrown_by(p, s);
  EXPECT_EQ(type, "InputError") << message;
  EXPECT_EQ(message.rfind("nlopt: r=", 0), 0u) << message;
  EXPECT_EQ(message.find("nlopt failure"), std::string::npos) << message;
}

// ---- Known bugs (reported with patches; enable once src/search.cpp is fixed) ---------------

/// A continuous space where most of the box has an empty workspace (NaN min_fJ, NaN
/// max_compression_force), with a minimised objective.
json mostly_empty_doc(int global_evals, int local_evals) {
  json doc = continuous_doc(global_evals, local_evals);
  doc["search"]["space"]["materials"] = {1};
  doc["search"]["space"]["n"] = {1, 6};
  doc["search"]["space"]["R"] = {0.01, 0.016};
  doc["search"]["space"]["r"] = {0.0015, 0.0035};
  doc["objectives"] = {{{"figure", "max_compression_force"}, {"sense", "min"}}};
  return doc;
}

// Bug 1: ContinuousModel maps a NaN figure to -1e300 before the sign of a minimised
// objective is applied, so an empty workspace scores +1e300: the best possible value.
TEST(NloptSearchKnownBugs, MinimisedObjectiveDoesNotPreferAnEmptyWorkspace) {
  const Problem p = problem_of(mostly_empty_doc(1, 1));
  const SearchOutcome out = run_search(p, parse_search(p), quiet());
  ASSERT_EQ(out.nlopt.size(), 1u);
  // The stored objective is oriented (negated when minimised): a positive force gives a
  // negative value; +1e300 means the optimum sits on an empty workspace.
  EXPECT_LT(out.nlopt[0].objective, 0.0) << out.nlopt[0].objective;
}

// Bug 2: with objective values of +-1e300 COBYLA proposes a NaN point (floor(NaN) cast to
// int gives n = INT_MIN, reported as the user's InputError "nlopt: n=-2147483648: must be
// >= 1"), and NLopt's roundoff_limited escapes run_search as a bare std::exception (the
// CLI's "internal error: nlopt roundoff-limited").
TEST(NloptSearchKnownBugs, ContinuousRunOverMostlyEmptyWorkspacesCompletes) {
  for (const auto& [g, l] : {std::pair<int, int>{1, 20}, {20, 20}}) {
    const Problem p = problem_of(mostly_empty_doc(g, l));
    const auto [type, message] = thrown_by(p, parse_search(p));
    EXPECT_EQ(type, "none") << "budgets " << g << "/" << l << ": " << message;
  }
}

// Bug 3: a staged search whose LAST stage has no admissible design throws "... so the next
// stage has no design to start from" although there is no next stage; an enumeration in
// the same situation returns an empty optimal set and no selection.
TEST(StagedSearchKnownBugs, LastStageWithoutAdmissibleDesignGivesNoSelection) {
  json doc = staged_doc();
  doc["search"]["stages"][1] = {{"name", "s2"}, {"vary", {"R"}}, {"fixed", {{"r", 0.001}}}};
  doc["constraints"] = {{{"figure", "r"}, {"op", ">="}, {"value", 0.0015}}};  // stage 1 only
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out;
  EXPECT_NO_THROW(out = run_search(p, s, quiet()));
  EXPECT_EQ(out.stages.size(), 2u);
  EXPECT_TRUE(out.optimal_set.empty());
  EXPECT_FALSE(out.selected.has_value());
}

// Bug 5: a maker's-check constraint ({"check": NAME}) has an empty figure, and
// ContinuousModel evaluates every constraint as a figure: figure(e, "") throws
// std::invalid_argument("unknown figure ") inside the NLopt callback, which comes out of
// run_search as that bare std::invalid_argument (the CLI's "internal error").
TEST(NloptSearchKnownBugs, CheckConstraintInAContinuousSearch) {
  json doc = continuous_doc(3, 2);
  doc["constraints"] = {{{"check", "pitch"}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  const auto [type, message] = thrown_by(p, s);
  EXPECT_EQ(type, "none") << message;
}

// ---- The results document -------------------------------------------------------------------

/// The text summary writes for a design (an oracle of its own, not design_text).
std::string summary_design_text(const Design& d) {
  std::ostringstream s;
  s << "n=" << d.n << ",material=" << d.material << ",R=" << d.R << ",r=" << d.r;
  if (d.H0) s << ",H0=" << *d.H0;
  if (!d.part.empty()) s << " (part " << d.part << ")";
  return s.str();
}

void expect_keys(const json& j, const std::vector<std::string>& keys, const std::string& what) {
  ASSERT_TRUE(j.is_object()) << what;
  for (const std::string& k : keys) EXPECT_TRUE(j.contains(k)) << what << " lacks " << k;
}

TEST(Results, JsonHasEveryDocumentedField) {
  json doc = small_product_doc();
  doc["constraints"] = {{{"figure", "A_w"}, {"op", ">="}, {"value", 0.0}}};
  doc["reference"] = {{"label", "outside the series"},
                      {"design", {{"n", 13}, {"material", 4}, {"R", 0.015}, {"r", 0.0015}}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(out.evaluations.size(), 8u);
  const auto ref = report_reference(p, s, &out);
  RunOptions o = quiet();
  o.full_detail = true;  // every documented field of a full row (compact rows: tests/test_compact_rows.cpp)
  const json j = results_json(p, s, out, ref, o);

  expect_keys(j, {"format", "springopt_version", "problem", "model", "search", "objectives", "constraints",
                  "selection_rule", "designs", "checks_summary", "stages", "pareto_front", "optimal_set", "selected",
                  "runner_up", "reference", "nlopt"},
              "results");
  EXPECT_FALSE(j.contains("timing")) << "run metadata: in the run record, not the result";
  for (const std::string& name : check_names()) {
    expect_keys(j.at("checks_summary").at(name), {"pass", "fail", "not_evaluable", "advisory"}, name);
    const json& row = j.at("checks_summary").at(name);
    EXPECT_EQ(row.at("pass").get<int>() + row.at("fail").get<int>() + row.at("not_evaluable").get<int>(), 9) << name;
  }
  EXPECT_EQ(j.at("format"), kResultsFormat);
  EXPECT_EQ(j.at("springopt_version"), SPRINGOPT_VERSION);
  expect_keys(j.at("problem"), {"file", "name", "document"}, "problem");
  EXPECT_EQ(j.at("problem").at("file"), kWhere);
  EXPECT_EQ(j.at("problem").at("name"), "zhang2020-as-published");
  EXPECT_EQ(j.at("problem").at("document"), doc);
  EXPECT_EQ(j.at("model"), to_json(p.model));
  EXPECT_EQ(j.at("search"), (json{{"space", "product"},
                                  {"source", "inline"},
                                  {"method", "enumerate"},
                                  {"shard", {{"index", 0}, {"count", 1}}},
                                  {"detail", "full"},
                                  {"designs_evaluated", 9}}));
  EXPECT_EQ(j.at("objectives"), json::parse(R"([{"figure": "A_w", "sense": "max"}, {"figure": "min_fJ", "sense": "max"}])"));
  EXPECT_EQ(j.at("constraints"),
            json::parse(R"([{"figure": "A_w", "op": ">=", "value": 0.0, "source": "/constraints/0", "default": false}])"));
  EXPECT_EQ(j.at("selection_rule"), to_json(s.selection));
  EXPECT_TRUE(j.at("nlopt").is_null());

  // Designs: the evaluation's fields plus id, admissible, pareto_rank, crowding.
  ASSERT_EQ(j.at("designs").size(), 9u) << "8 searched + the reference";
  for (std::size_t i = 0; i < 9; ++i) {
    const json& d = j.at("designs").at(i);
    expect_keys(d, {"design", "spring", "A_w", "A_w_error", "A_xy", "A_xy_error", "min_fJ", "min_fJ_pose",
                    "poses_evaluated", "feasible_samples", "extremes", "loads", "checks", "id", "admissible",
                    "pareto_rank", "crowding"},
                "design " + std::to_string(i));
    expect_keys(d.at("spring"), {"n", "R", "r", "E", "G", "H0"}, "spring");
    expect_keys(d.at("min_fJ_pose"), {"y", "theta"}, "min_fJ_pose");
    expect_keys(d.at("extremes"), {"y_feasible_min", "max_compression_force", "max_tension"}, "extremes");
    expect_keys(d.at("loads"), {"samples", "min_axial_length", "min_axial_length_pose", "min_inner_length",
                                "min_inner_length_pose", "max_axial_force", "max_axial_force_pose", "max_model_stress"},
                "loads");
    for (const std::string& name : check_names())
      expect_keys(d.at("checks").at(name), {"value", "limit", "unit", "relation", "status", "basis", "advisory"}, name);
    EXPECT_EQ(d.at("id"), i);
    EXPECT_EQ(d.at("admissible"), static_cast<bool>(out.admissible[i]));
    EXPECT_EQ(d.at("pareto_rank"), out.pareto_rank[i]);
    const json& c = d.at("crowding");
    EXPECT_TRUE(c.is_null() || c.is_number() || c == "inf") << c;
    EXPECT_EQ(c.is_null(), std::isnan(out.crowding[i]));
    // Each entry reads back as its evaluation.
    EXPECT_FALSE(d.contains("timing_s")) << "run metadata: in the run record, not the result";
    expect_identical(evaluation_from_json(d), out.evaluations[i], "designs/" + std::to_string(i));
  }
  // The reference was not in the series: appended, outside the search.
  const json& rd = j.at("designs").at(8);
  EXPECT_EQ(rd.at("design"), (json{{"n", 13}, {"material", 4}, {"R", 0.015}, {"r", 0.0015}}));
  EXPECT_EQ(rd.at("admissible"), false);
  EXPECT_EQ(rd.at("pareto_rank"), -1);
  EXPECT_TRUE(rd.at("crowding").is_null());

  ASSERT_EQ(j.at("stages").size(), 1u);
  const json& st = j.at("stages").at(0);
  expect_keys(st, {"name", "members", "tied_sets", "optimal_set", "explanation", "selected", "runner_up"}, "stage");
  EXPECT_EQ(st.at("name"), "all");
  EXPECT_EQ(st.at("members").size(), 8u);
  EXPECT_EQ(st.at("tied_sets").size(), 2u) << "one per criterion";
  EXPECT_EQ(j.at("pareto_front"), json(out.pareto_front));
  EXPECT_EQ(j.at("optimal_set"), json(out.optimal_set));

  ASSERT_TRUE(out.selected && out.runner_up);
  const json& sel = j.at("selected");
  expect_keys(sel, {"id", "design", "A_w", "A_w_error", "A_xy", "min_fJ", "rule", "explanation"}, "selected");
  EXPECT_EQ(sel.at("id"), *out.selected);
  EXPECT_EQ(sel.at("design"), to_json(out.evaluations[*out.selected].design));
  EXPECT_EQ(sel.at("A_w"), out.evaluations[*out.selected].workspace.A_w);
  EXPECT_EQ(sel.at("rule"), to_json(s.selection));
  EXPECT_EQ(sel.at("explanation"), out.explanation);
  const json& ru = j.at("runner_up");
  expect_keys(ru, {"id", "design", "A_w", "A_w_error", "A_xy", "min_fJ", "margin_of_selected"}, "runner_up");
  EXPECT_EQ(ru.at("id"), *out.runner_up);
  const json& m = ru.at("margin_of_selected");
  expect_keys(m, {"A_w", "A_w_relative", "A_w_tied", "min_fJ", "min_fJ_relative", "min_fJ_tied"}, "margin");
  const double d_aw = out.evaluations[*out.selected].workspace.A_w - out.evaluations[*out.runner_up].workspace.A_w;
  EXPECT_EQ(m.at("A_w"), d_aw);
  EXPECT_EQ(m.at("A_w_relative"), d_aw / std::abs(out.evaluations[*out.runner_up].workspace.A_w));

  const json& r = j.at("reference");
  expect_keys(r, {"id", "design", "A_w", "A_w_error", "A_xy", "min_fJ", "label", "in_optimal_set", "is_selected",
                  "evaluated_in_final_stage", "margin_of_selected"},
              "reference");
  EXPECT_EQ(r.at("id"), 8);
  EXPECT_EQ(r.at("label"), "outside the series");
  EXPECT_EQ(r.at("in_optimal_set"), false);
  EXPECT_EQ(r.at("is_selected"), false);
  EXPECT_EQ(r.at("evaluated_in_final_stage"), false);
}

TEST(Results, ReferenceInsideTheSearchIsNotEvaluatedAgain) {
  json doc = small_product_doc();
  doc["reference"] = {{"design", {{"n", 10}, {"material", 4}, {"R", 0.015}, {"r", 0.0015}}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  EXPECT_EQ(s.reference_label, "reference");
  SearchOutcome out = run_search(p, s, quiet());
  const auto ref = report_reference(p, s, &out);
  ASSERT_TRUE(ref.has_value());
  EXPECT_EQ(out.evaluations.size(), 8u);
  EXPECT_EQ(to_json(out.evaluations[ref->id].design), to_json(*s.reference));
  EXPECT_TRUE(ref->evaluated_in_final_stage);
  EXPECT_EQ(ref->is_selected, out.selected == ref->id);
  EXPECT_EQ(ref->in_optimal_set, std::count(out.optimal_set.begin(), out.optimal_set.end(), ref->id) > 0);
  ASSERT_EQ(ref->ties_selected.size(), 2u);
  if (ref->is_selected) {
    EXPECT_TRUE(ref->ties_selected[0] && ref->ties_selected[1]);
  }
}

TEST(Results, SummaryNamesTheSelectedDesign) {
  json doc = small_product_doc();
  doc["reference"] = {{"label", "the paper's choice"},
                      {"design", {{"n", 10}, {"material", 4}, {"R", 0.015}, {"r", 0.0015}}}};
  const Problem p = problem_of(doc);
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  const auto ref = report_reference(p, s, &out);
  const std::string text = summary(make_results(p, s, out, ref, quiet()));
  ASSERT_TRUE(out.selected && out.runner_up);
  EXPECT_NE(text.find("problem zhang2020-as-published: 8 designs evaluated (enumerate)"), std::string::npos) << text;
  EXPECT_NE(text.find("selected: " + summary_design_text(out.evaluations[*out.selected].design)), std::string::npos) << text;
  EXPECT_NE(text.find("optimal set (" + std::to_string(out.optimal_set.size()) + "):"), std::string::npos) << text;
  EXPECT_NE(text.find("runner-up: " + summary_design_text(out.evaluations[*out.runner_up].design)), std::string::npos) << text;
  EXPECT_NE(text.find("the paper's choice: n=10,material=4,R=0.015,r=0.0015"), std::string::npos) << text;
}

TEST(Results, LoadResultsChecksFormatAndVersion) {
  TempDir dir("search");
  const Problem p = problem_of(small_product_doc());
  const SearchSpec s = parse_search(p);
  SearchOutcome out = run_search(p, s, quiet());
  json j = results_json(p, s, out, report_reference(p, s, &out), quiet());
  const std::string good = dir.write("good.json", j.dump(1));
  EXPECT_EQ(load_results_document(good), j);

  json other = j;
  other["format"] = "springopt-results/9";
  const std::string v2 = dir.write("v9.json", other.dump());
  EXPECT_THROW_MSG(load_results_document(v2), v2 + ": /format: value \"springopt-results/9\": unsupported results format (this "
                                          "springopt reads \"springopt-results/2\" and \"springopt-results/1\")");
  const std::string problem = kProblems + "/zhang2020.json";
  EXPECT_THROW_MSG(load_results_document(problem), problem + ": /format: value \"springopt-problem/1\": unsupported results "
                                                    "format (this springopt reads \"springopt-results/2\" and \"springopt-results/1\")");
  const std::string plain = dir.write("plain.json", R"({"designs": []})");
  EXPECT_THROW_MSG(load_results_document(plain), plain + ": /format: value (missing): not a springopt results file (no "
                                                "\"format\": \"springopt-results/2\")");
  const std::string array = dir.write("array.json", "[1, 2]");
  EXPECT_THROW_MSG(load_results_document(array), array + ": /format: value [1,2]: not a springopt results file (no \"format\": "
                                                "\"springopt-results/2\")");
  json partial = j;
  partial.erase("designs");
  const std::string nodesigns = dir.write("nodesigns.json", partial.dump());
  EXPECT_THROW_MSG(load_results_document(nodesigns), nodesigns + ": /designs: value (missing): required field is missing");
  const std::string broken = dir.write("broken.json", "{\"format\": ");
  EXPECT_EQ(error_of([&] { load_results_document(broken); }).rfind(broken + ": malformed JSON: ", 0), 0u);
  EXPECT_THROW_MSG(load_results_document(kProblems + "/none.json"), kProblems + "/none.json: cannot open file for reading");
}

TEST(Results, EvaluationRoundTripsThroughJson) {
  const Problem p = problem_of(coarse_doc());
  const std::vector<Design> designs = {
      Design{10, 4, 0.015, 0.0015, std::nullopt, ""},
      Design{8, 1, 0.0175, 0.001, 0.1, "EX-1"},             // own H0 and a part id
      Design{1, 1, 0.01, 0.003, std::nullopt, ""}};         // empty workspace: NaN figures
  for (const Design& d : designs) {
    const Evaluation e = evaluate_design(p, d);
    const std::string what = to_json(d).dump();
    const Evaluation back = evaluation_from_json(to_json(e));
    expect_identical(e, back, what);
    EXPECT_EQ(back.design.H0, e.design.H0) << what;
    EXPECT_EQ(back.design.part, e.design.part) << what;
    EXPECT_EQ(back.timing_s, e.timing_s) << what;
    EXPECT_EQ(to_json(back.checks), to_json(e.checks)) << what;
    EXPECT_EQ(to_json(back), to_json(e)) << what << ": the whole document, loads and checks included";
    // Through text as well: numbers are written in round-trip form.
    expect_identical(e, evaluation_from_json(json::parse(to_json(e).dump())), what + " (text)");
  }
  EXPECT_TRUE(std::isnan(evaluate_design(p, designs[2]).workspace.min_fJ));
}

}  // namespace
}  // namespace springopt
