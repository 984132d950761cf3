// The figures of the run that wrote a results file, for a reader that shows them (the
// report's Timings): threads, wall time and evaluation times. They are run metadata, not
// part of the Results: the run record beside the file holds them (io/run_record.hpp), and a
// springopt-results/1 file held them itself; io/documents.hpp's run_times reads them.
#pragma once

#include <limits>

namespace springopt {

struct RunTimes {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double wall_s = kNaN;               ///< the run's wall time [s]; NaN: unknown
  double evaluation_s_total = kNaN;   ///< the evaluations' times, summed [s]; NaN: unknown
  double evaluation_s_median = kNaN;  ///< their median [s]; NaN: unknown
  int threads = 0;                    ///< 0: unknown
};

}  // namespace springopt
