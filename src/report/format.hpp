// Numbers and text of the report (internal to springopt_report; not installed): numbers
// written for data files and for people.
#pragma once

#include <filesystem>
#include <limits>
#include <string>

namespace springopt::report_detail {

namespace fs = std::filesystem;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// `v` with `prec` significant digits ("NaN", "inf", "-inf" when not finite).
std::string fmt(double v, int prec = 6);
/// A number in a data file: full precision, NaN for undefined (gnuplot skips it).
std::string dat(double v);
/// A number for people: "—" when undefined.
std::string human(double v, int prec = 6);
/// `s` escaped for HTML text and attribute values (report_html::escape).
std::string html(const std::string& s);

}  // namespace springopt::report_detail
