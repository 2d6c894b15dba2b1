#include "rattle_planner/local_planner_settings.h"

#include <algorithm>

namespace rattle_planner {

void DescribeLocalPlannerSettings(LocalPlannerSettings* s, rattle::SettingsTable* t) {
  using rattle::Range;
  t->Add("horizon_nodes", &s->horizon_nodes, Range::AtLeast(2));
  t->Add("dt", &s->dt, Range::Positive());
  t->Add("force_max", &s->force_max, Range::Positive());
  t->Add("torque_max", &s->torque_max, Range::Positive());
  t->Add("max_speed", &s->max_speed, Range::Positive());
  t->Add("terminal_speed", &s->terminal_speed, Range::Positive());
  t->Add("max_rate", &s->max_rate, Range::Positive());
  t->Add("q_pos", &s->q_pos, Range::NonNegative());
  t->Add("q_vel", &s->q_vel, Range::NonNegative());
  t->Add("q_att", &s->q_att, Range::NonNegative());
  t->Add("q_rate", &s->q_rate, Range::NonNegative());
  t->Add("terminal_weight", &s->terminal_weight, Range::NonNegative());
  t->Add("r_force", &s->r_force, Range::NonNegative());
  t->Add("r_torque", &s->r_torque, Range::NonNegative());
  t->Add("robot_radius", &s->robot_radius, Range::Positive());
  t->Add("obstacle_margin", &s->obstacle_margin, Range::NonNegative());
  t->Add("perceived_relief", &s->perceived_relief, Range::NonNegative());
  t->Add("payload_max", &s->payload_max, Range::NonNegative());
  t->Add("brake_force", &s->brake_force, Range::NonNegative());
  t->Add("brake_reaction", &s->brake_reaction, Range::NonNegative());
  t->Add("sigma_velocity", &s->sigma_velocity, Range::Positive());
  t->Add("sigma_rate", &s->sigma_rate, Range::Positive());
  t->Add("measurement_rate", &s->measurement_rate, Range::Positive());
  t->Add("sensitivity_memory", &s->sensitivity_memory, Range::NonNegative());
  t->Add("info_form", &s->info_form, {"regularised", "paper"});
  t->Add("info_normalization", &s->info_normalization, Range::Positive());
  t->Add("decoupled", &s->decoupled);
  t->Add("input_hold", &s->input_hold, Range::AtLeast(1));
  t->Add("max_iterations", &s->max_iterations, Range::AtLeast(1));
  t->Add("time_limit", &s->time_limit, Range::Positive());
  t->Add("tolerance", &s->tolerance, Range::Positive());
  t->Add("solver", &s->solver, {"interior_point", "ipopt"});
  t->Add("mu_strategy", &s->mu_strategy, {"monotone", "adaptive"});
  t->Add("acceptable_objective_change", &s->acceptable_objective_change, Range::Positive());
  t->Add("acceptable_iterations", &s->acceptable_iterations, Range::AtLeast(1));
  t->Add("solver_print_level", &s->solver_print_level, Range::Between(0, 12));
  t->Add("bounds_stride", &s->bounds_stride, Range::AtLeast(1));
  t->Add("waypoint_tolerance", &s->waypoint_tolerance, Range::Positive());
}

void LocalPlannerSettings::Validate() const {
  rattle::ValidateRanges(*this, &DescribeLocalPlannerSettings);
  if (!(terminal_speed <= max_speed)) throw SettingsError("terminal_speed", "must be <= max_speed");
}

LocalPlannerSettings LocalSettingsFromScenario(const rattle::Scenario& scenario) {
  LocalPlannerSettings s;
  s.robot_radius = scenario.robot.radius;
  s.sigma_velocity = std::max(scenario.noise.measurement(1), 1e-5);
  s.sigma_rate = std::max(scenario.noise.measurement(3), 1e-5);
  s.info_normalization = scenario.rattle.sigma_floor.cwiseAbs2().cwiseInverse();
  s.torque_max = std::min(s.torque_max, scenario.robot.torque_limit.minCoeff());
  s.force_max = std::min(s.force_max, scenario.robot.force_limit.minCoeff());
  s.payload_max = scenario.robot.max_payload;
  s.brake_force = 0.5 * scenario.robot.force_limit.minCoeff();
  return s;
}

}  // namespace rattle_planner
