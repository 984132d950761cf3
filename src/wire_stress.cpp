// The largest wire stress of the per-coil model at one pose (manufacturing.hpp,
// max_wire_stress): a 5° grid per coil with a per-coil upper bound that skips coils, then
// Newton or golden-section refinement. Its work arrays are the caller's WireStressScratch.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "manufacturing_detail.hpp"

namespace springopt {
namespace manufacturing_detail {
namespace {

// α grid of the stress search: 72 intervals per coil (5°), both ends included.
constexpr int kAlphaIntervals = 72;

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

}  // namespace
}  // namespace manufacturing_detail

// The reusable work arrays of the search: the per-coil laws and grid maxima, the α grid
// of the last partial coil seen (rebuilt when the span changes), and the coil frames of the
// last (n, θ) that the coil laws read (spring.hpp, PoseScratch).
struct WireStressScratch::Data {
  struct Best { double g; int j; double err; };
  std::vector<manufacturing_detail::CoilLaw> laws;
  std::vector<CoilLoad> loads;
  std::vector<Best> best;
  manufacturing_detail::AlphaTable partial{2.0 * manufacturing_detail::kPi};
  PoseScratch pose;
};

WireStressScratch::WireStressScratch() : d_(std::make_unique<Data>()) {}
WireStressScratch::~WireStressScratch() = default;
WireStressScratch::WireStressScratch(WireStressScratch&&) noexcept = default;
WireStressScratch& WireStressScratch::operator=(WireStressScratch&&) noexcept = default;

namespace manufacturing_detail {
namespace {

// The grid of a coil of angle `span` (coil_span): the shared whole-coil table, or the
// scratch's one for the partial coil.
const AlphaTable& alpha_table(double span, AlphaTable& partial) {
  if (span == 2.0 * kPi) return alpha_table();
  if (partial.span != span) partial = AlphaTable(span);
  return partial;
}

// The coil law of one coil from the spring model's own law (spring.hpp, coil_load).
CoilLaw coil_law(const Spring& s, const CoilLoad& c) {
  CoilLaw law;
  law.q = s.R * c.F_cy;
  law.p = s.R * c.F_cx;
  law.Z0 = c.Z0;
  law.b = c.s * c.F_cx;
  return law;
}

}  // namespace

WireStress wire_stress_at(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, int coil, double alpha) {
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

// Coils: every segment of coil_count(n), the partial last one on its own grid (the error
// bound keeps the whole coil's step, which is larger).
WireStress max_wire_stress_above(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, double floor_g,
                                 WireStressScratch& scratch) {
  const double h = 2.0 * kPi / kAlphaIntervals;
  using Best = WireStressScratch::Data::Best;
  std::vector<CoilLaw>& laws = scratch.data().laws;  // reused: no allocation per sample
  std::vector<Best>& best = scratch.data().best;
  AlphaTable& partial = scratch.data().partial;
  std::vector<CoilLoad>& loads = scratch.data().loads;
  coil_loads(s.n, pose, end, f, scratch.data().pose, &loads);  // every coil's law at once
  const int coils = static_cast<int>(loads.size());             // coil_count(s.n)
  // Every coil but the last spans 2π (coil_span); the last is the partial one, if any.
  const double last_span = coil_span(s.n, coils - 1);
  auto table = [&](int k) -> const AlphaTable& { return k + 1 < coils ? alpha_table() : alpha_table(last_span, partial); };
  laws.resize(static_cast<std::size_t>(coils));
  best.assign(static_cast<std::size_t>(coils), Best{-1.0, -1, 0.0});
  double pose_best = floor_g;
  for (int k = 0; k < coils; ++k) {
    const AlphaTable& t = table(k);
    const CoilLaw law = coil_law(s, loads[static_cast<std::size_t>(k)]);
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
    const AlphaTable& t = table(k);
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
  return wire_stress_at(s, pose, end, f, arg_k, arg_alpha);
}

}  // namespace manufacturing_detail

using namespace manufacturing_detail;

WireStress max_wire_stress(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, WireStressScratch& scratch) {
  WireStress w = max_wire_stress_above(s, pose, end, f, -1.0, scratch);
  if (w.coil < 0) w = wire_stress_at(s, pose, end, f, 0, 0.0);  // f = 0: every point is a maximum
  return w;
}

WireStress max_wire_stress_reference(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, int alpha_points) {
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
  return wire_stress_at(s, pose, end, f, best_k, best_alpha);
}

WireStress max_wire_stress(const Spring& s, Pose pose, Vec2 end, const SpringForce& f) {
  WireStressScratch scratch;
  return max_wire_stress(s, pose, end, f, scratch);
}

}  // namespace springopt
