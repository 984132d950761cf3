// Numbers in the texts people read (selection explanations, the maker's and vendor checks'
// basis lines, unit hints): one way of printing them, so that the same number reads the
// same everywhere.
#pragma once

#include <string>

namespace springopt {

/// x with 6 significant digits, as a C++ stream prints it by default (printf's %g):
/// 0.015, 1.5e-05, 2.5e+09, nan, inf.
std::string g6(double x);

}  // namespace springopt
