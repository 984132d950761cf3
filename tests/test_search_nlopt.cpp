// The NLopt search (docs/SEARCH.md): snapping to every combination of neighbours in the
// series, constraints in the continuous run, exceptions that keep their type and message,
// and the known bugs it must not regress to.

#include <gtest/gtest.h>

#include "search_support.hpp"

namespace springopt {
namespace {
// The continuous search's per-material record.
const std::vector<NloptOutcome>& nlopt_of(const SearchOutcome& out) {
  static const std::vector<NloptOutcome> none;
  const NloptRecord* r = out.record_as<NloptRecord>();
  return r ? r->materials : none;
}

namespace fs = std::filesystem;
using namespace search_testing;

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
  ASSERT_EQ(nlopt_of(out).size(), 2u);
  std::vector<std::size_t> all_snapped;
  for (std::size_t m = 0; m < 2; ++m) {
    const NloptOutcome& no = nlopt_of(out)[m];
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
  ASSERT_EQ(nlopt_of(out).size(), 1u);
  EXPECT_FALSE(nlopt_of(out)[0].snapped.empty());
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
  std::get<NloptSpec>(s.strategy).max_evals_global = 4;
  std::get<NloptSpec>(s.strategy).max_evals_local = 3;
  const SearchOutcome out = run_search(p, s, quiet());
  ASSERT_EQ(nlopt_of(out).size(), 1u);
  EXPECT_EQ(nlopt_of(out)[0].material, 4);
  EXPECT_FALSE(nlopt_of(out)[0].snapped.empty());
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
  ASSERT_EQ(nlopt_of(out).size(), 1u);
  // The stored objective is oriented (negated when minimised): a positive force gives a
  // negative value; +1e300 means the optimum sits on an empty workspace.
  EXPECT_LT(nlopt_of(out)[0].objective, 0.0) << nlopt_of(out)[0].objective;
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

// The stop record (docs/SEARCH.md, "Why a search stopped") read against NLopt's own result
// codes: a local phase that hits max_evals_local is a budget stop; one that meets xtol_rel in
// every material is converged. Two runs: a budget of 2 local evaluations (COBYLA needs more
// than n + 1 = 4 to build its first simplex, so it cannot converge), and a loose tolerance
// with room to meet it.
TEST(NloptSearch, TheStopRecordFollowsTheLocalPhasesResults) {
  json tight = continuous_doc(3, 2);
  tight["constraints"] = json::array();
  const Problem p1 = problem_of(tight);
  const SearchOutcome o1 = run_search(p1, parse_search(p1), quiet());
  ASSERT_TRUE(o1.stop);
  ASSERT_EQ(nlopt_of(o1).size(), 1u);
  EXPECT_EQ(nlopt_of(o1)[0].local_result_name, "MAXEVAL_REACHED");
  EXPECT_EQ(o1.stop->reason, StopReason::budget) << o1.stop->detail;
  EXPECT_NE(o1.stop->detail.find("material 4 MAXEVAL_REACHED"), std::string::npos) << o1.stop->detail;

  json loose = continuous_doc(3, 200);
  loose["constraints"] = json::array();
  loose["search"]["nlopt"]["xtol_rel"] = 0.5;
  const Problem p2 = problem_of(loose);
  const SearchOutcome o2 = run_search(p2, parse_search(p2), quiet());
  ASSERT_TRUE(o2.stop);
  const std::string r = nlopt_of(o2).at(0).local_result_name;
  const bool met = r == "XTOL_REACHED" || r == "FTOL_REACHED" || r == "SUCCESS";
  EXPECT_TRUE(met) << r;  // 200 evaluations for a 50 % tolerance
  EXPECT_EQ(o2.stop->reason, met ? StopReason::converged : StopReason::budget) << o2.stop->detail;
}

}  // namespace
}  // namespace springopt
