#pragma once
// Kinodynamic global planner (paper section III-A) on OMPL's control layer: 6-D state [r, v] in the
// scenario bounds and speed limit, translational dynamics with the current mass estimate, motion
// primitives as the control set, goal region = position tolerance. The paper's RRT with a
// best-primitive steer, or OMPL's SST on the same setup for comparison. ROS-free.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/collision_checker.h"
#include "rattle_planner/global_plan.h"
#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {

// A start moving at (nearly) the speed limit leaves the tree almost no primitive that stays under it;
// callers planning from a measured state scale its velocity to at most this fraction of the limit.
constexpr double kStartSpeedFraction = 0.8;

struct GlobalProblem {
  Vector6d start = Vector6d::Zero();               // current [r, v], world frame
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  // goal position [m]
  rattle::Bounds bounds;                           // limits on the robot's centre
  std::vector<rattle::Ellipsoid> obstacles;
  double mass = 0.0;               // current mass estimate [kg]
  unsigned int seed = 1;           // seeds every random choice of this plan
  double budget_scale = 1.0;       // multiplies the settings' time_limit and max_iterations
  double margin = -1.0;            // clearance beyond contact [m]; < 0: the settings'
  double perceived_margin = -1.0;  // ... from a perceived obstacle (<= margin); < 0: margin
};

enum class GlobalPlanStatus {
  kSuccess,
  kInvalidInput,  // non-finite numbers, non-positive mass, start faster than the limit
  kStartOutOfBounds,
  kStartInCollision,
  kGoalOutOfBounds,
  kGoalInCollision,
  kTimeout,  // no plan within the time or iteration limit
};

const char* GlobalPlanStatusName(GlobalPlanStatus status);

struct GlobalPlanResult {
  GlobalPlanStatus status = GlobalPlanStatus::kInvalidInput;
  std::string reason;                                                   // human-readable; empty on success
  GlobalPlan plan;                                                      // empty unless kSuccess
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> tree_edges;  // positions, when requested
  int iterations = 0;
  int tree_size = 0;
  double solve_time_s = 0.0;          // wall clock, including set-up
  double collision_margin = 0.0;      // margin used: the problem's, or the settings'
  std::vector<std::string> escaping;  // obstacles the start was inside the margin of (the plan gets away first)
  Escape escape;                      // the margins that let it (check the plan with them: SetEscape)
  int shortcuts = 0;                  // shortcuts made in the path found (plan_shortcut.h)
  double found_duration = 0.0;        // the path's duration as found, before them [s]
  bool ok() const { return status == GlobalPlanStatus::kSuccess; }
};

class GlobalPlanner {
 public:
  // Throws SettingsError for invalid settings.
  explicit GlobalPlanner(const GlobalPlannerSettings& settings);

  // Plans from problem.start to the goal region. Never throws for bad problems: they come back as a
  // status with a reason. `tree_edges` is filled when `keep_tree` (for visualisation).
  GlobalPlanResult Plan(const GlobalProblem& problem, bool keep_tree = false) const;

  // Checks start and goal (bounds, speed, collision); kSuccess when plannable.
  GlobalPlanStatus CheckProblem(const GlobalProblem& problem, const CollisionChecker& checker,
                                std::string* reason) const;

  const GlobalPlannerSettings& settings() const { return settings_; }

  // How fast an escaping obstacle's margin grows back, per metre from the start (see Plan): moving
  // straight away gains clearance at 1 per metre, so any heading within 60 degrees of that gets clear.
  static constexpr double kEscapeGrowth = 0.5;

 private:
  // Sets the checker's escape for the obstacles problem.start is inside the margin of; their names.
  std::vector<std::string> SetEscape(const GlobalProblem& problem, CollisionChecker* checker) const;

  GlobalPlannerSettings settings_;
};

// One failed attempt, reported before the next is made (attempt counts from 1).
using GlobalRetryCallback = std::function<void(int attempt, const GlobalPlanResult& failed)>;

// Plans `problem` with retries. The result is the last attempt's; `attempts` (if given) receives the
// number made, `total_time_s` their summed solve time.
GlobalPlanResult PlanWithRetries(const GlobalPlanner& planner, GlobalProblem problem, const GlobalRetrySettings& retry,
                                 bool keep_tree, const GlobalRetryCallback& on_retry, int* attempts = nullptr,
                                 double* total_time_s = nullptr);

}  // namespace rattle_planner
