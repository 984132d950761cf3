// The selection rule's JSON form (the problem file's "selection" object, docs/SELECTION.md):
// strict parsing and writing, parse_selection(to_json(rule)) == rule.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "springopt/search.hpp"
#include "springopt/selection.hpp"

namespace springopt {

/// Parses and validates the "selection" object `j` found in file `where` at JSON pointer
/// `path` (e.g. "/selection"). A front rule is {"rule": "knee" | "compromise", "front"?:
/// "exact" | "epsilon"}. Otherwise keys: "rule" (required, "lexicographic"), "criteria"
/// (required, non-empty array); each criterion: "figure" (required, a figure of the table:
/// resolve_figure, after every criterion's other keys),
/// "sense" (required, "max" | "min"), "tie" (optional, default {"kind": "none"}) with
/// "kind" (required) and "value" (required for relative/absolute, finite and >= 0;
/// forbidden otherwise). Unknown keys are rejected. Throws InputError with the message
/// "WHERE: PATH: value V: RULE".
SelectionRule parse_selection(const nlohmann::json& j, const std::string& where,
                              const std::string& path);

/// Parses one "tie" object (keys and rules as in a criterion's "tie") found in `where` at
/// JSON path `path`. Throws InputError.
TieRule parse_tie_rule(const nlohmann::json& j, const std::string& where, const std::string& path);

/// The figure named `name`, found in `where` at JSON path `path`, resolved from the figure
/// table (figures.hpp) once: the one place where a problem's figure names become figures.
/// Throws InputError "WHERE: PATH: value "NAME": unknown figure (figures: …)" for a name not
/// in the table.
FigureRef resolve_figure(const std::string& name, const std::string& where, const std::string& path);
/// The rules the docs set for a figure in a problem (docs/TOLERANCES.md): the tolerance
/// figures (A_w_tol_lo, A_w_tol_hi, A_xy_tol_*, min_fJ_tol_*) need the problem's
/// /tolerances block (without it they are NaN for every design). `figure` is found in
/// `where` at `path`. Throws InputError "WHERE: PATH: value "FIGURE": RULE".
void check_figure_in_problem(const std::string& figure, bool has_tolerances, const std::string& where,
                             const std::string& path);

/// The rules the docs set for a tie on `figure` (docs/SELECTION.md): "error_estimate" needs
/// a figure with an error estimate (docs/FIGURES.md); "tolerance" needs /tolerances.
/// `tie_json` is the tie object found in `where` at `path`. Throws InputError naming
/// PATH/kind.
void check_tie_in_problem(const TieRule& tie, const std::string& figure, bool has_tolerances,
                          const nlohmann::json& tie_json, const std::string& where, const std::string& path);

/// A stock list's vendor figures (price, stock, rate_published, rate_deviation) are NaN
/// for every design of another space (a product of series, a continuous search): as an
/// objective or a figure constraint of such a space they are an input error (issue 30;
/// before, a front of NaN designs beside a verdict that none is admissible). `doc` is the
/// problem document found in `where`, `s` its parsed study. Throws InputError naming
/// /objectives/I/figure or /constraints/I/figure.
void check_vendor_figures(const nlohmann::json& doc, const SearchSpec& s, const std::string& where);

/// The JSON form of `rule`; parse_selection(to_json(rule), ...) gives `rule` back.
nlohmann::json to_json(const SelectionRule& rule);

}  // namespace springopt
