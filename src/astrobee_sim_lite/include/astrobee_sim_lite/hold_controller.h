#pragma once
// Stand-in for FSW's own controller (gnc/ctl) in its stop mode: a PD law that holds the pose the robot
// had when the controller became active, with the flight mode's gains scaled by the mass and inertia
// of mob/inertia (FSW's gains are per unit mass / inertia). ROS-free.

#include <Eigen/Core>

#include "rattle_core/flight_modes.h"
#include "rattle_core/rigid_body_model.h"

namespace astrobee_sim_lite {

// The navigation state the controller sees (gnc/ekf): world position/velocity, world <- body attitude,
// body rates.
struct NavState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

class HoldController {
 public:
  // Holds `at` from now on.
  void Hold(const NavState& at);
  bool holding() const { return holding_; }
  void Release() { holding_ = false; }
  const NavState& target() const { return target_; }

  // Body force and torque about the centre of mass for state `now`; zero when not holding.
  // `position_error` / `attitude_error` receive the errors (world frame, body rotation vector).
  rattle::Input Wrench(const NavState& now, const rattle::InertialParams& inertia, const rattle::FlightModeSpec& gains,
                       Eigen::Vector3d* position_error, Eigen::Vector3d* attitude_error) const;

 private:
  bool holding_ = false;
  NavState target_;
};

}  // namespace astrobee_sim_lite
