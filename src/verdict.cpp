#include "springopt/verdict.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "springopt/results.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

std::string num(const json& v, int prec = 6) {
  if (!v.is_number()) return "undefined";
  std::ostringstream s;
  s.precision(prec);
  s << v.get<double>();
  return s.str();
}

const json* design_of(const json& results, const json& brief) {
  if (!brief.is_object() || !brief.contains("id") || !brief.at("id").is_number_unsigned()) return nullptr;
  const std::size_t id = brief.at("id").get<std::size_t>();
  const json& designs = results.at("designs");
  return id < designs.size() ? &designs.at(id) : nullptr;
}

bool defaults_off(const json& results) {
  return results.contains("default_constraints") && results.at("default_constraints").is_object() &&
         results.at("default_constraints").value("on", true) == false;
}

// "shear_stress_model (4.91e+08 Pa against <= 3.15e+08 Pa)" for each failing or
// unevaluable entry of a reasons/advisories array.
std::string rule_list(const json& entries) {
  std::string out;
  for (const json& x : entries) {
    std::ostringstream s;
    if (x.value("kind", "") == "not_searched") {
      out += (out.empty() ? "" : ", ") + x.value("rule", std::string("not searched"));
      continue;
    }
    s << x.value("name", "?");
    if (x.value("status", "") == "not_evaluable") {
      s << " (not evaluable)";
    } else if (x.value("status", "") == "undefined") {
      s << ": undefined against " << x.value("relation", "") << " " << num(x.value("limit", json()));
    } else {
      const std::string unit = x.value("unit", "");
      const std::string u = unit.empty() || unit == "1" ? "" : " " + unit;
      s << ": " << num(x.value("value", json()), 4) << u << " against " << x.value("relation", "") << " "
        << num(x.value("limit", json()), 4) << u;
    }
    out += (out.empty() ? "" : ", ") + s.str();
  }
  return out;
}

std::string percent(const json& rel) {
  if (!rel.is_number()) return "";
  std::ostringstream s;
  s.precision(3);
  s << " (" << 100.0 * rel.get<double>() << " %)";
  return s.str();
}

// The explanation of the last stage (what a front rule says about its choice).
std::string selection_explanation(const json& results) {
  const json stages = results.value("stages", json::array());
  if (!stages.is_array() || stages.empty() || !stages.back().is_object()) return "";
  return stages.back().value("explanation", std::string());
}

// "A_w -0.0233 (-59.8 %), fJ_mean 7.38e+09 (+55.7 %)": the selected design minus the
// runner-up in each objective, from /runner_up/margin_of_selected.
std::string objective_margins(const json& results) {
  const json m = results.at("runner_up").value("margin_of_selected", json::object());
  std::string out;
  for (const json& o : results.value("objectives", json::array())) {
    if (!o.is_object() || !o.contains("figure") || !o.at("figure").is_string()) continue;
    const std::string f = o.at("figure").get<std::string>();
    if (!m.is_object() || !m.contains(f)) continue;
    out += (out.empty() ? "" : ", ") + f + " " + num(m.at(f), 3) + percent(m.value(f + "_relative", json()));
  }
  return out.empty() ? "nothing the file records" : out;
}

}  // namespace

std::vector<std::string> failed_default_checks(const json& results, const json& design) {
  std::vector<std::string> out;
  if (!results.contains("default_constraints") || !design.contains("checks")) return out;
  for (const json& name : results.at("default_constraints").value("checks", json::array())) {
    const std::string n = name.get<std::string>();
    const json& c = design.at("checks");
    if (c.contains(n) && c.at(n).value("status", "") != "pass") out.push_back(n);
  }
  return out;
}

std::string admissibility_text(const json& results, const json& design) {
  if (!design.value("admissible", false)) return "no";
  const std::vector<std::string> failed = failed_default_checks(results, design);
  if (failed.empty()) return "yes";
  std::string list;
  for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
  return "yes, with the default checks off (fails " + list + ")";
}

std::string top_reasons_text(const json& results, std::size_t top) {
  if (!results.contains("reasons_summary") || !results.at("reasons_summary").is_array()) return "";
  std::string out;
  std::size_t k = 0;
  for (const json& r : results.at("reasons_summary")) {
    if (k++ == top) break;
    out += (out.empty() ? "" : "; ") + std::to_string(r.value("designs", 0)) + " × " + r.value("rule", "?");
  }
  return out;
}

std::string verdict(const json& results) {
  std::ostringstream s;
  const json& designs = results.at("designs");
  std::size_t admissible = 0;
  for (const json& d : designs) admissible += d.value("admissible", false) ? 1 : 0;
  const bool off = defaults_off(results);
  const bool recorded = results.contains("default_constraints");
  const std::string defaults =
      !recorded ? "The file does not record the default constraints (written before they existed)."
      : off ? "The default constraints (solid_length, working_length_inner, solid_stress) are SWITCHED OFF by "
              "/checks/default_constraints = false: a design that goes solid in the workspace can be selected."
            : "The default constraints (solid_length, working_length_inner, solid_stress) are on.";
  s << "Verdict: ";
  const json* sel = design_of(results, results.value("selected", json()));
  if (!sel) {
    s << "no design is admissible: all " << designs.size() << " evaluated designs are out. " << defaults;
  } else {
    const json& b = results.at("selected");
    s << "select " << design_text(b.at("design")) << ", A_w = " << num(b.value("A_w", json())) << " ± "
      << num(b.value("A_w_error", json()), 3) << " m·rad, min f_J = " << num(b.value("min_fJ", json())) << "; "
      << admissible << " of " << designs.size() << " designs are admissible. ";
    const json* ru = design_of(results, results.value("runner_up", json()));
    const json rule = results.value("selection_rule", json::object());
    const std::string front_rule = rule.is_object() ? rule.value("rule", std::string()) : std::string();
    if (front_rule == "knee" || front_rule == "compromise") {
      // A front rule (knee, compromise) trades the objectives: say how, not an A_w lead.
      s << "It is chosen by the " << front_rule << " rule on the " << rule.value("front", std::string("exact"))
        << " Pareto front: " << selection_explanation(results) << " ";
      if (ru) {
        s << "Against the runner-up " << design_text(results.at("runner_up").at("design")) << " it differs by "
          << objective_margins(results) << ". ";
      } else {
        s << "There is no runner-up. ";
      }
    } else if (ru) {
      const json& m = results.at("runner_up").value("margin_of_selected", json::object());
      s << "It leads the runner-up " << design_text(results.at("runner_up").at("design")) << " by "
        << num(m.value("A_w", json()), 3) << " m·rad in A_w" << percent(m.value("A_w_relative", json()))
        << (m.value("A_w_tied", false) ? ", a tie under the A_w rule (decided by the next criterion)" : "") << ". ";
    } else {
      s << "There is no runner-up. ";
    }
    const std::vector<std::string> failed = failed_default_checks(results, *sel);
    const std::string adv = rule_list(sel->value("advisories", json::array()));
    if (!failed.empty()) {
      std::string list;
      for (const std::string& f : failed) list += (list.empty() ? "" : ", ") + f;
      s << "It is admissible only because the default checks are off: it fails " << list << ". ";
    }
    s << (adv.empty() ? "It fails none of the maker's checks. "
                      : "Checks it fails that are not constraints: " + adv + ". ");
    s << defaults;
  }
  const json& ref = results.value("reference", json());
  if (const json* rd = design_of(results, ref)) {
    std::string label = ref.value("label", "the reference");
    if (!label.empty()) label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
    s << " " << label << " (" << design_text(ref.at("design")) << "): ";
    if (ref.value("is_selected", false)) {
      s << "is the selected design.";
    } else {
      const std::string why = rule_list(rd->value("reasons", json::array()));
      s << (rd->value("admissible", false) ? "admissible" : "not admissible") << (why.empty() ? "" : ", fails " + why)
        << (ref.value("in_optimal_set", false) ? "; in the optimal set" : "") << "; A_w = " << num(ref.value("A_w", json()))
        << " m·rad";
      const json& m = ref.value("margin_of_selected", json::object());
      if (m.value("A_w", json()).is_number()) {
        const double d = m.at("A_w").get<double>();
        const json rel = m.value("A_w_relative", json());  // null when the reference's A_w is 0
        s << ", " << num(json(std::abs(d)), 3) << " m·rad"
          << percent(rel.is_number() ? json(std::abs(rel.get<double>())) : json())
          << (d >= 0.0 ? " below" : " above") << " the selected design";
      }
      s << ".";
    }
  }
  const std::string top = top_reasons_text(results);
  if (!top.empty()) s << " Why designs are out (designs per rule): " << top << ".";
  return s.str();
}

}  // namespace springopt
