// The verdict that leads the summary and the report (docs/RESULTS-FORMAT.md, "Verdict"):
// one paragraph on the selected part, its margin over the runner-up, its failed or advisory
// checks, the default constraints and where the reference design stands; and the counts of
// why the other designs are out. A pure function of the Results.
#pragma once

#include <string>
#include <vector>

#include "springopt/results.hpp"

namespace springopt {

/// One paragraph, plain text, no line breaks.
std::string verdict(const Results& r);

/// The default maker's checks (default_constraint_checks()) that design `id` does not pass.
std::vector<std::string> failed_default_checks(const Results& r, std::size_t id);

/// "yes", "no", or, for a design admissible only because the default constraints are
/// switched off, "yes, with the default checks off (fails working_length_inner)".
std::string admissibility_text(const Results& r, std::size_t id);

/// "1603 × working_length_inner: ...; 707 × solid_stress: ... (not_evaluable); ..." for the
/// `top` most frequent reasons (reason_counts; "" when there is none).
std::string top_reasons_text(const Results& r, std::size_t top = 4);

}  // namespace springopt
