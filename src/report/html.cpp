#include "html.hpp"

#include <sstream>

namespace springopt::report_html {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& body) {
  std::ostringstream s;
  s << "<table>\n<tr>";
  for (const auto& h : head) s << "<th>" << escape(h) << "</th>";
  s << "</tr>\n";
  for (const auto& r : body) {
    s << "<tr>";
    for (const auto& c : r) s << "<td>" << escape(c) << "</td>";
    s << "</tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

}  // namespace springopt::report_html
