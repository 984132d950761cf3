// Common small types: fixed-size Eigen matrices, the pose, and the input error.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <stdexcept>
#include <string>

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

/// Thrown for anything wrong with the user's input (problem file, catalogue, CSV row,
/// command-line value). The message names the source (file, JSON path or CSV row),
/// the value and the rule it breaks; the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace springopt
