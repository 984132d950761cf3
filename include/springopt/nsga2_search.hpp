// NSGA-II over a catalogue (pagmo2's nsga2; docs/SEARCH.md, "NSGA-II"): the variables are
// the indices of n, material, R and r in a product series (four integers) or the row of a
// stock list (one integer), so every child is a catalogue design ("snapped" by rounding
// the index). Designs are evaluated once each (cache by design key); the search stops when
// the unique evaluations reach the budget. Reproducible for a seed and any thread count:
// evaluations are pure and pagmo's operators draw from the seeded engine only.
#pragma once

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/io/json_util.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Parses /search/nsga2 into s->nsga2 (InputError naming the key): population (multiple
/// of 4, 8…4096), max_evaluations (1…10^7), max_generations (1…10^6), seed (≥ 0), cr in
/// [0, 1), eta_c in [1, 100), m in [0, 1], eta_m in [1, 100). Allowed only with
/// "method": "nsga2", which needs a product or stock space.
void parse_nsga2(const JsonObject& search, SearchSpec* s);

/// Evaluates designs through `add` (which returns their indices in out->evaluations and
/// evaluates only the new ones) and records out->nsga2_history. Returns the indices of
/// every design NSGA-II asked for, unique, in first-asked order.
std::vector<std::size_t> run_nsga2(const SearchSpec& s, const RunOptions& o, SearchOutcome* out,
                                   const std::function<std::vector<std::size_t>(const std::vector<Design>&)>& add);

/// {"population", "seed", "max_evaluations", "generations", "unique_evaluations",
///  "fitness_calls", "history": [[unique, calls], ...]} for the results file.
nlohmann::json nsga2_json(const SearchSpec& s, const SearchOutcome& out);

}  // namespace springopt
