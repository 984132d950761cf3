#include "springopt/evaluate.hpp"

#include "springopt/json_util.hpp"
#include "springopt/vendor.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "springopt/figures.hpp"

namespace springopt {
namespace {


template <class M>
nlohmann::json rows(const M& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(number_or_null(m(i, j)));
    out.push_back(row);
  }
  return out;
}

}  // namespace

double spring_mass(const Problem& p, const Spring& s, int material_id, std::optional<double> n_total) {
  std::optional<double> rho;
  if (const Material* m = find_material(p.materials, material_id)) rho = m->density;
  if (!rho)
    if (const TensileEntry* t = p.tensile.find(material_id)) rho = t->density;
  if (!rho) return std::numeric_limits<double>::quiet_NaN();
  const double pi = 3.14159265358979323846, nt = n_total ? *n_total : s.n + p.checks.end_coils;
  return *rho * pi * s.r * s.r * 2.0 * pi * s.R * nt;
}

Evaluation evaluate_design(const Problem& p, const Design& d, const std::string& where) {
  Evaluation e;
  e.design = d;
  e.spring = make_spring(p, d, where);
  const auto t0 = std::chrono::steady_clock::now();
  e.workspace = analyse_workspace(p.joint, e.spring, p.limits, p.model.spring, p.model.workspace,
                                  make_loads_observer(e.spring, &e.loads));
  e.checks = spring_checks(e.spring, d.material, maker_options_for(d, p.checks), p.tensile, e.loads, d.Rm);
  if (p.tolerances)
    e.tolerance = tolerance_intervals(p.joint, p.limits, p.model.spring, p.model.workspace, e.spring, e.workspace, *p.tolerances);
  const int nt = p.model.workspace.ntheta + p.model.workspace.ntheta % 2;
  if (!p.model.workspace.coarse)  // the coarse pass of screening leaves the stats out (screen.hpp)
    e.stats = workspace_stats(p.joint, e.spring, p.limits, p.model.spring, p.model.workspace.ny, std::max(nt, 2));
  e.mass = spring_mass(p, e.spring, d.material, d.vendor ? d.vendor->n_total : std::nullopt);
  e.vendor_checks = vendor_checks(d, e.spring, p.checks);
  e.timing_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

nlohmann::json to_json(const Evaluation& e) {
  const WorkspaceResult& w = e.workspace;
  nlohmann::json j;
  j["design"] = to_json(e.design);
  j["spring"] = {{"n", whole_or_number(e.spring.n)}, {"R", e.spring.R}, {"r", e.spring.r},
                 {"E", e.spring.E}, {"G", e.spring.G}, {"H0", e.spring.H0}};
  j["A_w"] = w.A_w;
  j["A_w_error"] = w.A_w_error;
  j["A_xy"] = w.A_xy;
  j["A_xy_error"] = w.A_xy_error;
  j["min_fJ"] = number_or_null(w.min_fJ);
  j["min_fJ_pose"] = {{"y", number_or_null(w.min_fJ_pose.y)},
                      {"theta", number_or_null(w.min_fJ_pose.theta)}};
  j["poses_evaluated"] = w.poses_evaluated;
  j["feasible_samples"] = w.feasible_samples;
  j["refinement"] = {{"limit", w.refinement_limit()},
                     {"A_w_tol", w.A_w_tol},
                     {"y_root_tol", w.y_root_tol},
                     {"sections", w.sections_evaluated},
                     {"panels", {w.panels_at_tolerance, w.panels_at_floor, w.panels_at_depth, w.panels_at_budget}}};
  j["extremes"] = {{"y_feasible_min", number_or_null(w.y_feasible_min)},
                   {"max_compression_force", number_or_null(w.max_compression_force)},
                   {"max_tension", number_or_null(w.max_tension)}};
  j["loads"] = to_json(e.loads);
  j["checks"] = to_json(e.checks);
  if (e.tolerance) j["tolerance"] = to_json(*e.tolerance);
  if (!e.vendor_checks.empty()) j["vendor_checks"] = to_json(e.vendor_checks);
  j["timing_s"] = e.timing_s;
  nlohmann::json figs = nlohmann::json::object(), errs = nlohmann::json::object();
  for (const FigureDef& f : figure_table()) {
    figs[f.name] = number_or_null(f.value(e));
    if (f.error) errs[f.name] = number_or_null(f.error(e));
  }
  j["figures"] = figs;
  j["figure_errors"] = errs;
  return j;
}

nlohmann::json pose_to_json(const PoseMechanics& pm, Reason reason) {
  nlohmann::json j;
  j["y"] = pm.kin.pose.y;
  j["theta"] = pm.kin.pose.theta;
  j["x"] = pm.kin.x;
  j["l"] = {pm.kin.l[0], pm.kin.l[1]};
  j["T"] = {number_or_null(pm.T.x()), number_or_null(pm.T.y())};
  j["singular"] = pm.kin.singular;
  j["spring_force"] = {{"f_y", pm.f.x()}, {"f_x", pm.f.y()}, {"m", pm.f.z()}};
  j["Kp"] = rows(pm.Kp);
  j["K"] = rows(pm.K);
  j["f"] = pm.spring.f;
  j["k_t"] = pm.spring.k_t;
  j["k_r"] = pm.spring.k_r;
  j["KJ"] = pm.has_joint_stiffness ? rows(pm.KJ) : nlohmann::json();
  j["fJ"] = pm.has_joint_stiffness ? number_or_null(pm.joint.f) : nlohmann::json();
  j["k_Jt"] = pm.has_joint_stiffness ? number_or_null(pm.joint.k_t) : nlohmann::json();
  j["k_Jr"] = pm.has_joint_stiffness ? number_or_null(pm.joint.k_r) : nlohmann::json();
  j["feasible"] = reason == Reason::feasible;
  j["reason"] = to_string(reason);
  return j;
}

}  // namespace springopt
