// Refusing an invalid option struct at a library entry point (the `valid` members of
// Spring, SpringOptions, Limits, WorkspaceOptions, Joint, NloptSpec, Nsga2Spec, RunOptions;
// rules in src/valid.cpp).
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
