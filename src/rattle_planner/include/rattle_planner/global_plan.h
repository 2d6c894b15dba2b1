#pragma once
// A global plan P_g = {x_k, u_k, t_k} (paper section III-A): translational states [r, v] every
// primitive (2 s), each with the world-frame force held until the next waypoint, and the mass the
// plan was propagated with. Between waypoints the state follows the constant-force closed form.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rattle_planner/collision_checker.h"
#include "rattle_planner/translational_model.h"

namespace rattle_planner {

struct GlobalWaypoint {
  double t = 0.0;                                   // time from the plan start [s]
  Vector6d x = Vector6d::Zero();                    // [r (m), v (m/s)], world frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // world-frame force held from t to the next waypoint [N]
};

struct GlobalPlan {
  double mass = 0.0;                      // mass estimate the plan was propagated with [kg]
  std::vector<GlobalWaypoint> waypoints;  // t strictly increasing, first t = 0

  double Duration() const { return waypoints.empty() ? 0.0 : waypoints.back().t; }
  // State at time t (clamped to the plan).
  Vector6d StateAt(double t) const;
  // Length of the position path [m] (exact segments, summed finely).
  double PathLength() const;
};

// True when the part of `plan` after time `from_t` keeps the checker's clearance everywhere;
// otherwise `hit` (optional) names the obstacle in the way and the time of the first bad segment.
bool PlanFree(const GlobalPlan& plan, double from_t, const CollisionChecker& checker, std::string* hit = nullptr);

// The earliest of `elapsed` and the plan time whose position (sampled every `step` s) is nearest to `p`:
// where the rest of the plan starts for a robot that may lag its plan's schedule (the local planner
// tracks the plan with the tube's force limit, and runs took 120-190 s over 60 s plans). An obstacle
// checked only after `elapsed` on the plan was missed when it appeared on a lagging robot.
double PlanTimeFrom(const GlobalPlan& plan, double elapsed, const Eigen::Vector3d& p, double step = 0.5);

}  // namespace rattle_planner
