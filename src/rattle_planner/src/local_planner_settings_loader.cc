#include "rattle_planner/local_planner_settings_loader.h"

#include <string>
#include <vector>

#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {
namespace {

void OverrideTheta(const ros::NodeHandle& pnh, const std::string& name, rattle::Theta* v) {
  std::vector<double> values;
  if (!pnh.getParam(name, values)) return;
  if (values.size() != 4) throw SettingsError("~" + name + " must be a list of 4 numbers (m, Ixx, Iyy, Izz)");
  for (int i = 0; i < 4; ++i) (*v)(i) = values[i];
}

}  // namespace

LocalPlannerNodeSettings LoadLocalPlannerNodeSettings(const ros::NodeHandle& pnh) {
  LocalPlannerNodeSettings s;
  std::string scenario_path;
  if (!pnh.getParam("scenario", scenario_path) || scenario_path.empty()) {
    throw SettingsError("~scenario (the scenario YAML file) is required");
  }
  s.scenario = rattle::LoadScenarioFile(scenario_path);
  LocalPlannerSettings& p = s.planner;
  p = LocalSettingsFromScenario(s.scenario);
  pnh.getParam("horizon_nodes", p.horizon_nodes);
  pnh.getParam("dt", p.dt);
  pnh.getParam("force_max", p.force_max);
  pnh.getParam("torque_max", p.torque_max);
  pnh.getParam("max_speed", p.max_speed);
  pnh.getParam("terminal_speed", p.terminal_speed);
  pnh.getParam("max_rate", p.max_rate);
  pnh.getParam("q_pos", p.q_pos);
  pnh.getParam("q_vel", p.q_vel);
  pnh.getParam("q_att", p.q_att);
  pnh.getParam("q_rate", p.q_rate);
  pnh.getParam("terminal_weight", p.terminal_weight);
  pnh.getParam("r_force", p.r_force);
  pnh.getParam("r_torque", p.r_torque);
  pnh.getParam("robot_radius", p.robot_radius);
  pnh.getParam("obstacle_margin", p.obstacle_margin);
  pnh.getParam("sigma_velocity", p.sigma_velocity);
  pnh.getParam("sigma_rate", p.sigma_rate);
  OverrideTheta(pnh, "info_normalization", &p.info_normalization);
  pnh.getParam("max_iterations", p.max_iterations);
  pnh.getParam("time_limit", p.time_limit);
  pnh.getParam("tolerance", p.tolerance);
  pnh.getParam("bounds_stride", p.bounds_stride);
  pnh.getParam("mu_strategy", p.mu_strategy);
  pnh.getParam("acceptable_objective_change", p.acceptable_objective_change);
  pnh.getParam("acceptable_iterations", p.acceptable_iterations);
  pnh.getParam("measurement_rate", p.measurement_rate);
  p.Validate();
  CovarWeightSettings& w = s.weights;
  w.gamma0 = s.scenario.rattle.gamma0;
  w.alpha = s.scenario.rattle.alpha;
  w.beta = s.scenario.rattle.beta;
  w.sigma_floor = s.scenario.rattle.sigma_floor;
  OverrideTheta(pnh, "gamma0", &w.gamma0);
  pnh.getParam("alpha", w.alpha);
  pnh.getParam("beta", w.beta);
  OverrideTheta(pnh, "sigma_floor", &w.sigma_floor);
  w.Validate();
  s.info_aware = s.scenario.rattle.info_aware;
  pnh.getParam("info_aware", s.info_aware);
  s.replan_period = p.horizon_nodes * p.dt;
  pnh.getParam("replan_period", s.replan_period);
  if (!(s.replan_period > 0.0)) throw SettingsError("~replan_period must be > 0");
  pnh.getParam("plan_lead", s.plan_lead);
  if (!(s.plan_lead >= 0.0) || !(s.plan_lead < s.replan_period)) {
    throw SettingsError("~plan_lead must be >= 0 and below ~replan_period");
  }
  pnh.getParam("max_deviation", s.max_deviation);
  if (!(s.max_deviation > 0.0)) throw SettingsError("~max_deviation must be > 0");
  pnh.getParam("info_on_final_horizon", s.info_on_final_horizon);
  return s;
}

}  // namespace rattle_planner
