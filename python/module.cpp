// The Python module `springopt` (docs/PYTHON.md): the library's problem, evaluation,
// pose, map, study and check, with InputError as a ValueError subclass.
#include <pybind11/pybind11.h>

#include "py_common.hpp"
#include "springopt/types.hpp"
#include "springopt/version.hpp"

namespace springopt::py {

pyb::object from_text(const std::string& json_text) {
  static const pyb::object* loads = new pyb::object(pyb::module_::import("json").attr("loads"));  // never freed: lives as the module does
  return (*loads)(json_text);
}

}  // namespace springopt::py

PYBIND11_MODULE(springopt, m) {
  namespace py = springopt::py;
  m.doc() =
      "springopt: the helical compression spring of a cable-driven hybrid joint (Zhang et al.,\n"
      "Symmetry 2020, 12, 101). SI units throughout (m, rad, N, Pa). load_problem, evaluate,\n"
      "pose, map, run_study and check call the C++ library directly; docs/PYTHON.md.";
  m.attr("__version__") = SPRINGOPT_VERSION;
  pybind11::register_exception<springopt::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input (a ValueError): the message names the file, the JSON path or CSV row, the value and\n"
      "the rule, exactly as the CLI prints it after 'error: ' (exit code 2 there).";
  py::bind_problem(m);
  py::bind_evaluate(m);
  py::bind_study(m);
}
