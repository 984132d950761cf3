// Numbers and text of the report (format.hpp).
#include "format.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "html.hpp"

namespace springopt::report_detail {

std::string fmt(double v, int prec) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(prec) << v;
  return s.str();
}
/// A number in a data file: full precision, NaN for undefined (gnuplot skips it).
std::string dat(double v) { return std::isfinite(v) ? fmt(v, 10) : "NaN"; }
/// A number for people: "—" when undefined.
std::string human(double v, int prec) { return std::isfinite(v) ? fmt(v, prec) : "—"; }

std::string html(const std::string& s) { return report_html::escape(s); }


}  // namespace springopt::report_detail
