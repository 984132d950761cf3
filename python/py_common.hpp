// Shared pieces of the Python module (python/*.cpp): a document's text → Python objects, the
// validated problem wrapper, and the binders each file defines.
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "springopt/evaluate.hpp"
#include "springopt/problem.hpp"

namespace springopt::py {

namespace pyb = pybind11;

/// The Python value of a JSON document's text (an io/documents.hpp text): json.loads of it
/// (dict, list, str, int, float, bool, None). Needs the GIL.
pyb::object from_text(const std::string& json_text);

/// A problem as Python sees it: its typed fields are read and written in place; before
/// every computation `current()` rebuilds it from its document with the changed fields
/// written in (so the library's own parser validates them, with the CLI's messages).
struct PyProblem {
  Problem p;
  std::string synced;  ///< the editable fields as last validated (io/documents.hpp editable_fields_text)
  std::shared_ptr<const Problem> validated;  ///< a copy of p as last validated
};

/// One evaluated design with the (validated) problem it was evaluated in, for to_dict.
struct PyEvaluation {
  Evaluation e;
  std::shared_ptr<const Problem> problem;
};

/// The validated problem: re-parsed when an editable field changed since the last call
/// (InputError naming the file, JSON path, value and rule, as the CLI gives it). Needs no GIL.
std::shared_ptr<const Problem> current(PyProblem& pp);

/// A design from Python: None (the problem's /design), a Design, or the CLI's text
/// "n=10,material=4,R=0.015,r=0.0015" (parse_design, materials by id or name).
Design design_arg(const Problem& p, const pyb::object& design, std::string* where);

void bind_problem(pyb::module_& m);
void bind_evaluate(pyb::module_& m);
void bind_study(pyb::module_& m);

}  // namespace springopt::py
