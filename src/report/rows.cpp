// The report's reading of a results file (rows.hpp).
#include "rows.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "springopt/figures.hpp"
#include "springopt/enum_names.hpp"


namespace springopt::report_detail {

Row row_of(const SearchOutcome& out, std::size_t id) {
  Row r;
  r.id = id;
  const Evaluation& e = out.evaluations.at(id);
  r.e = &e;
  r.n = e.design.n;
  r.material = e.design.material;
  r.R = e.design.R;
  r.r = e.design.r;
  r.H0 = e.spring.H0;
  r.E = e.spring.E;
  r.G = e.spring.G;
  r.A_w = e.workspace.A_w;
  r.A_w_error = e.workspace.A_w_error;
  r.A_xy = e.workspace.A_xy;
  r.min_fJ = e.workspace.min_fJ;
  r.fJ_y = e.workspace.min_fJ_pose.y;
  r.fJ_theta = e.workspace.min_fJ_pose.theta;
  r.admissible = id < out.admissible.size() && out.admissible[id];
  for (const CheckResult& c : e.checks) r.checks.push_back(&c);
  std::stable_sort(r.checks.begin(), r.checks.end(), [](const CheckResult* a, const CheckResult* b) { return a->name < b->name; });
  return r;
}

std::vector<Row> rows_of(const SearchOutcome& out) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < out.evaluations.size(); ++i) rows.push_back(row_of(out, i));
  return rows;
}

std::string status_name(CheckResult::Status s) { return io::name_of(io::kCheckStatuses, s); }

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
  if (r.e->design.H0) s << ", H0=" << fmt(r.H0) << " m";
  if (!r.e->design.part.empty()) s << " (part " << r.e->design.part << ")";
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

std::string model_line(const ModelOptions& m) {
  const WorkspaceOptions& w = m.workspace;
  std::ostringstream s;
  s << "model: dx_form=" << io::name_of(io::kDxForms, m.spring.dx_form)
    << ", coil_integral=" << io::name_of(io::kCoilIntegrals, m.spring.integral);
  if (m.spring.integral == CoilIntegral::gauss_legendre) s << ", quadrature_nodes=" << m.spring.quadrature_nodes;
  s << ", ny=" << w.ny << ", ntheta=" << w.ntheta << ", tol=" << fmt(w.area_rel_tol) << ", max_depth=" << w.max_depth;
  return s.str();
}

std::string problem_name(const Results& r) { return r.recorded.name.empty() ? "(unnamed)" : r.recorded.name; }

std::optional<std::size_t> selected_of(const SelectionResult& s) {
  std::optional<std::size_t> id;
  if (s.selected != SelectionResult::npos) id.emplace(s.selected);
  return id;
}

Marks marks_of(const SearchOutcome& out, std::optional<std::size_t> reference, const std::string& reference_label) {
  Marks m;
  m.selected = out.selected;
  m.runner_up = out.runner_up;
  m.reference = reference;
  if (reference) m.reference_label = reference_label.empty() ? "reference" : reference_label;
  m.optimal = out.optimal_set;
  m.front = out.pareto_front;
  return m;
}

double row_figure(const Row& r, const std::string& name) {
  const FigureDef* f = find_figure(name);
  return f ? f->value(*r.e) : kNaN;
}

// The unit of an axis in words: f_J's own (SI) for the stiffness indices, the list's
// currency for a price (the designs' currency when they agree), none for a ratio.
std::string axis_unit(const FigureDef* d, const std::vector<Row>& rows) {
  if (!d) return "?";
  const std::string u = d->unit;
  if (u == "f_J") return "SI";
  if (u == "1") return "";
  if (u != "currency") return u;
  std::string c;
  for (const Row& r : rows)
    if (r.e->design.vendor && !r.e->design.vendor->currency.empty()) {
      if (!c.empty() && c != r.e->design.vendor->currency) return "the list's currency";
      c = r.e->design.vendor->currency;
    }
  return c.empty() ? "the list's currency" : c;
}

}  // namespace springopt::report_detail
