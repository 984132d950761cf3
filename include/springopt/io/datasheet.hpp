// A design's spring data sheet (datasheet.hpp) in a results file (docs/RESULTS-FORMAT.md,
// "datasheet") and in the `evaluate` output: written and read back, a symmetric pair.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "springopt/datasheet.hpp"

namespace springopt {

/// {"part"?, "d_mm", "D_mm", "OD_mm", "ID_mm", "spring_index", "n_active", "n_total", "ends",
///  "L0_mm", "Lc_mm", "Ln_mm", "rate_N_per_mm", "Fc_N", "extreme_poses": {...},
///  "force_deflection": [{"point", "length_mm", "force_N"}], "mass_g", "stress_utilisation",
///  "stress_utilisation_model", "solid_stress_utilisation", "tolerance": {"standard", "grade", "note"}};
/// undefined numbers are null. The force–deflection line is derived (rate (L0 − L) at each
/// finite length of L0, L1, L2, Ln, Lc), so a reader does not need it.
nlohmann::json to_json(const Datasheet& s);

/// The data sheet of what to_json wrote: every key to_json always writes is required, a
/// number or null (null: NaN); "part" optional; "force_deflection" is not read (it is
/// derived). InputError "WHERE: PATH/KEY: value V: RULE" otherwise; `path` is the sheet's
/// JSON path in `where` (e.g. "/designs/3/datasheet").
Datasheet datasheet_from_json(const nlohmann::json& j, const std::string& where, const std::string& path = "");

}  // namespace springopt
