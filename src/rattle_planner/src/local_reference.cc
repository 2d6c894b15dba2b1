#include "rattle_planner/local_reference.h"

#include <algorithm>
#include <cmath>

#include "rattle_planner/global_planner.h"

namespace rattle_planner {

void SampleReference(const GlobalPlan& plan, double t_from, const Eigen::Vector3d& goal,
                     const LocalPlannerSettings& settings, LocalProblem* problem) {
  const int n = settings.horizon_nodes;
  problem->ref_position.resize(n + 1);
  problem->ref_velocity.resize(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double t = t_from + k * settings.dt;
    if (!plan.waypoints.empty() && t <= plan.Duration()) {
      const Vector6d x = plan.StateAt(t);
      problem->ref_position[k] = x.head<3>();
      problem->ref_velocity[k] = x.tail<3>();
    } else {
      problem->ref_position[k] = goal;
      problem->ref_velocity[k].setZero();
    }
  }
}

double PlanProgress(const GlobalPlan& plan, const Eigen::Vector3d& position, double t_lo, double t_hi, double step) {
  if (plan.waypoints.empty()) return t_lo;
  t_lo = std::max(0.0, std::min(t_lo, plan.Duration()));
  t_hi = std::max(t_lo, std::min(t_hi, plan.Duration()));
  if (!(step > 0.0)) return t_hi;
  const auto distance = [&](double t) { return (plan.StateAt(t).head<3>() - position).squaredNorm(); };
  double best_t = t_lo, best = distance(t_lo);
  const int samples = static_cast<int>(std::ceil((t_hi - t_lo) / step));
  for (int i = 1; i <= samples; ++i) {
    const double t = std::min(t_hi, t_lo + i * step);
    const double d = distance(t);
    if (d < best) {
      best = d;
      best_t = t;
    }
  }
  // Golden-section search between the samples beside the nearest (the distance is smooth there).
  double a = std::max(t_lo, best_t - step), b = std::min(t_hi, best_t + step);
  constexpr double kInvPhi = 0.6180339887498949;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = distance(c), fd = distance(d);
  for (int i = 0; i < 30 && b - a > 1e-4; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = distance(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = distance(d);
    }
  }
  const double refined = 0.5 * (a + b);
  return distance(refined) < best ? refined : best_t;
}

double HorizonReach(const LocalPlannerSettings& settings, double mass) {
  const double horizon = settings.horizon_nodes * settings.dt;
  const double accel = settings.force_max / std::max(mass, 1e-6);
  const double v = settings.max_speed;
  // Rest to rest: accelerate, cruise at max_speed if it is reached, brake.
  if (accel * horizon / 2.0 <= v) return accel * horizon * horizon / 4.0;
  return v * (horizon - v / accel);
}

LocalProblem MakeLocalProblem(const LocalPlannerSettings& settings, const rattle::Scenario& scenario,
                              const GlobalPlan& plan, double t_from, const rattle::State& x0,
                              const rattle::Theta& theta, const rattle::Theta& sigma, const rattle::Theta& gamma,
                              const std::vector<rattle::Ellipsoid>& obstacles) {
  LocalProblem p;
  p.x0 = x0;
  SampleReference(plan, t_from, scenario.goal.position, settings, &p);
  // The global plan is translational: the robot cruises in the start attitude and turns to the goal
  // attitude on the horizons that reach the end of the global plan. The final horizon (no excitation,
  // settle) is the one of those with the goal within the horizon's reach: each local plan ends near
  // rest, so the robot flies slower than the global plan's clock, and by the clock alone an iss_default
  // run was "final" for its last 40 s, 1.2 m from the goal, and learnt nothing there. (Turning only on
  // that horizon instead left the 90 deg yaw to the end: 30 s longer runs.)
  const bool reaches_plan_end = t_from + settings.horizon_nodes * settings.dt >= plan.Duration();
  p.ref_attitude = reaches_plan_end ? scenario.goal.orientation : scenario.start.orientation;
  p.final_horizon = reaches_plan_end &&
                    (x0.segment<3>(rattle::kPos) - scenario.goal.position).norm() <= HorizonReach(settings, theta(0));
  p.theta = theta;
  p.sigma = sigma;
  p.gamma = gamma;
  p.obstacles = obstacles;
  p.bounds = scenario.bounds;
  return p;
}

PlanStart ChoosePlanStart(const std::vector<rattle::State>& previous_states, double previous_t0, double dt, double now,
                          const rattle::State& current, double lead, double max_deviation) {
  PlanStart out;
  out.t0 = now;
  out.x0 = current;
  out.elapsed_nodes = std::max(0, static_cast<int>(std::floor((now - previous_t0) / dt)));
  const int n = static_cast<int>(previous_states.size()) - 1;
  if (n < 1 || !(lead > 0.0) || !(dt > 0.0) || !std::isfinite(previous_t0)) return out;
  // Where the previous plan has the robot now (positions linear between nodes, held at the end).
  const double s = std::min(std::max((now - previous_t0) / dt, 0.0), static_cast<double>(n));
  const int k = std::min(static_cast<int>(std::floor(s)), n - 1);
  const Eigen::Vector3d p_now =
      previous_states[k].segment<3>(rattle::kPos) +
      (s - k) * (previous_states[k + 1].segment<3>(rattle::kPos) - previous_states[k].segment<3>(rattle::kPos));
  if ((current.segment<3>(rattle::kPos) - p_now).norm() > max_deviation) return out;
  const int j = static_cast<int>(std::ceil((now + lead - previous_t0) / dt - 1e-9));
  if (j <= s) return out;
  out.predicted = true;
  if (j <= n) {
    out.t0 = previous_t0 + j * dt;
    out.x0 = previous_states[j];
    out.elapsed_nodes = j;
  } else {
    // The previous plan ends before the lead: the controller holds its last point, at rest.
    out.t0 = now + lead;
    out.x0 = previous_states[n];
    out.x0.segment<3>(rattle::kVel).setZero();
    out.x0.segment<3>(rattle::kOmega).setZero();
    out.elapsed_nodes = n;
  }
  return out;
}

std::vector<rattle::Input> ShiftedInputs(const std::vector<rattle::Input>& inputs, int elapsed) {
  if (elapsed < 0) elapsed = 0;
  if (elapsed >= static_cast<int>(inputs.size())) return {};
  return std::vector<rattle::Input>(inputs.begin() + elapsed, inputs.end());
}

}  // namespace rattle_planner
