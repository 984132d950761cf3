#include "html.hpp"

#include <sstream>

#include "../markup.hpp"

namespace springopt::report_html {

std::string escape(const std::string& s) { return escape_markup(s, Markup::html); }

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
