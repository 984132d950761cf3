#include "springopt/stiffness_index.hpp"

#include <algorithm>
#include <cmath>

namespace springopt {

double smallest_singular_value(const Mat2& m) {
  // σ_max² + σ_min² = ‖m‖_F², σ_max σ_min = |det m|: take σ_max from the quadratic's
  // larger root (no cancellation), then σ_min = |det| / σ_max.
  const double fro2 = m.squaredNorm();
  if (fro2 == 0.0) return 0.0;
  const double det = m.determinant();
  const double disc = std::sqrt(std::max(0.0, fro2 * fro2 - 4.0 * det * det));
  const double smax = std::sqrt(0.5 * (fro2 + disc));
  return std::abs(det) / smax;
}

// The two translational rows come first and the rotational row last in both orders the
// index is taken in: K's (y, x, θ) and K_J's (F_x, F_y, M_z).
constexpr int kRotationRow = yxt::theta;
static_assert(yxt::theta == wrench_axis::m && yxt::y < 2 && yxt::x < 2 && wrench_axis::x < 2 && wrench_axis::y < 2,
              "translational rows 0 and 1, rotational row 2");

StiffnessIndex homogenised_index(const Mat32& K) {
  StiffnessIndex out;
  out.k_t = smallest_singular_value(K.topRows<2>());
  out.k_r = K.row(kRotationRow).norm();
  out.f = out.k_t * out.k_r;
  return out;
}

}  // namespace springopt
