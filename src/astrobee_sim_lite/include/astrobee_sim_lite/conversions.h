#pragma once
// Message <-> Eigen conversions for astrobee_sim_lite, in one place.

#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <sensor_msgs/Imu.h>

#include <vector>

#include "astrobee_sim_lite/simulator.h"

namespace astrobee_sim_lite {

void Vector3ToMsg(const Eigen::Vector3d& v, geometry_msgs::Vector3* msg);
Eigen::Vector3d Vector3FromMsg(const geometry_msgs::Vector3& msg);

// Body wrench [F; tau] of a FamCommand.
rattle::Input WrenchFromMsg(const ff_msgs::FamCommand& msg);

// Fills an EkfState (stamp and frames untouched) from a measurement and the noise sigmas.
void NavToEkfMsg(const NavMeasurement& nav, const Eigen::Vector4d& sigma, ff_msgs::EkfState* msg);

// Truth pose, twist (linear world, angular body) and the world -> body transform.
void StateToPoseMsg(const rattle::State& x, geometry_msgs::Pose* msg);
void StateToTwistMsg(const rattle::State& x, geometry_msgs::Twist* msg);
void PoseToTransformMsg(const geometry_msgs::Pose& pose, geometry_msgs::Transform* msg);

void WrenchToMsg(const rattle::Input& w, geometry_msgs::Wrench* msg);
void ImuToMsg(const ImuSample& imu, const Eigen::Vector2d& sigma, sensor_msgs::Imu* msg);
// hw/pmc/command <-> PmcCommand. False (command untouched) when the message does not hold two PMCs.
bool PmcCommandFromMsg(const ff_hw_msgs::PmcCommand& msg, PmcCommand* command);
void PmcCommandToMsg(const PmcCommand& command, ff_hw_msgs::PmcCommand* msg);
// hw/pmc/telemetry of the actuator (stamp untouched; msg->statuses preallocated or resized once). The
// impeller speed in the real PMC's counts, or with `gazebo_rpm` as FSW's Gazebo plugin writes it (rpm, 0
// above 255).
void PmcToTelemetryMsg(const PmcActuator& pmc, bool gazebo_rpm, ff_hw_msgs::PmcTelemetry* msg);

void EllipsoidsToMsg(const std::vector<rattle::Ellipsoid>& obstacles, rattle_msgs::EllipsoidArray* msg);

}  // namespace astrobee_sim_lite
