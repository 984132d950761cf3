#include "springopt/joint.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace springopt {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// |det A| below this fraction of ‖A‖_F² counts as singular: the tensions would carry
// fewer than ~4 significant digits.
constexpr double kSingularRelDet = 1e-12;

}  // namespace

double platform_x(const JointGeometry& g, Pose p) { return -(p.y - g.d) * std::tan(p.theta); }

Kinematics kinematics(const JointGeometry& g, Pose p, PoseScratch& scratch) {
  Kinematics k;
  k.pose = p;
  const detail::AngleTrig& tr = scratch.trig(p.theta);
  const double c = tr.c, s = tr.s, t = tr.t;
  k.x = -(p.y - g.d) * t;  // platform_x
  const double sec2 = 1.0 + t * t;
  k.L[0] = Vec2(k.x - g.b * c + g.a, p.y - g.b * s);
  k.L[1] = Vec2(k.x + g.b * c - g.a, p.y + g.b * s);
  for (int m = 0; m < 2; ++m) {
    k.l[m] = k.L[m].norm();
    k.u[m] = k.L[m] / k.l[m];
    k.A(m, 0) = -k.L[m].x() * t + k.L[m].y();
  }
  const double yd = p.y - g.d;
  k.A(0, 1) = -k.L[0].x() * yd * sec2 - g.b * c * k.L[0].y() + g.b * s * k.L[0].x();
  k.A(1, 1) = -k.L[1].x() * yd * sec2 + g.b * c * k.L[1].y() - g.b * s * k.L[1].x();
  k.B = Vec2(k.l[0], k.l[1]).asDiagonal();
  // Written so that a NaN counts as singular (a NaN compares false).
  k.singular = !(std::abs(k.A.determinant()) > kSingularRelDet * k.A.squaredNorm());
  return k;
}

Kinematics kinematics(const JointGeometry& g, Pose p) {
  PoseScratch scratch;
  return kinematics(g, p, scratch);
}

Mat2 inverse_jacobian(const Kinematics& k) {
  Mat2 out;
  out.row(0) = k.A.row(0) / k.l[0];
  out.row(1) = k.A.row(1) / k.l[1];
  return out;
}

Mat32 structure_matrix(const JointGeometry& g, const Kinematics& k, PoseScratch& scratch) {
  const detail::AngleTrig& tr = scratch.trig(k.pose.theta);
  const Vec2 dir(tr.c, tr.s);
  const std::array<Vec2, 2> rho = {-g.b * dir, g.b * dir};
  Mat32 S;
  for (int m = 0; m < 2; ++m)
    S.col(m) = -Vec3(k.u[m].x(), k.u[m].y(), cross2(rho[m], k.u[m]));
  return S;
}

StructureDerivatives structure_matrix_derivatives(const JointGeometry& g, const Kinematics& k,
                                                  PoseScratch& scratch) {
  const detail::AngleTrig& tr = scratch.trig(k.pose.theta);
  const double c = tr.c, s = tr.s, t = tr.t;
  const double x_theta = -(k.pose.y - g.d) * (1.0 + t * t);  // dx/dθ
  const Vec2 dir(c, s), ddir(-s, c);
  const std::array<Vec2, 2> rho = {-g.b * dir, g.b * dir};
  const std::array<Vec2, 2> drho = {-g.b * ddir, g.b * ddir};
  // dL_m/dy = (dx/dy, 1) = (−tanθ, 1); dL_m/dθ = (dx/dθ, 0) + dρ_m/dθ.
  const Vec2 dL_dy(-t, 1.0);
  StructureDerivatives out;
  for (int m = 0; m < 2; ++m) {
    const Vec2 dL_dth = Vec2(x_theta, 0.0) + drho[m];
    const Vec2& u = k.u[m];
    const Mat2 proj = (Mat2::Identity() - u * u.transpose()) / k.l[m];
    const Vec2 du_dy = proj * dL_dy;
    const Vec2 du_dth = proj * dL_dth;
    out.dy.col(m) = -Vec3(du_dy.x(), du_dy.y(), cross2(rho[m], du_dy));
    out.dtheta.col(m) =
        -Vec3(du_dth.x(), du_dth.y(), cross2(drho[m], u) + cross2(rho[m], du_dth));
  }
  return out;
}

Mat32 structure_matrix(const JointGeometry& g, const Kinematics& k) {
  PoseScratch scratch;
  return structure_matrix(g, k, scratch);
}

StructureDerivatives structure_matrix_derivatives(const JointGeometry& g, const Kinematics& k) {
  PoseScratch scratch;
  return structure_matrix_derivatives(g, k, scratch);
}

Vec2 cable_tensions(const Kinematics& k, const Vec2& Q) {
  // A⁻ᵀ Q by the 2×2 adjugate; then scale by B.
  const Mat2& A = k.A;
  const double det = A.determinant();
  const Vec2 lam((A(1, 1) * Q.x() - A(1, 0) * Q.y()) / det,
                 (-A(0, 1) * Q.x() + A(0, 0) * Q.y()) / det);
  return Vec2(k.l[0] * lam.x(), k.l[1] * lam.y());
}

Vec2 generalised_load(Pose p, double d, const SpringForce& f_spring, const Vec3& w, PoseScratch& scratch) {
  const Mat32 P = displacement_map(p, d, scratch);
  const SpringForce w_yxm{w(wrench_axis::y), w(wrench_axis::x), w(wrench_axis::m)};  // in the spring's order
  return P.transpose() * (w_yxm.vec() - f_spring.vec());
}

Vec2 generalised_load(Pose p, double d, const SpringForce& f_spring, const Vec3& w) {
  PoseScratch scratch;
  return generalised_load(p, d, f_spring, w, scratch);
}

Mat32 joint_stiffness(const Joint& j, const Kinematics& k, const Vec2& T, PoseScratch& scratch) {
  const Mat32 S = structure_matrix(j.geometry, k, scratch);
  const StructureDerivatives dS = structure_matrix_derivatives(j.geometry, k, scratch);
  const double eac = j.cable.E_c * j.cable.A_c;
  const Vec2 kl(eac / (k.l[0] + j.cable.l_cw), eac / (k.l[1] + j.cable.l_cw));
  Mat32 KJ;
  KJ.col(pose_axis::y) = -dS.dy * T;
  KJ.col(pose_axis::theta) = -dS.dtheta * T;
  KJ -= S * kl.asDiagonal() * inverse_jacobian(k);
  return KJ;
}

Mat32 joint_stiffness(const Joint& j, const Kinematics& k, const Vec2& T) {
  PoseScratch scratch;
  return joint_stiffness(j, k, T, scratch);
}

void add_joint_stiffness(const Joint& j, Pose p, PoseMechanics* pm, PoseScratch& scratch) {
  pm->K = pm->Kp * displacement_map(p, j.geometry.d, scratch);
  pm->spring = homogenised_index(pm->K);
  if (pm->kin.singular) return;
  pm->KJ = joint_stiffness(j, pm->kin, pm->T, scratch);
  pm->joint = homogenised_index(pm->KJ);
  pm->has_joint_stiffness = true;
}

PoseMechanics evaluate_pose(const Joint& j, const Spring& s, const SpringOptions& opt, Pose p,
                            bool with_joint_stiffness, PoseScratch& scratch) {
  PoseMechanics out;
  out.kin = kinematics(j.geometry, p, scratch);
  const Vec2 end(out.kin.x, p.y);
  out.Kp = compliance(s, p, end, opt, scratch).inverse();
  out.f = SpringForce::of(out.Kp * spring_displacement(p, s.H0, j.geometry.d, opt.dx_form, scratch).vec());
  if (!out.kin.singular)
    out.T = cable_tensions(out.kin, generalised_load(p, j.geometry.d, out.f, j.external_wrench, scratch));
  if (with_joint_stiffness) add_joint_stiffness(j, p, &out, scratch);
  return out;
}

PoseMechanics evaluate_pose(const Joint& j, const Spring& s, const SpringOptions& opt, Pose p,
                            bool with_joint_stiffness) {
  PoseScratch scratch;
  return evaluate_pose(j, s, opt, p, with_joint_stiffness, scratch);
}

}  // namespace springopt
