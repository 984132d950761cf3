#include "springopt/manufacturing.hpp"

#include <fmt/printf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <cstdio>
#include <stdexcept>

#include "springopt/bounds.hpp"

namespace springopt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Below this |θ| the arc length is its Taylor form y (1 + θ²/6) (as in spring.cpp).
constexpr double kStraightTheta = 1e-8;

// α grid of the stress search: 72 intervals per coil (5°), both ends included.
constexpr int kAlphaIntervals = 72;

// EN 15800, Table 1 (cold-coiled compression springs): limits of the standard's scope.
constexpr double kIndexMin = 4.0, kIndexMax = 20.0;
constexpr double kWireMin = 0.07e-3, kWireMax = 16e-3;      // [m]
constexpr double kMeanMin = 0.63e-3, kMeanMax = 200e-3;     // [m]
constexpr double kFreeLengthMax = 630e-3;                   // [m]
constexpr double kCoilsMin = 2.0;

// EN 13906-1, 10.2 and 10.1.1: permissible shear stress as a fraction of R_m.
constexpr double kStaticFraction = 0.5;
constexpr double kSolidFraction = 0.56;

// printf-style text of the checks' `basis` lines, type-checked and of any length ({fmt}).
template <class... Args>
std::string format(const char* f, const Args&... args) {
  return fmt::sprintf(f, args...);
}

double mm(double m) { return m * 1e3; }
double mpa(double pa) { return pa * 1e-6; }

// ---- Stress search along α -----------------------------------------------------------

// Maximises g over [lo, hi] by golden-section search, starting from the bracket around a
// grid maximum; returns the abscissa of the best value seen (never worse than `start`).
template <class G>
double golden_max(const G& g, double lo, double hi, double start, double g_start) {
  const double inv_phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double x1 = b - inv_phi * (b - a), x2 = a + inv_phi * (b - a);
  double g1 = g(x1), g2 = g(x2);
  double best = start, g_best = g_start;
  // 60 reductions shrink a 10° bracket below 1e-13 rad.
  for (int it = 0; it < 60 && b - a > 1e-13; ++it) {
    if (g1 > g_best) best = x1, g_best = g1;
    if (g2 > g_best) best = x2, g_best = g2;
    if (g1 < g2) {
      a = x1, x1 = x2, g1 = g2;
      x2 = a + inv_phi * (b - a), g2 = g(x2);
    } else {
      b = x2, x2 = x1, g2 = g1;
      x1 = b - inv_phi * (b - a), g1 = g(x1);
    }
  }
  if (g1 > g_best) best = x1, g_best = g1;
  if (g2 > g_best) best = x2;
  return best;
}

// The α grid of one coil over [0, span]: span = 2π for a whole coil, 2π f for the partial
// last coil of a fractional n (spring.hpp, coil_span).
struct AlphaTable {
  double span = 2.0 * kPi;
  std::array<double, kAlphaIntervals + 1> alpha, c, s;
  AlphaTable() : AlphaTable(2.0 * kPi) {}
  explicit AlphaTable(double sp) : span(sp) {
    for (int j = 0; j <= kAlphaIntervals; ++j) {
      alpha[j] = span * j / kAlphaIntervals;  // for 2π: the former 2π j/72, bit for bit
      c[j] = std::cos(alpha[j]);
      s[j] = std::sin(alpha[j]);
    }
  }
};
const AlphaTable& alpha_table() {
  static const AlphaTable t;
  return t;
}
// The grid of coil k of n: the shared whole-coil table, or a per-thread one for the partial coil.
const AlphaTable& alpha_table(double n, int k) {
  const double span = coil_span(n, k);
  if (span == 2.0 * kPi) return alpha_table();
  thread_local AlphaTable partial(span);
  if (partial.span != span) partial = AlphaTable(span);
  return partial;
}

// |M(α)|² of one coil from the α-structure of the per-coil model (spring.hpp,
// internal_moments): with q = R F_cy, p = R F_cx and Z(α) = Z0 + b α (b = s F_cx),
//   |M|² = M_rad² + M_ax² + M_tan² = Z² − 2 q Z cos α + q² + p² sin² α.
// The coefficients come from the spring model's own coil law (spring.hpp, coil_load), which
// tests/test_manufacturing.cpp checks against internal_moments.
struct CoilLaw {
  double Z0, b, p, q;
  double g(double a, double ca, double sa) const {
    const double Z = Z0 + b * a;
    return Z * Z - 2.0 * q * Z * ca + q * q + p * p * sa * sa;
  }
  double g(double a) const { return g(a, std::cos(a), std::sin(a)); }
  // First and second derivatives along α (Z' = b).
  double d1(double a, double ca, double sa) const {
    const double Z = Z0 + b * a;
    return 2.0 * Z * b - 2.0 * q * (b * ca - Z * sa) + 2.0 * p * p * sa * ca;
  }
  double d2(double a, double ca, double sa) const {
    const double Z = Z0 + b * a;
    return 2.0 * b * b - 2.0 * q * (-2.0 * b * sa - Z * ca) + 2.0 * p * p * (ca * ca - sa * sa);
  }
  // Newton's method for the maximum in [lo, hi] from x (a grid maximum); nullopt when a
  // step leaves the bracket or the curvature is not negative (then golden section decides).
  std::optional<double> newton_max(double x, double lo, double hi) const {
    for (int it = 0; it < 8; ++it) {
      const double ca = std::cos(x), sa = std::sin(x);
      const double g2 = d2(x, ca, sa);
      if (!(g2 < 0.0)) return std::nullopt;
      const double step = -d1(x, ca, sa) / g2;
      x += step;
      if (x < lo || x > hi) return std::nullopt;
      if (std::abs(step) < 1e-12) return x;
    }
    return x;
  }
  // Upper bound of g over α ∈ [0, 2π] (|Z| is largest at an end, Z being linear); also a
  // bound over the shorter span of a partial coil.
  double bound() const {
    const double zmax = std::max(std::abs(Z0), std::abs(Z0 + 2.0 * kPi * b));
    const double t = zmax + std::abs(q);
    return t * t + p * p;
  }
  // Bound of |g''| over the coil, for the grid's error bound h² max|g''| / 8.
  double curvature_bound() const {
    const double zmax = std::max(std::abs(Z0), std::abs(Z0 + 2.0 * kPi * b));
    return 2.0 * b * b + 4.0 * std::abs(q * b) + 2.0 * std::abs(q) * zmax + 2.0 * p * p;
  }
};

CoilLaw coil_law(const Spring& s, Pose pose, Vec2 end, const Vec3& f, int k) {
  const CoilLoad c = coil_load(s.n, pose, end, f, k);  // the spring model's own law
  CoilLaw law;
  law.q = s.R * c.F_cy;
  law.p = s.R * c.F_cx;
  law.Z0 = c.Z0;
  law.b = c.s * c.F_cx;
  return law;
}

WireStress finish(const Spring& s, Pose pose, Vec2 end, const Vec3& f, int coil, double alpha) {
  WireStress w;
  w.coil = coil;
  w.alpha = alpha;
  w.moments = internal_moments(s.n, s.R, pose, end, f, coil, alpha);
  const double d = 2.0 * s.r;
  const double unit = 16.0 / (kPi * d * d * d);
  w.tau_eq = unit * w.moments.norm();
  w.tau_torsion = unit * std::abs(w.moments(2));
  w.sigma_bending = 2.0 * unit * std::hypot(w.moments(0), w.moments(1));
  return w;
}

// The fast search: skips coils whose bound cannot beat `floor_g` (|M|² of a maximum already
// known); returns coil = −1 when no coil can.
// Coils: every segment of coil_count(n), the partial last one on its own grid (the error
// bound keeps the whole coil's step, which is larger).
WireStress max_wire_stress_above(const Spring& s, Pose pose, Vec2 end, const Vec3& f, double floor_g) {
  const double h = 2.0 * kPi / kAlphaIntervals;
  const int coils = coil_count(s.n);
  struct Best { double g; int j; double err; };
  thread_local std::vector<CoilLaw> laws;  // reused: no allocation per sample
  thread_local std::vector<Best> best;
  laws.resize(static_cast<std::size_t>(coils));
  best.assign(static_cast<std::size_t>(coils), Best{-1.0, -1, 0.0});
  double pose_best = floor_g;
  for (int k = 0; k < coils; ++k) {
    const AlphaTable& t = alpha_table(s.n, k);
    const CoilLaw law = coil_law(s, pose, end, f, k);
    laws[k] = law;
    if (law.bound() <= pose_best) continue;
    Best b{-1.0, 0, h * h * law.curvature_bound() / 8.0};
    for (int j = 0; j <= kAlphaIntervals; ++j) {
      const double g = law.g(t.alpha[j], t.c[j], t.s[j]);
      if (g > b.g) b.g = g, b.j = j;
    }
    best[k] = b;
    pose_best = std::max(pose_best, b.g);
  }
  // Refine every coil whose grid maximum plus its error bound reaches the best grid value.
  int arg_k = -1;
  double arg_alpha = 0.0, arg_g = floor_g;
  for (int k = 0; k < coils; ++k) {
    const Best& b = best[k];
    if (b.j < 0 || b.g + b.err < pose_best) continue;
    const AlphaTable& t = alpha_table(s.n, k);
    const CoilLaw& law = laws[k];
    const double lo = t.alpha[std::max(b.j - 1, 0)];
    const double hi = t.alpha[std::min(b.j + 1, kAlphaIntervals)];
    const std::optional<double> nm = law.newton_max(t.alpha[b.j], lo, hi);
    double a = nm && law.g(*nm) >= b.g ? *nm
                                       : golden_max([&](double x) { return law.g(x); }, lo, hi, t.alpha[b.j], b.g);
    const double g = law.g(a);
    if (g > arg_g) arg_g = g, arg_k = k, arg_alpha = a;
  }
  if (arg_k < 0) return WireStress{};
  return finish(s, pose, end, f, arg_k, arg_alpha);
}

}  // namespace

// ---- Results ---------------------------------------------------------------------------

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names = {
      "spring_index_min",     "spring_index_max",     "wire_diameter_min", "wire_diameter_max",
      "mean_diameter_min",    "mean_diameter_max",    "free_length_max",   "active_coils_min",
      "solid_length",         "pitch",                "working_length_axial",
      "working_length_inner", "buckling",             "natural_frequency", "shear_stress_en",
      "shear_stress_model",   "solid_stress"};
  return names;
}

const std::vector<std::string>& default_constraint_checks() {
  static const std::vector<std::string> names = {"solid_length", "working_length_inner", "solid_stress"};
  return names;
}

bool passes(const std::vector<CheckResult>& checks, const std::vector<std::string>& required) {
  const auto& names = check_names();
  bool ok = true;
  for (const std::string& r : required) {
    if (std::find(names.begin(), names.end(), r) == names.end())
      throw std::invalid_argument("passes: unknown check name \"" + r + "\"");
    const auto it = std::find_if(checks.begin(), checks.end(), [&](const CheckResult& c) { return c.name == r; });
    if (it == checks.end()) throw std::invalid_argument("passes: check \"" + r + "\" is not among the results");
    ok = ok && it->status == CheckResult::Status::pass;
  }
  return ok;
}

// ---- Options ---------------------------------------------------------------------------

// ---- Tensile strength data -------------------------------------------------------------

const TensileEntry* TensileTable::find(int material_id) const {
  for (const TensileEntry& e : materials)
    if (e.material_id == material_id) return &e;
  return nullptr;
}

std::optional<TensileStrength> tensile_strength(const TensileEntry& e, double d, std::string* why) {
  const double x = d * 1e3;  // [mm]
  // Relative slack for diameters that arrive through m ↔ mm conversion (0.0015 m · 1000).
  const double eps = 1e-9 * std::max(1.0, x);
  auto say = [&](const std::string& s) { if (why) *why = s; };
  if (e.kind == TensileEntry::Kind::none) {
    say("no tensile-strength data for material " + std::to_string(e.material_id) + " (" + e.grade + ")");
    return std::nullopt;
  }
  if (e.kind == TensileEntry::Kind::points) {
    const auto& p = e.points;
    if (x < p.front().d_mm - eps || x > p.back().d_mm + eps) {
      say(format("d = %g mm outside the tabulated %g to %g mm of %s (no extrapolation)", x, p.front().d_mm,
                 p.back().d_mm, e.grade.c_str()));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(x - p[i].d_mm) <= eps) {
        say(format("%s: row d = %g mm", e.grade.c_str(), p[i].d_mm));
        return TensileStrength{p[i].Rm_min_MPa * 1e6, p[i].Rm_max_MPa * 1e6};
      }
    std::size_t i = 1;
    while (p[i].d_mm < x) ++i;
    const double u = (x - p[i - 1].d_mm) / (p[i].d_mm - p[i - 1].d_mm);
    say(format("%s: interpolated between rows d = %g and %g mm", e.grade.c_str(), p[i - 1].d_mm, p[i].d_mm));
    return TensileStrength{(p[i - 1].Rm_min_MPa + u * (p[i].Rm_min_MPa - p[i - 1].Rm_min_MPa)) * 1e6,
                           (p[i - 1].Rm_max_MPa + u * (p[i].Rm_max_MPa - p[i - 1].Rm_max_MPa)) * 1e6};
  }
  for (const auto& r : e.ranges)
    if (x >= r.d_lo_mm - eps && x <= r.d_hi_mm + eps) {
      say(format("%s: row %g <= d <= %g mm", e.grade.c_str(), r.d_lo_mm, r.d_hi_mm));
      return TensileStrength{r.Rm_min_MPa * 1e6, r.Rm_max_MPa * 1e6};
    }
  say(format("d = %g mm in no tabulated diameter range of %s", x, e.grade.c_str()));
  return std::nullopt;
}

// ---- Workspace extremes ----------------------------------------------------------------

WireStress max_wire_stress(const Spring& s, Pose pose, Vec2 end, const Vec3& f) {
  WireStress w = max_wire_stress_above(s, pose, end, f, -1.0);
  if (w.coil < 0) w = finish(s, pose, end, f, 0, 0.0);  // f = 0: every point is a maximum
  return w;
}

WireStress max_wire_stress_reference(const Spring& s, Pose pose, Vec2 end, const Vec3& f, int alpha_points) {
  if (alpha_points < 2) throw std::invalid_argument("max_wire_stress_reference: alpha_points must be >= 2");
  int best_k = 0;
  double best_alpha = 0.0, best_g = -1.0;
  for (int k = 0; k < coil_count(s.n); ++k) {
    const double h = coil_span(s.n, k) / alpha_points;
    auto g = [&](double a) { return internal_moments(s.n, s.R, pose, end, f, k, a).squaredNorm(); };
    int bj = 0;
    double bg = -1.0;
    for (int j = 0; j <= alpha_points; ++j) {
      const double v = g(j * h);
      if (v > bg) bg = v, bj = j;
    }
    const double a = golden_max(g, std::max(bj - 1, 0) * h, std::min(bj + 1, alpha_points) * h, bj * h, bg);
    const double v = g(a);
    if (v > best_g) best_g = v, best_k = k, best_alpha = a;
  }
  return finish(s, pose, end, f, best_k, best_alpha);
}

double centre_line_length(Pose pose) {
  const double t = pose.theta;
  if (std::abs(t) < kStraightTheta) return pose.y * (1.0 + t * t / 6.0);
  return pose.y * t / std::sin(t);
}

double inner_side_length(Pose pose, double R) { return centre_line_length(pose) - R * std::abs(pose.theta); }

void accumulate(WorkspaceLoads* w, const Spring& s, const PoseMechanics& pm) {
  const Pose p = pm.kin.pose;
  const bool first = w->samples == 0;
  ++w->samples;
  const double axial = centre_line_length(p), inner = inner_side_length(p, s.R), force = -pm.f(0);
  if (first || axial < w->min_axial_length) w->min_axial_length = axial, w->min_axial_length_pose = p;
  if (first || axial > w->max_axial_length) w->max_axial_length = axial, w->max_axial_length_pose = p;
  if (first || inner < w->min_inner_length) w->min_inner_length = inner, w->min_inner_length_pose = p;
  if (first || force > w->max_axial_force) w->max_axial_force = force, w->max_axial_force_pose = p;
  // Only coils that can beat the maximum so far are searched.
  const double d = 2.0 * s.r;
  const double unit = 16.0 / (kPi * d * d * d);
  const double ratio = w->max_stress.tau_eq / unit;
  const double floor_g = first ? -1.0 : ratio * ratio;
  const Vec2 end(pm.kin.x, p.y);
  WireStress ws = max_wire_stress_above(s, p, end, pm.f, floor_g);
  if (first && ws.coil < 0) ws = finish(s, p, end, pm.f, 0, 0.0);
  if (ws.coil >= 0 && (first || ws.tau_eq > w->max_stress.tau_eq)) w->max_stress = ws, w->max_stress_pose = p;
}

FeasibleObserver make_loads_observer(const Spring& s, WorkspaceLoads* loads) {
  return [s, loads](const PoseMechanics& pm) { accumulate(loads, s, pm); };
}

// ---- Formulas --------------------------------------------------------------------------

double bergstraesser_factor(double w) { return w > 0.75 ? (w + 0.5) / (w - 0.75) : kNaN; }

double solid_length(const Spring& s, const MakerOptions& o) {
  const double nt = s.n + o.end_coils, d = 2.0 * s.r;
  return o.end_type == EndType::closed_ground ? nt * d : (nt + 1.5) * d;
}

double minimum_gap_sum(const Spring& s) {
  const double d = 2.0 * s.r, D = 2.0 * s.R;
  return (0.0015 * D * D / d + 0.1 * d) * s.n;
}

double buckling_deflection(const Spring& s, double nu) {
  const double ratio = s.G / s.E, D = 2.0 * s.R;
  const double slender = kPi * D / (nu * s.H0);
  const double arg = 1.0 - (1.0 - ratio) / (0.5 + ratio) * slender * slender;
  if (arg < 0.0) return kInf;
  return s.H0 * 0.5 / (1.0 - ratio) * (1.0 - std::sqrt(arg));
}

double natural_frequency(const Spring& s, double rho) {
  const double d = 2.0 * s.r, D = 2.0 * s.R;
  return d / (2.0 * kPi * s.n * D * D) * std::sqrt(s.G / (2.0 * rho));
}

// ---- The checks ------------------------------------------------------------------------

std::vector<CheckResult> spring_checks(const Spring& s, int material_id, const MakerOptions& o,
                                       const TensileTable& table, const WorkspaceLoads& loads,
                                       std::optional<double> Rm_override) {
  using Status = CheckResult::Status;
  const double d = 2.0 * s.r, D = 2.0 * s.R, w = D / d, L0 = s.H0, n = s.n;
  std::vector<CheckResult> out;
  auto add = [&](const char* name, double value, double limit, const char* unit, const char* rel,
                 std::string basis, bool advisory = false) -> CheckResult& {
    CheckResult c;
    c.name = name, c.value = value, c.limit = limit, c.unit = unit, c.relation = rel;
    c.basis = std::move(basis), c.advisory = advisory;
    if (!std::isfinite(value) || std::isnan(limit)) {
      c.status = Status::not_evaluable;
    } else {
      const std::string r = rel;
      const bool ok = r == "<=" ? value <= limit : r == ">=" ? value >= limit : r == "<" ? value < limit : value > limit;
      c.status = ok ? Status::pass : Status::fail;
    }
    out.push_back(std::move(c));
    return out.back();
  };
  auto not_evaluable = [&](const char* name, double value, const char* unit, const char* rel, std::string basis,
                           bool advisory = false) {
    add(name, value, kNaN, unit, rel, std::move(basis), advisory).status = Status::not_evaluable;
  };

  // 1. EN 15800 scope (Table 1).
  const std::string dims = format("w = D/d = %g/%g mm = %.4g", mm(D), mm(d), w);
  add("spring_index_min", w, kIndexMin, "1", ">=", "EN 15800 Table 1: 4 <= w <= 20; " + dims);
  add("spring_index_max", w, kIndexMax, "1", "<=", "EN 15800 Table 1: 4 <= w <= 20; " + dims);
  add("wire_diameter_min", d, kWireMin, "m", ">=", format("EN 15800 Table 1: 0.07 mm <= d <= 16 mm; d = 2r = %g mm", mm(d)));
  add("wire_diameter_max", d, kWireMax, "m", "<=", format("EN 15800 Table 1: 0.07 mm <= d <= 16 mm; d = 2r = %g mm", mm(d)));
  add("mean_diameter_min", D, kMeanMin, "m", ">=", format("EN 15800 Table 1: 0.63 mm <= D <= 200 mm; D = 2R = %g mm", mm(D)));
  add("mean_diameter_max", D, kMeanMax, "m", "<=", format("EN 15800 Table 1: 0.63 mm <= D <= 200 mm; D = 2R = %g mm", mm(D)));
  add("free_length_max", L0, kFreeLengthMax, "m", "<=", format("EN 15800 Table 1: L0 <= 630 mm; L0 = H0 = %g mm", mm(L0)));
  add("active_coils_min", n, kCoilsMin, "1", ">=", format("EN 15800 Table 1: n >= 2; n = %g", s.n));

  // 2./3. Solid length, pitch and the smallest working lengths.
  const double Lc = solid_length(s, o), Sa = minimum_gap_sum(s), Ln = Lc + Sa, nt = n + o.end_coils;
  const std::string lc_text =
      o.end_type == EndType::closed_ground
          ? format("closed and ground ends: L_c = n_t d = (%g + %g) x %g mm = %.4g mm", n, o.end_coils, mm(d), mm(Lc))
          : format("closed ends, not ground: L_c = (n_t + 1.5) d = (%g + 1.5) x %g mm = %.4g mm", nt, mm(d), mm(Lc));
  add("solid_length", Lc, L0, "m", "<", "EN 13906-1 9.10, " + lc_text + format("; must stay below L0 = %g mm", mm(L0)));
  const double allowance = Lc - n * d, pitch = (L0 - allowance) / n;
  add("pitch", pitch, d, "m", ">",
      format("free length: p = (L0 - e)/n = (%g - %.4g)/%g mm = %.4g mm with end allowance e = L_c - n d "
             "(%s), must exceed d = %g mm",
             mm(L0), mm(allowance), s.n, mm(pitch),
             o.end_type == EndType::closed_ground ? "n_end d, closed and ground" : "(n_end + 1.5) d, closed", mm(d)));
  const std::string ln_text =
      format("EN 13906-1 9.9: L_n = L_c + S_a = %.4g + %.4g mm, S_a = (0.0015 D^2/d + 0.1 d) n (static)", mm(Lc), mm(Sa));
  if (loads.samples == 0) {
    not_evaluable("working_length_axial", kNaN, "m", ">=", ln_text + "; no feasible pose in the workspace");
    not_evaluable("working_length_inner", kNaN, "m", ">=", ln_text + "; no feasible pose in the workspace");
  } else {
    add("working_length_axial", loads.min_axial_length, Ln, "m", ">=",
        ln_text + format("; smallest centre-line length s = y theta/sin theta = %.4g mm at y = %.4g mm, theta = %.4g rad",
                         mm(loads.min_axial_length), mm(loads.min_axial_length_pose.y), loads.min_axial_length_pose.theta));
    add("working_length_inner", loads.min_inner_length, Ln, "m", ">=",
        ln_text + format("; smallest inner-side length s - R|theta| = %.4g mm at y = %.4g mm, theta = %.4g rad",
                         mm(loads.min_inner_length), mm(loads.min_inner_length_pose.y), loads.min_inner_length_pose.theta));
  }

  // 4. Buckling of the free column (a warning: the joint's shaft guides the spring).
  const double sK = buckling_deflection(s, o.seat_factor);
  const double smax = loads.samples ? L0 - loads.min_axial_length : kNaN;
  const std::string bk = format("EN 13906-1 9.14, seat factor nu = %g; shaft-guided, a fail is a warning", o.seat_factor);
  if (std::isinf(sK)) {
    // Safe for any deflection, so it passes even without a workspace.
    add("buckling", smax, kInf, "m", "<=", bk + "; root argument < 0: buckling-safe for any deflection", true)
        .status = Status::pass;
  } else if (loads.samples == 0) {
    not_evaluable("buckling", kNaN, "m", "<=", bk + format("; s_K = %.4g mm; no feasible pose", mm(sK)), true);
    out.back().limit = sK;
  } else {
    add("buckling", smax, sK, "m", "<=",
        bk + format("; largest deflection L0 - s_min = %.4g mm against s_K = %.4g mm", mm(smax), mm(sK)), true);
  }

  // 5. Fundamental frequency.
  const TensileEntry* entry = table.find(material_id);
  const std::string fe_text = "EN 13906-1 9.12, both ends fixed: f_e = d/(2 pi n D^2) sqrt(G/(2 rho))";
  if (!entry || !entry->density) {
    not_evaluable("natural_frequency", kNaN, "Hz", ">=",
                  fe_text + format("; no density for material %d in %s", material_id, table.file.c_str()));
  } else {
    const double fe = natural_frequency(s, *entry->density);
    add("natural_frequency", fe, o.min_natural_frequency, "Hz", ">=",
        fe_text + format(" = %.4g Hz with rho = %g kg/m^3", fe, *entry->density) +
            (o.min_natural_frequency > 0.0 ? format("; required >= %g Hz", o.min_natural_frequency)
                                           : std::string("; no excitation frequency declared (limit 0)")));
  }

  // 6. Shear stress against the allowable from R_m(d).
  std::optional<double> Rm;
  bool Rm_is_lower_bound = false;  // then only a pass is certain
  std::string rm_text;
  if (Rm_override) {
    Rm = *Rm_override;
    rm_text = format("R_m = %.4g MPa from the design's stock-list row", mpa(*Rm));
  } else if (!entry) {
    rm_text = format("no tensile-strength entry for material %d in %s", material_id, table.file.c_str());
  } else {
    std::string why;
    const auto ts = tensile_strength(*entry, d, &why);
    const TensileEntry* lower = entry->lower_bound_material_id ? table.find(entry->lower_bound_material_id) : nullptr;
    std::string lwhy;
    const auto lts = !ts && lower ? tensile_strength(*lower, d, &lwhy) : std::nullopt;
    if (ts) {
      Rm = ts->min;
      rm_text = format("R_m,min = %.4g MPa (R_m,max %.4g) at d = %g mm: ", mpa(ts->min), mpa(ts->max), mm(d)) + why;
    } else if (lts) {
      Rm = lts->min;
      Rm_is_lower_bound = true;
      rm_text = why + format("; LOWER BOUND R_m >= %.4g MPa from %s at d = %g mm (", mpa(lts->min), lower->grade.c_str(), mm(d)) +
                entry->lower_bound_reason + "): a pass is certain, a value above the allowable is not_evaluable";
    } else {
      rm_text = why;
    }
  }
  const double k = bergstraesser_factor(w);
  const double unit8 = 8.0 * D / (kPi * d * d * d);  // τ per newton of axial force
  const std::string k_text = format("k = (w + 0.5)/(w - 0.75) = %.5g", k);
  auto stress_check = [&](const char* name, double value, double fraction, std::string basis) {
    basis += "; " + rm_text;
    if (!Rm || !std::isfinite(value) || (Rm_is_lower_bound && !(value <= fraction * *Rm))) {
      not_evaluable(name, value, "Pa", "<=", basis);
    } else {
      add(name, value, fraction * *Rm, "Pa", "<=", basis + format("; allowable %.3g R_m = %.4g MPa", fraction, mpa(fraction * *Rm)));
    }
  };
  if (loads.samples == 0) {
    not_evaluable("shear_stress_en", kNaN, "Pa", "<=", "EN 13906-1 9.5: tau_k = k 8 D F/(pi d^3); no feasible pose");
    not_evaluable("shear_stress_model", kNaN, "Pa", "<=", "per-coil model stress; no feasible pose");
  } else {
    const double F = std::max(loads.max_axial_force, 0.0);
    const double tau = unit8 * F;
    stress_check("shear_stress_en", k * tau, kStaticFraction,
                 format("EN 13906-1 9.5/10.2: tau_k = k 8 D F/(pi d^3), F = largest compression -f_y = %.4g N "
                        "over the workspace, %s; tau_k = %.4g MPa (uncorrected tau = %.4g MPa)",
                        F, k_text.c_str(), mpa(k * tau), mpa(tau)));
    const WireStress& m = loads.max_stress;
    stress_check("shear_stress_model", k * m.tau_eq, kStaticFraction,
                 format("per-coil model, Tresca tau_eq = sqrt(tau_t^2 + (sigma_b/2)^2) = 16|M|/(pi d^3) maximised over "
                        "coils, alpha and %lld feasible poses, times %s: %.4g MPa (uncorrected %.4g MPa: torsion "
                        "%.4g, bending %.4g MPa, coil %d, alpha %.4g rad, y = %.4g mm, theta = %.4g rad)",
                        static_cast<long long>(loads.samples), k_text.c_str(), mpa(k * m.tau_eq), mpa(m.tau_eq),
                        mpa(m.tau_torsion), mpa(m.sigma_bending), m.coil, m.alpha, mm(loads.max_stress_pose.y),
                        loads.max_stress_pose.theta));
  }
  if (Lc >= L0) {
    not_evaluable("solid_stress", kNaN, "Pa", "<=",
                  format("EN 13906-1 10.1.1: the spring has no travel to solid (L_c = %.4g mm >= L0)", mm(Lc)));
  } else {
    const double Fc = axial_rate(s) * (L0 - Lc);
    stress_check("solid_stress", k * unit8 * Fc, kSolidFraction,
                 format("EN 13906-1 10.1.1 (cold coiled): tau_kc = k 8 D F_c/(pi d^3), F_c = R_axial (L0 - L_c) = "
                        "%.4g N of the straight spring, %s; tau_kc = %.4g MPa",
                        Fc, k_text.c_str(), mpa(k * unit8 * Fc)));
  }
  return out;
}

}  // namespace springopt
