// The lexicographic selection rule with ties (docs/SELECTION.md): hand-made candidate
// sets for each tie kind, NaN and the min sense, the leader-based (non-transitive) ties,
// the selected design and runner-up, the explanation text, and every validation error
// with its exact message.
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

#include "springopt/selection.hpp"
#include "springopt/types.hpp"
#include "springopt/io/values.hpp"

namespace springopt {
namespace {

using nlohmann::json;
using Indices = std::vector<std::size_t>;
using Table = std::vector<std::vector<double>>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

using springopt::testing::error_of;

SelectionRule parse(const json& j) { return parse_selection(j, "p.json", "/selection"); }

/// The rule of the brief (the paper's choice): largest workspace area within its
/// error estimate, then the largest minimum stiffness index within 0.1 %.
const char* kPaperRule = R"({
  "rule": "lexicographic",
  "criteria": [
    {"figure": "A_w", "sense": "max", "tie": {"kind": "error_estimate"}},
    {"figure": "min_fJ", "sense": "max", "tie": {"kind": "relative", "value": 1e-3}}
  ]
})";

/// A one-criterion rule.
SelectionRule single(bool maximise, TieRule::Kind kind, double value = 0.0) {
  SelectionRule r;
  r.criteria.push_back({"fJ_mean", maximise, {kind, value}});
  return r;
}

TEST(Select, ExactTiesAndIndexOrder) {
  const SelectionResult r = select(single(true, TieRule::Kind::none), {{5, 7, 7, 3}}, {});
  EXPECT_EQ(r.ranking, (Indices{1, 2, 0, 3}));
  ASSERT_EQ(r.tied_sets.size(), 1u);
  EXPECT_EQ(r.tied_sets[0], (Indices{1, 2}));
  EXPECT_EQ(r.optimal_set, (Indices{1, 2}));
  EXPECT_EQ(r.selected, 1u);
  EXPECT_EQ(r.runner_up, std::optional<std::size_t>(2));
  EXPECT_EQ(r.explanation,
            "Criterion 1, fJ_mean (max): leader design 1 with 7; 2 of 4 candidates tie with it by exact equality.\n"
            "Selected design 1; runner-up design 2.");
}

// The caller's ids name the designs in the explanation (the search passes evaluation ids, so
// that no text is rewritten afterwards); the sets stay positions. A wrong count is refused.
TEST(Select, TheExplanationNamesDesignsByTheCallersIds) {
  const SelectionResult r = select(single(true, TieRule::Kind::none), {{5, 7, 7, 3}}, {}, {}, {40, 11, 30, 2});
  EXPECT_EQ(r.optimal_set, (Indices{1, 2}));
  EXPECT_EQ(r.selected, 1u);
  EXPECT_EQ(r.explanation,
            "Criterion 1, fJ_mean (max): leader design 11 with 7; 2 of 4 candidates tie with it by exact equality.\n"
            "Selected design 11; runner-up design 30.");
  EXPECT_THROW(select(single(true, TieRule::Kind::none), {{5, 7}}, {}, {}, {1, 2, 3}), std::invalid_argument);
}

TEST(Select, AbsoluteTieIsInclusiveAndMeasuredAgainstTheLeader) {
  // 1.0 − 0.5 = 0.5 exactly: |a − b| <= value includes the bound.
  EXPECT_EQ(select(single(true, TieRule::Kind::absolute, 0.5), {{0.5, 1.0, 0.25}}, {}).optimal_set,
            (Indices{1, 0}));
  // A chain of near-equal designs: each is within 0.15 of its neighbour, but only design
  // 1 is within 0.15 of the leader. Chaining would have taken all four.
  const SelectionResult r = select(single(true, TieRule::Kind::absolute, 0.15), {{1.0, 0.9, 0.8, 0.7}}, {});
  EXPECT_EQ(r.optimal_set, (Indices{0, 1}));
}

TEST(Select, ErrorEstimateAndRelativeTiesIncludeTheirBound) {
  // The documented bounds are inclusive (|a − b| <= err_a + err_b, <= value · max(|a|, |b|));
  // with binary-exact numbers the difference equals the bound exactly. Bug caught: `<`.
  EXPECT_EQ(select(single(true, TieRule::Kind::error_estimate), {{0.5, 1.0, 0.25}}, {{0.25, 0.25, 0.25}}).optimal_set,
            (Indices{1, 0}));
  EXPECT_EQ(select(single(true, TieRule::Kind::relative, 0.25), {{0.75, 1.0, 0.5}}, {}).optimal_set,
            (Indices{1, 0}));
  EXPECT_TRUE(ties({TieRule::Kind::error_estimate, 0.0}, 1.0, 0.5, 0.25, 0.25));
  EXPECT_FALSE(ties({TieRule::Kind::error_estimate, 0.0}, 1.0, 0.5, 0.25, 0.125));
  EXPECT_TRUE(ties({TieRule::Kind::relative, 0.25}, 0.75, 1.0, 0.0, 0.0));
  EXPECT_FALSE(ties({TieRule::Kind::relative, 0.125}, 0.75, 1.0, 0.0, 0.0));
  EXPECT_TRUE(ties({TieRule::Kind::absolute, 0.5}, 1.0, 0.5, 0.0, 0.0));
}

TEST(Select, RelativeTieWithMinSense) {
  // Leader 1.999; 2.0 is 0.001 <= 1e-3 · 2.0 away, 2.001 is 0.002 <= 1e-3 · 2.001 away.
  const SelectionResult r = select(single(false, TieRule::Kind::relative, 1e-3), {{2.0, 2.001, 1.999, 3.0}}, {});
  EXPECT_EQ(r.ranking, (Indices{2, 0, 1, 3}));
  EXPECT_EQ(r.optimal_set, (Indices{2, 0, 1}));
  EXPECT_EQ(r.selected, 2u);
  EXPECT_EQ(r.runner_up, std::optional<std::size_t>(0));
  // Max sense: 99.95 is within 0.1 of 100, 99.8 is not.
  EXPECT_EQ(select(single(true, TieRule::Kind::relative, 1e-3), {{99.8, 100.0, 99.95}}, {}).optimal_set,
            (Indices{1, 2}));
}

TEST(Select, ErrorEstimateTieThenSecondCriterionPicksOne) {
  // A_w errors: design 4 (9.8 ± 0.1) and design 1 (9.5 ± 0.3) reach the leader
  // (10.0 ± 0.3); design 2 (9.0 ± 0.2) and design 3 (8.0 ± 0.1) do not.
  const Table values = {{10.0, 9.5, 9.0, 8.0, 9.8}, {0.2, 0.5, 0.9, 0.95, 0.3}};
  const Table errors = {{0.3, 0.3, 0.2, 0.1, 0.1}, {}};
  const SelectionResult r = select(parse(json::parse(kPaperRule)), values, errors);
  EXPECT_EQ(r.ranking, (Indices{0, 4, 1, 2, 3}));
  ASSERT_EQ(r.tied_sets.size(), 2u);
  EXPECT_EQ(r.tied_sets[0], (Indices{0, 4, 1}));
  EXPECT_EQ(r.tied_sets[1], (Indices{1}));  // min_fJ 0.5 beats 0.3 and 0.2 by far more than 0.1 %
  EXPECT_EQ(r.optimal_set, (Indices{1}));
  EXPECT_EQ(r.selected, 1u);
  // The runner-up is the best of the exact ranking that is not selected: design 0.
  EXPECT_EQ(r.runner_up, std::optional<std::size_t>(0));
  EXPECT_EQ(r.explanation,
            "Criterion 1, A_w (max): leader design 0 with 10; 3 of 5 candidates tie with it within the "
            "error estimates (|a - b| <= err_a + err_b).\n"
            "Criterion 2, min_fJ (max): leader design 1 with 0.5; 1 of 3 candidates ties with it within "
            "relative tolerance 0.001.\n"
            "Selected design 1; runner-up design 0.");
}

TEST(Select, PaperLikeRuleKeepsNearEqualStiffnessAndPrefersTheRanking) {
  // Designs 0 and 2 tie on A_w (|12.0 − 11.9| = 0.1 <= 0.05 + 0.08) and on min_fJ
  // (|0.4000 − 0.4002| = 2e-4 <= 1e-3 · 0.4002); the optimal set is in ranking order, so
  // the larger exact A_w (design 0) is selected though design 2 led on min_fJ.
  const Table values = {{12.0, 10.0, 11.9}, {0.4000, 0.9, 0.4002}};
  const Table errors = {{0.05, 0.05, 0.08}, {}};
  const SelectionResult r = select(parse(json::parse(kPaperRule)), values, errors);
  EXPECT_EQ(r.tied_sets[0], (Indices{0, 2}));
  EXPECT_EQ(r.tied_sets[1], (Indices{0, 2}));
  EXPECT_EQ(r.selected, 0u);
  EXPECT_EQ(r.runner_up, std::optional<std::size_t>(2));
  EXPECT_NE(r.explanation.find("leader design 2 with 0.4002; 2 of 2 candidates tie"), std::string::npos)
      << r.explanation;
}

TEST(Select, NaNRanksLastForEitherSense) {
  const Table values = {{kNaN, 1.0, kNaN, 2.0}};
  EXPECT_EQ(select(single(true, TieRule::Kind::none), values, {}).ranking, (Indices{3, 1, 0, 2}));
  EXPECT_EQ(select(single(false, TieRule::Kind::none), values, {}).ranking, (Indices{1, 3, 0, 2}));
  // NaN never ties a number, whatever the tolerance or error estimate.
  EXPECT_EQ(select(single(true, TieRule::Kind::absolute, 1e300), values, {}).optimal_set, (Indices{3, 1}));
  const SelectionResult e =
      select(single(true, TieRule::Kind::error_estimate), values, {{kNaN, 5.0, kNaN, 5.0}});
  EXPECT_EQ(e.optimal_set, (Indices{3, 1}));
  // Only NaN left: the NaN designs tie with each other (nothing tells them apart).
  const SelectionResult all = select(single(true, TieRule::Kind::none), {{kNaN, kNaN}}, {});
  EXPECT_EQ(all.optimal_set, (Indices{0, 1}));
  EXPECT_EQ(all.selected, 0u);
  // NaN in the second criterion (e.g. min_fJ of an empty workspace) loses there.
  SelectionRule two = single(true, TieRule::Kind::none);
  two.criteria.push_back({"y_range", true, {}});
  const SelectionResult s = select(two, {{1, 1, 1}, {kNaN, 4, 5}}, {});
  EXPECT_EQ(s.ranking, (Indices{2, 1, 0}));
  EXPECT_EQ(s.tied_sets[0], (Indices{2, 1, 0}));
  EXPECT_EQ(s.optimal_set, (Indices{2}));
}

TEST(Select, DeterministicWithIndexAndNextCriterionTieBreaking) {
  SelectionRule two = single(true, TieRule::Kind::none);
  two.criteria.push_back({"y_range", false, {}});
  // Identical designs: index order throughout.
  const SelectionResult same = select(two, {{1, 1, 1}, {2, 2, 2}}, {});
  EXPECT_EQ(same.ranking, (Indices{0, 1, 2}));
  EXPECT_EQ(same.optimal_set, (Indices{0, 1, 2}));
  EXPECT_EQ(same.selected, 0u);
  EXPECT_EQ(same.runner_up, std::optional<std::size_t>(1));
  // Equal first criterion: the ranking uses the second (min sense here).
  const Table values = {{1, 1, 0}, {5, 3, 0}};
  const SelectionResult a = select(two, values, {});
  EXPECT_EQ(a.ranking, (Indices{1, 0, 2}));
  EXPECT_EQ(a.selected, 1u);
  const SelectionResult b = select(two, values, {});
  EXPECT_EQ(b.ranking, a.ranking);
  EXPECT_EQ(b.tied_sets, a.tied_sets);
  EXPECT_EQ(b.explanation, a.explanation);
}

TEST(Select, LeaderAmongEqualValuesIsTheEarliestInRanking) {
  // Designs 0 and 1 share the best value but not the error estimate; the leader is the
  // earlier in ranking order (design 0, error 0.1), so design 2 (0.25 away, error 0.1)
  // does not tie, as it would against design 1's error 0.2.
  const SelectionResult r = select(single(true, TieRule::Kind::error_estimate), {{1.0, 1.0, 0.75}},
                                   {{0.1, 0.2, 0.1}});
  EXPECT_EQ(r.optimal_set, (Indices{0, 1}));
}

TEST(Select, SingleDesignAndUncalledResult) {
  const SelectionResult one = select(single(false, TieRule::Kind::none), {{3.5}}, {});
  EXPECT_EQ(one.selected, 0u);
  EXPECT_FALSE(one.runner_up.has_value());
  EXPECT_EQ(one.explanation,
            "Criterion 1, fJ_mean (min): leader design 0 with 3.5; 1 of 1 candidate ties with it by exact equality.\n"
            "Selected design 0; no runner-up (only one design).");
  const SelectionResult none;
  EXPECT_EQ(none.selected, SelectionResult::npos);
  EXPECT_TRUE(none.tied_sets.empty());
  EXPECT_EQ(none.explanation, "select() was not called.");
}

TEST(Select, RejectsInconsistentInputs) {
  const SelectionRule err = single(true, TieRule::Kind::error_estimate);
  const SelectionRule plain = single(true, TieRule::Kind::none);
  EXPECT_THROW(select(SelectionRule{}, {{1}}, {}), std::invalid_argument);
  EXPECT_THROW(select(plain, {}, {}), std::invalid_argument);
  EXPECT_THROW(select(plain, {{}}, {}), std::invalid_argument);
  EXPECT_THROW(select(plain, {{1}, {2}}, {}), std::invalid_argument);
  EXPECT_THROW(select(plain, {{1, 2}}, {{1}}), std::invalid_argument);
  EXPECT_THROW(select(plain, {{1, 2}}, {{}, {}}), std::invalid_argument);
  EXPECT_THROW(select(err, {{1, 2}}, {}), std::invalid_argument);
  EXPECT_THROW(select(err, {{1, 2}}, {{}}), std::invalid_argument);
  EXPECT_THROW(select(err, {{1, 2}}, {{0.1, -0.1}}), std::invalid_argument);
  EXPECT_THROW(select(err, {{1, 2}}, {{0.1, kNaN}}), std::invalid_argument);
  EXPECT_THROW(select(single(true, TieRule::Kind::relative, -1), {{1}}, {}), std::invalid_argument);
  EXPECT_THROW(select(single(true, TieRule::Kind::absolute, kNaN), {{1}}, {}), std::invalid_argument);
  SelectionRule ragged = plain;
  ragged.criteria.push_back({"y_range", true, {}});
  EXPECT_THROW(select(ragged, {{1, 2}, {1}}, {}), std::invalid_argument);
}

TEST(ParseSelection, PaperRuleAndRoundTrip) {
  const json doc = json::parse(kPaperRule);
  const SelectionRule r = parse(doc);
  ASSERT_EQ(r.criteria.size(), 2u);
  EXPECT_EQ(r.criteria[0].figure, "A_w");
  EXPECT_TRUE(r.criteria[0].maximise);
  EXPECT_EQ(r.criteria[0].tie.kind, TieRule::Kind::error_estimate);
  EXPECT_EQ(r.criteria[1].figure, "min_fJ");
  EXPECT_EQ(r.criteria[1].tie.kind, TieRule::Kind::relative);
  EXPECT_EQ(r.criteria[1].tie.value, 1e-3);
  EXPECT_EQ(to_json(r), doc);
  // Every kind and sense; an omitted tie is written back as {"kind": "none"}.
  const json all = json::parse(R"({"rule": "lexicographic", "criteria": [
      {"figure": "fJ_p10", "sense": "min"},
      {"figure": "theta_range", "sense": "max", "tie": {"kind": "absolute", "value": 0.25}},
      {"figure": "A_xy", "sense": "min", "tie": {"kind": "relative", "value": 0}}]})");
  const SelectionRule s = parse(all);
  EXPECT_FALSE(s.criteria[0].maximise);
  EXPECT_EQ(s.criteria[0].tie.kind, TieRule::Kind::none);
  EXPECT_EQ(s.criteria[1].tie.kind, TieRule::Kind::absolute);
  EXPECT_EQ(s.criteria[1].tie.value, 0.25);
  const json written = to_json(s);
  EXPECT_EQ(written["criteria"][0]["tie"], json({{"kind", "none"}}));
  EXPECT_EQ(to_json(parse(written)), written);
}

/// parse() of the paper's rule with the value at JSON pointer `pointer` replaced.
SelectionRule parse_with(const std::string& pointer, const json& value) {
  json doc = json::parse(kPaperRule);
  doc[json::json_pointer(pointer)] = value;
  return parse(doc);
}

/// parse() of the paper's rule with the key at `pointer` removed.
SelectionRule parse_without(const std::string& pointer) {
  json doc = json::parse(kPaperRule);
  const json::json_pointer p(pointer);
  doc[p.parent_pointer()].erase(p.back());
  return parse(doc);
}

TEST(ParseSelection, ValidationErrors) {
  EXPECT_THROW_MSG(parse(json(5)), "p.json: /selection: value 5: must be a JSON object");
  EXPECT_THROW_MSG(parse_with("/weights", json::array()),
                   "p.json: /selection/weights: value []: unknown key \"weights\" (allowed: rule, criteria)");
  EXPECT_THROW_MSG(parse_without("/rule"), "p.json: /selection/rule: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/rule", "pareto"),
                   "p.json: /selection/rule: value \"pareto\": must be one of \"lexicographic\", \"knee\", \"compromise\"");
  EXPECT_THROW_MSG(parse_with("/rule", 1), "p.json: /selection/rule: value 1: must be a string");
  EXPECT_THROW_MSG(parse_without("/criteria"),
                   "p.json: /selection/criteria: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria", json::object()),
                   "p.json: /selection/criteria: value {}: must be an array of criteria");
  EXPECT_THROW_MSG(parse_with("/criteria", json::array()),
                   "p.json: /selection/criteria: value []: must hold at least one criterion");
  EXPECT_THROW_MSG(parse_with("/criteria/1", "min_fJ"),
                   "p.json: /selection/criteria/1: value \"min_fJ\": must be a JSON object");
  EXPECT_THROW_MSG(parse_with("/criteria/0/weight", 2),
                   "p.json: /selection/criteria/0/weight: value 2: unknown key \"weight\" (allowed: figure, "
                   "sense, tie)");
  EXPECT_THROW_MSG(parse_without("/criteria/1/figure"),
                   "p.json: /selection/criteria/1/figure: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria/0/figure", 7),
                   "p.json: /selection/criteria/0/figure: value 7: must be a string");
  EXPECT_THROW_MSG(parse_with("/criteria/0/figure", ""),
                   "p.json: /selection/criteria/0/figure: value \"\": must be a non-empty figure name");
  EXPECT_THROW_MSG(parse_without("/criteria/0/sense"),
                   "p.json: /selection/criteria/0/sense: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria/0/sense", "maximum"),
                   "p.json: /selection/criteria/0/sense: value \"maximum\": must be one of \"max\", \"min\"");
  EXPECT_THROW_MSG(parse_with("/criteria/0/sense", true),
                   "p.json: /selection/criteria/0/sense: value true: must be a string");
  EXPECT_THROW_MSG(parse_with("/criteria/0/tie", "none"),
                   "p.json: /selection/criteria/0/tie: value \"none\": must be a JSON object");
  EXPECT_THROW_MSG(parse_with("/criteria/0/tie/sigma", 2),
                   "p.json: /selection/criteria/0/tie/sigma: value 2: unknown key \"sigma\" (allowed: kind, "
                   "value)");
  EXPECT_THROW_MSG(parse_without("/criteria/0/tie/kind"),
                   "p.json: /selection/criteria/0/tie/kind: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria/0/tie/kind", "fuzzy"),
                   "p.json: /selection/criteria/0/tie/kind: value \"fuzzy\": must be one of \"none\", "
                   "\"error_estimate\", \"relative\", \"absolute\", \"tolerance\"");
  EXPECT_THROW_MSG(parse_without("/criteria/1/tie/value"),
                   "p.json: /selection/criteria/1/tie/value: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria/1/tie/value", -0.5),
                   "p.json: /selection/criteria/1/tie/value: value -0.5: must be >= 0");
  EXPECT_THROW_MSG(parse_with("/criteria/1/tie/value", "1e-3"),
                   "p.json: /selection/criteria/1/tie/value: value \"1e-3\": must be a number");
  EXPECT_THROW_MSG(parse_with("/criteria/1/tie/value", std::numeric_limits<double>::infinity()),
                   "p.json: /selection/criteria/1/tie/value: value null: must be finite");
  EXPECT_THROW_MSG(parse_with("/criteria/1/tie", json({{"kind", "absolute"}})),
                   "p.json: /selection/criteria/1/tie/value: value (missing): required field is missing");
  EXPECT_THROW_MSG(parse_with("/criteria/0/tie/value", 0.1),
                   "p.json: /selection/criteria/0/tie/value: value 0.1: is allowed only when kind is "
                   "\"relative\" or \"absolute\"");
  EXPECT_THROW_MSG(parse_with("/criteria/1/tie", json({{"kind", "none"}, {"value", 0}})),
                   "p.json: /selection/criteria/1/tie/value: value 0: is allowed only when kind is "
                   "\"relative\" or \"absolute\"");
}

}  // namespace
}  // namespace springopt
