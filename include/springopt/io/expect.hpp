// The expectations' JSON side (docs/CI.md): the problem file's "expect" array, one
// expectation given on the command line, and a run rebuilt from a results file. Defined in
// src/io/expect.cpp.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/expect.hpp"

namespace springopt {

/// Parses an "expect" array (docs/CI.md) found in `where` at JSON path `path`. Designs are
/// checked against the problem (known material …); figures against figure_names().
/// Throws InputError naming file, JSON path, value and rule.
std::vector<Expectation> parse_expectations(const nlohmann::json& array, const Problem& p,
                                            const std::string& where, const std::string& path);

/// Parses one expectation given on the command line, e.g.
///   "selected n=10,material=4,R=0.015,r=0.0015"
///   "in_optimal_set n=10,material=4,R=0.015,r=0.0015"
///   "not_in_optimal_set …", "not_selected …", "runner_up …"
///   "within_margin n=…  A_w relative 0.003" (tie kinds: error_estimate, relative V, absolute V, none)
///   "passes_checks n=…", "figure_range A_w 0.039 0.040" (the selected design)
/// `index` numbers it in messages ("--expect 2"). It is turned into the JSON of one "expect"
/// item and read by parse_expectations. Throws InputError.
Expectation parse_expectation_text(const std::string& text, const Problem& p, int index);

/// A search outcome rebuilt from a results file (springopt-results/1): the problem from its
/// embedded document (catalogues resolved against the recorded problem file's folder), the
/// designs and their figures as written, each stage's members, and the selections
/// recomputed from those figures with the problem's rule (as `springopt merge` does).
RebuiltRun rebuild_from_results(const nlohmann::json& results, const std::string& file);

}  // namespace springopt
