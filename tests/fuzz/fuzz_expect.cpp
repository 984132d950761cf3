// libFuzzer harness: check's expectations (issue 30), as `springopt check` reads them: the
// /expect array of a problem (parse_expectations against the guard problem, which has
// tolerances, and against the stock problem, which has none) and one --expect text. Any
// exception other than InputError, any crash, leak or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "springopt/io/documents.hpp"
#include "springopt/io/expect.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/io/load.hpp"

namespace {
const springopt::Problem& problem(int which) {
  static const springopt::Problem guard = springopt::load_problem(SPRINGOPT_SOURCE_DIR "/problems/zhang2020-guard.json");
  static const springopt::Problem stock = springopt::load_problem(SPRINGOPT_SOURCE_DIR "/problems/example-stock.json");
  return which == 0 ? guard : stock;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int which = 0; which < 2; ++which) {
    try {
      springopt::parse_expectation_text(text, problem(which), 1);
    } catch (const springopt::InputError&) {
    }
    try {
      const nlohmann::json doc = springopt::parse_json_text(text, "fuzz.json");
      springopt::parse_expectations(doc, problem(which), "fuzz.json", "/expect");
    } catch (const springopt::InputError&) {
    }
  }
  return 0;
}
