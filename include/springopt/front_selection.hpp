// The front rules of docs/SELECTION.md (knee, compromise; exact or ε front) and the
// front's summary in a results file: which set it is the front of, its hypervolume
// against a declared or derived reference point, its knee and compromise, its ε front,
// and the rank correlations of its objectives.
#pragma once

#include <optional>
#include <string>
#include <vector>


#include "springopt/search.hpp"

namespace springopt {


/// Oriented objective vectors (larger is better) of evaluation i, NaN → −∞.
std::vector<double> objective_vector(const SearchSpec& s, const Evaluation& e);

/// Applies the spec's front rule to the candidates (indices into evs); the result names
/// evaluations directly. The front is over the candidates with every objective defined;
/// the ranking lists the front by score (ties: lower index), then the other candidates by
/// index. optimal_set = the designs with the best score exactly.
SelectionResult select_on_front(const SearchSpec& s, const std::vector<Evaluation>& evs,
                                const std::vector<std::size_t>& candidates);


/// Hypervolume reference point (oriented: larger is better) for the objectives: declared
/// values where every objective declares one (`declared` = true), else the front's nadir
/// moved by 10 % of the front's range (away from the front; 1 where the range is 0).
std::vector<double> hypervolume_reference(const SearchSpec& s, const std::vector<std::vector<double>>& front,
                                          bool* declared);

}  // namespace springopt
