#include "springopt/datasheet.hpp"

#include <cmath>
#include <sstream>

#include "springopt/io/json_util.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/io/values.hpp"

namespace springopt {
namespace {

const CheckResult* find_check(const Evaluation& e, const char* name) {
  for (const CheckResult& c : e.checks)
    if (c.name == name) return &c;
  return nullptr;
}

// value/limit of a check that was evaluated (pass or fail); NaN otherwise.
double utilisation(const Evaluation& e, const char* name) {
  const CheckResult* c = find_check(e, name);
  if (!c || c->status == CheckResult::Status::not_evaluable || !(c->limit > 0.0)) return Datasheet::kNaN;
  return c->value / c->limit;
}

int grade_of(const Problem& p) { return p.tolerances ? p.tolerances->grade : 2; }

}  // namespace

Datasheet datasheet(const Problem& p, const Evaluation& e) {
  const Spring& s = e.spring;
  Datasheet ds;
  ds.part = e.design.part;
  ds.d_mm = 2e3 * s.r;
  ds.D_mm = 2e3 * s.R;
  ds.OD_mm = 2e3 * (s.R + s.r);
  ds.ID_mm = 2e3 * (s.R - s.r);
  ds.spring_index = s.R / s.r;
  ds.n_active = s.n;
  ds.n_total = s.n + p.checks.end_coils;
  ds.ends = io::name_of(io::kEndTypes, p.checks.end_type);
  ds.L0_mm = 1e3 * s.H0;
  const double Lc = solid_length(s, p.checks);
  ds.Lc_mm = 1e3 * Lc;
  ds.Ln_mm = 1e3 * (Lc + minimum_gap_sum(s));
  const double k = axial_rate(s);  // [N/m]
  ds.rate_N_per_mm = 1e-3 * k;
  ds.Fc_N = Lc < s.H0 ? k * (s.H0 - Lc) : Datasheet::kNaN;
  const WorkspaceLoads& w = e.loads;
  if (w.samples > 0) {
    ds.L1_mm = 1e3 * w.max_axial_length, ds.L1_y_mm = 1e3 * w.max_axial_length_pose.y;
    ds.L1_theta = w.max_axial_length_pose.theta;
    ds.F1_N = k * (s.H0 - w.max_axial_length);
    ds.L2_mm = 1e3 * w.min_axial_length, ds.L2_y_mm = 1e3 * w.min_axial_length_pose.y;
    ds.L2_theta = w.min_axial_length_pose.theta;
    ds.F2_N = k * (s.H0 - w.min_axial_length);
    ds.F_max_model_N = w.max_axial_force, ds.F_max_y_mm = 1e3 * w.max_axial_force_pose.y;
    ds.F_max_theta = w.max_axial_force_pose.theta;
  }
  ds.mass_g = 1e3 * e.mass;
  ds.stress_utilisation = utilisation(e, "shear_stress_en");
  ds.stress_utilisation_model = utilisation(e, "shear_stress_model");
  ds.solid_stress_utilisation = utilisation(e, "solid_stress");
  ds.tolerance_grade = grade_of(p);
  ds.tolerance_note =
      "the figures are computed at the nominal dimensions; EN 15800 grade " + std::to_string(ds.tolerance_grade) +
      " is the tolerance class they assume for D, L0 and the rate" +
      (ds.tolerance_grade == 2 ? " (the default: the problem declares no /tolerances/grade)" : " (/tolerances/grade)");
  return ds;
}

nlohmann::json to_json(const Datasheet& s) {
  nlohmann::json j;
  if (!s.part.empty()) j["part"] = s.part;
  j["d_mm"] = number_or_null(s.d_mm);
  j["D_mm"] = number_or_null(s.D_mm);
  j["OD_mm"] = number_or_null(s.OD_mm);
  j["ID_mm"] = number_or_null(s.ID_mm);
  j["spring_index"] = number_or_null(s.spring_index);
  j["n_active"] = whole_or_number(s.n_active);
  j["n_total"] = whole_or_number(s.n_total);
  j["ends"] = s.ends;
  j["L0_mm"] = number_or_null(s.L0_mm);
  j["Lc_mm"] = number_or_null(s.Lc_mm);
  j["Ln_mm"] = number_or_null(s.Ln_mm);
  j["rate_N_per_mm"] = number_or_null(s.rate_N_per_mm);
  j["Fc_N"] = number_or_null(s.Fc_N);
  j["extreme_poses"] = {
      {"longest", {{"length_mm", number_or_null(s.L1_mm)}, {"force_N", number_or_null(s.F1_N)}, {"y_mm", number_or_null(s.L1_y_mm)}, {"theta", number_or_null(s.L1_theta)}}},
      {"shortest", {{"length_mm", number_or_null(s.L2_mm)}, {"force_N", number_or_null(s.F2_N)}, {"y_mm", number_or_null(s.L2_y_mm)}, {"theta", number_or_null(s.L2_theta)}}},
      {"largest_model_force",
       {{"force_N", number_or_null(s.F_max_model_N)}, {"y_mm", number_or_null(s.F_max_y_mm)}, {"theta", number_or_null(s.F_max_theta)}}}};
  nlohmann::json line = nlohmann::json::array();
  const double k = s.rate_N_per_mm;
  auto point = [&](const char* name, double L) {
    if (std::isfinite(L)) line.push_back({{"point", name}, {"length_mm", L}, {"force_N", number_or_null(k * (s.L0_mm - L))}});
  };
  point("L0", s.L0_mm);
  point("L1", s.L1_mm);
  point("L2", s.L2_mm);
  point("Ln", s.Ln_mm);
  point("Lc", s.Lc_mm);
  j["force_deflection"] = line;
  j["mass_g"] = number_or_null(s.mass_g);
  j["stress_utilisation"] = number_or_null(s.stress_utilisation);
  j["stress_utilisation_model"] = number_or_null(s.stress_utilisation_model);
  j["solid_stress_utilisation"] = number_or_null(s.solid_stress_utilisation);
  j["tolerance"] = {{"standard", "EN 15800"}, {"grade", s.tolerance_grade}, {"note", s.tolerance_note}};
  return j;
}

std::vector<std::pair<std::string, std::string>> datasheet_rows(const nlohmann::json& j) {
  auto f = [&](const nlohmann::json& v, int prec = 4) {
    if (!v.is_number()) return std::string("—");
    std::ostringstream s;
    s.precision(prec);
    s << v.get<double>();
    return s.str();
  };
  auto at = [&](const char* k) { return j.contains(k) ? j.at(k) : nlohmann::json(); };
  std::vector<std::pair<std::string, std::string>> rows;
  if (j.contains("part")) rows.push_back({"part", j.at("part").get<std::string>()});
  rows.push_back({"OD / D / ID", f(at("OD_mm")) + " / " + f(at("D_mm")) + " / " + f(at("ID_mm")) + " mm"});
  rows.push_back({"wire d", f(at("d_mm")) + " mm (index w = " + f(at("spring_index")) + ")"});
  rows.push_back({"coils: active / total", f(at("n_active")) + " / " + f(at("n_total")) + " (" + j.value("ends", std::string("?")) + " ends)"});
  rows.push_back({"free length L0 / solid length L_c / L_n", f(at("L0_mm")) + " / " + f(at("Lc_mm")) + " / " + f(at("Ln_mm")) + " mm"});
  rows.push_back({"rate", f(at("rate_N_per_mm")) + " N/mm"});
  const nlohmann::json& ep = j.value("extreme_poses", nlohmann::json::object());
  for (const char* which : {"longest", "shortest"}) {
    const nlohmann::json& e = ep.value(which, nlohmann::json::object());
    rows.push_back({std::string(which == std::string("longest") ? "L1" : "L2") + " (" + which + " in the workspace)",
                    f(e.value("length_mm", nlohmann::json())) + " mm at " + f(e.value("force_N", nlohmann::json())) +
                        " N (y = " + f(e.value("y_mm", nlohmann::json())) + " mm, theta = " + f(e.value("theta", nlohmann::json()), 3) + " rad)"});
  }
  const nlohmann::json& mf = ep.value("largest_model_force", nlohmann::json::object());
  rows.push_back({"largest compression of the bent spring (model)",
                  f(mf.value("force_N", nlohmann::json())) + " N (y = " + f(mf.value("y_mm", nlohmann::json())) + " mm, theta = " +
                      f(mf.value("theta", nlohmann::json()), 3) + " rad)"});
  std::string line;
  for (const nlohmann::json& p : j.value("force_deflection", nlohmann::json::array()))
    line += (line.empty() ? "" : ", ") + p.value("point", std::string("?")) + " " + f(p.value("length_mm", nlohmann::json())) + " mm: " +
            f(p.value("force_N", nlohmann::json())) + " N";
  rows.push_back({"force–deflection line F = rate (L0 − L)", line});
  rows.push_back({"mass", f(at("mass_g")) + " g"});
  rows.push_back({"shear-stress utilisation (EN / model / at solid)",
                  f(at("stress_utilisation"), 3) + " / " + f(at("stress_utilisation_model"), 3) + " / " +
                      f(at("solid_stress_utilisation"), 3)});
  const nlohmann::json& t = j.value("tolerance", nlohmann::json::object());
  rows.push_back({"tolerance", t.value("standard", std::string("EN 15800")) + " grade " + f(t.value("grade", nlohmann::json()), 1) +
                                   ": " + t.value("note", std::string(""))});
  return rows;
}

}  // namespace springopt
