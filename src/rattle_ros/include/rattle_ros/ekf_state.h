#pragma once
// ff_msgs/EkfState (gnc/ekf) as the 13-D state of rattle_core's model: [r, v, q (x y z w), ω], the frames
// FSW's EKF publishes (world position, velocity and attitude, body rates).

#include <ff_msgs/EkfState.h>

#include "rattle_core/rigid_body_model.h"

namespace rattle {

inline State StateFromEkf(const ff_msgs::EkfState& msg) {
  State x;
  x << msg.pose.position.x, msg.pose.position.y, msg.pose.position.z, msg.velocity.x, msg.velocity.y, msg.velocity.z,
      msg.pose.orientation.x, msg.pose.orientation.y, msg.pose.orientation.z, msg.pose.orientation.w, msg.omega.x,
      msg.omega.y, msg.omega.z;
  return x;
}

}  // namespace rattle
