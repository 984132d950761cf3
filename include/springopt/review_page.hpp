// The page model of the interactive review page (review.html, docs/REPORT.md "The review
// page"): typed rows and axes that the report builds from a Results and its DesignMaps
// (src/report/review.cpp) and that the io layer writes as the page's embedded data
// (review_page_text, io/documents.hpp; src/io/review_page.cpp). No JSON here: the report
// fills these fields, the io layer alone turns them into text.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace springopt {

/// One column of the figure table (figures.hpp): every design carries a value for each.
struct ReviewAxis {
  std::string name;        ///< the figure's name (docs/FIGURES.md)
  std::string unit;        ///< its SI unit as the figure table states it ("1" for ratios)
  std::string definition;  ///< one line
};

/// One objective of the study's front (an axis of the 2-D pairs and of the parallel
/// coordinates): the page finds its column among ReviewPage::axes by name.
struct ReviewObjective {
  std::string figure;
  bool maximise = true;
};

/// One constraint of the study: FIGURE >= VALUE or <= VALUE (the page computes each design's
/// value, limit and margin from the design's column of that figure), or a maker's check that
/// must pass (`check`: its name, or "all"; then `figure` is empty).
struct ReviewConstraint {
  std::string figure, check;
  bool at_least = true;
  double value = 0.0;
};

/// One check or constraint of a design, with its margin: margin = value − limit for a
/// lower bound (">=", ">"), limit − value for an upper bound, so a positive margin passes;
/// NaN when the value or the limit is undefined.
struct ReviewCheck {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string kind;      ///< "check" (a maker's check) or "vendor" (a stock list's published datum)
  std::string name;
  double value = kNaN, limit = kNaN, margin = kNaN;
  std::string relation;  ///< ">=", "<=", ">" or "<"
  std::string unit;
  std::string status;    ///< "pass", "fail", "not_evaluable", "undefined"
  bool advisory = false; ///< a maker's check that is not a constraint of the study
  bool excludes = false; ///< among the reasons the design is out (reasons.hpp exclusions)
};

/// A design's workspace map on the review grid: one reason code (workspace.hpp Reason, as an
/// integer) per node, (ntheta + 1) × (ny + 1) nodes with y fastest; empty when not computed.
struct ReviewMap {
  std::vector<int> reasons;
};

/// One evaluated design.
struct ReviewDesign {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t id = 0;
  std::string text;            ///< "n=…, material …, R=… m, r=… m" (rows.hpp design_text)
  double n = kNaN, material = kNaN, R = kNaN, r = kNaN, H0 = kNaN;  ///< [1, id, m, m, m]
  std::string part;            ///< stock-list part id ("" for a series design)
  bool admissible = false;
  bool searched = true;        ///< a member of some stage (false: the reference only)
  std::string admissible_text; ///< verdict.hpp admissibility_text
  std::vector<double> values;  ///< one per ReviewPage::axes (NaN where undefined)
  std::vector<ReviewCheck> checks;
  /// The data sheet as (quantity, value) rows, as index.html shows it; empty without a problem.
  std::vector<std::pair<std::string, std::string>> sheet;
  ReviewMap map;
};

/// A marked design: role ("selected", "runner-up", "reference", "knee", "compromise") and its id.
struct ReviewMark {
  std::string role;
  std::string label;
  std::size_t id = 0;
};

/// One feasibility reason of a pose: its code (Reason as an integer), colour and legend.
struct ReviewReason {
  int code = 0;
  std::string colour, text;
};

/// The whole page.
struct ReviewPage {
  std::string title;    ///< the problem's name
  std::string verdict;  ///< verdict.hpp verdict()
  std::string results_file;
  std::vector<ReviewAxis> axes;
  std::vector<ReviewObjective> objectives;
  std::vector<ReviewConstraint> constraints;
  std::vector<ReviewDesign> designs;  ///< by id
  std::vector<ReviewMark> marks;
  std::vector<std::size_t> front, optimal;
  std::vector<std::pair<double, std::string>> materials;  ///< material id and its text
  std::vector<ReviewReason> reasons;
  /// The review maps' grid: θ from theta0 to theta1 [rad] in ntheta cells, y from y0 to y1 [m]
  /// in ny cells; ny = ntheta = 0 when no map was computed.
  int ny = 0, ntheta = 0;
  double theta0 = 0.0, theta1 = 0.0, y0 = 0.0, y1 = 0.0;
  std::string map_note;  ///< which designs have a map and on which grid
};

}  // namespace springopt
