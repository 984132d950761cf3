// Text escaped for HTML and XML (internal to the libraries; not installed): one helper for
// the report's pages (src/report/html.cpp) and the JUnit XML of `springopt check`
// (expect.cpp).
#pragma once

#include <string>

namespace springopt {

enum class Markup {
  html,  ///< &, <, > and " as entities (text and double-quoted attribute values)
  xml,   ///< as html, and ' as &apos;; control characters XML 1.0 forbids become spaces
};

/// `s` with &, <, >, " as &amp; &lt; &gt; &quot;. For Markup::xml also ' as &apos;, and
/// each control character other than tab, LF and CR (not allowed in XML 1.0) as a space.
std::string escape_markup(const std::string& s, Markup m);

}  // namespace springopt
