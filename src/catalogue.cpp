#include "springopt/catalogue.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <iterator>
#include <stdexcept>

#include "springopt/text.hpp"
#include "springopt/types.hpp"

namespace springopt {
namespace {

// ---- CSV ----------------------------------------------------------------------------------

/// Quoted form of a value for messages, as JSON, cut at 80 characters like input_error_message.
std::string shown(const std::string& s) { return json_quoted_text(s); }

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
