// Numbers in the texts people read (selection explanations, the maker's and vendor checks'
// basis lines, unit hints): one way of printing them, so that the same number reads the
// same everywhere.
#pragma once

#include <string>
#include <vector>

namespace springopt {

/// x with 6 significant digits, as a C++ stream prints it by default (printf's %g):
/// 0.015, 1.5e-05, 2.5e+09, nan, inf.
std::string g6(double x);

/// The names of a table's rows, in the table's order: name(row) for each row.
template <class Rows, class Name>
std::vector<std::string> names_of(const Rows& rows, Name name) {
  std::vector<std::string> out;
  for (const auto& row : rows) out.emplace_back(name(row));
  return out;
}

}  // namespace springopt

namespace springopt {

/// x as the results file's JSON writer prints it: the shortest digits that read back as x,
/// in fixed notation when the decimal exponent n (x = 0.d₁d₂… × 10ⁿ) lies in (−4, 15]
/// ("1753812345.678", "0.001234", "15.0"), else "1.5e-05", "2.5e+20"; "null" when x is
/// not finite.
std::string json_number_text(double x);

}  // namespace springopt
