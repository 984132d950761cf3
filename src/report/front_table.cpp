#include "front_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "html.hpp"

namespace springopt::report_html {
namespace {

using json = nlohmann::json;

std::string cell(const json& obj, const std::string& key, int prec = 4) {
  if (!obj.is_object() || !obj.contains(key)) return "—";
  const json& v = obj.at(key);
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_number()) return "—";
  std::ostringstream s;
  s.precision(prec);
  s << v.get<double>();
  return s.str();
}

// A design id: a non-negative integer, however the JSON value was built.
bool is_id(const json& v) { return v.is_number_integer() && v.get<long long>() >= 0; }

std::vector<std::size_t> ids(const json& a) {
  std::vector<std::size_t> out;
  if (a.is_array())
    for (const json& x : a)
      if (is_id(x)) out.push_back(x.get<std::size_t>());
  return out;
}

std::size_t id_or_max(const json& results, const char* key) {
  const json b = results.value(key, json());
  return b.is_object() && b.contains("id") && is_id(b.at("id")) ? b.at("id").get<std::size_t>()
                                                                             : static_cast<std::size_t>(-1);
}

double figure_of(const json& d, const std::string& f) {
  const json fig = d.value("figures", json::object());
  if (fig.is_object() && fig.contains(f) && fig.at(f).is_number()) return fig.at(f).get<double>();
  if (d.contains(f) && d.at(f).is_number()) return d.at(f).get<double>();
  return NAN;
}

}  // namespace

std::string front_table(const json& results, std::size_t limit) {
  const json& designs = results.at("designs");
  const json front = results.value("front", json());
  std::vector<std::size_t> members = ids(front.is_object() ? front.value("members", json()) : results.value("pareto_front", json()));
  members.erase(std::remove_if(members.begin(), members.end(), [&](std::size_t i) { return i >= designs.size(); }), members.end());
  if (members.empty()) return "";
  std::vector<std::pair<std::string, bool>> obj;  // figure, maximise
  for (const json& o : results.value("objectives", json::array()))
    if (o.is_object() && o.contains("figure") && o.at("figure").is_string())
      obj.push_back({o.at("figure").get<std::string>(), o.value("sense", std::string("max")) == "max"});
  if (!obj.empty()) {
    const auto [f, max] = obj.front();
    std::stable_sort(members.begin(), members.end(), [&, f = f, max = max](std::size_t a, std::size_t b) {
      const double x = figure_of(designs.at(a), f), y = figure_of(designs.at(b), f);
      return std::isnan(y) ? !std::isnan(x) : (max ? x > y : x < y);
    });
  }
  const std::size_t sel = id_or_max(results, "selected"), run = id_or_max(results, "runner_up");
  const json knee = front.is_object() ? front.value("knee", json()) : json();
  const json comp = front.is_object() ? front.value("compromise", json()) : json();
  bool vendor = false;
  for (std::size_t i : members) vendor = vendor || designs.at(i).contains("vendor");
  std::vector<std::string> head = {"#", "mark"};
  if (vendor) head.insert(head.end(), {"part", "price"});
  head.insert(head.end(), {"n", "material", "OD mm", "ID mm", "d mm", "n_t", "L0 mm", "L_c mm", "rate N/mm", "mass g",
                           "τ_k/τ_zul"});
  for (const auto& [f, max] : obj) head.push_back(f + (max ? " (max)" : " (min)"));
  std::vector<std::vector<std::string>> body;
  for (std::size_t k = 0; k < members.size() && k < limit; ++k) {
    const std::size_t i = members[k];
    const json& d = designs.at(i);
    const json ds = d.value("datasheet", json::object()), de = d.value("design", json::object());
    std::string mark;
    auto add = [&](bool on, const char* what) { if (on) mark += (mark.empty() ? "" : ", ") + std::string(what); };
    add(i == sel, "selected");
    add(i == run, "runner-up");
    add(is_id(knee) && knee.get<std::size_t>() == i, "knee");
    add(is_id(comp) && comp.get<std::size_t>() == i, "compromise");
    std::vector<std::string> row = {std::to_string(i), mark};
    if (vendor) {
      const json v = d.value("vendor", json::object());
      row.push_back(cell(de, "part").empty() ? cell(v, "part") : cell(de, "part"));
      row.push_back(cell(v, "price"));
    }
    for (const char* key : {"n", "material"}) row.push_back(cell(de, key, 6));
    for (const char* key : {"OD_mm", "ID_mm", "d_mm", "n_total", "L0_mm", "Lc_mm", "rate_N_per_mm", "mass_g",
                            "stress_utilisation"})
      row.push_back(cell(ds, key));
    for (const auto& [f, max] : obj) {
      const double v = figure_of(d, f);
      std::ostringstream s;
      s.precision(6);
      if (std::isfinite(v)) s << v; else s << "—";
      row.push_back(s.str());
    }
    body.push_back(row);
  }
  std::ostringstream h;
  h << "<p>The " << members.size() << " designs of the Pareto front"
    << (front.is_object() && front.contains("of") && front.at("of").is_string() ? " (" + escape(front.at("of").get<std::string>()) + ")" : "")
    << ", best first in the first objective, with their data-sheet columns (EN 15800 grade as the data sheet states; "
       "docs/RESULTS-FORMAT.md)"
    << (members.size() > limit ? "; the first " + std::to_string(limit) + " are shown, the results file holds all" : "")
    << ".</p>\n"
    << table(head, body);
  return h.str();
}

std::string datasheet_table(const json& design) {
  const json ds = design.value("datasheet", json::object());
  if (!ds.is_object() || ds.empty()) return "";
  const json tol = ds.value("tolerance", json::object());
  std::vector<std::vector<std::string>> body = {
      {"outside / inside / mean diameter OD, ID, D", cell(ds, "OD_mm") + " / " + cell(ds, "ID_mm") + " / " + cell(ds, "D_mm") + " mm"},
      {"wire diameter d", cell(ds, "d_mm") + " mm"},
      {"spring index w = D/d", cell(ds, "spring_index")},
      {"active / total coils", cell(ds, "n_active") + " / " + cell(ds, "n_total")},
      {"ends", cell(ds, "ends")},
      {"free length L0", cell(ds, "L0_mm") + " mm"},
      {"solid length L_c; L_n = L_c + S_a", cell(ds, "Lc_mm") + " mm; " + cell(ds, "Ln_mm") + " mm"},
      {"rate R = G d⁴ / (8 D³ n)", cell(ds, "rate_N_per_mm") + " N/mm"},
      {"force at solid length F_c", cell(ds, "Fc_N") + " N"},
      {"mass", cell(ds, "mass_g") + " g"},
      {"shear-stress utilisation τ_k/τ_zul (model k τ_eq/τ_zul)", cell(ds, "stress_utilisation") + " (" + cell(ds, "stress_utilisation_model") + ")"},
      {"solid-stress utilisation τ_kc/τ_c,zul", cell(ds, "solid_stress_utilisation")},
      {"tolerance grade the figures assume", cell(tol, "standard") + " grade " + cell(tol, "grade")},
  };
  const json ex = ds.value("extreme_poses", json::object());
  for (const char* k : {"longest", "shortest"})
    if (ex.is_object() && ex.contains(k))
      body.push_back({std::string(k) + " length in the workspace (force, pose y, θ)",
                      cell(ex.at(k), "length_mm") + " mm (" + cell(ex.at(k), "force_N") + " N; y = " + cell(ex.at(k), "y_mm") +
                          " mm, θ = " + cell(ex.at(k), "theta") + " rad)"});
  std::vector<std::vector<std::string>> line;
  for (const json& p : ds.value("force_deflection", json::array()))
    line.push_back({cell(p, "point"), cell(p, "length_mm"), cell(p, "force_N")});
  return table({"quantity", "value"}, body) + (line.empty() ? "" : "<p>Force–deflection line (straight spring):</p>\n" +
                                                                  table({"point", "length mm", "force N"}, line));
}

}  // namespace springopt::report_html
