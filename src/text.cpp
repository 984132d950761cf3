#include "springopt/text.hpp"

#include <algorithm>
#include <sstream>

namespace springopt {

std::string g6(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace springopt

#include <charconv>
#include <cmath>

namespace springopt {

std::string json_number_text(double x) {
  if (!std::isfinite(x)) return "null";
  if (x == 0.0) return std::signbit(x) ? "-0.0" : "0.0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);  // shortest: d.ddde±XX
  std::string t(buf, r.ptr);
  std::string sign;
  if (t[0] == '-') sign = "-", t.erase(0, 1);
  const std::size_t e = t.find('e');
  std::string digits = t.substr(0, e);
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  const int k = static_cast<int>(digits.size());
  const int n = std::stoi(t.substr(e + 1)) + 1;  // x = 0.digits × 10^n
  std::string out;
  if (k <= n && n <= 15) {
    out = digits + std::string(static_cast<std::size_t>(n - k), '0') + ".0";
  } else if (0 < n && n <= 15) {
    out = digits.substr(0, static_cast<std::size_t>(n)) + "." + digits.substr(static_cast<std::size_t>(n));
  } else if (-4 < n && n <= 0) {
    out = "0." + std::string(static_cast<std::size_t>(-n), '0') + digits;
  } else {
    const int ex = n - 1;
    out = digits.substr(0, 1) + (k > 1 ? "." + digits.substr(1) : "") + "e" + (ex < 0 ? "-" : "+") +
          (std::abs(ex) < 10 ? "0" : "") + std::to_string(std::abs(ex));
  }
  return sign + out;
}

}  // namespace springopt
