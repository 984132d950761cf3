// libFuzzer harness: the results loader (strict JSON text and validate_results, as
// load_results does) and then the readers that trust it: results_from_json (every design
// through evaluation_from_json) and summary. An nlohmann exception escaping a reader after
// validation passed is a validation gap; any exception other than InputError, any crash,
// leak or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "springopt/io/compact_rows.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/io/results.hpp"
#include "springopt/io/values.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json j = springopt::parse_json_text(text, "fuzz.json");
    if (!j.is_object()) return 0;
    const nlohmann::json format = j.value("format", nlohmann::json());
    if (format != springopt::kResultsFormat && format != springopt::kResultsFormatV1) return 0;
    springopt::validate_results(j, "fuzz.json");
    springopt::check_compact_rows(j, "fuzz.json");  // as load_results does
    springopt::ResultsReadOptions o;
    o.problem_optional = true;  // the recorded catalogues are not beside the fuzzer
    springopt::summary(springopt::results_from_json(j, "fuzz.json", o));
  } catch (const springopt::InputError&) {
  }
  return 0;
}
