#include "markup.hpp"

namespace springopt {

std::string escape_markup(const std::string& s, Markup m) {
  const bool xml = m == Markup::xml;
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += xml ? "&apos;" : "'"; break;
      default:
        // Control characters other than tab and line ends are not allowed in XML 1.0.
        if (xml && static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') o += ' ';
        else o += c;
    }
  }
  return o;
}

}  // namespace springopt
