#include "springopt/catalogue.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <stdexcept>

#include "springopt/io/json_util.hpp"
#include "springopt/types.hpp"
#include "springopt/io/values.hpp"

namespace springopt {
namespace {

using nlohmann::json;

// ---- Series -------------------------------------------------------------------------------

/// The array at `key` (required unless `optional`), non-empty; each element checked by
/// `read` (which returns the value or an error rule) and compared for duplicates.
template <class T, class Read>
std::vector<T> value_list(const JsonObject& o, const char* key, bool optional, Read read) {
  std::vector<T> out;
  if (optional && !o.has(key)) return out;
  const json& a = o.at(key);
  if (!a.is_array()) o.fail(key, "must be a JSON array of values");
  if (a.empty()) o.fail(key, "must list at least one value");
  const std::string base = o.path_of(key);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string at = base + "/" + std::to_string(i);
    T v{};
    const std::string rule = read(a[i], &v);
    if (!rule.empty()) throw InputError(input_error_message(o.where(), at, a[i], rule));
    for (std::size_t k = 0; k < out.size(); ++k)
      if (out[k] == v)
        throw InputError(input_error_message(o.where(), at, a[i],
                                             "duplicate value (already at " + base + "/" + std::to_string(k) + ")"));
    out.push_back(v);
  }
  return out;
}

/// Integral JSON number of magnitude ≤ 1e9 (as JsonObject::integer), at least `min`.
auto read_integer(int min, const char* min_rule) {
  return [min, min_rule](const json& v, int* out) -> std::string {
    if (!v.is_number()) return "must be an integer";
    const double x = v.get<double>();
    if (!v.is_number_integer() && std::floor(x) != x) return "must be an integer";
    if (std::abs(x) > 1e9) return "must be an integer of magnitude below 1e9";
    *out = static_cast<int>(x);
    if (*out < min) return min_rule;
    return "";
  };
}

std::string read_positive(const json& v, double* out) {
  if (!v.is_number()) return "must be a number";
  *out = v.get<double>();
  if (!std::isfinite(*out)) return "must be finite";
  if (!(*out > 0.0)) return "must be > 0";
  return "";
}

// ---- CSV ----------------------------------------------------------------------------------

/// Quoted form of a value for messages, as JSON, cut at 80 characters like input_error_message.
std::string shown(const std::string& s) {
  std::string v = json(s).dump(-1, ' ', false, json::error_handler_t::replace);
  if (v.size() > 80) v = v.substr(0, 77) + "...";
  return v;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string csv_field(const std::string& s) {
  const bool quote = s.find_first_of(",\"\r\n") != std::string::npos ||
                     (!s.empty() && (is_blank(s.front()) || is_blank(s.back()) || s.front() == '#'));
  if (!quote) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string shortest(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

}  // namespace

// ---- Series -------------------------------------------------------------------------------

Series parse_series(const nlohmann::json& j, const std::string& where, const std::string& path) {
  const JsonObject o(j, where, path);
  o.allow_only({"format", "description", "source", "n", "material", "R", "r", "H0"});
  if (o.has("format") && o.string("format") != "springopt-series/1") o.fail("format", "must be \"springopt-series/1\"");
  Series s;
  s.description = o.string("description", "");
  s.source = o.string("source", "");
  s.n = value_list<int>(o, "n", false, read_integer(1, "must be >= 1 (active coils)"));
  s.material = value_list<int>(o, "material", false, read_integer(-1000000000, ""));
  s.R = value_list<double>(o, "R", false, read_positive);
  s.r = value_list<double>(o, "r", false, read_positive);
  s.H0 = value_list<double>(o, "H0", true, read_positive);
  return s;
}

Series load_series(const std::string& file) {
  const json doc = read_json_file(file);
  const JsonObject o(doc, file, "");
  o.string("format");  // required in a file
  return parse_series(doc, file, "");
}

std::vector<Design> expand(const Series& s) {
  std::vector<Design> out;
  const std::vector<std::optional<double>> heights =
      s.H0.empty() ? std::vector<std::optional<double>>{std::nullopt}
                   : std::vector<std::optional<double>>(s.H0.begin(), s.H0.end());
  out.reserve(s.n.size() * s.material.size() * s.R.size() * s.r.size() * heights.size());
  for (int n : s.n)
    for (int m : s.material)
      for (double R : s.R)
        for (double r : s.r)
          for (const auto& H0 : heights) {
            Design d;
            d.n = n;
            d.material = m;
            d.R = R;
            d.r = r;
            d.H0 = H0;
            out.push_back(d);
          }
  return out;
}

void check_materials(const std::vector<Design>& designs, const std::vector<Material>& materials,
                     const std::string& where) {
  for (const Design& d : designs) {
    if (find_material(materials, d.material)) continue;
    std::string ids;
    for (const Material& m : materials) ids += (ids.empty() ? "" : ", ") + std::to_string(m.id);
    throw InputError(where + ": " + (d.part.empty() ? std::string() : "part " + shown(d.part) + ": ") +
                     "material=" + std::to_string(d.material) + ": unknown material id " +
                     std::to_string(d.material) + " (known ids: " + ids + ")");
  }
}

// ---- Stock lists --------------------------------------------------------------------------

std::vector<Design> designs_of(const std::vector<StockItem>& items) {
  std::vector<Design> out;
  out.reserve(items.size());
  for (const StockItem& it : items) {
    out.push_back(it.design);
    out.back().Rm = it.Rm;
  }
  return out;
}

std::string to_csv(const std::vector<StockItem>& items) {
  std::vector<std::string> vendor;
  for (const StockItem& it : items)
    for (const auto& [name, value] : it.vendor) {
      bool known = false;
      for (const auto& v : vendor) known = known || v == name;
      if (!known) vendor.push_back(name);
    }
  std::string out = "part_id,material_id,d_m,D_m,n,L0_m,Rm_MPa,end_type,n_total";
  for (const auto& v : vendor) out += "," + csv_field(v);
  out += "\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const StockItem& it = items[i];
    const Design& d = it.design;
    if (d.part.empty() || !d.H0)
      throw std::invalid_argument("to_csv: item " + std::to_string(i) + " needs a part id and H0");
    out += csv_field(d.part) + "," + std::to_string(d.material) + "," + shortest(2.0 * d.r) + "," +
           shortest(2.0 * d.R) + "," + shortest(d.n) + "," + shortest(*d.H0) + "," +
           (it.Rm ? shortest(*it.Rm / 1e6) : "") + "," + csv_field(it.end_type) + "," +
           (it.n_total ? shortest(*it.n_total) : "");
    for (const auto& v : vendor) {
      std::string value;
      for (const auto& [name, text] : it.vendor)
        if (name == v) value = text;
      out += "," + csv_field(value);
    }
    out += "\n";
  }
  return out;
}

}  // namespace springopt
