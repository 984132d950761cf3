// Strict JSON text parsing: a SAX pre-pass (nlohmann's parser is iterative, so the pass
// itself needs no stack) rejects what a DOM parse would accept silently or turn into an
// unclear failure later: nesting too deep for the recursive copy, comparison and dump of
// the DOM; a duplicate key (the last value would win without a word); a number beyond
// the range of a double (1e999). Only a document that passes is parsed into a DOM.
#include <string>
#include <unordered_set>
#include <vector>

#include "springopt/io/json_util.hpp"
#include "springopt/types.hpp"

namespace springopt {
namespace {

using json = nlohmann::json;

std::string pointer_token(const std::string& key) {  // RFC 6901 escaping
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

class StrictChecker final : public nlohmann::json_sax<json> {
 public:
  explicit StrictChecker(std::string where) : where_(std::move(where)) {}

  bool null() override { return value("null"); }
  bool boolean(bool b) override { return value(b ? "true" : "false"); }
  bool number_integer(number_integer_t v) override { return value(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return value(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return value(s); }
  bool string(string_t& s) override { return value(json(s).dump(-1, ' ', false, json::error_handler_t::replace)); }
  bool binary(binary_t&) override { return value("(binary)"); }

  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) duplicate_ = true;  // reported with the value that follows
    return true;
  }

  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& ex) override {
    if (ex.id == 406) {  // out_of_range: number overflow
      begin_value(token);
      fail(token, "number out of the range of a double (magnitude above 1.8e308)");
    }
    throw InputError(where_ + ": malformed JSON: " + ex.what() +
                     (frames_.empty() ? std::string() : " (inside " + path() + ")"));
  }

 private:
  struct Frame {
    bool object = false;
    std::string key;                      // the current key (objects)
    std::size_t count = 0;                // elements seen so far (arrays)
    std::unordered_set<std::string> keys;  // keys seen so far (objects)
  };

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_)
      p += "/" + (f.object ? pointer_token(f.key) : std::to_string(f.count == 0 ? 0 : f.count - 1));
    return p;
  }

  // A value (scalar or container) begins in the innermost frame.
  void begin_value(const std::string& shown) {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (!f.object) ++f.count;
    if (duplicate_) {
      duplicate_ = false;
      fail(shown, "duplicate key \"" + f.key + "\" (each key at most once in an object: a later value would silently replace the earlier)");
    }
  }

  bool value(const std::string& shown) {
    begin_value(shown);
    return true;
  }

  bool open(bool object) {
    begin_value(object ? "{...}" : "[...]");
    if (static_cast<int>(frames_.size()) >= kMaxJsonDepth)
      fail(object ? "{...}" : "[...]", "nested deeper than " + std::to_string(kMaxJsonDepth) +
                                           " levels of arrays and objects (the limit of every JSON input)");
    frames_.push_back(Frame{object, {}, 0, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  [[noreturn]] void fail(std::string shown, const std::string& rule) const {
    if (shown.size() > 80) shown = shown.substr(0, 77) + "...";
    std::string p = path();
    if (p.size() > 200) p = p.substr(0, 100) + "/.../" + p.substr(p.size() - 60);
    throw InputError(where_ + ": " + (p.empty() ? std::string("/") : p) + ": value " + shown + ": " + rule);
  }

  std::string where_;
  std::vector<Frame> frames_;
  bool duplicate_ = false;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& where) {
  StrictChecker checker(where);
  json::sax_parse(text, &checker);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // not reached for text the checker passed
    throw InputError(where + ": malformed JSON: " + e.what());
  }
}

}  // namespace springopt
