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

/// x as the JSON files spell it (the JSON library's dump: the shortest text that reads back to x,
/// "10.0" for a whole double, "null" for NaN or ±inf); with `whole_as_integer`, a whole x of
/// magnitude below 2⁵³ as an integer ("10"), as whole_or_number writes coil counts. For
/// messages that quote a value as its file does. Defined in src/io/json_util.cpp.
std::string json_number_text(double x, bool whole_as_integer = false);
/// s as a JSON string literal, quotes included (invalid UTF-8 replaced by U+FFFD), cut to
/// 80 characters ("..." last) as input_error_message cuts values: a CSV cell or part id
/// quoted in a message. Defined in src/io/json_util.cpp.
std::string json_quoted_text(const std::string& s);

/// The names of a table's rows, in the table's order: name(row) for each row.
template <class Rows, class Name>
std::vector<std::string> names_of(const Rows& rows, Name name) {
  std::vector<std::string> out;
  for (const auto& row : rows) out.emplace_back(name(row));
  return out;
}

}  // namespace springopt
