#include "rattle_core/quaternion.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/skew.h"

namespace rattle {

Quat QuatIdentity() { return Quat(0, 0, 0, 1); }

Quat QuatMultiply(const Quat& a, const Quat& b) {
  const Eigen::Vector3d ea = a.head<3>(), eb = b.head<3>();
  const double wa = a.w(), wb = b.w();
  Quat out;
  out.head<3>() = wa * eb + wb * ea + ea.cross(eb);
  out.w() = wa * wb - ea.dot(eb);
  return out;
}

Quat QuatConjugate(const Quat& q) { return Quat(-q.x(), -q.y(), -q.z(), q.w()); }

Quat QuatNormalized(const Quat& q) {
  const double n = q.norm();
  if (!(n > 0.0) || !std::isfinite(n)) return QuatIdentity();
  return q / n;
}

Quat QuatFromAxisAngle(const Eigen::Vector3d& axis, double angle) {
  const double n = axis.norm();
  if (!(n > 0.0)) return QuatIdentity();
  Quat q;
  q.head<3>() = axis / n * std::sin(0.5 * angle);
  q.w() = std::cos(0.5 * angle);
  return q;
}

Eigen::Matrix3d QuatToRotation(const Quat& q) {
  const Eigen::Vector3d e = q.head<3>();
  const double w = q.w();
  return (w * w - e.squaredNorm()) * Eigen::Matrix3d::Identity() + 2.0 * e * e.transpose() + 2.0 * w * Skew(e);
}

Eigen::Vector3d QuatRotate(const Quat& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d e = q.head<3>();
  const double w = q.w();
  return (w * w - e.squaredNorm()) * v + 2.0 * e.dot(v) * e + 2.0 * w * e.cross(v);
}

Eigen::Matrix<double, 3, 4> QuatRotateJacobian(const Quat& q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d e = q.head<3>();
  const double w = q.w();
  Eigen::Matrix<double, 3, 4> j;
  j.leftCols<3>() = -2.0 * v * e.transpose() + 2.0 * e * v.transpose() + 2.0 * e.dot(v) * Eigen::Matrix3d::Identity() -
                    2.0 * w * Skew(v);
  j.col(3) = 2.0 * w * v + 2.0 * e.cross(v);
  return j;
}

Quat QuatDerivative(const Quat& q, const Eigen::Vector3d& omega_body) {
  const Eigen::Vector3d e = q.head<3>();
  Quat d;
  d.head<3>() = 0.5 * (q.w() * omega_body + e.cross(omega_body));
  d.w() = -0.5 * e.dot(omega_body);
  return d;
}

Eigen::Matrix4d QuatDerivativeJacobianQ(const Eigen::Vector3d& omega_body) {
  Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
  j.topLeftCorner<3, 3>() = -0.5 * Skew(omega_body);
  j.topRightCorner<3, 1>() = 0.5 * omega_body;
  j.bottomLeftCorner<1, 3>() = -0.5 * omega_body.transpose();
  return j;
}

Eigen::Matrix<double, 4, 3> QuatDerivativeJacobianOmega(const Quat& q) {
  Eigen::Matrix<double, 4, 3> j;
  j.topRows<3>() = 0.5 * (q.w() * Eigen::Matrix3d::Identity() + Skew(q.head<3>()));
  j.bottomRows<1>() = -0.5 * q.head<3>().transpose();
  return j;
}

double QuatAngleBetween(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(QuatNormalized(a).dot(QuatNormalized(b))));
  return 2.0 * std::acos(d);
}

Eigen::Vector3d QuatToRotationVector(const Quat& q_in) {
  Quat q = QuatNormalized(q_in);
  if (q.w() < 0) q = -q;
  const double s = q.head<3>().norm();
  if (s < 1e-12) return 2.0 * q.head<3>();
  const double angle = 2.0 * std::atan2(s, q.w());
  return q.head<3>() / s * angle;
}

}  // namespace rattle
