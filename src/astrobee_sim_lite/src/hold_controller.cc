#include "astrobee_sim_lite/hold_controller.h"

#include "rattle_core/quaternion.h"

namespace astrobee_sim_lite {

void HoldController::Hold(const NavState& at) {
  target_ = at;
  target_.orientation = rattle::QuatNormalized(at.orientation);
  holding_ = true;
}

rattle::Input HoldController::Wrench(const NavState& now, const rattle::InertialParams& inertia,
                                     const rattle::FlightModeSpec& gains, Eigen::Vector3d* position_error,
                                     Eigen::Vector3d* attitude_error) const {
  rattle::Input w = rattle::Input::Zero();
  position_error->setZero();
  attitude_error->setZero();
  if (!holding_) return w;
  const rattle::Quat q = rattle::QuatNormalized(now.orientation);
  *position_error = target_.position - now.position;
  const Eigen::Vector3d accel_world =
      gains.pos_kp.cwiseProduct(*position_error) - gains.vel_kd.cwiseProduct(now.velocity);
  w.head<3>() = inertia.mass * rattle::QuatRotate(rattle::QuatConjugate(q), accel_world);
  // Rotation from the current body to the target attitude, in body axes (shortest way round).
  *attitude_error = rattle::QuatToRotationVector(rattle::QuatMultiply(rattle::QuatConjugate(q), target_.orientation));
  const Eigen::Vector3d alpha = gains.att_kp.cwiseProduct(*attitude_error) - gains.omega_kd.cwiseProduct(now.omega);
  w.tail<3>() = inertia.inertia.cwiseProduct(alpha);
  return w;
}

}  // namespace astrobee_sim_lite
