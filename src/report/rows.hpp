// The report's reading of a results file (internal to springopt_report; not installed):
// each design as a Row of the fields the figures and tables use (NaN where a field is
// missing), the marked designs (selected, reference, runner-up, optimal set, front), and
// the text that names a design, a parameter or the model options.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "format.hpp"

namespace springopt::report_detail {

struct Row {
  std::size_t id = 0;
  json design;
  double n = kNaN, material = kNaN, R = kNaN, r = kNaN, H0 = kNaN, E = kNaN, G = kNaN;
  double A_w = kNaN, A_w_error = kNaN, A_xy = kNaN, min_fJ = kNaN, fJ_y = kNaN, fJ_theta = kNaN;
  bool admissible = false;
  bool searched = true;  ///< a member of some stage (false: evaluated only as the reference)
  std::string admissible_text;  ///< verdict.hpp admissibility_text ("" before write_report fills it)
  json checks;  ///< null when the design has none
  json figures;  ///< the design's "figures" object (docs/FIGURES.md), empty in older files
};


/// Design `id` of the results' "designs" array.
Row row_of(const json& d, std::size_t id);
/// Every design of the "designs" array, ids by position.
std::vector<Row> rows_of(const json& designs);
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
std::string model_line(const json& results);
/// /problem/name, or "(unnamed)".
std::string problem_name(const json& results);
/// The id of a {"id": …} object or a bare id; nothing for anything else.
std::optional<std::size_t> id_of(const json& j);
/// The ids of an array (entries that are not ids are skipped).
std::vector<std::size_t> ids_of(const json& j);

struct Marks {
  std::optional<std::size_t> selected, reference, runner_up;
  std::vector<std::size_t> optimal, front;
  std::string reference_label = "reference";
};

/// The marked designs of the results (selected, runner-up, reference, optimal set, front).
Marks marks_of(const json& results);

/// The value of figure `name` of a row: its "figures" entry, else the fields of old files.
double row_figure(const Row& r, const std::string& name);

}  // namespace springopt::report_detail
