#pragma once
// Quaternion-feedback attitude control (Wie & Barba 1985): tau = -Kp e - Kd (omega - omega_ref)
// + omega x I omega, with e the vector part of the error quaternion q_ref^-1 q taken on the short
// way round, gains from a natural frequency and damping ratio per axis, saturated per axis.

#include <Eigen/Core>

#include "rattle_core/scenario.h"

namespace rattle_control {

struct AttitudePdSettings {
  double natural_frequency = 0.4;  // [rad/s]
  double damping = 0.9;            // damping ratio (0.9: < 1 % overshoot on a linearised axis)
  Eigen::Vector3d torque_limit = rattle::RobotSpec().torque_limit;  // [N m] (the scenario's robot.torque_limit)
};

// Attitude error vector 2 * vec(q_ref^-1 q), sign chosen for the shorter rotation [rad, small angle].
Eigen::Vector3d AttitudeError(const Eigen::Vector4d& q, const Eigen::Vector4d& q_ref);

// Body torque for attitude q, body rate omega, reference q_ref / omega_ref, principal inertia.
Eigen::Vector3d AttitudePdTorque(const Eigen::Vector4d& q, const Eigen::Vector3d& omega, const Eigen::Vector4d& q_ref,
                                 const Eigen::Vector3d& omega_ref, const Eigen::Vector3d& inertia,
                                 const AttitudePdSettings& settings);

}  // namespace rattle_control
