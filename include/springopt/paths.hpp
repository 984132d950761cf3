// How a file name written inside an input file is found: relative to that file's folder.
// One rule for the problem's catalogues, the stock list and its column map, the tolerance
// tables, the tensile-strength table and the problem recorded in a results file.
#pragma once

#include <string>

namespace springopt {

/// The folder that names written in `file` are relative to: its parent path, or "." when
/// it has none (a bare file name).
std::string folder_of(const std::string& file);

/// `name` as written in a file whose folder is `base_dir`: unchanged when it is absolute or
/// when base_dir is empty, else base_dir/name (lexically; nothing is checked on disk).
std::string resolve_path(const std::string& base_dir, const std::string& name);

}  // namespace springopt
