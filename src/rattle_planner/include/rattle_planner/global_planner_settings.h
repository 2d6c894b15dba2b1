#pragma once
// Settings of the global planner (rattle_planner/README.md, "Global planner"), with the reference
// implementation's values as defaults. Validate() throws SettingsError naming the bad field.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"

namespace rattle_planner {

using rattle::SettingsError;

// kRrt: the kinodynamic RRT with RATTLE's steer (the primitive ending nearest the sample, its whole
// segment certified). OMPL's planners as peers, with OMPL's own steering (a random primitive, propagated
// while every step is valid) on the same primitives, propagator and validity checks: kSst, kKpiece
// (KPIECE1, projection onto the position), kControlRrt (plain control RRT).
enum class GlobalAlgorithm { kRrt, kSst, kKpiece, kControlRrt };

struct GlobalPlannerSettings {
  GlobalAlgorithm algorithm = GlobalAlgorithm::kRrt;  // kinodynamic RRT (paper) or an OMPL peer
  double primitive_force = 0.1;             // magnitude of the default primitives: +-F on each world axis, and zero [N]
  std::vector<Eigen::Vector3d> primitives;  // world-frame forces [N]; empty = the 7 default primitives
  double hold_time = 2.0;                   // every primitive is held this long; also the waypoint spacing [s]
  double integration_step = 0.05;           // propagation step (states OMPL sees inside a primitive) [s]
  int max_iterations = 10000;               // planner iterations before giving up
  double time_limit = 1.0;                  // wall-clock limit per plan [s]
  double goal_bias = 0.05;                  // probability of steering toward the goal region
  double goal_tolerance = 0.2;              // goal region: position within this distance of the goal [m]
  double velocity_weight = 0.01;            // tree distance |dp| + w |dv|
  double max_speed = 0.05;                  // |v| limit [m/s]
  Eigen::Vector3d robot_semi_axes = Eigen::Vector3d::Constant(0.25);  // robot bounding ellipsoid [m]
  double collision_margin = 0.06;    // clearance demanded beyond contact, for tracking error [m] (above the
                                     //   local planner's obstacle_margin, so its plans are feasible there)
  bool steer_best_primitive = true;  // RRT steer: the primitive ending nearest the sample (false: one
                                     //   random primitive, OMPL's default)
  int steer_checked_candidates = 1;  // RRT steer: how many of the nearest-ending primitives are checked for
                                     //   collision before the sample is given up (0: all of them)
  // SST's radii must be well below a primitive's length, which from rest is only
  // F t^2 / 2m = 1.3 cm: with larger ones SST prunes almost every new node.
  double sst_selection_radius = 0.02;  // SST only: selection radius (tree distance units)
  double sst_pruning_radius = 0.005;   // SST only: pruning radius (tree distance units)
  double kpiece_cell_size = 0.1;       // KPIECE1 only: grid cell of its position projection [m]
  bool shortcut = false;               // shortcut the path found (plan_shortcut.h), whichever the algorithm
  int shortcut_candidates = 4000;      // joins a shortcut tries at most

  // The primitive set in use (the explicit list, or the 7 default primitives).
  std::vector<Eigen::Vector3d> PrimitiveForces() const;
  // Steps per primitive: hold_time / integration_step, rounded.
  unsigned int StepsPerPrimitive() const;
  void Validate() const;
};

// The keys of GlobalPlannerSettings (field names; `robot_radius` sets robot_semi_axes to a sphere).
void DescribeGlobalPlannerSettings(GlobalPlannerSettings* s, rattle::SettingsTable* table);

// Defaults with the robot's bounding sphere taken from the scenario (`robot.radius`).
GlobalPlannerSettings GlobalSettingsFromScenario(const rattle::Scenario& scenario);

// "rrt", "sst", "kpiece" or "control_rrt"; throws SettingsError for anything else.
GlobalAlgorithm ParseGlobalAlgorithm(const std::string& name);
const char* GlobalAlgorithmName(GlobalAlgorithm algorithm);

// Retrying a plan that timed out (a loaded machine, an unlucky seed): each retry has its own seed and the
// budget (time and iterations) grown by `budget_growth` over the previous attempt's. Other failures
// (start or goal in collision or out of bounds, bad input) are not retried: the same problem fails again.
struct GlobalRetrySettings {
  int retries = 3;             // retries after the first attempt (0: none)
  double budget_growth = 2.0;  // budget factor per retry (1, 2, 4, 8 x the settings' budget)
};

}  // namespace rattle_planner
