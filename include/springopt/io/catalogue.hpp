// The JSON readers of the catalogues (docs/CATALOGUES.md): a materials array and a series
// object, with the strict checks and the InputError of docs/PROBLEM-FORMAT.md. Defined in
// material.cpp and catalogue.cpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/catalogue.hpp"
#include "springopt/material.hpp"

namespace springopt {

/// Parses a materials array (each item: id, name, E, G, optional density, source, and
/// optional aliases, standard, density_source, tensile_strength, notes). No alias may be an
/// integer (it would read as an id). `where` names the file and
/// `path` the JSON path of the array, for error messages. Throws InputError.
std::vector<Material> parse_materials(const nlohmann::json& array, const std::string& where,
                                      const std::string& path);

/// Validates a series object {"format"?, "description"?, "source"?, "n", "material", "R",
/// "r", "H0"?} found at JSON pointer `path` of the document `where` (a file name, for
/// messages). `format` is optional here (inline series in a problem file) but, if given,
/// must be "springopt-series/1"; unknown keys are errors. Throws InputError
/// "WHERE: PATH/KEY[/INDEX]: value V: RULE", e.g. ".../R/3: value 0.02: duplicate value
/// (already at .../R/1)".
Series parse_series(const nlohmann::json& j, const std::string& where, const std::string& path);

}  // namespace springopt
