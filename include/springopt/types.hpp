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

}  // namespace springopt
