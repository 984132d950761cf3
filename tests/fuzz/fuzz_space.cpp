// libFuzzer harness: a stock space's reading options (issue 30): the column map (header →
// column name, inline or a column-map file), delimiter, decimal mark, max_errors and
// rate_tolerance, applied by default to the shipped vendor-format list catalogs/vendor-example-stock.csv as
// parse_study reads a problem's /search/space. Any exception other than InputError, any
// crash, leak or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "springopt/io/json_util.hpp"
#include "springopt/io/load.hpp"
#include "springopt/io/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const springopt::Problem p = springopt::load_problem(SPRINGOPT_SOURCE_DIR "/problems/example-stock.json");
  static const nlohmann::json base = springopt::parse_json_text(p.document, p.file);
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    nlohmann::json doc = base;
    nlohmann::json space = springopt::parse_json_text(text, "fuzz.json");
    if (space.is_object()) {
      if (!space.contains("kind")) space["kind"] = "stock";
      if (!space.contains("file")) space["file"] = "../catalogs/vendor-example-stock.csv";
    }
    doc["search"]["space"] = space;
    springopt::parse_study(doc, p);
  } catch (const springopt::InputError&) {
  }
  return 0;
}
