// Common small types: fixed-size Eigen matrices and the pose (and, for older includers,
// the input error of input_error.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <stdexcept>
#include <string>

#include "springopt/input_error.hpp"

namespace springopt {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;

/// Pose of the upper platform in the joint's coordinates X = (y, θ) (docs/MODEL.md §1).
/// y: height of the platform centre O2 above O1 [m]; theta: bending angle [rad],
/// negative for the clockwise bend the study covers.
struct Pose {
  double y = 0.0;
  double theta = 0.0;
};

/// Index of each component in the spring's (y, x, θ) order (docs/MODEL.md §3): of a
/// displacement (Δy, Δx, θ), of a generalised force (f_y, f_x, m), of the rows and columns
/// of D and K_p, and of the rows of P = ∂(y, x, θ)/∂(y, θ) and K = K_p P. Code that picks an
/// entry names it, D(yxt::x, yxt::x) for D_xx, so that no reader takes index 0 for x.
namespace yxt {
constexpr int y = 0;      ///< Δy [m], f_y [N]
constexpr int x = 1;      ///< Δx [m], f_x [N]
constexpr int theta = 2;  ///< θ [rad], m [N·m]
}  // namespace yxt

/// Index of each component of a wrench on the platform in global axes, (F_x, F_y, M_z): of
/// Joint::external_wrench and of the rows of the structure matrix S and of K_J.
namespace wrench_axis {
constexpr int x = 0;  ///< F_x [N]
constexpr int y = 1;  ///< F_y [N]
constexpr int m = 2;  ///< M_z [N·m]
}  // namespace wrench_axis

/// Index of each joint coordinate of X = (y, θ): of Q and of the columns of P, K and K_J.
namespace pose_axis {
constexpr int y = 0;
constexpr int theta = 1;
}  // namespace pose_axis

/// Generalised force on the spring end at O2 (docs/MODEL.md §1, §3), by name: f_y and f_x
/// along the global y and x axes [N], m about z [N·m]. The linear algebra works on vec(),
/// the (y, x, θ) vector (f_y, f_x, m) that K_p maps displacements to.
struct SpringForce {
  double y = 0.0;  ///< f_y [N]
  double x = 0.0;  ///< f_x [N]
  double m = 0.0;  ///< m [N·m]
  Vec3 vec() const {
    Vec3 v;
    v(yxt::y) = y, v(yxt::x) = x, v(yxt::theta) = m;
    return v;
  }
  static SpringForce of(const Vec3& v) { return {v(yxt::y), v(yxt::x), v(yxt::theta)}; }
};

/// Displacement of the spring end from the free state, by name: Δy, Δx [m] and θ [rad];
/// vec() is the (y, x, θ) vector (Δy, Δx, θ).
struct SpringDisplacement {
  double y = 0.0;      ///< Δy [m]
  double x = 0.0;      ///< Δx [m]
  double theta = 0.0;  ///< θ [rad]
  Vec3 vec() const {
    Vec3 v;
    v(yxt::y) = y, v(yxt::x) = x, v(yxt::theta) = theta;
    return v;
  }
  static SpringDisplacement of(const Vec3& v) { return {v(yxt::y), v(yxt::x), v(yxt::theta)}; }
};

}  // namespace springopt
