// The report's tables in a spring maker's terms (internal to the library; not installed):
// the Pareto front with the data-sheet columns of docs/RESULTS-FORMAT.md (`datasheet`),
// and the full data sheet of one design. Both draw typed values: the Results, their front
// summary and the designs' data sheets (datasheet.hpp); a value a design lacks shows as "—".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "springopt/datasheet.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/results.hpp"

namespace springopt::report_html {

/// HTML for the front `front` of `r` (front_summary(r.study, r.outcome)): one row per
/// member, ordered by the first objective (best first), with OD, ID, d, total coils, L0,
/// L_c, rate, mass and the shear-stress utilisation from the member's data sheet
/// (`sheets[id]`, "—" where it has none), the value of each objective, and a mark for the
/// selected design, the runner-up, the knee and the compromise. At most `limit` rows (the
/// file has them all). "" when the front has no member among the evaluations.
std::string front_table(const Results& r, const FrontSummary& front, const std::vector<std::optional<Datasheet>>& sheets,
                        std::size_t limit = 60);

/// HTML for one design's data sheet: the quantities, then the force–deflection line.
std::string datasheet_table(const Datasheet& ds);
/// The data sheet's (quantity, value) rows, as datasheet_table shows them (and review.html).
std::vector<std::vector<std::string>> datasheet_cells(const Datasheet& ds);

}  // namespace springopt::report_html
