// libFuzzer harness: the --design parser and the design rules (parse_design, then
// make_spring against the paper's problem, as `springopt evaluate --design` does). Any
// exception other than InputError, any crash, leak or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "springopt/io/load.hpp"
#include "springopt/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const springopt::Problem problem = springopt::load_problem(SPRINGOPT_SOURCE_DIR "/problems/zhang2020.json");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    springopt::make_spring(problem, springopt::parse_design(text));
  } catch (const springopt::InputError&) {
  }
  return 0;
}
