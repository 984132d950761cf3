// The interactive review page (internal to springopt_report; not installed): the page model
// of review_page.hpp built from the report's rows and the caller's review maps, and
// review.html rendered around it (docs/REPORT.md, "The review page").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rows.hpp"
#include "springopt/datasheet.hpp"
#include "springopt/design_maps.hpp"
#include "springopt/front_selection.hpp"
#include "springopt/review_page.hpp"

namespace springopt::report_detail {

/// The page model of the results: every row with its figure-table values, its maker's checks
/// with margins, its data sheet (`sheets[id]`, none without a problem) and its review map
/// (dd.review); the marked designs, the front, the objectives and constraints of the study.
ReviewPage review_page(const Results& results, const DesignFigureData& dd, const std::vector<Row>& rows, const Marks& mk,
                       const FrontSummary& front, const std::vector<std::optional<Datasheet>>& sheets,
                       const std::string& results_file);

/// review.html: one self-contained page, the model as inline JSON and the page's script and
/// style inline (src/report/review.js, review.css, compiled in); it fetches nothing.
std::string review_html(const ReviewPage& p, std::string data);

}  // namespace springopt::report_detail
