// Loading a problem file (docs/PROBLEM-FORMAT.md): the document is read and parsed once, and
// the problem and its study (the "search", "objectives", "constraints", "selection" and
// "reference" sections) are read from that one parse. No JSON in these declarations: the
// document's JSON forms are in io/problem.hpp.
#pragma once

#include <optional>
#include <string>

#include "springopt/problem.hpp"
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

}  // namespace springopt
