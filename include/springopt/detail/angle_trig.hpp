// sin, cos and tan of the bending angle θ, computed together: a value, not a cache. The
// caller that evaluates many poses at one θ keeps it in its PoseScratch (spring.hpp), so a
// pose at a θ already seen costs no trigonometric call.
#pragma once

#include <cmath>
#include <limits>

namespace springopt::detail {

struct AngleTrig {
  double theta = std::numeric_limits<double>::quiet_NaN();  ///< the angle they belong to [rad]
  double s = 0.0, c = 1.0, t = 0.0;                         ///< sin θ, cos θ, tan θ
};

inline AngleTrig angle_trig(double theta) { return {theta, std::sin(theta), std::cos(theta), std::tan(theta)}; }

}  // namespace springopt::detail
