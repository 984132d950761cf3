// The design's checks against its problem and the spring it builds (the problem's JSON
// reading is in src/io/problem.cpp).
#include "springopt/problem.hpp"
#include "springopt/work_budget.hpp"

#include <cmath>
#include <string>

#include "springopt/bounds.hpp"
#include "springopt/text.hpp"
#include "springopt/types.hpp"

namespace springopt {
namespace {

/// The value of design key `key` as a file spells it (n whole as an integer).
std::string design_value_text(const Design& d, const std::string& key) {
  if (key == "n") return json_number_text(d.n, true);
  if (key == "material") return std::to_string(d.material);
  if (key == "R") return json_number_text(d.R);
  if (key == "r") return json_number_text(d.r);
  return json_number_text(d.H0.value_or(0.0));
}

}  // namespace

DesignViolation design_violation(const Problem& p, const Design& d) {
  if (!(d.n >= 1.0) || !std::isfinite(d.n)) return {"n", "must be >= 1 (active coils)"};
  if (!(d.R > 0.0)) return {"R", "must be > 0"};
  if (!(d.r > 0.0)) return {"r", "must be > 0"};
  if (!(d.r < d.R))
    return {"r", "must be < R = " + json_number_text(d.R) + " (the wire radius must be below the mean coil radius)"};
  if (d.H0 && !(*d.H0 > 0.0)) return {"H0", "must be > 0"};
  if (const auto v = bounds::spring_violation(d.n, d.R, d.r, d.H0.value_or(p.free_height))) {
    static const char* const keys[] = {"n", "R", "r", "H0"};
    for (const char* k : keys)
      if (v.key == k) return {k, v.rule};
  }
  if (!find_material(p.materials, d.material)) {
    std::string ids;
    for (const Material& m : p.materials) ids += (ids.empty() ? "" : ", ") + std::to_string(m.id);
    return {"material", "unknown material id " + std::to_string(d.material) + " (known ids: " + ids + ")"};
  }
  return {nullptr, ""};
}

Spring make_spring(const Problem& p, const Design& d, const std::string& where) {
  const auto [key, rule] = design_violation(p, d);
  if (key) throw InputError(where + ": " + key + "=" + design_value_text(d, key) + ": " + rule);
  const Material& m = *find_material(p.materials, d.material);
  Spring s;
  s.n = d.n;
  s.R = d.R;
  s.r = d.r;
  s.E = m.E;
  s.G = m.G;
  s.H0 = d.H0.value_or(p.free_height);
  // Bounded work (work_budget.hpp): refused here, with the design named, before any work.
  if (const std::string rule = work_rule(p.model.spring, p.model.workspace, s.n); !rule.empty())
    throw InputError(where + ": n=" + design_value_text(d, "n") + ": " + rule);
  return s;
}

bool ModelOptions::valid(std::string* why) const {
  std::string w;
  if (!spring.valid(&w)) {
    if (why) *why = "spring: " + w;
    return false;
  }
  if (!workspace.valid(&w)) {
    if (why) *why = "workspace: " + w;
    return false;
  }
  return true;
}

}  // namespace springopt
