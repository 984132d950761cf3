// The results file (docs/RESULTS-FORMAT.md) as the JSON form of Results (results.hpp):
// to_json writes it, results_from_json and load_results read it back, validate_results
// checks every key a reader uses. A read-back Results written again gives the same
// document (tests/test_io_roundtrip.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/io/documents.hpp"  // ResultsReadOptions, load_results, recreate_problem
#include "springopt/results.hpp"

namespace springopt {

/// The whole results document of `r` (which must hold its problem). Designs the document
/// refers to by id get full detail, the others a compact row (compact_rows.hpp), unless
/// r.full_detail. InputError when a design that needs full detail is a compact row of
/// the file it came from (a merge of shards written without --full-detail: the message
/// names that part, the row and how to run the shards instead).
nlohmann::json to_json(const Results& r);

nlohmann::json to_json(const InputDigest& d);

/// The Results of a validated results document (validate_results): every design as
/// written (a compact row as evaluation_from_json reads it), the stages, front, optimal
/// set, selection, runner-up, reference, NLopt and NSGA-II records as written, and the
/// problem re-created from the recorded document. `file` names it in messages.
Results results_from_json(const nlohmann::json& j, const std::string& file, const ResultsReadOptions& o = {});

/// Checks a results document already read from `file` (format, version, validate_results,
/// check_compact_rows) and returns it: what load_results does between reading and
/// results_from_json, for a caller that has read the file for another reason.
const nlohmann::json& check_results_document(const nlohmann::json& j, const std::string& file);

/// Reads and checks a results file's document without re-creating its problem (format,
/// version, validate_results, check_compact_rows).
nlohmann::json load_results_document(const std::string& file);

/// Checks the type, range and ids of every key that the reader uses (unknown extra keys
/// are accepted). Throws InputError "FILE: PATH: value V: RULE". src/io/results_check.cpp.
void validate_results(const nlohmann::json& results, const std::string& file);

}  // namespace springopt
