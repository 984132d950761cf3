// The selection rule's JSON form (the problem file's "selection" object, docs/SELECTION.md):
// strict parsing and writing, parse_selection(to_json(rule)) == rule.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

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

/// The JSON form of `rule`; parse_selection(to_json(rule), ...) gives `rule` back.
nlohmann::json to_json(const SelectionRule& rule);

}  // namespace springopt
