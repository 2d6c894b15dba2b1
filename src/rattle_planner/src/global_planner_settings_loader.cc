#include "rattle_planner/global_planner_settings_loader.h"

#include <string>

namespace rattle_planner {

GlobalPlannerNodeSettings LoadGlobalPlannerNodeSettings(const ros::NodeHandle& pnh) {
  GlobalPlannerNodeSettings s;
  std::string scenario_path;
  if (!pnh.getParam("scenario", scenario_path) || scenario_path.empty()) {
    throw SettingsError("~scenario (the scenario YAML file) is required");
  }
  s.scenario = rattle::LoadScenarioFile(scenario_path);
  s.seed = static_cast<int>(s.scenario.seed);
  GlobalPlannerSettings& p = s.planner;
  p = GlobalSettingsFromScenario(s.scenario);
  std::string algorithm;
  if (pnh.getParam("algorithm", algorithm)) p.algorithm = ParseGlobalAlgorithm(algorithm);
  pnh.getParam("primitive_force", p.primitive_force);
  pnh.getParam("hold_time", p.hold_time);
  pnh.getParam("integration_step", p.integration_step);
  pnh.getParam("max_iterations", p.max_iterations);
  pnh.getParam("time_limit", p.time_limit);
  pnh.getParam("goal_bias", p.goal_bias);
  pnh.getParam("goal_tolerance", p.goal_tolerance);
  pnh.getParam("velocity_weight", p.velocity_weight);
  pnh.getParam("max_speed", p.max_speed);
  double radius = 0.0;
  if (pnh.getParam("robot_radius", radius)) p.robot_semi_axes = Eigen::Vector3d::Constant(radius);
  pnh.getParam("collision_margin", p.collision_margin);
  pnh.getParam("steer_best_primitive", p.steer_best_primitive);
  pnh.getParam("sst_selection_radius", p.sst_selection_radius);
  pnh.getParam("sst_pruning_radius", p.sst_pruning_radius);
  p.Validate();
  pnh.getParam("mass_replan_threshold", s.replan.mass_threshold);
  pnh.getParam("mass_replan_min_interval", s.replan.mass_min_interval);
  if (!(s.replan.mass_threshold > 0.0)) throw SettingsError("~mass_replan_threshold must be > 0");
  if (!(s.replan.mass_min_interval >= 0.0)) throw SettingsError("~mass_replan_min_interval must be >= 0");
  pnh.getParam("plan_on_start", s.plan_on_start);
  pnh.getParam("publish_tree", s.publish_tree);
  pnh.getParam("max_tree_markers", s.max_tree_markers);
  if (s.max_tree_markers < 0) throw SettingsError("~max_tree_markers must be >= 0");
  pnh.getParam("seed", s.seed);
  return s;
}

}  // namespace rattle_planner
