// Refusing an invalid option struct at a library entry point (the `valid` members of
// every options struct: the physics ones, each strategy's settings, RunOptions, MakerOptions,
// StockListOptions, ToleranceSpec, ModelOptions, ReportOptions; docs/ARCHITECTURE.md says
// where each one's rules are).
#pragma once

#include <stdexcept>
#include <string>

namespace springopt {

/// Throws std::invalid_argument("WHERE: WHAT: FIELD: RULE (value V)") unless x.valid().
template <class T>
void require_valid(const T& x, const char* where, const char* what) {
  std::string why;
  if (!x.valid(&why)) throw std::invalid_argument(std::string(where) + ": " + what + ": " + why);
}

}  // namespace springopt
