// The JSON side of the study's modules, declared here so that their headers need no JSON:
// the /selection checks that read the problem document, and the "front" and reasons parts
// of a results file (docs/RESULTS-FORMAT.md). The strategies' settings and records: src/io/strategies.hpp.
// Defined in src/io/study.cpp.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/front_selection.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/reasons.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Refuses at parse time what a front rule cannot do (InputError at /selection): a staged
/// search (stages select lexicographically), or an ε front over an objective whose figure
/// has no error estimate (docs/FIGURES.md).
void check_front_rule(const SearchSpec& s, const JsonObject& selection);

/// The "front" object of a results file (docs/RESULTS-FORMAT.md).
nlohmann::json front_json(const SearchSpec& s, const SearchOutcome& out);

nlohmann::json to_json(const Exclusion& x);
nlohmann::json to_json(const std::vector<Exclusion>& xs);


}  // namespace springopt
