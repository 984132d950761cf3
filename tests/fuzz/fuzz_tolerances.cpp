// libFuzzer harness: a tolerance catalogue (issue 30: implausible values gave an internal
// error), read as load_tolerance_tables reads one, then the tolerance box of the paper's
// design from it. Any exception other than InputError, any crash, leak or sanitizer
// report is a bug; a box from an accepted catalogue is finite and >= 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "springopt/io/json_util.hpp"
#include "springopt/io/tolerance.hpp"
#include "springopt/tolerance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json doc = springopt::parse_json_text(text, "fuzz.json");
    const springopt::ToleranceTables t = springopt::parse_tolerance_tables(doc, "fuzz.json");
    springopt::Spring s;
    s.n = 10, s.R = 0.015, s.r = 0.0015, s.H0 = 0.105, s.E = 1.1e11, s.G = 4.2e10;
    for (int grade = 1; grade <= 3; ++grade) {
      const springopt::ToleranceBox b = springopt::tolerance_box(t, grade, s);
      for (double x : {b.dD, b.dd, b.dL0, b.rate})
        if (!(std::isfinite(x) && x >= 0.0)) std::abort();
      if (!(b.rate < 1.0)) std::abort();  // every stiffness stays positive at the box's corners
    }
  } catch (const springopt::InputError&) {
  }
  return 0;
}
