// The maker's checks' names and the tensile-strength lookup (manufacturing.hpp); their JSON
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

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names = {
      "spring_index_min",     "spring_index_max",     "wire_diameter_min", "wire_diameter_max",
      "mean_diameter_min",    "mean_diameter_max",    "free_length_max",   "active_coils_min",
      "solid_length",         "pitch",                "working_length_axial",
      "working_length_inner", "buckling",             "natural_frequency", "shear_stress_en",
      "shear_stress_model",   "solid_stress"};
  return names;
}

const std::vector<std::string>& default_constraint_checks() {
  static const std::vector<std::string> names = {"solid_length", "working_length_inner", "solid_stress"};
  return names;
}

bool passes(const std::vector<CheckResult>& checks, const std::vector<std::string>& required) {
  const auto& names = check_names();
  bool ok = true;
  for (const std::string& r : required) {
    if (std::find(names.begin(), names.end(), r) == names.end())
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
