#include "astrobee_sim_lite/conversions.h"

#include <algorithm>
#include <cmath>

namespace astrobee_sim_lite {

void Vector3ToMsg(const Eigen::Vector3d& v, geometry_msgs::Vector3* msg) {
  msg->x = v.x();
  msg->y = v.y();
  msg->z = v.z();
}

Eigen::Vector3d Vector3FromMsg(const geometry_msgs::Vector3& msg) { return Eigen::Vector3d(msg.x, msg.y, msg.z); }

namespace {

void ToQuaternion(const Eigen::Vector4d& q, geometry_msgs::Quaternion* msg) {
  msg->x = q(0);
  msg->y = q(1);
  msg->z = q(2);
  msg->w = q(3);
}

}  // namespace

rattle::Input WrenchFromMsg(const ff_msgs::FamCommand& msg) {
  rattle::Input u;
  u << msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z, msg.wrench.torque.x, msg.wrench.torque.y,
      msg.wrench.torque.z;
  return u;
}

void NavToEkfMsg(const NavMeasurement& nav, const Eigen::Vector4d& sigma, ff_msgs::EkfState* msg) {
  msg->pose.position.x = nav.position.x();
  msg->pose.position.y = nav.position.y();
  msg->pose.position.z = nav.position.z();
  ToQuaternion(nav.orientation, &msg->pose.orientation);
  Vector3ToMsg(nav.velocity, &msg->velocity);
  Vector3ToMsg(nav.omega, &msg->omega);
  Vector3ToMsg(nav.accel, &msg->accel);
  // cov_diag order: orientation, gyro bias, velocity, accel bias, position.
  for (int i = 0; i < 3; ++i) {
    msg->cov_diag[i] = static_cast<float>(sigma(2) * sigma(2));
    msg->cov_diag[3 + i] = 0.0f;
    msg->cov_diag[6 + i] = static_cast<float>(sigma(1) * sigma(1));
    msg->cov_diag[9 + i] = 0.0f;
    msg->cov_diag[12 + i] = static_cast<float>(sigma(0) * sigma(0));
  }
  msg->confidence = ff_msgs::EkfState::CONFIDENCE_GOOD;
  msg->status = 0;
  msg->estimating_bias = false;
}

void StateToPoseMsg(const rattle::State& x, geometry_msgs::Pose* msg) {
  msg->position.x = x(rattle::kPos);
  msg->position.y = x(rattle::kPos + 1);
  msg->position.z = x(rattle::kPos + 2);
  ToQuaternion(x.segment<4>(rattle::kQuat), &msg->orientation);
}

void StateToTwistMsg(const rattle::State& x, geometry_msgs::Twist* msg) {
  Vector3ToMsg(x.segment<3>(rattle::kVel), &msg->linear);
  Vector3ToMsg(x.segment<3>(rattle::kOmega), &msg->angular);
}

void PoseToTransformMsg(const geometry_msgs::Pose& pose, geometry_msgs::Transform* msg) {
  msg->translation.x = pose.position.x;
  msg->translation.y = pose.position.y;
  msg->translation.z = pose.position.z;
  msg->rotation = pose.orientation;
}

void WrenchToMsg(const rattle::Input& w, geometry_msgs::Wrench* msg) {
  Vector3ToMsg(w.head<3>(), &msg->force);
  Vector3ToMsg(w.tail<3>(), &msg->torque);
}

void ImuToMsg(const ImuSample& imu, const Eigen::Vector2d& sigma, sensor_msgs::Imu* msg) {
  msg->orientation.w = 1.0;
  msg->orientation_covariance[0] = -1.0;  // no orientation from this IMU
  Vector3ToMsg(imu.gyro, &msg->angular_velocity);
  Vector3ToMsg(imu.accel, &msg->linear_acceleration);
  for (int i = 0; i < 3; ++i) {
    msg->linear_acceleration_covariance[4 * i] = sigma(0) * sigma(0);
    msg->angular_velocity_covariance[4 * i] = sigma(1) * sigma(1);
  }
}

bool PmcCommandFromMsg(const ff_hw_msgs::PmcCommand& msg, PmcCommand* command) {
  if (msg.goals.size() != static_cast<std::size_t>(rattle::fam::kModules)) return false;
  for (int m = 0; m < rattle::fam::kModules; ++m) {
    command->motor_speed[m] = msg.goals[m].motor_speed;
    for (int i = 0; i < rattle::fam::kNozzlesPerModule; ++i) {
      command->nozzle_positions(m * rattle::fam::kNozzlesPerModule + i) = msg.goals[m].nozzle_positions[i];
    }
  }
  return true;
}

void PmcCommandToMsg(const PmcCommand& command, ff_hw_msgs::PmcCommand* msg) {
  msg->goals.resize(rattle::fam::kModules);
  for (int m = 0; m < rattle::fam::kModules; ++m) {
    msg->goals[m].motor_speed = command.motor_speed[m];
    for (int i = 0; i < rattle::fam::kNozzlesPerModule; ++i) {
      const double p = command.nozzle_positions(m * rattle::fam::kNozzlesPerModule + i);
      msg->goals[m].nozzle_positions[i] = static_cast<std::uint8_t>(std::clamp(std::lround(p), 0L, 255L));
    }
  }
}

void PmcToTelemetryMsg(const PmcActuator& pmc, bool gazebo_rpm, ff_hw_msgs::PmcTelemetry* msg) {
  msg->statuses.resize(rattle::fam::kModules);
  for (int m = 0; m < rattle::fam::kModules; ++m) {
    ff_hw_msgs::PmcStatus& st = msg->statuses[m];
    const double speed = pmc.impeller_speed()(m);
    st.motor_speed =
        gazebo_rpm ? rattle::fam::ImpellerSpeedToGazeboRpm(speed) : rattle::fam::ImpellerSpeedToTelemetry(speed);
    // Plenum pressure in Pa, clamped to the field (the ICD's counts are not public).
    st.pressure = static_cast<std::uint16_t>(std::clamp(pmc.output().delta_pressure(m), 0.0, 65535.0));
    st.command_id = 0;
  }
}

void EllipsoidsToMsg(const std::vector<rattle::Ellipsoid>& obstacles, rattle_msgs::EllipsoidArray* msg) {
  msg->ellipsoids.resize(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const rattle::Ellipsoid& e = obstacles[i];
    auto& out = msg->ellipsoids[i];
    out.name = e.name;
    out.center.x = e.center.x();
    out.center.y = e.center.y();
    out.center.z = e.center.z();
    Vector3ToMsg(e.semi_axes, &out.semi_axes);
    out.perceived = e.perceived;
  }
}

}  // namespace astrobee_sim_lite
