// NSGA-II over a catalogue (pagmo2's nsga2; docs/SEARCH.md, "NSGA-II"): the variables are
// the indices of n, material, R and r in a product series (four integers) or the row of a
// stock list (one integer), so every child is a catalogue design ("snapped" by rounding
// the index). Designs are evaluated once each (cache by design key); the search stops when
// the unique evaluations reach the budget. Reproducible for a seed and any thread count:
// evaluations are pure and pagmo's operators draw from the seeded engine only.
#pragma once

#include <functional>
#include <vector>


#include "springopt/search.hpp"

namespace springopt {


/// Evaluates designs through `add` (which returns their indices in out->evaluations and
/// evaluates only the new ones) and records out->nsga2_history. Returns the indices of
/// every design NSGA-II asked for, unique, in first-asked order.
std::vector<std::size_t> run_nsga2(const SearchSpec& s, const RunOptions& o, SearchOutcome* out,
                                   const std::function<std::vector<std::size_t>(const std::vector<Design>&)>& add);


}  // namespace springopt
