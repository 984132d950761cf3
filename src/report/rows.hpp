// The report's reading of a results file (internal to springopt_report; not installed):
// each evaluated design as a Row of the fields the figures and tables use, the marked designs (selected, reference, runner-up, optimal set, front), and
// the text that names a design, a parameter or the model options.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "format.hpp"
#include "springopt/figures.hpp"
#include "springopt/results.hpp"

namespace springopt::report_detail {

struct Row {
  std::size_t id = 0;
  const Evaluation* e = nullptr;  ///< the design's evaluation (in the outcome the row was made from)
  double n = kNaN, material = kNaN, R = kNaN, r = kNaN, H0 = kNaN, E = kNaN, G = kNaN;
  double A_w = kNaN, A_w_error = kNaN, A_xy = kNaN, min_fJ = kNaN, fJ_y = kNaN, fJ_theta = kNaN;
  bool admissible = false;
  bool searched = true;  ///< a member of some stage (false: evaluated only as the reference)
  std::string admissible_text;  ///< verdict.hpp admissibility_text ("" before write_report fills it)
  /// The design's maker's checks sorted by name (empty when it carries none).
  std::vector<const CheckResult*> checks;
};


/// Design `id` of the outcome (its evaluation and admissibility); the row points into `out`.
Row row_of(const SearchOutcome& out, std::size_t id);
/// Every design of the outcome, ids by position.
std::vector<Row> rows_of(const SearchOutcome& out);
/// "pass", "fail" or "not_evaluable".
std::string status_name(CheckResult::Status s);
/// The design parameter `name` (n, material, R, r, H0) of a row; NaN for another name.
double param(const Row& r, const std::string& name);
/// "n=…, material …, R=… m, r=… m" (with H0 and the part id when the design has them).
std::string design_text(const Row& r);
/// "material ID (E/G = …/… GPa)".
std::string material_text(const Row& r);
/// The axis label of a design parameter.
std::string param_label(const std::string& p);
/// Lengths are plotted in mm on the axes of the stage figures (the data files stay in SI).
bool is_length(const std::string& p);
/// A line's title in a stage figure: "n = 10", "R = 15 mm", or the material's text.
std::string param_value_text(const std::string& p, double v, const std::vector<Row>& rows);
/// "model: dx_form=…, coil_integral=…, ny=…, ntheta=…, tol=…, max_depth=…".
std::string model_line(const ModelOptions& m);
/// The recorded problem's name, or "(unnamed)".
std::string problem_name(const Results& r);
/// The selected design of a selection; nothing when it has none.
std::optional<std::size_t> selected_of(const SelectionResult& s);

struct Marks {
  std::optional<std::size_t> selected, reference, runner_up;
  std::vector<std::size_t> optimal, front;
  std::string reference_label = "reference";
};

/// The marked designs of an outcome (selected, runner-up, optimal set, front) and its
/// reference design (with its label; "" gives "reference").
Marks marks_of(const SearchOutcome& out, std::optional<std::size_t> reference, const std::string& reference_label);

/// The value of figure `name` (figures.hpp) of a row; NaN for a name that is no figure.
double row_figure(const Row& r, const std::string& name);

/// The unit of figure `d` on an axis, in words: "SI" for the stiffness indices (unit f_J),
/// the stock list's currency for a price (the rows' currency when they agree, else "the
/// list's currency"), "" for a ratio or count (unit 1), else the figure table's; "?" for none.
std::string axis_unit(const FigureDef* d, const std::vector<Row>& rows);

}  // namespace springopt::report_detail
