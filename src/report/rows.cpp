// The report's reading of a results file (rows.hpp).
#include "rows.hpp"

#include <cmath>
#include <sstream>


namespace springopt::report_detail {

Row row_of(const json& d, std::size_t id) {
  Row r;
  r.id = id;
  r.design = d.value("design", json::object());
  const json sp = d.value("spring", json::object());
  r.n = num(r.design, "n");
  r.material = num(r.design, "material");
  r.R = num(r.design, "R");
  r.r = num(r.design, "r");
  r.H0 = std::isfinite(num(sp, "H0")) ? num(sp, "H0") : num(r.design, "H0");
  r.E = num(sp, "E");
  r.G = num(sp, "G");
  r.A_w = num(d, "A_w");
  r.A_w_error = num(d, "A_w_error");
  r.A_xy = num(d, "A_xy");
  r.min_fJ = num(d, "min_fJ");
  if (d.contains("min_fJ_pose")) {
    r.fJ_y = num(d.at("min_fJ_pose"), "y");
    r.fJ_theta = num(d.at("min_fJ_pose"), "theta");
  }
  r.admissible = d.value("admissible", false);
  r.figures = d.value("figures", json::object());
  if (d.contains("checks") && d.at("checks").is_object() && !d.at("checks").empty()) r.checks = d.at("checks");
  return r;
}

std::vector<Row> rows_of(const json& designs) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < designs.size(); ++i) rows.push_back(row_of(designs.at(i), i));
  return rows;
}

double param(const Row& r, const std::string& name) {
  if (name == "n") return r.n;
  if (name == "material") return r.material;
  if (name == "R") return r.R;
  if (name == "r") return r.r;
  if (name == "H0") return r.H0;
  return kNaN;
}

std::string design_text(const Row& r) {
  std::ostringstream s;
  s << "n=" << fmt(r.n) << ", material " << fmt(r.material) << ", R=" << fmt(r.R) << " m, r=" << fmt(r.r) << " m";
  if (r.design.contains("H0")) s << ", H0=" << fmt(r.H0) << " m";
  if (r.design.contains("part") && r.design.at("part").is_string()) s << " (part " << r.design.at("part").get<std::string>() << ")";
  return s.str();
}

std::string material_text(const Row& r) {
  std::string s = "material " + fmt(r.material);
  if (std::isfinite(r.E) && std::isfinite(r.G)) s += " (E/G = " + fmt(r.E / 1e9, 4) + "/" + fmt(r.G / 1e9, 4) + " GPa)";
  return s;
}

std::string param_label(const std::string& p) {
  if (p == "n") return "n (active coils)";
  if (p == "material") return "material id";
  if (p == "R") return "R, mean coil radius [mm]";
  if (p == "r") return "r, wire radius [mm]";
  if (p == "H0") return "H_0, free height [mm]";
  return p;
}
bool is_length(const std::string& p) { return p == "R" || p == "r" || p == "H0"; }

std::string param_value_text(const std::string& p, double v, const std::vector<Row>& rows) {
  if (p == "material") {
    for (const Row& r : rows)
      if (r.material == v) return material_text(r);
    return "material " + fmt(v);
  }
  if (p == "n") return "n = " + fmt(v);
  return p + " = " + fmt(v * 1e3) + " mm";
}

std::string model_line(const json& results) {
  const json m = results.value("model", json::object());
  const json w = m.value("workspace", json::object());
  std::ostringstream s;
  s << "model: dx_form=" << m.value("dx_form", std::string("?")) << ", coil_integral=" << m.value("coil_integral", std::string("?"));
  if (m.value("coil_integral", std::string()) == "gauss_legendre") s << ", quadrature_nodes=" << m.value("quadrature_nodes", 0);
  s << ", ny=" << w.value("ny", 0) << ", ntheta=" << w.value("ntheta", 0) << ", tol=" << fmt(num(w, "area_rel_tol"))
    << ", max_depth=" << w.value("max_depth", 0);
  return s.str();
}

std::string problem_name(const json& results) {
  const json& p = results.at("problem");
  return p.is_object() && p.contains("name") && p.at("name").is_string() ? p.at("name").get<std::string>() : "(unnamed)";
}

std::optional<std::size_t> id_of(const json& j) {
  if (j.is_object() && j.contains("id") && j.at("id").is_number_unsigned()) return j.at("id").get<std::size_t>();
  if (j.is_number_unsigned()) return j.get<std::size_t>();
  return std::nullopt;
}

std::vector<std::size_t> ids_of(const json& j) {
  std::vector<std::size_t> v;
  if (j.is_array())
    for (const json& e : j)
      if (e.is_number_unsigned()) v.push_back(e.get<std::size_t>());
  return v;
}

Marks marks_of(const json& results) {
  Marks m;
  m.selected = id_of(results.at("selected"));
  if (results.contains("runner_up")) m.runner_up = id_of(results.at("runner_up"));
  if (results.contains("reference") && results.at("reference").is_object()) {
    m.reference = id_of(results.at("reference"));
    m.reference_label = results.at("reference").value("label", std::string("reference"));
    if (m.reference_label.empty()) m.reference_label = "reference";
  }
  m.optimal = ids_of(results.at("optimal_set"));
  m.front = ids_of(results.value("pareto_front", json::array()));
  return m;
}

double row_figure(const Row& r, const std::string& name) {
  if (r.figures.contains(name) && r.figures.at(name).is_number()) return r.figures.at(name).get<double>();
  return name == "A_w" ? r.A_w : name == "min_fJ" ? r.min_fJ : kNaN;
}

}  // namespace springopt::report_detail
