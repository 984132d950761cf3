// The cable-driven hybrid joint: kinematics and velocity Jacobian (paper eqs. 1–6),
// cable tensions from statics (docs/MODEL.md §2), Cartesian stiffness and its index
// (eqs. 20–24, docs/MODEL.md §4). Units: SI; pose X = (y, θ).
#pragma once

#include <string>

#include <array>
#include <limits>

#include "springopt/spring.hpp"
#include "springopt/stiffness_index.hpp"
#include "springopt/types.hpp"

namespace springopt {

/// Platform geometry (docs/MODEL.md §1): A_m = (∓a, 0), B_m = (∓b, 0) in the platform frame,
/// pivot at (0, d). All in metres, a, b, d > 0.
struct JointGeometry {
  double a = 0.0;
  double b = 0.0;
  double d = 0.0;
};

/// Cable as a massless linear spring (eq. 24): k_m = E_c A_c / (l_m + l_cw).
struct CableModel {
  double E_c = 0.0;   ///< modulus [Pa]
  double A_c = 0.0;   ///< cross-section [m²]
  double l_cw = 0.0;  ///< winch length, constant [m]
};

struct Joint {
  JointGeometry geometry;
  CableModel cable;
  /// External wrench on the platform at O2, global axes: (F_x [N], F_y [N], M_z [N·m]).
  /// Zero in the paper's study.
  Vec3 external_wrench = Vec3::Zero();
  /// True when every field is within its documented range (docs/PROBLEM-FORMAT.md); else
  /// false with the first broken rule, "FIELD: RULE (value V)", in *why (if non-null).
  bool valid(std::string* why = nullptr) const;
};

/// x of the platform centre from the shaft constraint, eq. (1): x = −(y − d) tan θ [m].
double platform_x(const JointGeometry& g, Pose p);

/// Kinematic state at a pose (eqs. 2–5).
struct Kinematics {
  Pose pose;
  double x = 0.0;                 ///< eq. (1) [m]
  std::array<Vec2, 2> L;          ///< cable vectors A_m → B_m [m]
  std::array<double, 2> l{};      ///< cable lengths [m]
  std::array<Vec2, 2> u;          ///< unit vectors L_m / l_m
  Mat2 A = Mat2::Zero();          ///< eq. (5): B q̇ = A Ẋ [m², m²/rad]
  Mat2 B = Mat2::Zero();          ///< diag(l1, l2) [m]
  bool singular = false;          ///< det A = 0 to round-off: tensions undefined
};

/// With `scratch` (spring.hpp, PoseScratch), the trigonometry of θ is the scratch's.
Kinematics kinematics(const JointGeometry& g, Pose p, PoseScratch& scratch);
Kinematics kinematics(const JointGeometry& g, Pose p);

/// J⁻¹ = ∂l/∂X = B⁻¹ A (2×2). Precondition: lengths > 0.
Mat2 inverse_jacobian(const Kinematics& k);

/// Structure matrix S (3×2), rows (F_x, F_y, M_z): the cable wrench on the platform is S T.
Mat32 structure_matrix(const JointGeometry& g, const Kinematics& k, PoseScratch& scratch);
Mat32 structure_matrix(const JointGeometry& g, const Kinematics& k);

/// Total derivatives ∂S/∂y and ∂S/∂θ with x following the constraint (analytic).
struct StructureDerivatives {
  Mat32 dy;
  Mat32 dtheta;
};
StructureDerivatives structure_matrix_derivatives(const JointGeometry& g, const Kinematics& k,
                                                  PoseScratch& scratch);
StructureDerivatives structure_matrix_derivatives(const JointGeometry& g, const Kinematics& k);

/// Cable tensions T = Jᵀ Q = B A⁻ᵀ Q for the generalised force Q (in (y, θ)) that the
/// cables must balance (docs/MODEL.md §2). Precondition: !k.singular.
Vec2 cable_tensions(const Kinematics& k, const Vec2& Q);

/// Generalised force in (y, θ) the cables balance: Q = −Pᵀ f + Pᵀ w_ext,
/// f = (f_y, f_x, m) on the spring end, w_ext = (F_x, F_y, M_z) on the platform.
Vec2 generalised_load(Pose p, double d, const SpringForce& f_spring, const Vec3& external_wrench,
                      PoseScratch& scratch);
Vec2 generalised_load(Pose p, double d, const SpringForce& f_spring, const Vec3& external_wrench);

/// Cartesian stiffness K_J (3×2, rows (F_x, F_y, M_z), columns (y, θ)), eq. (21):
/// K_J = −[∂S/∂y T, ∂S/∂θ T] − S K_l J⁻¹.
Mat32 joint_stiffness(const Joint& j, const Kinematics& k, const Vec2& T, PoseScratch& scratch);
Mat32 joint_stiffness(const Joint& j, const Kinematics& k, const Vec2& T);

/// Everything at one pose for one spring.
struct PoseMechanics {
  Kinematics kin;
  Mat3 Kp = Mat3::Zero();  ///< D⁻¹, order (y, x, θ)
  Mat32 K = Mat32::Zero(); ///< K_p P, eq. (14)
  SpringForce f;           ///< generalised force on the spring end: f.y, f.x [N], f.m [N·m]
  Vec2 T = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  ///< NaN when singular
  StiffnessIndex spring;   ///< f from K
  bool has_joint_stiffness = false;
  Mat32 KJ = Mat32::Zero();
  StiffnessIndex joint;    ///< f_J from K_J
};

/// Evaluates a pose. With `with_joint_stiffness` false, K, K_J and the indices f and f_J
/// are skipped (left zero; feasibility needs only x, l and T). Preconditions: valid
/// inputs (see problem.hpp). `scratch` (spring.hpp, PoseScratch) keeps the trigonometry of θ
/// and the coil sums of (s.n, θ) between calls: a loop over y at fixed θ with one scratch
/// costs O(1) a pose; the result is bit for bit the same with any scratch.
PoseMechanics evaluate_pose(const Joint& j, const Spring& s, const SpringOptions& opt, Pose p,
                            bool with_joint_stiffness, PoseScratch& scratch);
/// The same with a fresh scratch of its own (O(n) a call).
PoseMechanics evaluate_pose(const Joint& j, const Spring& s, const SpringOptions& opt, Pose p,
                            bool with_joint_stiffness = true);

/// Completes a pose evaluated without stiffness: K, f, and (unless singular) K_J and f_J,
/// exactly as evaluate_pose(..., true, ...) computes them (which calls this), so that a
/// pose first evaluated for feasibility costs only its stiffness when it turns out to be
/// feasible. Precondition: `pm` is evaluate_pose(j, s, opt, p, false, ...) of this pose.
void add_joint_stiffness(const Joint& j, Pose p, PoseMechanics* pm, PoseScratch& scratch);

}  // namespace springopt
