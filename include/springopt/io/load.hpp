// Loading a problem file (docs/PROBLEM-FORMAT.md): the document is read and parsed once, and
// the problem and its study (the "search", "objectives", "constraints", "selection" and
// "reference" sections) are read from that one parse. Loading a results file
// (docs/RESULTS-FORMAT.md) into Results. No JSON in these declarations: the documents'
// JSON forms are in io/problem.hpp and io/results.hpp.
#pragma once

#include <optional>
#include <string>

#include "springopt/problem.hpp"
#include "springopt/results.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Loads and validates a problem file (its study is not read: see load_study). A catalogue
/// named in it is resolved relative to the problem file's folder. Throws InputError naming
/// file, JSON path, value and rule.
Problem load_problem(const std::string& file);

/// A problem file's problem and, when the document has a /search section, its study.
struct LoadedStudy {
  Problem problem;
  std::optional<SearchSpec> study;  ///< empty when the document has no /search
};

/// Loads a problem file and its study from one parse of the document: the problem's errors
/// first (as load_problem), then the study's (as parse_search). InputError on bad input.
LoadedStudy load_study(const std::string& file);

/// The study of `p`, read from p.document (for a Problem that was built or edited after it
/// was loaded; load_study reads the same from the parse it already has). Validates the
/// problem's "search", "objectives", "constraints", "selection" and "reference" sections:
/// InputError naming p.file, the JSON path, the value and the rule.
SearchSpec parse_search(const Problem& p);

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

/// Reads a results file: its format and version, validate_results, check_compact_rows,
/// then results_from_json. InputError "FILE: PATH: value V: RULE" on the first problem.
Results load_results(const std::string& file, const ResultsReadOptions& o = {});

}  // namespace springopt
