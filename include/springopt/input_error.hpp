// The error for anything wrong with the user's input, in a header of its own so that code
// that reports input errors (parsers, CSV, selection) needs no Eigen.
#pragma once

#include <stdexcept>

namespace springopt {

/// Thrown for anything wrong with the user's input (problem file, catalogue, CSV row,
/// command-line value). The message names the source (file, JSON path or CSV row),
/// the value and the rule it breaks; the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace springopt
