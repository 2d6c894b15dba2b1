#pragma once
// Message <-> core conversions of the planner package, as free functions (one place per package).

#include <ff_msgs/EkfState.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <rattle_msgs/InfoWeights.h>
#include <rattle_msgs/Plan.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <utility>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_planner/covar_weight.h"
#include "rattle_planner/global_plan.h"
#include "rattle_planner/local_planner.h"
#include "rattle_ros/ekf_state.h"

namespace rattle_planner {

using rattle::StateFromEkf;  // gnc/ekf as the 13-D state, unchecked (rattle_ros/ekf_state.h)

// Obstacles from `rattle/obstacles`; false with a reason for non-finite or non-positive values.
bool EllipsoidsFromMsg(const rattle_msgs::EllipsoidArray& msg, std::vector<rattle::Ellipsoid>* out,
                       std::string* reason);

// A planner's `rattle/obstacles` input: each set validated (EllipsoidsFromMsg) and applied once per revision.
class ObstacleInput {
 public:
  // True with the set in `out` when it is valid and of a revision not applied yet; false for a malformed set
  // (counted, `reason` says why; the obstacles in force stay) or one already applied (`reason` untouched).
  bool Accept(const rattle_msgs::EllipsoidArray& msg, std::vector<rattle::Ellipsoid>* out, std::string* reason);
  std::uint32_t revision() const { return revision_; }  // of the set in force
  std::uint64_t rejected() const { return rejected_; }

 private:
  bool received_ = false;
  std::uint32_t revision_ = 0;
  std::uint64_t rejected_ = 0;
};

// A global plan as a 6-D rattle_msgs/Plan (world-frame forces, zero torques); `stamp` is t_0.
void GlobalPlanToMsg(const GlobalPlan& plan, const ros::Time& stamp, std::uint32_t plan_id, double solve_time,
                     rattle_msgs::Plan* msg);

// A 6-D plan message back as a GlobalPlan; the mass is not carried by the message, so the result
// holds unit mass with each force set to the velocity change over its segment (exact for the
// constant-force segments of a global plan). False with a reason when malformed.
bool GlobalPlanFromMsg(const rattle_msgs::Plan& msg, GlobalPlan* plan, std::string* reason);

// A local plan as a 13-D rattle_msgs/Plan: node k at k dt, body-frame wrenches (the last node repeats
// zero), the horizon's FIM diagonal and the Gamma used, fallback flag and reason.
void LocalPlanToMsg(const LocalPlanResult& plan, double dt, const ros::Time& stamp, std::uint32_t plan_id,
                    rattle_msgs::Plan* msg);

// COVARWEIGHT's inputs and outputs as rattle_msgs/InfoWeights.
void InfoWeightsToMsg(const InfoWeights& weights, const CovarWeightSettings& settings, const rattle::Theta& sigma,
                      const ros::Time& stamp, rattle_msgs::InfoWeights* msg);

// rviz markers: the RRT tree (line list, at most `max_edges`), the path (line strip, sampled every
// 0.5 s) and the waypoints (sphere list). Replaces the previous set.
void GlobalPlanMarkers(const GlobalPlan& plan, const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& tree,
                       std::size_t max_edges, const ros::Time& stamp, visualization_msgs::MarkerArray* out);

}  // namespace rattle_planner
