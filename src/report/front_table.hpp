// The report's tables in a spring maker's terms (internal to the library; not installed):
// the Pareto front with the data-sheet columns of docs/RESULTS-FORMAT.md (`datasheet`),
// and the full data sheet of one design. Both read a results file (docs/RESULTS-FORMAT.md)
// that has passed the results checks; a key a design lacks shows as "—".
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace springopt::report_html {

/// HTML for /front (or /pareto_front in older files): one row per front member, ordered by
/// the first objective (best first), with the part id and price where the catalogue gives
/// them, OD, ID, d, active and total coils, L0, L_c, rate, mass, the shear-stress
/// utilisation, the value of each objective, and a mark for the selected design, the
/// runner-up, the knee and the compromise. At most `limit` rows (the file has them all).
/// "" when the results have no front.
std::string front_table(const nlohmann::json& results, std::size_t limit = 60);

/// HTML for one design's `datasheet` object: the quantities, then the force–deflection
/// line. "" when the design has no data sheet.
std::string datasheet_table(const nlohmann::json& design);

}  // namespace springopt::report_html
