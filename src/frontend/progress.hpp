// The progress the front ends (the CLI and the Python module) show on stderr for the
// library's long tasks (ProgressFn, springopt/parallel.hpp): on a terminal a bar redrawn in
// place with the rate and the time left; otherwise (a log, a pipe) one line per 10 % of each
// task. The library never prints; this file is compiled into the front ends, not the library.
#pragma once

#include <cstdio>

#include "springopt/parallel.hpp"

namespace springopt::frontend {

/// A ProgressFn that draws on `out` (stderr by default): a bar when `terminal`, else a
/// line at each 10 % step. The rate and the estimate of the time left are from the time
/// since the task's first call with done = 1 (a task restarts when done goes back to 1).
ProgressFn progress_printer(bool terminal, std::FILE* out = stderr);

/// progress_printer(isatty(stderr)) unless `quiet`, then an empty ProgressFn (no progress).
ProgressFn stderr_progress(bool quiet);

}  // namespace springopt::frontend
