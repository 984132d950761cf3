// The design-review report of a results file (docs/REPORT.md): a self-contained folder
// with index.html, every figure as PNG and SVG, and for each figure the gnuplot script
// and data file that drew it (so a reviewer can re-plot). Figures: the Pareto front of
// A_w against min f_J; per stage, A_w and min f_J against the varying parameters (paper
// Figures 3, 4, 7, 8); for the selected (and reference) design the workspace coloured by
// the reason of each pose (Figure 9), the cable tensions at one θ (Figure 6b/d), the
// spring index f (Figure 5) and f_J over the workspace; manufacturability checks when
// the designs carry them. Plotting is done by gnuplot, run as a separate program.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "springopt/design_maps.hpp"
#include "springopt/results.hpp"
#include "springopt/run_times.hpp"
#include "springopt/search.hpp"

namespace springopt {

/// Settings of a report.
struct ReviewPage;

struct ReportOptions {
  std::string gnuplot = "gnuplot";  ///< the program run for every figure
  std::string results_file;       ///< shown in the HTML ("" if unknown)
  /// The run's threads and timings (run metadata, not part of the Results: run_times()
  /// reads them from the run record beside the results file), shown in the Timings table.
  RunTimes run;
  /// How review.html's page model becomes the page's inline JSON: the io layer's
  /// `review_page_text` (io/documents.hpp), which the front end passes in, since the report
  /// includes no JSON and no io header. Empty: review.html is not written, and a note says so.
  std::function<std::string(const ReviewPage&)> review_json;
  /// True when gnuplot names a program (non-empty); else false with the rule in *why.
  bool valid(std::string* why = nullptr) const;
};

/// The design parameters (n, material, R, r, H0; in that order) that take more than one
/// value among the evaluations `ids` of `out` (ids out of range are skipped). H0 is the
/// spring's effective free height.
std::vector<std::string> varying_parameters(const SearchOutcome& out, const std::vector<std::size_t>& ids);

/// One line of a per-stage plot: the line parameter's value and, per x value, the figure
/// (aggregated when other parameters vary) and the design it comes from.
struct LinePoint {
  double x = 0.0;
  double A_w = 0.0;           ///< NaN if no design
  std::size_t A_w_id = 0;
  double min_fJ = 0.0;        ///< NaN if undefined (empty workspace)
  std::size_t min_fJ_id = 0;
  bool admissible = true;     ///< the design(s) behind the values meet the constraints
};
struct Line {
  double value = 0.0;  ///< the line parameter's value (NaN for a single line)
  std::vector<LinePoint> points;  ///< by increasing x
};
/// A view of a stage: `x` on the abscissa, one line per value of `line` ("" = one line);
/// with `aggregated_over` non-empty, each point is the best A_w (and, separately, the best
/// min f_J) over the designs that share its x and line values: over the admissible ones if
/// any is admissible (then `admissible` is true), else over all.
struct LineView {
  std::string x, line;
  std::vector<std::string> aggregated_over;
  std::vector<Line> lines;
};
/// The views of the stage with these members: one view of the two (or one) varying
/// parameters, or, when more vary, (n, material) and (R, r) (then H0) aggregated over
/// the rest. The abscissa is the first varying of n, R, r, H0; material is a line.
std::vector<LineView> stage_views(const SearchOutcome& out, const std::vector<std::size_t>& members);

/// One figure of the report: files STEM.png, STEM.svg, STEM.gp and its data file(s).
struct ReportFigure {
  std::string stem;
  std::string title;    ///< plain text
  std::string caption;  ///< plain text: what it shows and how it was computed
  std::string section;  ///< "pareto", "stages", "design", "checks"
  std::vector<std::string> data_files;
};

struct ReportOutcome {
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;  ///< figures omitted and why, warnings
  double map_s = 0.0;              ///< wall time of the workspace maps (DesignMaps::map_s) [s]
  double wall_s = 0.0;
};

/// Full path of `program` if it is an executable on PATH (or a path to one), else "".
std::string find_program(const std::string& program);

/// Writes the report of `results` (computed, or read back by load_results) into the
/// existing folder `dir`, running gnuplot for each figure and checking that it wrote both
/// files. Everything comes from the typed Results: the design figures from `designs`
/// (computed by the caller with design_maps: the report runs no model; its problem_notes
/// open the page's notes), the data sheets from datasheet() in results.problem (none
/// without a problem), the front's knee and compromise from front_summary().
/// Throws std::runtime_error when gnuplot fails (with its messages).
ReportOutcome write_report(const Results& results, const DesignFigureData& designs, const ReportOptions& o,
                           const std::string& dir);

/// write_report() into DIR.tmp-PID, then renamed to `dir`: an existing `dir` is replaced
/// only on success, and only if it is empty or an earlier report (it holds the marker
/// file .springopt-report); otherwise InputError before any work. On failure the
/// temporary folder is removed and `dir` is left as it was.
ReportOutcome write_report_folder(const Results& results, const DesignFigureData& designs, const ReportOptions& o,
                                  const std::string& dir);

}  // namespace springopt
