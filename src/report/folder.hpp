// The report's files and folder (internal to springopt_report; not installed).
#pragma once

#include <string>

#include "format.hpp"

namespace springopt::report_detail {

/// The file that marks a folder as a springopt report (write_report_folder replaces only
/// such a folder, or an empty one).
inline constexpr const char* kMarker = ".springopt-report";

/// Writes `text` to `file` in one piece (write_file_atomically, output_file.hpp). Throws
/// InputError naming the file and the system's reason (errno) when it cannot.
void write_text(const fs::path& file, const std::string& text);

}  // namespace springopt::report_detail
