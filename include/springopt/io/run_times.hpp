// The figures of the run that wrote a results file, read for a reader that shows them (the
// report's Timings): threads, wall time and evaluation times. They are run metadata, not
// part of the results: the run record beside the file holds them (run_record.hpp), and a
// springopt-results/1 file held them itself. No JSON in these declarations.
#pragma once

#include <limits>

#include "springopt/results.hpp"

namespace springopt {

struct RunTimes {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double wall_s = kNaN;               ///< the run's wall time [s]; NaN: unknown
  double evaluation_s_total = kNaN;   ///< the evaluations' times, summed [s]; NaN: unknown
  double evaluation_s_median = kNaN;  ///< their median [s]; NaN: unknown
  int threads = 0;                    ///< 0: unknown
};

/// The run figures of `r` read back from its file r.file: those of the run record beside
/// it when one matches the file (matching_run_record), else, for a springopt-results/1
/// file, its own /timing and /search/threads; every figure neither gives stays unknown.
/// (A run record's figure replaces the file's; a record without threads keeps the file's.)
RunTimes run_times(const Results& r);

}  // namespace springopt
