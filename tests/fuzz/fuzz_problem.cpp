// libFuzzer harness: the problem loader (strict JSON text, then parse_problem and
// parse_study, as `springopt optimise` reads a problem). Any exception other than
// InputError, any crash, leak or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "springopt/io/json_util.hpp"
#include "springopt/io/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json doc = springopt::parse_json_text(text, "fuzz.json");
    springopt::Problem p = springopt::parse_problem(doc, "fuzz.json", SPRINGOPT_SOURCE_DIR "/problems");
    p.file = SPRINGOPT_SOURCE_DIR "/problems/fuzz.json";  // catalogues resolve beside the shipped problems
    if (p.design) springopt::make_spring(p, *p.design, "fuzz.json: /design");
    if (doc.contains("search")) springopt::parse_study(doc, p);
  } catch (const springopt::InputError&) {
  }
  return 0;
}
