// What the commands write besides their --out files: stdout, checked (a write to a full
// disk or a closed stdout is an error, never lost silently), and the input files that no
// output may name (output_file.hpp: check_not_an_input).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "springopt/problem.hpp"
#include "springopt/search.hpp"

namespace springopt::cli {

/// Writes `text` to stdout and (when `flush`) flushes it; throws WriteError "writing
/// stdout failed: REASON" (errno) if either fails.
void put_stdout(std::string_view text, bool flush = true);

/// Flushes stdout at the end of a command; WriteError as put_stdout if it fails or an
/// earlier write to it failed.
void finish_stdout();

/// The files a problem's evaluation reads: the problem file, its materials, tensile and
/// tolerance catalogues, and `spec`'s series or stock list when given.
std::vector<std::string> input_files(const Problem& p, const SearchSpec* spec = nullptr);

}  // namespace springopt::cli
