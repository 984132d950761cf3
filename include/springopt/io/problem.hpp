// A problem document's JSON side (docs/PROBLEM-FORMAT.md): the problem and its study parsed
// from a document, the design object, and the JSON forms of Design and ModelOptions
// written into results files. Loading from a file is in io/load.hpp.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "springopt/io/json_util.hpp"
#include "springopt/io/load.hpp"
#include "springopt/io/vendor.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Validates a parsed document; `where` names it in messages; `base_dir` resolves
/// catalogue paths. The result's `file` is "<memory>" and its `document` is doc.dump().
Problem parse_problem(const nlohmann::json& doc, const std::string& where,
                      const std::string& base_dir);

/// The problem of document `doc`, read from `file` (load_problem without the reading): file
/// names it in messages and its folder resolves catalogues; the result's `file` is `file`.
Problem problem_of_file(const nlohmann::json& doc, const std::string& file);

/// The study of document `doc`, which `p` was parsed from (parse_problem(doc, ...)):
/// catalogues resolve against p.file's folder, messages name p.file. Throws InputError.
SearchSpec parse_study(const nlohmann::json& doc, const Problem& p);

/// p.document parsed back (null when the Problem was not read from a document).
nlohmann::json problem_document(const Problem& p);

/// Reads a design object {n, material, R, r, H0?, part?} and checks it against the problem
/// (design_violation): InputError with the object's file and path.
Design parse_design_object(const JsonObject& o, const Problem& p);

/// JSON forms used in outputs (and read back by round-trip tests). A design's vendor data
/// (stock lists) is written under "vendor" (docs/RESULTS-FORMAT.md).
nlohmann::json to_json(const Design& d);
nlohmann::json to_json(const ModelOptions& m);

/// Reads to_json(Design) back (results files): {n, material, R, r, H0?, part?, Rm?,
/// vendor?}; types only, no check against a problem. Throws InputError naming `where`.
Design design_from_json(const nlohmann::json& j, const std::string& where);
/// Reads to_json(ModelOptions) back with the problem file's rules (/model); `path` is the
/// object's JSON path in `where` for messages ("/model" in a results file).
ModelOptions model_from_json(const nlohmann::json& j, const std::string& where, const std::string& path = "");

}  // namespace springopt
