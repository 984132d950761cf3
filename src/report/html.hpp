// HTML pieces shared by the report's writers (internal to the library; not installed).
#pragma once

#include <string>
#include <vector>

namespace springopt::report_html {

/// `s` with &, <, > and " escaped for HTML text and attribute values.
std::string escape(const std::string& s);

/// A <table> with one header row `head` and the rows of `body`, every cell escaped. Rows
/// may be shorter than the header (the browser leaves the rest empty).
std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& body);

}  // namespace springopt::report_html
