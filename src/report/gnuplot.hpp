// The report's gnuplot driver (internal to springopt_report; not installed): a figure as a
// gnuplot script (Fig, script_of), gnuplot's string literals, tic formats and colour-box
// tics, and the launcher that runs gnuplot as a separate program on one script and checks
// the PNG and SVG it wrote.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "format.hpp"
#include "springopt/report.hpp"

namespace springopt::report_detail {

/// A gnuplot double-quoted string literal.
std::string gq(const std::string& s);

/// A gnuplot tic format with enough significant digits to tell the tics of [lo, hi] apart
/// (a tic step is about an eighth of the span).
std::string tic_format(double lo, double hi);
/// A power of ten that brings `v` to [1, 10), for axis labels of large numbers.
int decade(double v);
/// Explicit colour-box tics of a log scale over [lo, hi]: 1-2-5 steps over up to 3 decades,
/// powers of ten beyond ("" when [lo, hi] is not a positive range).
std::string log_cbtics(double lo, double hi);

struct Fig {
  ReportFigure meta;
  std::string title;                   ///< enhanced text (A_w etc. as subscripts)
  std::vector<std::string> subtitles;  ///< literal text
  std::string body;                    ///< settings and the plot command
  std::vector<std::pair<std::string, std::string>> files;  ///< data files written with it
  int width = 1100, height = 700;
  double extra_top = 0.0;  ///< more top margin [character heights], e.g. for an x2 axis
};


/// The whole script of `f`: terminal, title and subtitles, body, then the same plot as SVG.
std::string script_of(const Fig& f);

/// The bytes of `file` ("" if it cannot be read).
std::string read_text(const fs::path& file);

/// Runs gnuplot on STEM.gp in `dir` (posix_spawn: no shell; its output to a log file read
/// back); returns its warnings (empty if none). Throws
/// std::runtime_error when gnuplot fails or does not write a valid STEM.png and STEM.svg.
std::string run_gnuplot(const std::string& gnuplot, const fs::path& dir, const std::string& stem);

/// The first line(s) of `gnuplot --version` ("unknown" when it fails); uses a scratch
/// file in `dir`.
std::string gnuplot_version(const std::string& gnuplot, const fs::path& dir);

}  // namespace springopt::report_detail
