// Running a search (docs/SEARCH.md): parallel evaluation is deterministic, constraints
// decide admissibility, the Pareto front is the non-dominated front of the admissible
// designs, shards partition an enumeration, and the staged search chains its stages and
// evaluates a design once.

#include <gtest/gtest.h>

#include "search_support.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;
using namespace search_testing;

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
  // One verdict per criterion, each the documented rule (docs/SELECTION.md) worked from the
  // two designs' workspace fields, not through the figure table: A_w ties within the sum of
  // the error estimates, min_fJ (tie "none") only when equal. Regression snapshot
  // (problems/zhang2020.json with kCoarse): the reference ties with the selected design on
  // A_w, so a fault that drops A_w's estimate where ties are decided breaks this.
  ASSERT_EQ(s.selection.criteria.size(), 2u);
  ASSERT_EQ(ref->ties_selected.size(), 2u);
  ASSERT_TRUE(out.selected.has_value());
  const WorkspaceResult& wr = out.evaluations[ref->id].workspace;
  const WorkspaceResult& ws = out.evaluations[*out.selected].workspace;
  EXPECT_EQ(ref->ties_selected[0], std::abs(wr.A_w - ws.A_w) <= wr.A_w_error + ws.A_w_error);
  EXPECT_EQ(ref->ties_selected[1], wr.min_fJ == ws.min_fJ);
  EXPECT_TRUE(ref->ties_selected[0]);
  EXPECT_EQ(to_json(out.evaluations[ref->id].design), to_json(*s.reference));
}

// ---- NLopt ----------------------------------------------------------------------------------

/// The series values next to x: the largest <= x and the smallest >= x (one if equal or
/// outside the range).

}  // namespace
}  // namespace springopt
