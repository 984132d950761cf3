// The selection rule's JSON form: parse_selection, parse_tie_rule and to_json(SelectionRule).
#include "springopt/io/selection.hpp"

#include "springopt/figures.hpp"
#include "springopt/io/enums.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/types.hpp"

namespace springopt {
namespace {

using nlohmann::json;
using Kind = TieRule::Kind;

bool has_tolerance(Kind k) { return k == Kind::relative || k == Kind::absolute; }

TieRule parse_tie(const JsonObject& t) {
  t.allow_only({"kind", "value"});
  TieRule tie;
  tie.kind = io::read_enum(t, "kind", io::kTieKinds);
  if (has_tolerance(tie.kind)) {
    tie.value = t.number("value");
    if (!(tie.value >= 0.0)) t.fail("value", "must be >= 0");
  } else if (t.has("value")) {
    t.fail("value", "is allowed only when kind is \"relative\" or \"absolute\"");
  }
  return tie;
}

/// "max" (true) or "min" (false), required.
bool read_sense(const JsonObject& c) {
  const std::string s = c.string("sense");
  if (s != "max" && s != "min") c.fail("sense", "must be one of \"max\", \"min\"");
  return s == "max";
}

}  // namespace

TieRule parse_tie_rule(const json& j, const std::string& where, const std::string& path) {
  return parse_tie(JsonObject(j, where, path));
}

SelectionRule parse_selection(const json& j, const std::string& where, const std::string& path) {
  const JsonObject o(j, where, path);
  SelectionRule rule;
  rule.kind = io::read_enum(o, "rule", io::kSelectionKinds);
  if (rule.kind != SelectionRule::Kind::lexicographic) {  // a front rule (docs/SELECTION.md)
    o.allow_only({"rule", "front"});
    rule.epsilon_front = o.choice("front", {"exact", "epsilon"}, "exact") == "epsilon";
    return rule;
  }
  o.allow_only({"rule", "criteria"});
  const json& list = o.at("criteria");
  if (!list.is_array())
    throw InputError(input_error_message(where, o.path_of("criteria"), list, "must be an array of criteria"));
  if (list.empty())
    throw InputError(input_error_message(where, o.path_of("criteria"), list, "must hold at least one criterion"));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonObject c(list[i], where, o.path_of("criteria") + "/" + std::to_string(i));
    c.allow_only({"figure", "sense", "tie"});
    Criterion cr;
    names.push_back(c.string("figure"));
    if (names.back().empty()) c.fail("figure", "must be a non-empty figure name");
    cr.maximise = read_sense(c);
    if (c.has("tie")) cr.tie = parse_tie(c.object("tie"));
    rule.criteria.push_back(cr);
  }
  for (std::size_t i = 0; i < names.size(); ++i)  // after the keys of every criterion, as before the table
    rule.criteria[i].figure = resolve_figure(names[i], where, o.path_of("criteria") + "/" + std::to_string(i) + "/figure");
  return rule;
}

FigureRef resolve_figure(const std::string& name, const std::string& where, const std::string& path) {
  if (find_figure(name)) return FigureRef(name);
  std::string list;
  for (const auto& f : figure_names()) list += (list.empty() ? "" : ", ") + f;
  throw InputError(input_error_message(where, path, json(name), "unknown figure (figures: " + list + ")"));
}

json to_json(const SelectionRule& rule) {
  if (rule.kind != SelectionRule::Kind::lexicographic)
    return {{"rule", io::name_of(io::kSelectionKinds, rule.kind)}, {"front", rule.epsilon_front ? "epsilon" : "exact"}};
  json criteria = json::array();
  for (const Criterion& c : rule.criteria) {
    json tie = {{"kind", io::name_of(io::kTieKinds, c.tie.kind)}};
    if (has_tolerance(c.tie.kind)) tie["value"] = c.tie.value;
    criteria.push_back({{"figure", c.figure.name()}, {"sense", c.maximise ? "max" : "min"}, {"tie", tie}});
  }
  return {{"rule", "lexicographic"}, {"criteria", criteria}};
}

void check_figure_in_problem(const std::string& figure, bool has_tolerances, const std::string& where,
                             const std::string& path) {
  const FigureDef* def = find_figure(figure);
  if (!has_tolerances && def && def->needs == Needs::tolerances)
    throw InputError(input_error_message(where, path, json(figure),
                                         "a tolerance figure needs the problem's /tolerances block (docs/TOLERANCES.md); "
                                         "without it the figure is undefined for every design"));
}

void check_tie_in_problem(const TieRule& tie, const std::string& figure, bool has_tolerances, const json& tie_json,
                          const std::string& where, const std::string& path) {
  const JsonObject t(tie_json, where, path);
  if (tie.kind == Kind::tolerance && !has_tolerances)
    t.fail("kind", "a \"tolerance\" tie needs the problem's /tolerances block (docs/TOLERANCES.md)");
  if (tie.kind == Kind::error_estimate && !figure_has_error(figure))
    t.fail("kind", "\"error_estimate\" needs a figure with an error estimate; " + figure + " has none (docs/FIGURES.md)");
}

void check_vendor_figures(const json& doc, const SearchSpec& s, const std::string& where) {
  if (s.kind == SpaceKind::stock) return;
  for (const char* key : {"objectives", "constraints"}) {
    if (!doc.contains(key) || !doc.at(key).is_array()) continue;
    const json& list = doc.at(key);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object() || !list[i].contains("figure") || !list[i].at("figure").is_string()) continue;
      const std::string f = list[i].at("figure").get<std::string>();
      if (const FigureDef* def = find_figure(f); def && def->needs == Needs::stock_list)
        throw InputError(input_error_message(where, std::string("/") + key + "/" + std::to_string(i) + "/figure", json(f),
                                             "a stock list's figure: it is undefined for every design of a space that is "
                                             "not a stock list (/search/space/kind \"stock\", docs/CATALOGUES.md)"));
    }
  }
}

}  // namespace springopt
