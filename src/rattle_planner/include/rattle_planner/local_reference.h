#pragma once
// Building a local planning problem: the global plan sampled at the local planner's nodes from the
// current time (paper: "local planning between global plan waypoints"), then the goal at rest once
// the global plan has ended.

#include <Eigen/Core>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_planner/global_plan.h"
#include "rattle_planner/local_planner.h"

namespace rattle_planner {

// Fills problem->ref_position / ref_velocity for nodes k = 0 .. N at t_from + k dt (plan time).
void SampleReference(const GlobalPlan& plan, double t_from, const Eigen::Vector3d& goal,
                     const LocalPlannerSettings& settings, LocalProblem* problem);

// Where on the global plan the robot is: the plan time in [t_lo, t_hi] whose position is nearest
// `position` (scanned every `step` seconds, then exact between the two samples beside the nearest).
// The local reference starts there rather than at the clock's time on the plan: local plans end near
// rest, so the robot falls behind the plan's clock, and a reference sampled by the clock ran ahead of it
// along the path (20 s, 0.3 m, in a passage draw) and pulled every plan across the corner toward it,
// against the obstacles' margins.
double PlanProgress(const GlobalPlan& plan, const Eigen::Vector3d& position, double t_lo, double t_hi, double step);

// How far a plan can go from rest to rest in one horizon at the settings' force and speed limits for
// `mass` [m].
double HorizonReach(const LocalPlannerSettings& settings, double mass);

// The whole problem from a scenario's geometry, a global plan and the current state and estimate;
// gamma as given. The attitude target is the start attitude while cruising and the goal attitude
// on the horizons reaching the end of the global plan; the final horizon is the one of those with the
// goal within HorizonReach of x0.
LocalProblem MakeLocalProblem(const LocalPlannerSettings& settings, const rattle::Scenario& scenario,
                              const GlobalPlan& plan, double t_from, const rattle::State& x0,
                              const rattle::Theta& theta, const rattle::Theta& sigma, const rattle::Theta& gamma,
                              const std::vector<rattle::Ellipsoid>& obstacles);

// Where the next local plan starts. While the robot follows the previous plan (within
// `max_deviation` of where it should be now), `lead` seconds ahead on it, at a node: the solve then
// runs while the robot flies the rest of the previous plan and the controller switches at t0 without
// a jump. Otherwise (no previous plan, off it, no lead) the current state, now.
struct PlanStart {
  double t0 = 0.0;  // plan start time [s], the same clock as `now`
  rattle::State x0 = rattle::State::Zero();
  int elapsed_nodes = 0;   // nodes of the previous plan before t0 (to shift its inputs for a warm start)
  bool predicted = false;  // x0 comes from the previous plan
};
PlanStart ChoosePlanStart(const std::vector<rattle::State>& previous_states, double previous_t0, double dt, double now,
                          const rattle::State& current, double lead, double max_deviation);

// The inputs of a plan from node `elapsed` on (empty when the plan is that short).
std::vector<rattle::Input> ShiftedInputs(const std::vector<rattle::Input>& inputs, int elapsed);

}  // namespace rattle_planner
