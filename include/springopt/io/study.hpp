// The JSON side of the study's modules, declared here so that their headers need no JSON:
// the /search/nsga2 and /selection checks that read the problem document, and the
// "front", "search/nsga2" and reasons parts of a results file (docs/RESULTS-FORMAT.md).
// Defined in src/io/study.cpp.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/front_selection.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/nsga2_search.hpp"
#include "springopt/reasons.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Parses /search/nsga2 into s->nsga2 (InputError naming the key): population (multiple
/// of 4, 8…4096), max_evaluations (1…10^7), max_generations (1…10^6), seed (≥ 0), cr in
/// [0, 1), eta_c in [1, 100), m in [0, 1], eta_m in [1, 100). Allowed only with
/// "method": "nsga2", which needs a product or stock space.
void parse_nsga2(const JsonObject& search, SearchSpec* s);

/// {"population", "seed", "max_evaluations", "max_generations", "generations",
///  "unique_evaluations", "fitness_calls", "history": [[unique, calls], ...], "counted"} for
/// the results file: the history has one pair per generation and one for the initial
/// population (generations + 1), the last of them the totals.
nlohmann::json nsga2_json(const SearchSpec& s, const SearchOutcome& out);

/// Refuses at parse time what a front rule cannot do (InputError at /selection): a staged
/// search (stages select lexicographically), or an ε front over an objective whose figure
/// has no error estimate (docs/FIGURES.md).
void check_front_rule(const SearchSpec& s, const JsonObject& selection);

/// The "front" object of a results file (docs/RESULTS-FORMAT.md).
nlohmann::json front_json(const SearchSpec& s, const SearchOutcome& out);

nlohmann::json to_json(const Exclusion& x);
nlohmann::json to_json(const std::vector<Exclusion>& xs);


}  // namespace springopt
