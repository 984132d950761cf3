// The report's figures (internal to springopt_report; not installed): each function
// returns the figures of one section as gnuplot scripts with their data (Fig, gnuplot.hpp)
// and adds to `notes` what it omitted and why.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "gnuplot.hpp"
#include "rows.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/report.hpp"

namespace springopt::report_detail {

/// The bounding box of the finite points added to it (plot ranges, zooms).
struct Box {
  double x0 = kNaN, x1 = kNaN, y0 = kNaN, y1 = kNaN;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::isnan(x0) ? x : std::min(x0, x);
    x1 = std::isnan(x1) ? x : std::max(x1, x);
    y0 = std::isnan(y0) ? y : std::min(y0, y);
    y1 = std::isnan(y1) ? y : std::max(y1, y);
  }
  bool valid() const { return std::isfinite(x0); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

/// The Pareto front of the results' first two objectives and its zoom on the selection;
/// with three objectives the three pairs (pareto_figures.cpp).
std::vector<Fig> pareto_figures(const Results& results, const FrontSummary& front, const std::vector<Row>& rows,
                                const Marks& mk, std::vector<std::string>* notes);

/// varying_parameters and stage_views (report.hpp) over the rows (stage_figures.cpp).
std::vector<std::string> varying_parameters(const std::vector<Row>& rows, const std::vector<std::size_t>& ids);
std::vector<LineView> stage_views(const std::vector<Row>& rows, const std::vector<std::size_t>& members);

/// Per stage, A_w and min f_J against the varying parameters (stage_figures.cpp).
std::vector<Fig> stage_figures(const Results& results, const std::vector<Row>& rows, const Marks& mk,
                               std::vector<std::string>* notes);

struct DesignContext {
  std::string role;   ///< "selected" or "reference"
  std::string label;  ///< "selected design" / the reference's label
  const Row* row = nullptr;
};

/// The workspace by reason, the cable tensions at one θ, the spring index f and the joint
/// index f_J of one design, drawn from its maps (design_maps.hpp; design_figures.cpp).
/// Adds the maps' notes to `notes`; none of the figures when the design was not drawn.
std::vector<Fig> design_figures(const Results& results, const DesignMaps& maps, const DesignContext& dc,
                                std::vector<std::string>* notes);

/// The manufacturability checks of the designs that carry them (checks_figure.cpp).
std::vector<Fig> checks_figures(const Results& results, const std::vector<Row>& rows, const Marks& mk,
                                std::vector<std::string>* notes);

}  // namespace springopt::report_detail
