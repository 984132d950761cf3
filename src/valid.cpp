// The validity rules of the library's option structs (the `valid` members declared in
// spring.hpp, workspace.hpp, joint.hpp and search.hpp), in the way of Ceres'
// Solver::Options::IsValid: one rule per field, the same ranges the problem parser
// enforces (docs/PROBLEM-FORMAT.md, "Bounds"), so that a struct built in code is held to
// what a problem file is held to. Every library entry point that takes one calls
// require_valid() (valid.hpp) and refuses an invalid one with std::invalid_argument.
#include <cmath>
#include <sstream>
#include <string>

#include "springopt/bounds.hpp"
#include "springopt/joint.hpp"
#include "springopt/search.hpp"
#include "springopt/spring.hpp"
#include "springopt/workspace.hpp"

namespace springopt {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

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

}  // namespace

bool Spring::valid(std::string* why) const {
  namespace b = bounds;
  Rules c(why);
  c.in("n", n, b::kCoilsMin, b::kCoilsMax)
      .in("R", R, b::kCoilRadiusMin, b::kCoilRadiusMax, "m")
      .in("r", r, b::kWireRadiusMin, b::kWireRadiusMax, "m")
      .that(R > r, "R", R, "must be > r: the coil's mean radius exceeds the wire's")
      .that(R / r <= b::kIndexMax, "R", R, "R/r must be <= 200")
      .that(H0 > 0.0 && H0 <= b::kFreeHeightMax, "H0", H0, "must be in (0, 6.3] m")
      .that(n * 2.0 * r < H0, "H0", H0, "must exceed n 2r: the active coils pressed solid are shorter than the free height")
      .that(std::isfinite(E) && E > 0.0 && E <= 1.2e12, "E", E, "must be in (0, 1.2e12] Pa")
      .that(std::isfinite(G) && G > 0.0 && G <= E, "G", G, "must be in (0, E] Pa");
  return c.ok();
}

bool SpringOptions::valid(std::string* why) const {
  Rules c(why);
  c.that(dx_form == DxForm::paper || dx_form == DxForm::exact, "dx_form", static_cast<double>(dx_form), "must be paper or exact")
      .that(integral == CoilIntegral::closed_form || integral == CoilIntegral::gauss_legendre, "coil_integral",
            static_cast<double>(integral), "must be closed_form or gauss_legendre")
      .in("quadrature_nodes", quadrature_nodes, 2, 200);
  return c.ok();
}

bool WorkspaceOptions::valid(std::string* why) const {
  Rules c(why);
  c.in("ny", ny, 4, 4096).in("ntheta", ntheta, 2, 4096).in("area_rel_tol", area_rel_tol, 1e-12, 0.1).in("max_depth", max_depth, 0, 30)
      .that(max_sections == 0 || (max_sections >= 6LL * ntheta + 2 && max_sections <= 1000000000000000LL), "max_sections",
            static_cast<double>(max_sections), "must be 0 (no budget) or in [6 ntheta + 2, 1e15]")
      .that(!coarse || ntheta % kCoarseDivisor == 0, "ntheta", ntheta,
            "must be a multiple of 4 for the coarse pass of screening");
  return c.ok();
}

// The limits the model can work with. The problem parser adds the physical bounds (tensions
// >= 0 and within 1e6 N, lengths within 10 m); in code a limit may be switched off by a huge
// value (T_min = -1e30), so only order and finiteness are required here.
bool Limits::valid(std::string* why) const {
  const double L = bounds::kLengthMax;
  Rules c(why);
  c.that(std::isfinite(T_min), "T_min", T_min, "must be finite")
      .that(std::isfinite(T_max) && T_min < T_max, "T_max", T_max, "must be finite and > T_min")
      .that(std::isfinite(l_min), "l_min", l_min, "must be finite")
      .that(std::isfinite(x_min), "x_min", x_min, "must be finite")
      .that(std::isfinite(x_max) && x_min < x_max, "x_max", x_max, "must be finite and > x_min")
      .that(std::abs(theta_min) < kHalfPi, "theta_min", theta_min, "must satisfy |theta| < pi/2")
      .that(std::abs(theta_max) < kHalfPi, "theta_max", theta_max, "must satisfy |theta| < pi/2")
      .that(theta_min < theta_max, "theta_min", theta_min, "must be < theta_max")
      .that(y_min > 0.0 && y_min <= L, "y_min", y_min, "must be in (0, 10] m")
      .in("y_max", y_max, 0.0, L, "m")
      .that(y_min < y_max, "y_min", y_min, "must be < y_max");
  return c.ok();
}

bool Joint::valid(std::string* why) const {
  namespace b = bounds;
  Rules c(why);
  c.that(geometry.a > 0.0 && geometry.a <= b::kLengthMax, "a", geometry.a, "must be in (0, 10] m")
      .that(geometry.b > 0.0 && geometry.b <= b::kLengthMax, "b", geometry.b, "must be in (0, 10] m")
      .that(geometry.d > 0.0 && geometry.d <= b::kLengthMax, "d", geometry.d, "must be in (0, 10] m")
      .that(cable.E_c > 0.0 && cable.E_c <= b::kCableModulusMax, "E_c", cable.E_c, "must be in (0, 1.2e12] Pa")
      .that(cable.A_c > 0.0 && cable.A_c <= b::kCableAreaMax, "A_c", cable.A_c, "must be in (0, 1e-2] m^2")
      .in("l_cw", cable.l_cw, 0.0, b::kFreeCableMax, "m")
      .in("F_x", external_wrench(0), -b::kForceMax, b::kForceMax, "N")
      .in("F_y", external_wrench(1), -b::kForceMax, b::kForceMax, "N")
      .in("M_z", external_wrench(2), -b::kMomentMax, b::kMomentMax, "N m");
  return c.ok();
}

bool NloptSpec::valid(std::string* why) const {
  Rules c(why);
  c.that(!global.empty(), "global", 0, "must name an NLopt algorithm")
      .that(!local.empty(), "local", 0, "must name an NLopt algorithm")
      .in("max_evals_global", max_evals_global, 1, 1e7)
      .in("max_evals_local", max_evals_local, 1, 1e7)
      .that(xtol_rel > 0.0 && xtol_rel < 1.0, "xtol_rel", xtol_rel, "must be in (0, 1)");
  return c.ok();
}

bool EnumerateSettings::valid(std::string*) const { return true; }

bool StagedSettings::valid(std::string* why) const {
  Rules c(why);
  c.that(!stages.empty(), "stages", 0, "must hold at least one stage");
  for (const Stage& st : stages) c.that(!st.vary.empty(), "stages", 0, "each stage must vary at least one variable");
  return c.ok();
}

bool Nsga2Spec::valid(std::string* why) const {
  Rules c(why);
  c.that(population >= 8 && population <= 4096 && population % 4 == 0, "population", population,
         "must be a multiple of 4 in [8, 4096]")
      .in("max_evaluations", max_evaluations, 1, 1e7)
      .that(max_evaluations >= population, "max_evaluations", max_evaluations,
            "must be at least population (the initial population is evaluated whole)")
      .in("max_generations", max_generations, 1, 1e6)
      .that(cr >= 0.0 && cr < 1.0, "cr", cr, "must be in [0, 1)")
      .that(eta_c >= 1.0 && eta_c < 100.0, "eta_c", eta_c, "must be in [1, 100)")
      .in("m", m, 0.0, 1.0)
      .that(eta_m >= 1.0 && eta_m < 100.0, "eta_m", eta_m, "must be in [1, 100)");
  return c.ok();
}

bool RunOptions::valid(std::string* why) const {
  Rules c(why);
  c.in("threads", threads, 0, 1024).in("shard_count", shard_count, 1, 1e6).that(
      shard_index >= 0 && shard_index < shard_count, "shard_index", shard_index, "must be in [0, shard_count)");
  return c.ok();
}

}  // namespace springopt
