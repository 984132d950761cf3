#include "springopt/units.hpp"
#include "springopt/text.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

namespace springopt {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// A length in the unit a designer reads best: mm below 1 m, m above.
std::string length_text(double metres) { return metres < 1.0 ? g6(metres * 1000.0) + " mm" : g6(metres) + " m"; }

}  // namespace

std::optional<double> unit_factor(UnitKind kind, std::string_view unit) {
  const std::string u = lower(unit);
  switch (kind) {
    case UnitKind::length:
      if (u == "mm") return 1e-3;
      if (u == "cm") return 1e-2;
      if (u == "m") return 1.0;
      if (u == "in" || u == "inch" || u == "\"") return 0.0254;
      break;
    case UnitKind::rate:
      if (u == "n/mm") return 1e3;
      if (u == "n/m") return 1.0;
      if (u == "lbf/in" || u == "lb/in") return 4.4482216152605 / 0.0254;
      break;
    case UnitKind::force:
      if (u == "n") return 1.0;
      if (u == "lbf" || u == "lb") return 4.4482216152605;
      break;
    case UnitKind::stress:
      if (u == "mpa" || u == "n/mm2" || u == "n/mm\xC2\xB2" || u == "n/mm^2") return 1e6;
      break;
  }
  return std::nullopt;
}

double to_si(double value, double factor) {
  if (factor < 1.0) {
    const double k = std::round(1.0 / factor);
    if (std::abs(1.0 / factor - k) < 1e-6 * k) return value / k;
  }
  return value * factor;
}

const char* unit_names(UnitKind kind) {
  switch (kind) {
    case UnitKind::length: return "mm, cm, m, in";
    case UnitKind::rate: return "N/mm, N/m, lbf/in";
    case UnitKind::force: return "N, lbf";
    case UnitKind::stress: return "MPa, N/mm2";
  }
  return "";
}

DimensionRange plausible_range(Dimension d) {
  // Wire: EN 10270 covers cold-drawn spring wire of 0.05-20 mm; hot-coiled springs are
  // wound from bar up to about 80 mm. Coils: a spring index D/d of at least 4 on the finest
  // wire gives D >= 0.2 mm; 1 m covers the largest industrial compression springs. Free
  // length: from 0.5 mm to 5 m. A mm/m slip moves a value by a factor 1000, outside these.
  switch (d) {
    case Dimension::wire_diameter: return {0.05e-3, 80e-3, "wire diameter"};
    case Dimension::coil_diameter: return {0.2e-3, 1.0, "coil diameter"};
    case Dimension::free_length: return {0.5e-3, 5.0, "length"};
  }
  return {0, 0, ""};
}

std::string implausible(Dimension d, double metres, double as_written, const std::string& unit, bool halved) {
  DimensionRange r = plausible_range(d);
  const double k = halved ? 0.5 : 1.0;
  const double lo = r.lo * k, hi = r.hi * k;
  if (metres >= lo && metres <= hi) return "";
  std::string what = std::string(halved ? "radius (half a " : "") + r.name + (halved ? ")" : "");
  std::string rule = "implausible " + what + ": " + length_text(metres) + " (plausible: " + length_text(lo) +
                     " to " + length_text(hi) + ")";
  const std::string u = lower(unit);
  // The unit the value was probably meant in: the first alternative that lands in range.
  const char* alternatives[] = {"mm", "m", "in"};
  for (const char* alt : alternatives) {
    if (u == alt) continue;
    const double m = as_written * *unit_factor(UnitKind::length, alt);
    if (m >= lo && m <= hi)
      return rule + "; likely a unit slip: read as " + g6(as_written) + " " + alt + " it is plausible (" +
             length_text(m) + ")";
  }
  return rule;
}

}  // namespace springopt
