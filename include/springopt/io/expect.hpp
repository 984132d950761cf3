// The expectations' JSON side (docs/CI.md): the problem file's "expect" array, one
// expectation given on the command line, and a run rebuilt from a results file. Defined in
// src/io/expect.cpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/expect.hpp"
#include "springopt/io/documents.hpp"

namespace springopt {

/// Parses an "expect" array (docs/CI.md) found in `where` at JSON path `path`. Designs are
/// checked against the problem (known material …); figures against figure_names().
/// Throws InputError naming file, JSON path, value and rule.
std::vector<Expectation> parse_expectations(const nlohmann::json& array, const Problem& p,
                                            const std::string& where, const std::string& path);

// parse_expectation_text, the command line's form of one expectation, is in io/documents.hpp.

}  // namespace springopt
