// The maker's checks' registry (check_table) and the tensile-strength lookup (manufacturing.hpp); their JSON
// forms (check results, the /checks options, the tensile-strength catalogue) are in
// src/io/manufacturing.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "manufacturing_detail.hpp"
#include "springopt/bounds.hpp"

namespace springopt {

using manufacturing_detail::format;
// ---- Results ---------------------------------------------------------------------------

// The check registry: one row per maker's check. The reason text (`rule`) is the rule in the
// words of docs/MANUFACTURABILITY.md (the limit's symbol, not its number, which differs from
// design to design); screening is how the coarse pass's value stands to the full one's
// (screen.hpp): a minimum over the feasible samples can only fall as samples are added, a
// maximum only rise.
const std::vector<CheckDef>& check_table() {
  using C = Check;
  using D = Dependence;
  static const std::vector<CheckDef> rows = {
      {C::spring_index_min, "spring_index_min", "1", ">=", D::exact, "w = D/d >= 4 (EN 15800)", "EN 15800 Table 1", false, false},
      {C::spring_index_max, "spring_index_max", "1", "<=", D::exact, "w = D/d <= 20 (EN 15800)", "EN 15800 Table 1", false, false},
      {C::wire_diameter_min, "wire_diameter_min", "m", ">=", D::exact, "d >= 0.07 mm (EN 15800)", "EN 15800 Table 1", false, false},
      {C::wire_diameter_max, "wire_diameter_max", "m", "<=", D::exact, "d <= 16 mm (EN 15800)", "EN 15800 Table 1", false, false},
      {C::mean_diameter_min, "mean_diameter_min", "m", ">=", D::exact, "D >= 0.63 mm (EN 15800)", "EN 15800 Table 1", false, false},
      {C::mean_diameter_max, "mean_diameter_max", "m", "<=", D::exact, "D <= 200 mm (EN 15800)", "EN 15800 Table 1", false, false},
      {C::free_length_max, "free_length_max", "m", "<=", D::exact, "L0 <= 630 mm (EN 15800)", "EN 15800 Table 1", false, false},
      {C::active_coils_min, "active_coils_min", "1", ">=", D::exact, "n >= 2 (EN 15800)", "EN 15800 Table 1", false, false},
      {C::solid_length, "solid_length", "m", "<", D::exact, "L_c < L0 (EN 13906-1 9.10)", "EN 13906-1 9.10", false, true},
      {C::pitch, "pitch", "m", ">", D::exact, "p > d", "none: geometry of the free spring (coils apart at L0)", false, false},
      {C::working_length_axial, "working_length_axial", "m", ">=", D::sample_min,  // smallest centre-line length
       "centre-line length >= L_n = L_c + S_a (EN 13906-1 9.9)", "EN 13906-1 9.9", false, false},
      {C::working_length_inner, "working_length_inner", "m", ">=", D::sample_min,  // smallest inner-side length
       "inner-side length >= L_n = L_c + S_a (EN 13906-1 9.9)", "EN 13906-1 9.9", false, true},
      {C::buckling, "buckling", "m", "<=", D::sample_max,  // L0 − smallest centre-line length
       "deflection <= s_K (EN 13906-1 9.14)", "EN 13906-1 9.14", true, false},
      {C::natural_frequency, "natural_frequency", "Hz", ">=", D::exact,
       "f_e >= min_natural_frequency (EN 13906-1 9.12)", "EN 13906-1 9.12", false, false},
      {C::shear_stress_en, "shear_stress_en", "Pa", "<=", D::sample_max,  // at the largest compression
       "tau_k <= 0.5 R_m (EN 13906-1 10.2)", "EN 13906-1 9.5 and 10.2", false, false},
      {C::shear_stress_model, "shear_stress_model", "Pa", "<=", D::sample_max,  // the largest model stress
       "k tau_eq <= 0.5 R_m (per-coil model)", "none: the per-coil model's stress against EN 13906-1 10.2's allowable", false, false},
      {C::solid_stress, "solid_stress", "Pa", "<=", D::exact, "tau_kc <= 0.56 R_m (EN 13906-1 10.1.1)", "EN 13906-1 10.1.1", false, true},
  };
  return rows;
}

const CheckDef& check_def(Check c) { return check_table().at(static_cast<std::size_t>(c)); }

const CheckDef* find_check_def(const std::string& name) {
  const auto& t = check_table();
  const auto it = std::find_if(t.begin(), t.end(), [&](const CheckDef& c) { return name == c.name; });
  return it == t.end() ? nullptr : &*it;
}

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const CheckDef& c : check_table()) out.push_back(c.name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& default_constraint_checks() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const CheckDef& c : check_table())
      if (c.default_constraint) out.push_back(c.name);
    return out;
  }();
  return names;
}

bool passes(const std::vector<CheckResult>& checks, const std::vector<std::string>& required) {
  bool ok = true;
  for (const std::string& r : required) {
    if (!find_check_def(r))
      throw std::invalid_argument("passes: unknown check name \"" + r + "\"");
    const auto it = std::find_if(checks.begin(), checks.end(), [&](const CheckResult& c) { return c.name == r; });
    if (it == checks.end()) throw std::invalid_argument("passes: check \"" + r + "\" is not among the results");
    ok = ok && it->status == CheckResult::Status::pass;
  }
  return ok;
}

// ---- Options ---------------------------------------------------------------------------

// ---- Tensile strength data -------------------------------------------------------------

const TensileEntry* TensileTable::find(int material_id) const {
  for (const TensileEntry& e : materials)
    if (e.material_id == material_id) return &e;
  return nullptr;
}

std::optional<TensileStrength> tensile_strength(const TensileEntry& e, double d, std::string* why) {
  const double x = d * 1e3;  // [mm]
  // Relative slack for diameters that arrive through m ↔ mm conversion (0.0015 m · 1000).
  const double eps = 1e-9 * std::max(1.0, x);
  auto say = [&](const std::string& s) { if (why) *why = s; };
  if (e.kind == TensileEntry::Kind::none) {
    say("no tensile-strength data for material " + std::to_string(e.material_id) + " (" + e.grade + ")");
    return std::nullopt;
  }
  if (e.kind == TensileEntry::Kind::points) {
    const auto& p = e.points;
    if (x < p.front().d_mm - eps || x > p.back().d_mm + eps) {
      say(format("d = %g mm outside the tabulated %g to %g mm of %s (no extrapolation)", x, p.front().d_mm,
                 p.back().d_mm, e.grade.c_str()));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(x - p[i].d_mm) <= eps) {
        say(format("%s: row d = %g mm", e.grade.c_str(), p[i].d_mm));
        return TensileStrength{p[i].Rm_min_MPa * 1e6, p[i].Rm_max_MPa * 1e6};
      }
    std::size_t i = 1;
    while (p[i].d_mm < x) ++i;
    const double u = (x - p[i - 1].d_mm) / (p[i].d_mm - p[i - 1].d_mm);
    say(format("%s: interpolated between rows d = %g and %g mm", e.grade.c_str(), p[i - 1].d_mm, p[i].d_mm));
    return TensileStrength{(p[i - 1].Rm_min_MPa + u * (p[i].Rm_min_MPa - p[i - 1].Rm_min_MPa)) * 1e6,
                           (p[i - 1].Rm_max_MPa + u * (p[i].Rm_max_MPa - p[i - 1].Rm_max_MPa)) * 1e6};
  }
  for (const auto& r : e.ranges)
    if (x >= r.d_lo_mm - eps && x <= r.d_hi_mm + eps) {
      say(format("%s: row %g <= d <= %g mm", e.grade.c_str(), r.d_lo_mm, r.d_hi_mm));
      return TensileStrength{r.Rm_min_MPa * 1e6, r.Rm_max_MPa * 1e6};
    }
  say(format("d = %g mm in no tabulated diameter range of %s", x, e.grade.c_str()));
  return std::nullopt;
}

}  // namespace springopt
