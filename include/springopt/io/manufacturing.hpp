// The JSON side of the maker's checks (docs/MANUFACTURABILITY.md, docs/RESULTS-FORMAT.md):
// each value type with its writer and its reader, a symmetric pair
// (tests/test_io_roundtrip.cpp). Enum names come from io/enums.hpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/manufacturing.hpp"

namespace springopt {

/// {"name": {"value", "limit", "unit", "relation", "status", "basis", "advisory"}, ...}.
nlohmann::json to_json(const std::vector<CheckResult>& checks);
/// Reads to_json(std::vector<CheckResult>) back (the order of the object's keys).
std::vector<CheckResult> checks_from_json(const nlohmann::json& checks);

/// Parses the "checks" object: keys end_type ("closed_ground" | "closed"), end_coils,
/// seat_factor, min_natural_frequency, required (array of check names), tensile_catalog;
/// all optional. null (the key absent from the problem) gives the defaults. Throws
/// InputError "WHERE: PATH/KEY: value V: RULE".
MakerOptions parse_maker_options(const nlohmann::json& j, const std::string& where,
                                 const std::string& path);
nlohmann::json to_json(const MakerOptions& o);

/// Validates {"format": "springopt-tensile-strength/1", "description"?, "materials": [...]}.
TensileTable parse_tensile_strength(const nlohmann::json& doc, const std::string& where);
TensileTable load_tensile_strength(const std::string& file);
nlohmann::json to_json(const TensileTable& t);

nlohmann::json to_json(const WorkspaceLoads& w);
/// Reads to_json(WorkspaceLoads) back.
WorkspaceLoads loads_from_json(const nlohmann::json& j);

}  // namespace springopt
