// The collector of broken rules behind every `valid` member (src/valid.cpp for the physics
// option structs, src/search/ for the search's (RunOptions in valid.cpp, each strategy's
// settings in its file), stock_list.cpp for StockListOptions), in the way of
// Ceres' Solver::Options::IsValid: one rule per field, the first broken one kept as
// "FIELD: RULE (value V)". Private to the libraries.
#pragma once

#include <sstream>
#include <string>

namespace springopt::valid_detail {


// Collects the first broken rule: "FIELD: RULE (value V)".
class Rules {
 public:
  explicit Rules(std::string* why) : why_(why) {}
  // Requires lo <= v <= hi (NaN fails).
  Rules& in(const char* field, double v, double lo, double hi, const char* unit = "") {
    if (!(v >= lo && v <= hi)) fail(field, v, "must be in [" + g(lo) + ", " + g(hi) + "]" + (*unit ? " " + std::string(unit) : ""));
    return *this;
  }
  Rules& that(bool ok, const char* field, double v, const std::string& rule) {
    if (!ok) fail(field, v, rule);
    return *this;
  }
  bool ok() const { return ok_; }

 private:
  static std::string g(double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
  }
  void fail(const char* field, double v, const std::string& rule) {
    if (!ok_) return;  // keep the first
    ok_ = false;
    if (why_) *why_ = std::string(field) + ": " + rule + " (value " + g(v) + ")";
  }
  std::string* why_;
  bool ok_ = true;
};


}  // namespace springopt::valid_detail
