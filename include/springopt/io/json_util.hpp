// Strict reading of JSON documents with error messages that name the source, the JSON
// path, the value and the rule (docs/STYLE.md, rule 5), and atomic writing of output files.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/output_file.hpp"  // write_file_atomically

namespace springopt {

/// A view of one JSON object while it is validated: knows its source and JSON pointer
/// path, checks that every key is known, and reads typed fields with rules.
class JsonObject {
 public:
  /// Throws InputError if `j` is not an object.
  JsonObject(const nlohmann::json& j, std::string where, std::string path);

  /// Rejects any key not in `allowed` (message lists the allowed keys).
  void allow_only(std::initializer_list<const char*> allowed) const;
  void allow_only(const std::vector<std::string>& allowed) const;

  bool has(const char* key) const;
  const nlohmann::json& at(const char* key) const;  ///< required; throws if missing
  std::string path_of(const char* key) const { return path_ + "/" + key; }
  const std::string& where() const { return where_; }
  const std::string& path() const { return path_; }

  /// Sub-object (required).
  JsonObject object(const char* key) const;
  /// The objects of a required non-empty array, each at PATH/KEY/i (fails "must be a
  /// non-empty array" otherwise, and names the element that is not an object).
  std::vector<JsonObject> objects(const char* key) const;

  double number(const char* key) const;                       ///< required, finite
  double number(const char* key, double fallback) const;      ///< optional
  double positive(const char* key) const;                     ///< required, > 0
  double positive(const char* key, double fallback) const;
  int integer(const char* key) const;                         ///< required, integral
  int integer(const char* key, int fallback) const;
  std::string string(const char* key) const;
  std::string string(const char* key, const std::string& fallback) const;
  /// One of `choices`.
  std::string choice(const char* key, std::initializer_list<const char*> choices,
                     const std::string& fallback) const;

  /// Throws InputError "WHERE: PATH/KEY: value V: RULE".
  [[noreturn]] void fail(const char* key, const std::string& rule) const;
  [[noreturn]] void fail_here(const std::string& rule) const;

 private:
  const nlohmann::json& j_;
  std::string where_;
  std::string path_;
};

/// x as JSON: an integer when x is a whole number of magnitude below 2⁵³ (so whole coil
/// counts print as 10, not 10.0, as they did when n was an int), the number otherwise.
nlohmann::json whole_or_number(double x);

/// The array [to_json(x) for each x of xs]: the list form of a value type's writer.
template <class T>
nlohmann::json json_array_of(const std::vector<T>& xs) {
  nlohmann::json a = nlohmann::json::array();
  for (const T& x : xs) a.push_back(to_json(x));
  return a;
}
/// x as a JSON number when finite, else null (NaN, ±inf: "undefined" in the results).
nlohmann::json number_or_null(double x);

/// "WHERE: PATH: value V: RULE" — the one format of every input error.
std::string input_error_message(const std::string& where, const std::string& path,
                                const nlohmann::json& value, const std::string& rule);

/// Limits on every JSON input (reasons in docs/PROBLEM-FORMAT.md, "Limits"): the
/// deepest springopt document nests 8 levels, and a results file of a 100,000-row stock
/// list is about 150 MB.
constexpr int kMaxJsonDepth = 64;
constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t{256} << 20;  // 256 MiB

/// Parses JSON text strictly: syntax, nesting depth ≤ kMaxJsonDepth, no duplicate key in
/// any object, every number within the range of a double. Throws InputError
/// "WHERE: PATH: value V: RULE" (or "WHERE: malformed JSON: ..." with line and column).
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

/// Reads and parses a JSON file (as parse_json_text) of at most `max_bytes`; throws
/// InputError naming the file (and line/column for a syntax error).
nlohmann::json read_json_file(const std::string& file, std::uintmax_t max_bytes = kMaxJsonBytes);


}  // namespace springopt
