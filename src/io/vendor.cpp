// A stock-list part's vendor data in a results file (docs/RESULTS-FORMAT.md, a design's
// "vendor"): written and read back, a symmetric pair.
#include "springopt/io/vendor.hpp"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "springopt/io/json_util.hpp"
#include "springopt/types.hpp"

namespace springopt {
namespace {

nlohmann::json opt(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

}  // namespace

nlohmann::json to_json(const VendorData& v) {
  nlohmann::json cols = nlohmann::json::array();
  for (std::size_t i = 0; v.headers && i < v.cells.size(); ++i) cols.push_back({(*v.headers)[i], v.cells[i]});
  return {{"source", v.source},
          {"row", v.row},
          {"columns", cols},
          {"material_text", v.material_text},
          {"end_type", v.end_type},
          {"finish", v.finish},
          {"n_total", opt(v.n_total)},
          {"rate", opt(v.rate)},
          {"solid_length", opt(v.solid_length)},
          {"max_load", opt(v.max_load)},
          {"price", opt(v.price)},
          {"currency", v.currency},
          {"stock", opt(v.stock)},
          {"rate_tolerance", v.rate_tolerance}};
}

VendorData vendor_from_json(const nlohmann::json& j, const std::string& where) {
  const auto bad = [&](const std::string& key, const std::string& rule) {
    throw InputError(input_error_message(where, "/vendor/" + key, j.contains(key) ? j.at(key) : nlohmann::json(), rule));
  };
  if (!j.is_object()) throw InputError(input_error_message(where, "/vendor", j, "must be an object"));
  VendorData v;
  const auto text = [&](const char* key, std::string* out) {
    if (!j.contains(key)) return;
    if (!j.at(key).is_string()) bad(key, "must be a string");
    *out = j.at(key).get<std::string>();
  };
  const auto number = [&](const char* key, std::optional<double>* out) {
    if (!j.contains(key) || j.at(key).is_null()) return;
    if (!j.at(key).is_number()) bad(key, "must be a number or null");
    *out = j.at(key).get<double>();
  };
  text("source", &v.source);
  text("material_text", &v.material_text);
  text("end_type", &v.end_type);
  text("finish", &v.finish);
  text("currency", &v.currency);
  if (j.contains("row")) {
    if (!j.at("row").is_number_integer()) bad("row", "must be an integer");
    v.row = j.at("row").get<int>();
  }
  if (j.contains("columns")) {
    const nlohmann::json& c = j.at("columns");
    if (!c.is_array()) bad("columns", "must be an array of [header, text] pairs");
    std::vector<std::string> headers;
    for (const auto& p : c) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
        bad("columns", "must be an array of [header, text] pairs");
      headers.push_back(p[0].get<std::string>());
      v.cells.push_back(p[1].get<std::string>());
    }
    v.headers = std::make_shared<const std::vector<std::string>>(std::move(headers));
  }
  number("n_total", &v.n_total);
  number("rate", &v.rate);
  number("solid_length", &v.solid_length);
  number("max_load", &v.max_load);
  number("price", &v.price);
  number("stock", &v.stock);
  std::optional<double> tol;
  number("rate_tolerance", &tol);
  if (tol) v.rate_tolerance = *tol;
  return v;
}

}  // namespace springopt
