// The Python module `springopt` (docs/PYTHON.md): the library's problem, evaluation,
// pose, map, study and check, with InputError as a ValueError subclass.
#include <pybind11/pybind11.h>

#include "py_common.hpp"
#include "springopt/types.hpp"
#include "springopt/version.hpp"

namespace springopt::py {

pyb::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return pyb::none();
    case nlohmann::json::value_t::boolean: return pyb::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return pyb::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return pyb::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return pyb::float_(j.get<double>());
    case nlohmann::json::value_t::string: return pyb::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      pyb::list l;
      for (const auto& v : j) l.append(to_python(v));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      pyb::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[pyb::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: return pyb::none();  // binary, discarded: not produced by springopt
  }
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
