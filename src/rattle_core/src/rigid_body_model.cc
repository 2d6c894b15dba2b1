#include "rattle_core/rigid_body_model.h"

#include "rattle_core/quaternion.h"
#include "rattle_core/skew.h"

namespace rattle {

Theta InertialParams::ToTheta() const { return Theta(mass, inertia.x(), inertia.y(), inertia.z()); }

InertialParams InertialParams::WithTheta(const Theta& theta) const {
  InertialParams p = *this;
  p.mass = theta(0);
  p.inertia = theta.tail<3>();
  return p;
}

BodyAcceleration ComputeBodyAcceleration(const Eigen::Vector3d& omega, const Input& u, const InertialParams& p) {
  const Eigen::Vector3d force = u.head<3>();
  const Eigen::Vector3d torque = u.tail<3>();
  const Eigen::Vector3d& c = p.com_offset;
  const Eigen::Vector3d g = torque - c.cross(force) - omega.cross(p.inertia.cwiseProduct(omega));
  BodyAcceleration acc;
  acc.angular = g.cwiseQuotient(p.inertia);
  acc.linear = force / p.mass + c.cross(acc.angular) - omega.cross(omega.cross(c));
  return acc;
}

State StateDerivative(const State& x, const Input& u, const InertialParams& p) {
  const Quat q = x.segment<4>(kQuat);
  const Eigen::Vector3d omega = x.segment<3>(kOmega);
  const BodyAcceleration acc = ComputeBodyAcceleration(omega, u, p);
  State xdot;
  xdot.segment<3>(kPos) = x.segment<3>(kVel);
  xdot.segment<3>(kVel) = QuatRotate(q, acc.linear);
  xdot.segment<4>(kQuat) = QuatDerivative(q, omega);
  xdot.segment<3>(kOmega) = acc.angular;
  return xdot;
}

void LinearizeDynamics(const State& x, const Input& u, const InertialParams& p, ModelJacobians* jac) {
  const Quat q = x.segment<4>(kQuat);
  const Eigen::Vector3d w = x.segment<3>(kOmega);
  const Eigen::Vector3d force = u.head<3>();
  const Eigen::Vector3d& c = p.com_offset;
  const Eigen::Vector3d& inertia = p.inertia;
  const Eigen::Vector3d inv_inertia = inertia.cwiseInverse();
  const Eigen::Matrix3d inv_i = inv_inertia.asDiagonal();
  const Eigen::Matrix3d skew_c = Skew(c);
  const BodyAcceleration acc = ComputeBodyAcceleration(w, u, p);
  const Eigen::Vector3d g = acc.angular.cwiseProduct(inertia);
  const Eigen::Matrix3d rot = QuatToRotation(q);

  // Angular acceleration alpha = I^-1 g.
  const Eigen::Matrix3d dalpha_dw = inv_i * (Skew(inertia.cwiseProduct(w)) - Skew(w) * inertia.asDiagonal());
  const Eigen::Matrix3d dalpha_df = -inv_i * skew_c;
  const Eigen::Matrix3d& dalpha_dtau = inv_i;
  Eigen::Matrix<double, 3, 4> dalpha_dtheta = Eigen::Matrix<double, 3, 4>::Zero();
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d dg = -w(j) * Skew(w).col(j);
    dalpha_dtheta.col(1 + j) = inv_i * dg;
    dalpha_dtheta(j, 1 + j) -= g(j) * inv_inertia(j) * inv_inertia(j);
  }

  // Linear acceleration a = F/m + c x alpha - w x (w x c).
  const Eigen::Matrix3d da_dw =
      skew_c * dalpha_dw - (w.dot(c) * Eigen::Matrix3d::Identity() + w * c.transpose() - 2.0 * c * w.transpose());
  const Eigen::Matrix3d da_df = Eigen::Matrix3d::Identity() / p.mass + skew_c * dalpha_df;
  const Eigen::Matrix3d da_dtau = skew_c * dalpha_dtau;
  Eigen::Matrix<double, 3, 4> da_dtheta = skew_c * dalpha_dtheta;
  da_dtheta.col(0) = -force / (p.mass * p.mass);

  jac->A.setZero();
  jac->B.setZero();
  jac->G.setZero();
  jac->A.block<3, 3>(kPos, kVel).setIdentity();
  jac->A.block<3, 4>(kVel, kQuat) = QuatRotateJacobian(q, acc.linear);
  jac->A.block<3, 3>(kVel, kOmega) = rot * da_dw;
  jac->A.block<4, 4>(kQuat, kQuat) = QuatDerivativeJacobianQ(w);
  jac->A.block<4, 3>(kQuat, kOmega) = QuatDerivativeJacobianOmega(q);
  jac->A.block<3, 3>(kOmega, kOmega) = dalpha_dw;

  jac->B.block<3, 3>(kVel, 0) = rot * da_df;
  jac->B.block<3, 3>(kVel, 3) = rot * da_dtau;
  jac->B.block<3, 3>(kOmega, 0) = dalpha_df;
  jac->B.block<3, 3>(kOmega, 3) = dalpha_dtau;

  jac->G.block<3, 4>(kVel, 0) = rot * da_dtheta;
  jac->G.block<3, 4>(kOmega, 0) = dalpha_dtheta;
}

void LinearizeInComOffset(const Eigen::Vector3d& omega, const Input& u, const InertialParams& p, Eigen::Matrix3d* da_dc,
                          Eigen::Matrix3d* dalpha_dc) {
  const BodyAcceleration acc = ComputeBodyAcceleration(omega, u, p);
  // g = tau - c x F - ... = tau + [F]x c - ...
  *dalpha_dc = p.inertia.cwiseInverse().asDiagonal() * Skew(u.head<3>());
  const Eigen::Matrix3d skew_w = Skew(omega);
  *da_dc = -Skew(acc.angular) + Skew(p.com_offset) * (*dalpha_dc) - skew_w * skew_w;
}

namespace {

// World-frame velocity of the centre of mass.
Eigen::Vector3d CenterOfMassVelocity(const State& x, const InertialParams& p) {
  const Quat q = x.segment<4>(kQuat);
  const Eigen::Vector3d w = x.segment<3>(kOmega);
  return x.segment<3>(kVel) + QuatRotate(q, w.cross(p.com_offset));
}

}  // namespace

double KineticEnergy(const State& x, const InertialParams& p) {
  const Eigen::Vector3d w = x.segment<3>(kOmega);
  return 0.5 * p.mass * CenterOfMassVelocity(x, p).squaredNorm() + 0.5 * w.dot(p.inertia.cwiseProduct(w));
}

Eigen::Vector3d LinearMomentumWorld(const State& x, const InertialParams& p) {
  return p.mass * CenterOfMassVelocity(x, p);
}

Eigen::Vector3d AngularMomentumWorld(const State& x, const InertialParams& p) {
  const Quat q = x.segment<4>(kQuat);
  const Eigen::Vector3d w = x.segment<3>(kOmega);
  const Eigen::Vector3d r_cm = x.segment<3>(kPos) + QuatRotate(q, p.com_offset);
  return QuatRotate(q, p.inertia.cwiseProduct(w)) + r_cm.cross(LinearMomentumWorld(x, p));
}

}  // namespace rattle
