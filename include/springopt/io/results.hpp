// The results file (docs/RESULTS-FORMAT.md) as the JSON form of Results (results.hpp):
// to_json writes it, results_from_json and load_results read it back, validate_results
// checks every key a reader uses. A read-back Results written again gives the same
// document (tests/test_io_roundtrip.cpp).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/output_file.hpp"
#include "springopt/results.hpp"

namespace springopt {

/// The whole results document of `r` (which must hold its problem). Designs the document
/// refers to by id get full detail, the others a compact row (compact_rows.hpp), unless
/// r.full_detail. InputError when a design that needs full detail is a compact row of
/// the file it came from (a merge of shards written without --full-detail: the message
/// names that part, the row and how to run the shards instead).
nlohmann::json to_json(const Results& r);

nlohmann::json to_json(const InputDigest& d);

/// The text of the results file of `r`: exactly to_json(r).dump(1) followed by a newline
/// (tests/test_results_stream.cpp), written to `put` piece by piece. Only the document
/// without its "designs" and one design row at a time are ever held (not the whole tree,
/// not the whole text), so the memory it needs does not grow with the designs beyond the
/// Results themselves (docs/PERFORMANCE.md, "Memory"). Throws what to_json(r) throws, and
/// before the first piece.
void write_results(const Results& r, const TextSink& put);
void write_results(const Results& r, std::ostream& os);

/// write_results into `file`, atomically (write_file_atomically_streamed, output_file.hpp:
/// never a partial file). Returns the SHA-256 (hex) of the bytes written, for the run
/// record (run_record.hpp).
std::string write_results_file(const Results& r, const std::string& file);

/// How a reader obtains the problem of a results file.
struct ResultsReadOptions {
  /// Load this problem file instead of the recorded document (InputError if it fails:
  /// the user named it); a note says when it differs from the record.
  std::optional<std::string> problem_file;
  /// Resolve the recorded document's catalogues against the recorded absolute folder
  /// (/problem/folder, as merge does: the parts come from one machine) instead of the
  /// folder of /problem/file from the current directory (report and check: a results file
  /// travels with its checkout).
  bool recorded_folder = false;
  /// When the problem cannot be re-created: true gives Results::problem = nullopt with a
  /// note; false throws the InputError.
  bool problem_optional = false;
  /// false: do not re-create the problem (Results::problem stays nullopt and the study is
  /// the recorded one), for a caller that checks the record first (merge).
  bool recreate_problem = true;
};

/// The problem of `r` (read with recreate_problem = false) re-created from its record as
/// `o` says, into r->problem, r->problem_source, r->problem_notes and r->study (parsed
/// from the problem, keeping the recorded space source). InputError unless
/// o.problem_optional.
void recreate_problem(const ResultsReadOptions& o, Results* r);

/// The Results of a validated results document (validate_results): every design as
/// written (a compact row as evaluation_from_json reads it), the stages, front, optimal
/// set, selection, runner-up, reference, NLopt and NSGA-II records as written, and the
/// problem re-created from the recorded document. `file` names it in messages.
Results results_from_json(const nlohmann::json& j, const std::string& file, const ResultsReadOptions& o = {});

/// Reads a results file: its format and version, validate_results, check_compact_rows,
/// then results_from_json. InputError "FILE: PATH: value V: RULE" on the first problem.
Results load_results(const std::string& file, const ResultsReadOptions& o = {});

/// Reads and checks a results file's document without re-creating its problem (format,
/// version, validate_results, check_compact_rows).
nlohmann::json load_results_document(const std::string& file);

/// Checks the type, range and ids of every key that the reader uses (unknown extra keys
/// are accepted). Throws InputError "FILE: PATH: value V: RULE". src/io/results_check.cpp.
void validate_results(const nlohmann::json& results, const std::string& file);

}  // namespace springopt
