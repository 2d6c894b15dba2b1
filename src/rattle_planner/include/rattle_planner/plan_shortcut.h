#pragma once
// Shortcutting a global plan. The RRT returns the first path its tree finds: from a start far from rest or
// around a new obstacle it loops (iss_replan's replan around the astronaut: 3.5 m where 2 m would do, 100
// s of flight). A shortcut replaces the waypoints between two of the plan's states with fewer pieces of the
// same length (the plan's hold_time), each holding the force of least total effort that joins the two
// states exactly; it is kept when every piece stays within the force, the speed limit, the bounds, the
// checker's clearance (escape and perceived margins included) and extra_clearance beyond it. Greedy from
// the start, the farthest state first. ROS-free.

#include "rattle_core/scenario.h"
#include "rattle_planner/collision_checker.h"
#include "rattle_planner/global_plan.h"

namespace rattle_planner {

struct ShortcutLimits {
  double hold_time = 2.0;     // length of each new piece [s] (the plan's waypoint spacing)
  double max_force = 0.1;     // |force| of each piece [N] (a primitive's)
  double max_speed = 0.05;    // |v| [m/s]
  int max_candidates = 4000;  // joins tried before it stops (each is O(pieces); collision checks last)
  // Clearance a join keeps beyond the checker's, sampled every `sample_time`: a shortcut otherwise runs
  // along an obstacle at exactly the margin, and the first growth of the tube (a grasp) blocks the plan
  // where the robot has no other way past (iss_payload, by the wall).
  double extra_clearance = 0.02;  // [m]
  double sample_time = 0.1;       // [s]
};

struct ShortcutResult {
  int shortcuts = 0;                                   // joins kept
  int candidates = 0;                                  // joins tried
  double duration_before = 0.0, duration_after = 0.0;  // [s]
};

// The forces `pieces` pieces of `h` s each must hold to take the point mass `mass` from `from` to `to`
// exactly, with the least sum of squared forces; false when pieces < 2 (one piece cannot set both the
// position and the velocity). `forces` gets `pieces` entries.
bool JoiningForces(const Vector6d& from, const Vector6d& to, double mass, int pieces, double h,
                   std::vector<Eigen::Vector3d>* forces);

// Shortcuts `plan` in place (its mass, first and last states kept).
ShortcutResult ShortcutPlan(const CollisionChecker& checker, const rattle::Bounds& bounds, const ShortcutLimits& limits,
                            GlobalPlan* plan);

}  // namespace rattle_planner
