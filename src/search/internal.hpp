// What the files of the search share (src/search/): the archive of evaluations that every
// strategy adds to, admissibility, the per-stage selection and the NLopt strategy. Private
// to the library; the public interface is springopt/search.hpp.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "springopt/search.hpp"

namespace springopt::search_detail {

/// Admissible = no reason to be out (reasons.hpp: one definition for both).
bool admissible(const SearchSpec& s, const Evaluation& e);

/// The number of threads for `work` items: `requested` (0 = all cores), at least 1 and
/// at most max(work, 1).
int thread_count(int requested, std::size_t work);

/// Adds the designs not yet evaluated to out->evaluations (seen: design key → index);
/// returns the indices of all of `designs` in out->evaluations.
std::vector<std::size_t> add_designs(const Problem& p, const std::vector<Design>& designs, int threads,
                                     bool progress, SearchOutcome* out, std::map<std::string, std::size_t>* seen,
                                     const std::function<bool()>& cancel = {});

/// The selection of one stage over the admissible designs among `members` (indices into
/// out.evaluations); an empty selection with an explanation when none is admissible.
StageOutcome make_stage(const SearchSpec& s, const SearchOutcome& out, const std::string& name,
                        const std::vector<std::size_t>& members);

/// Throws InputError "<where>: unknown NLopt algorithm" unless `name` is one NLopt has.
void check_nlopt_algorithm(const std::string& name, const std::string& where);

/// The continuous search (docs/SEARCH.md, "NLopt"): per material a global then a local
/// phase, then the snapped catalogue neighbours are evaluated through add_designs; their
/// indices are appended to *candidates and each material's record to out->nlopt.
void run_nlopt(const Problem& p, const SearchSpec& s, const RunOptions& o, SearchOutcome* out,
               std::map<std::string, std::size_t>* seen, std::vector<std::size_t>* candidates);

}  // namespace springopt::search_detail
