// Homogenised stiffness indices of a unit-inconsistent 3×2 stiffness matrix
// (paper eqs. 22–23, docs/MODEL.md §4).
#pragma once

#include "springopt/types.hpp"

namespace springopt {

/// k_t: translational index, the smallest singular value of rows 1–2 (2×2, unit N/m or N);
/// k_r: rotational index, the Euclidean norm of row 3; f = k_t · k_r.
struct StiffnessIndex {
  double k_t = 0.0;
  double k_r = 0.0;
  double f = 0.0;
};

/// Indices of K (rows: two forces then one moment; columns: (y, θ)).
/// Used for the joint (K_J → f_J) and for the spring (K → f).
StiffnessIndex homogenised_index(const Mat32& K);

/// Smallest singular value of a 2×2 matrix, stable for nearly singular matrices.
double smallest_singular_value(const Mat2& m);

}  // namespace springopt
