// Compact rows of a results file (docs/RESULTS-FORMAT.md, "Compact rows"). A results file
// keeps the full detail (loads, data sheet, advisories, check texts, refinement record,
// every figure) only for the designs the rest of the document refers to by id: the front,
// the optimal set, the selected, runner-up and reference designs, each stage's selected
// and runner-up and optimal set, the knee, compromise and ε front, and NLopt's snapped
// designs. Every other design gets a compact row that holds what the search decisions are
// made of: the design, its spring, A_w, A_xy and min_fJ with their error estimates, the
// extremes, every check's value, limit and verdict (without its text), the tolerance
// intervals, the stored figures (mass and the workspace statistics) and every figure the
// problem's objectives, constraints and selection use, with their error estimates.
// evaluation_from_json reads a compact row back into an Evaluation whose every figure
// (figures.hpp), constraint verdict and check status equal the original's, so merge and
// check recompute the same front and selection from compact rows.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/search.hpp"

namespace springopt {

/// Marks the designs the results document `j` refers to by id (everything but "designs"
/// must be filled in): true = full detail. `n` is the number of designs.
std::vector<bool> full_detail_ids(const nlohmann::json& j, std::size_t n);

/// The compact row of an evaluation (without id, admissible, reasons, rank and crowding,
/// which results_json adds as for a full row).
nlohmann::json compact_row(const SearchSpec& s, const Evaluation& e);

/// Row i of the "designs" array of a results file, in full detail when `full`, else
/// compact; with id, admissible, reasons, pareto_rank and crowding (a full row: also
/// datasheet and advisories). The streamed writer (write_results) makes one at a time.
nlohmann::json design_row(const Problem& p, const SearchSpec& s, const SearchOutcome& out, std::size_t i, bool full);

/// The "designs" array of a results file: row i in full detail when full[i], else compact;
/// each with id, admissible, reasons, pareto_rank and crowding (full rows: also datasheet
/// and advisories).
nlohmann::json design_rows(const Problem& p, const SearchSpec& s, const SearchOutcome& out, const std::vector<bool>& full);

/// Whether a row of "designs" is compact ("compact": true).
bool is_compact(const nlohmann::json& row);

/// Every compact row of a results file checked against itself: each figure it records must
/// equal the figure recomputed from the row's fields (the row is what the search decisions
/// are made of). InputError "FILE: /designs/I/figures/F: value V: RULE" otherwise.
void check_compact_rows(const nlohmann::json& results, const std::string& file);

/// merge: throws the InputError for design `id` of the merged document `merged`, which
/// needs full detail but is the compact row `part_id` of `part_file` (its detail was not
/// kept, and the merge must not invent it): "FILE: /designs/ID: value {design}: RULE" with
/// what the design is in the merged result and how to run the shards instead
/// (docs/PERFORMANCE.md, "Compact rows and merge").
[[noreturn]] void require_full_detail(const nlohmann::json& merged, const std::string& part_file, std::size_t part_id,
                                      const nlohmann::json& design, std::size_t id);

}  // namespace springopt
