// The JSON readers of the catalogues (docs/CATALOGUES.md): a materials array and file, a
// series object and file, and a stock space's reading options (with its column-map file),
// with the strict checks and the InputError of docs/PROBLEM-FORMAT.md. Defined in
// src/io/catalogue.cpp. (The stock list itself is CSV: catalogue.hpp, parse_stock_list.)
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/catalogue.hpp"
#include "springopt/io/json_util.hpp"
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

/// Loads a series file; `format` is required there. Throws InputError naming the file.
Series load_series(const std::string& file);

/// Loads a materials catalogue file {"format": "springopt-materials/1", "materials": [...]}.
std::vector<Material> load_materials(const std::string& file);

/// The reading options of a problem file's stock space (/search/space): "columns" (an
/// object, vendor header → column name, or the path of a `springopt-column-map/1` file
/// resolved against `base_dir`), "delimiter" (",", ";", "tab", "detect"), "decimal"
/// ("point", "comma", "detect"), "max_errors", "rate_tolerance". The caller sets
/// `materials`. Throws InputError naming the file, JSON path, value and rule.
StockListOptions parse_stock_options(const JsonObject& space, const std::string& base_dir);

}  // namespace springopt
