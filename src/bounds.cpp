#include "springopt/bounds.hpp"

#include <cstdio>

namespace springopt::bounds {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

constexpr const char* kSpringReason = "EN 15800's scope widened ten-fold; docs/PROBLEM-FORMAT.md, Bounds";

}  // namespace

std::string range_rule(double v, double lo, double hi, const char* unit, const char* reason) {
  if (v >= lo && v <= hi) return "";
  return "must be in [" + g(lo) + ", " + g(hi) + "]" + (*unit ? std::string(" ") + unit : "") + " (" + reason + ")";
}

std::string coils_rule(double n) {
  return range_rule(n, kCoilsMin, kCoilsMax, "active coils", "EN 15800: L0 <= 630 mm holds at most 9000 coils of its thinnest wire");
}

Violation spring_violation(double n, double R, double r, double H0) {
  if (auto rule = coils_rule(n); !rule.empty()) return {"n", rule};
  if (auto rule = range_rule(r, kWireRadiusMin, kWireRadiusMax, "m", kSpringReason); !rule.empty()) return {"r", rule};
  if (auto rule = range_rule(R, kCoilRadiusMin, kCoilRadiusMax, "m", kSpringReason); !rule.empty()) return {"R", rule};
  if (!(H0 > 0.0 && H0 <= kFreeHeightMax))
    return {"H0", "must be in (0, " + g(kFreeHeightMax) + "] m (" + kSpringReason + ")"};
  if (!(R <= kIndexMax * r))
    return {"R", "spring index R/r = " + g(R / r) + " must be <= " + g(kIndexMax) + " (" + kSpringReason + ")"};
  if (!(n * 2.0 * r < H0))
    return {"n", "n·2r = " + g(n * 2.0 * r) + " m must be < H0 = " + g(H0) +
                     " m (the active coils pressed solid must be shorter than the free height)"};
  return {};
}

std::string modulus_rule(double E) {
  return range_rule(E, kModulusMin, kModulusMax, "Pa",
                    "from below the plastics springs are made of to diamond; a modulus in MPa or GPa is outside");
}

std::string shear_modulus_rule(double G, double E) {
  if (G >= kShearRatioMin * E && G <= kShearRatioMax * E) return "";
  return "must be in [E/4, E] = [" + g(kShearRatioMin * E) + ", " + g(kShearRatioMax * E) +
         "] Pa for E = " + g(E) + " Pa (Poisson's ratio E/(2G) - 1 = " + g(E / (2.0 * G) - 1.0) +
         " must be in [-0.5, 1]; a G in another unit than E is outside)";
}

std::string density_rule(double density) {
  return range_rule(density, kDensityMin, kDensityMax, "kg/m^3",
                    "from below polypropylene to above osmium, the densest element; g/cm^3 is outside");
}

std::string tensile_strength_rule(double Rm) {
  if (Rm >= kTensileMin && Rm <= kTensileMax) return "";
  return "tensile strength must be in [" + g(kTensileMin / 1e6) + ", " + g(kTensileMax / 1e6) +
         "] MPa (from plastics to 2.5 times the strongest steel wire; a value in Pa or GPa is outside)";
}

}  // namespace springopt::bounds
