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

/// A series file's document (with "format": "springopt-series/1"): parse_series reads it
/// back to the same Series; description, source and H0 are written only when set.
nlohmann::json to_json(const Series& s);

/// Loads a materials catalogue file {"format": "springopt-materials/1", "materials": [...]}.
std::vector<Material> load_materials(const std::string& file);

/// A material as a catalogue's item: id, name, E, G, and aliases, standard, density and
/// source when set (parse_materials reads it back to the same Material). The catalogue's
/// tensile-strength tables and notes are not part of Material: see io/manufacturing.hpp.
nlohmann::json to_json(const Material& m);
/// The materials array of a catalogue (each item as to_json(Material)).
nlohmann::json to_json(const std::vector<Material>& mats);

/// The reading options of a problem file's stock space (/search/space): "columns" (an
/// object, vendor header → column name, or the path of a `springopt-column-map/1` file
/// resolved against `base_dir`), "delimiter" (",", ";", "tab", "detect"), "decimal"
/// ("point", "comma", "detect"), "max_errors", "rate_tolerance". The caller sets
/// `materials`. Throws InputError naming the file, JSON path, value and rule.
StockListOptions parse_stock_options(const JsonObject& space, const std::string& base_dir);

}  // namespace springopt
