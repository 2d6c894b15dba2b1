#include "rattle_control/attitude_pd.h"

#include <Eigen/Geometry>

#include "rattle_core/quaternion.h"

namespace rattle_control {

Eigen::Vector3d AttitudeError(const Eigen::Vector4d& q, const Eigen::Vector4d& q_ref) {
  Eigen::Vector4d err =
      rattle::QuatMultiply(rattle::QuatConjugate(rattle::QuatNormalized(q_ref)), rattle::QuatNormalized(q));
  if (err.w() < 0.0) err = -err;
  return 2.0 * err.head<3>();
}

Eigen::Vector3d AttitudePdTorque(const Eigen::Vector4d& q, const Eigen::Vector3d& omega, const Eigen::Vector4d& q_ref,
                                 const Eigen::Vector3d& omega_ref, const Eigen::Vector3d& inertia,
                                 const AttitudePdSettings& settings) {
  const double wn = settings.natural_frequency;
  const Eigen::Vector3d kp = inertia * (wn * wn);
  const Eigen::Vector3d kd = inertia * (2.0 * settings.damping * wn);
  const Eigen::Vector3d e = AttitudeError(q, q_ref);
  Eigen::Vector3d tau =
      -kp.cwiseProduct(e) - kd.cwiseProduct(omega - omega_ref) + omega.cross(inertia.cwiseProduct(omega));
  if (!tau.allFinite()) return Eigen::Vector3d::Zero();
  return tau.cwiseMax(-settings.torque_limit).cwiseMin(settings.torque_limit);
}

}  // namespace rattle_control
