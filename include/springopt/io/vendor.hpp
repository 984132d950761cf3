// A stock-list part's vendor data in a results file (docs/RESULTS-FORMAT.md, a design's
// "vendor"): to_json and vendor_from_json, a symmetric pair (tests/test_io_roundtrip.cpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "springopt/design.hpp"

namespace springopt {

nlohmann::json to_json(const VendorData& v);
/// Reads to_json(VendorData) back (results files); throws InputError naming `where`.
VendorData vendor_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace springopt
