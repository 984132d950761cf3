#include "springopt/io/json_util.hpp"
#include "springopt/text.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "springopt/types.hpp"

namespace springopt {

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

nlohmann::json whole_or_number(double x) {
  if (std::isfinite(x) && std::floor(x) == x && std::abs(x) < 9007199254740992.0)
    return static_cast<std::int64_t>(x);
  return x;
}

std::string json_number_text(double x, bool whole_as_integer) {
  return (whole_as_integer ? whole_or_number(x) : nlohmann::json(x)).dump();
}

std::string json_quoted_text(const std::string& s) {
  std::string v = nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (v.size() > 80) v = v.substr(0, 77) + "...";
  return v;
}

std::string input_error_message(const std::string& where, const std::string& path,
                                const nlohmann::json& value, const std::string& rule) {
  // Invalid UTF-8 in a value (text given on the command line) is shown replaced, never
  // an escaped exception of the JSON library (found by fuzz_expect, issue 30).
  std::string v = value.is_discarded() ? std::string("(missing)") : value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (v.size() > 80) v = v.substr(0, 77) + "...";
  return where + ": " + (path.empty() ? std::string("/") : path) + ": value " + v + ": " + rule;
}

JsonObject::JsonObject(const nlohmann::json& j, std::string where, std::string path)
    : j_(j), where_(std::move(where)), path_(std::move(path)) {
  if (!j_.is_object()) fail_here("must be a JSON object");
}

void JsonObject::allow_only(std::initializer_list<const char*> allowed) const {
  allow_only(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void JsonObject::allow_only(const std::vector<std::string>& allowed) const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || it.key() == a;
    if (ok) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(input_error_message(where_, path_of(it.key().c_str()), it.value(),
                                         "unknown key \"" + it.key() + "\" (allowed: " + list + ")"));
  }
}

bool JsonObject::has(const char* key) const { return j_.contains(key) && !j_.at(key).is_null(); }

const nlohmann::json& JsonObject::at(const char* key) const {
  if (!j_.contains(key))
    throw InputError(input_error_message(where_, path_of(key), nlohmann::json(nlohmann::json::value_t::discarded),
                                         "required field is missing"));
  return j_.at(key);
}

JsonObject JsonObject::object(const char* key) const { return JsonObject(at(key), where_, path_of(key)); }

std::vector<JsonObject> JsonObject::objects(const char* key) const {
  const nlohmann::json& a = at(key);
  if (!a.is_array() || a.empty()) fail(key, "must be a non-empty array");
  std::vector<JsonObject> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.emplace_back(a[i], where_, path_of(key) + "/" + std::to_string(i));
  return out;
}

void JsonObject::fail(const char* key, const std::string& rule) const {
  const nlohmann::json v = j_.contains(key) ? j_.at(key) : nlohmann::json(nlohmann::json::value_t::discarded);
  throw InputError(input_error_message(where_, path_of(key), v, rule));
}

void JsonObject::fail_here(const std::string& rule) const {
  throw InputError(input_error_message(where_, path_, j_, rule));
}

double JsonObject::number(const char* key) const {
  const auto& v = at(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}
double JsonObject::number(const char* key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
double JsonObject::positive(const char* key) const {
  const double x = number(key);
  if (!(x > 0.0)) fail(key, "must be > 0");
  return x;
}
double JsonObject::positive(const char* key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}
int JsonObject::integer(const char* key) const {
  const auto& v = at(key);
  if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
    fail(key, "must be an integer");
  const double x = v.get<double>();
  if (std::abs(x) > 1e9) fail(key, "must be an integer of magnitude below 1e9");
  return static_cast<int>(x);
}
int JsonObject::integer(const char* key, int fallback) const {
  return has(key) ? integer(key) : fallback;
}
std::string JsonObject::string(const char* key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}
std::string JsonObject::string(const char* key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}
std::string JsonObject::choice(const char* key, std::initializer_list<const char*> choices,
                               const std::string& fallback) const {
  if (!has(key)) return fallback;
  const std::string s = string(key);
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  }
  fail(key, "must be one of " + list);
}

nlohmann::json read_json_file(const std::string& file, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file + ": is a folder, not a JSON file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open file for reading");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_bytes)
    throw InputError(file + ": file of " + std::to_string(size) + " bytes: exceeds the limit of " +
                     std::to_string(max_bytes) + " bytes for a JSON input (docs/PROBLEM-FORMAT.md, Limits)");
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)  // a pipe or a file that grew while it was read
      throw InputError(file + ": more than " + std::to_string(max_bytes) +
                       " bytes: exceeds the limit for a JSON input (docs/PROBLEM-FORMAT.md, Limits)");
  }
  return parse_json_text(text, file);
}

}  // namespace springopt
