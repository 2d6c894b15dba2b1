#include "rattle_fsw_bridge/conversions.h"

#include <cmath>
#include <cstring>

#include "rattle_core/scenario.h"

namespace rattle_fsw_bridge {

namespace fam = rattle::fam;

bool NozzleCommandFromMsg(const ff_hw_msgs::PmcCommand& msg, NozzleCommand* command, std::string* reason) {
  if (msg.goals.size() != static_cast<std::size_t>(fam::kModules)) {
    *reason = "hw/pmc/command must have 2 goals (one per PMC), got " + std::to_string(msg.goals.size());
    return false;
  }
  for (int m = 0; m < fam::kModules; ++m) {
    command->motor_speed[m] = msg.goals[m].motor_speed;
    for (int j = 0; j < fam::kNozzlesPerModule; ++j) {
      command->nozzle_positions(m * fam::kNozzlesPerModule + j) = msg.goals[m].nozzle_positions[j];
    }
  }
  return true;
}

bool ImpellerCountsFromMsg(const ff_hw_msgs::PmcTelemetry& msg, std::array<std::uint8_t, fam::kModules>* counts,
                           std::string* reason) {
  if (msg.statuses.size() != static_cast<std::size_t>(fam::kModules)) {
    *reason = "hw/pmc/telemetry must have 2 statuses (one per PMC), got " + std::to_string(msg.statuses.size());
    return false;
  }
  for (int m = 0; m < fam::kModules; ++m) (*counts)[m] = msg.statuses[m].motor_speed;
  return true;
}

void WrenchToMsg(const rattle::Input& wrench, geometry_msgs::Wrench* msg) {
  msg->force.x = wrench(0);
  msg->force.y = wrench(1);
  msg->force.z = wrench(2);
  msg->torque.x = wrench(3);
  msg->torque.y = wrench(4);
  msg->torque.z = wrench(5);
}

Eigen::Vector3d CenterOfMassFromMsg(const geometry_msgs::InertiaStamped& msg) {
  return Eigen::Vector3d(msg.inertia.com.x, msg.inertia.com.y, msg.inertia.com.z);
}

bool MergeInertia(const geometry_msgs::InertiaStamped& estimate, const geometry_msgs::InertiaStamped& fsw,
                  geometry_msgs::InertiaStamped* merged, std::string* reason) {
  const auto& e = estimate.inertia;
  const Eigen::Vector3d inertia(e.ixx, e.iyy, e.izz);
  if (!std::isfinite(e.m) || !(e.m > 0.0) || !inertia.allFinite()) {
    *reason = "the estimate on mob/inertia_est is not finite or its mass is not positive";
    return false;
  }
  if (!rattle::InertiaFeasible(inertia)) {
    *reason = "the estimate on mob/inertia_est is not a physical inertia (triangle inequality)";
    return false;
  }
  const Eigen::Vector3d com = CenterOfMassFromMsg(fsw);
  if (!com.allFinite()) {
    *reason = "the centre of mass on mob/inertia is not finite";
    return false;
  }
  *merged = fsw;
  merged->inertia.m = e.m;
  merged->inertia.ixx = e.ixx;
  merged->inertia.iyy = e.iyy;
  merged->inertia.izz = e.izz;
  merged->inertia.ixy = merged->inertia.ixz = merged->inertia.iyz = 0.0;
  return true;
}

bool MotionStateFromBytes(const std::uint8_t* data, std::size_t size, int* state) {
  // std_msgs/Header: uint32 seq, time stamp (2 x uint32), string frame_id (uint32 length + bytes).
  constexpr std::size_t kFixed = 12;
  if (size < kFixed + 4) return false;
  std::uint32_t length = 0;
  std::memcpy(&length, data + kFixed, sizeof(length));  // little-endian, as ROS 1 serializes
  const std::size_t at = kFixed + 4 + static_cast<std::size_t>(length);
  if (length > size || at >= size) return false;
  *state = static_cast<std::int8_t>(data[at]);
  return true;
}

}  // namespace rattle_fsw_bridge
