// The results of a search (docs/RESULTS-FORMAT.md): the document has every documented
// field, a reference inside the search is not evaluated again, the summary names the
// selected design, load_results checks format and version, and an evaluation round-trips.

#include <gtest/gtest.h>

#include "search_support.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;
using namespace search_testing;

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
                                  {"designs_evaluated", 9},
                                  // 8 designs enumerated (the 9th is the appended reference)
                                  {"stop", {{"reason", "exhausted"}, {"detail", "every design of the space (8) was evaluated"}}}}));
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
