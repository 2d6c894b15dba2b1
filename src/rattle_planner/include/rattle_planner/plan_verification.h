#pragma once
// Independent verification of a global plan, sharing no code with the planner's Bullet checks:
// integrates the waypoints' forces with RK4 every `dt` seconds, and at every step measures the
// robot's bounding sphere against each obstacle with rattle_core's exact analytic distance, the
// bounds and the speed limit; also checks that each segment ends at the next waypoint.

#include <string>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/global_plan.h"

namespace rattle_planner {

struct PlanVerification {
  bool ok = false;
  std::string reason;                 // first violation found (empty when ok)
  double min_clearance = 1e300;       // smallest sphere-obstacle distance over the plan [m]
  double max_speed = 0.0;             // largest |v| [m/s]
  double max_bound_violation = 0.0;   // largest excursion outside the bounds [m] (0 when inside)
  double max_continuity_error = 0.0;  // largest |integrated segment end - next waypoint| [m, m/s]
  int samples = 0;
};

PlanVerification VerifyGlobalPlan(const GlobalPlan& plan, const std::vector<rattle::Ellipsoid>& obstacles,
                                  double robot_radius, const rattle::Bounds& bounds, double max_speed,
                                  double dt = 0.01);

}  // namespace rattle_planner
