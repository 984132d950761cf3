// The maker's checks' data at the edges: check names and their JSON, the /checks options
// of a problem, and the tensile-strength tables (manufacturing.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "manufacturing_detail.hpp"
#include "springopt/bounds.hpp"
#include "springopt/json_util.hpp"

namespace springopt {
namespace {

using namespace manufacturing_detail;

[[noreturn]] void fail_at(const std::string& where, const std::string& path, const nlohmann::json& v,
                          const std::string& rule) {
  throw InputError(input_error_message(where, path, v, rule));
}

}  // namespace

// ---- Results ---------------------------------------------------------------------------

const char* to_string(CheckResult::Status s) {
  switch (s) {
    case CheckResult::Status::pass: return "pass";
    case CheckResult::Status::fail: return "fail";
    case CheckResult::Status::not_evaluable: return "not_evaluable";
  }
  return "?";
}

const char* to_string(EndType e) { return e == EndType::closed ? "closed" : "closed_ground"; }

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names = {
      "spring_index_min",     "spring_index_max",     "wire_diameter_min", "wire_diameter_max",
      "mean_diameter_min",    "mean_diameter_max",    "free_length_max",   "active_coils_min",
      "solid_length",         "pitch",                "working_length_axial",
      "working_length_inner", "buckling",             "natural_frequency", "shear_stress_en",
      "shear_stress_model",   "solid_stress"};
  return names;
}

nlohmann::json to_json(const std::vector<CheckResult>& checks) {
  nlohmann::json j = nlohmann::json::object();
  for (const CheckResult& c : checks)
    j[c.name] = {{"value", number_or_null(c.value)}, {"limit", number_or_null(c.limit)},
                 {"unit", c.unit},                   {"relation", c.relation},
                 {"status", to_string(c.status)},    {"basis", c.basis},
                 {"advisory", c.advisory}};
  return j;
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

MakerOptions parse_maker_options(const nlohmann::json& j, const std::string& where, const std::string& path) {
  MakerOptions o;
  if (j.is_null()) return o;
  const JsonObject obj(j, where, path);
  obj.allow_only({"end_type", "end_coils", "seat_factor", "min_natural_frequency", "required", "tensile_catalog",
                  "default_constraints"});
  if (obj.has("default_constraints")) {
    if (!obj.at("default_constraints").is_boolean())
      obj.fail("default_constraints", "must be true or false (false switches off the default constraints: " +
                                          std::string("solid_length, working_length_inner, solid_stress)"));
    o.default_constraints = obj.at("default_constraints").get<bool>();
  }
  o.end_type = obj.choice("end_type", {"closed_ground", "closed"}, "closed_ground") == "closed" ? EndType::closed
                                                                                                : EndType::closed_ground;
  o.end_coils = obj.number("end_coils", 2.0);
  if (o.end_coils < 0.0 || o.end_coils > 100.0) obj.fail("end_coils", "must be between 0 and 100 (inactive end coils)");
  o.seat_factor = obj.positive("seat_factor", 0.5);
  if (o.seat_factor > 10.0) obj.fail("seat_factor", "must be at most 10 (EN 13906-1 seating coefficients are 0.5 to 2)");
  o.min_natural_frequency = obj.number("min_natural_frequency", 0.0);
  if (o.min_natural_frequency < 0.0) obj.fail("min_natural_frequency", "must be >= 0 (Hz)");
  o.tensile_catalog = obj.string("tensile_catalog", "");
  if (obj.has("required")) {
    const nlohmann::json& r = obj.at("required");
    if (!r.is_array()) obj.fail("required", "must be an array of check names");
    const auto& names = check_names();
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string p = obj.path_of("required") + "/" + std::to_string(i);
      if (!r[i].is_string()) fail_at(where, p, r[i], "must be a check name (string)");
      const std::string name = r[i].get<std::string>();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        fail_at(where, p, r[i], "unknown check name (known: " + list + ")");
      }
      if (std::find(o.required.begin(), o.required.end(), name) != o.required.end())
        fail_at(where, p, r[i], "listed twice");
      o.required.push_back(name);
    }
  }
  return o;
}

nlohmann::json to_json(const MakerOptions& o) {
  nlohmann::json j = {{"end_type", to_string(o.end_type)},
                      {"end_coils", o.end_coils},
                      {"seat_factor", o.seat_factor},
                      {"min_natural_frequency", o.min_natural_frequency},
                      {"required", o.required},
                      {"default_constraints", o.default_constraints}};
  if (!o.tensile_catalog.empty()) j["tensile_catalog"] = o.tensile_catalog;
  return j;
}

// ---- Tensile strength data -------------------------------------------------------------

const TensileEntry* TensileTable::find(int material_id) const {
  for (const TensileEntry& e : materials)
    if (e.material_id == material_id) return &e;
  return nullptr;
}

namespace {

// Reads a row of `count` positive numbers.
std::array<double, 4> read_row(const nlohmann::json& row, std::size_t count, const std::string& where,
                               const std::string& path, const char* shape) {
  if (!row.is_array() || row.size() != count) fail_at(where, path, row, std::string("must be an array ") + shape);
  std::array<double, 4> v{};
  for (std::size_t i = 0; i < count; ++i) {
    if (!row[i].is_number()) fail_at(where, path, row, std::string("must be an array of numbers ") + shape);
    v[i] = row[i].get<double>();
    if (!(v[i] > 0.0) || !std::isfinite(v[i])) fail_at(where, path, row, "entries must be finite and > 0");
  }
  return v;
}

// Rm_min and Rm_max [MPa] of a row within the material bounds (bounds.hpp).
void check_tensile(double lo_MPa, double hi_MPa, const std::string& where, const std::string& path,
                   const nlohmann::json& row) {
  for (const double v : {lo_MPa, hi_MPa})
    if (const std::string rule = bounds::tensile_strength_rule(v * 1e6); !rule.empty())
      fail_at(where, path, row, format("Rm %g MPa: ", v) + rule);
}

}  // namespace

TensileTable parse_tensile_strength(const nlohmann::json& doc, const std::string& where) {
  const JsonObject top(doc, where, "");
  top.allow_only({"format", "description", "materials"});
  if (top.string("format") != "springopt-tensile-strength/1")
    top.fail("format", "must be \"springopt-tensile-strength/1\"");
  TensileTable t;
  t.file = where;
  t.description = top.string("description", "");
  const nlohmann::json& arr = top.at("materials");
  if (!arr.is_array() || arr.empty()) top.fail("materials", "must be a non-empty array of material entries");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string path = "/materials/" + std::to_string(i);
    const JsonObject o(arr[i], where, path);
    o.allow_only({"material_id", "grade", "source", "density", "density_source", "Rm_MPa_vs_d_mm",
                  "Rm_MPa_by_d_range_mm", "notes", "Rm_lower_bound"});
    TensileEntry e;
    e.material_id = o.integer("material_id");
    if (e.material_id < 1) o.fail("material_id", "must be >= 1");
    if (t.find(e.material_id)) o.fail("material_id", "duplicate material_id");
    e.grade = o.string("grade");
    if (e.grade.empty()) o.fail("grade", "must not be empty");
    e.source = o.string("source");
    if (e.source.empty()) o.fail("source", "must not be empty (every number needs its source)");
    if (o.has("density")) e.density = o.positive("density");
    if (e.density)
      if (const std::string rule = bounds::density_rule(*e.density); !rule.empty()) o.fail("density", rule);
    e.density_source = o.string("density_source", "");
    if (e.density && e.density_source.empty())
      o.fail("density_source", "must name the source of a non-null density");
    e.notes = o.string("notes", "");
    if (o.has("Rm_lower_bound")) {
      const JsonObject lb = o.object("Rm_lower_bound");
      lb.allow_only({"material_id", "reason"});
      e.lower_bound_material_id = lb.integer("material_id");
      e.lower_bound_reason = lb.string("reason");
      if (e.lower_bound_material_id < 1 || e.lower_bound_material_id == e.material_id)
        lb.fail("material_id", "must be another entry's material_id");
      if (e.lower_bound_reason.empty()) lb.fail("reason", "must say why that grade bounds this one from below");
    }
    const bool has_points = o.has("Rm_MPa_vs_d_mm"), has_ranges = o.has("Rm_MPa_by_d_range_mm");
    if (has_points && has_ranges)
      o.fail("Rm_MPa_by_d_range_mm", "give either Rm_MPa_vs_d_mm or Rm_MPa_by_d_range_mm, not both");
    if (has_points) {
      const nlohmann::json& rows = o.at("Rm_MPa_vs_d_mm");
      if (!rows.is_array() || rows.empty())
        o.fail("Rm_MPa_vs_d_mm", "must be null or a non-empty array of [d_mm, Rm_min_MPa, Rm_max_MPa] rows");
      e.kind = TensileEntry::Kind::points;
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string rp = o.path_of("Rm_MPa_vs_d_mm") + "/" + std::to_string(r);
        const auto v = read_row(rows[r], 3, where, rp, "[d_mm, Rm_min_MPa, Rm_max_MPa]");
        if (v[1] > v[2]) fail_at(where, rp, rows[r], "Rm_min must not exceed Rm_max");
        check_tensile(v[1], v[2], where, rp, rows[r]);
        if (!e.points.empty() && !(v[0] > e.points.back().d_mm))
          fail_at(where, rp, rows[r], "diameters must increase strictly from row to row");
        e.points.push_back({v[0], v[1], v[2]});
      }
    }
    if (has_ranges) {
      const nlohmann::json& rows = o.at("Rm_MPa_by_d_range_mm");
      if (!rows.is_array() || rows.empty())
        o.fail("Rm_MPa_by_d_range_mm",
               "must be null or a non-empty array of [d_lo_mm, d_hi_mm, Rm_min_MPa, Rm_max_MPa] rows");
      e.kind = TensileEntry::Kind::ranges;
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string rp = o.path_of("Rm_MPa_by_d_range_mm") + "/" + std::to_string(r);
        const auto v = read_row(rows[r], 4, where, rp, "[d_lo_mm, d_hi_mm, Rm_min_MPa, Rm_max_MPa]");
        if (!(v[0] < v[1])) fail_at(where, rp, rows[r], "d_lo must be below d_hi");
        if (v[2] > v[3]) fail_at(where, rp, rows[r], "Rm_min must not exceed Rm_max");
        check_tensile(v[2], v[3], where, rp, rows[r]);
        if (!e.ranges.empty() && v[0] < e.ranges.back().d_hi_mm)
          fail_at(where, rp, rows[r], "ranges must increase and not overlap (d_lo below the previous d_hi)");
        e.ranges.push_back({v[0], v[1], v[2], v[3]});
      }
    }
    t.materials.push_back(std::move(e));
  }
  return t;
}

TensileTable load_tensile_strength(const std::string& file) {
  return parse_tensile_strength(read_json_file(file), file);
}

nlohmann::json to_json(const TensileTable& t) {
  nlohmann::json mats = nlohmann::json::array();
  for (const TensileEntry& e : t.materials) {
    nlohmann::json j = {{"material_id", e.material_id}, {"grade", e.grade}, {"source", e.source},
                        {"density", e.density ? nlohmann::json(*e.density) : nlohmann::json(nullptr)},
                        {"density_source", e.density_source}};
    if (e.kind == TensileEntry::Kind::points) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& p : e.points) rows.push_back({p.d_mm, p.Rm_min_MPa, p.Rm_max_MPa});
      j["Rm_MPa_vs_d_mm"] = rows;
    } else if (e.kind == TensileEntry::Kind::ranges) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& r : e.ranges) rows.push_back({r.d_lo_mm, r.d_hi_mm, r.Rm_min_MPa, r.Rm_max_MPa});
      j["Rm_MPa_by_d_range_mm"] = rows;
    } else {
      j["Rm_MPa_vs_d_mm"] = nullptr;
    }
    j["notes"] = e.notes;
    if (e.lower_bound_material_id)
      j["Rm_lower_bound"] = {{"material_id", e.lower_bound_material_id}, {"reason", e.lower_bound_reason}};
    mats.push_back(j);
  }
  return {{"format", "springopt-tensile-strength/1"}, {"description", t.description}, {"materials", mats}};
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
