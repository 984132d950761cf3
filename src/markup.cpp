#include "markup.hpp"

namespace springopt {

std::string escape_markup(const std::string& s, Markup m) {
  const bool xml = m == Markup::xml;
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    // U+FFFE and U+FFFF (EF BF BE, EF BF BF) are not XML 1.0 characters: U+FFFD instead.
    if (xml && static_cast<unsigned char>(c) == 0xEF && i + 2 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
        (static_cast<unsigned char>(s[i + 2]) == 0xBE || static_cast<unsigned char>(s[i + 2]) == 0xBF)) {
      o += "\xEF\xBF\xBD";
      i += 2;
      continue;
    }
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
