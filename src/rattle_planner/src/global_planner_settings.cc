#include "rattle_planner/global_planner_settings.h"

#include <cmath>

namespace rattle_planner {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw SettingsError(what);
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::vector<Eigen::Vector3d> GlobalPlannerSettings::PrimitiveForces() const {
  if (!primitives.empty()) return primitives;
  std::vector<Eigen::Vector3d> out{Eigen::Vector3d::Zero()};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      f(axis) = sign * primitive_force;
      out.push_back(f);
    }
  }
  return out;
}

unsigned int GlobalPlannerSettings::StepsPerPrimitive() const {
  return static_cast<unsigned int>(std::lround(hold_time / integration_step));
}

void GlobalPlannerSettings::Validate() const {
  Require(Positive(primitive_force), "primitive_force must be > 0");
  for (const auto& f : primitives) Require(f.allFinite(), "primitives must be finite");
  Require(Positive(hold_time), "hold_time must be > 0");
  Require(Positive(integration_step) && integration_step <= hold_time,
          "integration_step must be > 0 and <= hold_time");
  Require(std::abs(StepsPerPrimitive() * integration_step - hold_time) < 1e-9 * hold_time,
          "hold_time must be a whole multiple of integration_step");
  Require(max_iterations > 0, "max_iterations must be > 0");
  Require(Positive(time_limit), "time_limit must be > 0");
  Require(goal_bias >= 0.0 && goal_bias <= 1.0, "goal_bias must be in [0, 1]");
  Require(Positive(goal_tolerance), "goal_tolerance must be > 0");
  Require(std::isfinite(velocity_weight) && velocity_weight >= 0.0, "velocity_weight must be >= 0");
  Require(Positive(max_speed), "max_speed must be > 0");
  Require(robot_semi_axes.allFinite() && (robot_semi_axes.array() > 0.0).all(), "robot_semi_axes must be > 0");
  Require(std::isfinite(collision_margin) && collision_margin >= 0.0, "collision_margin must be >= 0");
  Require(Positive(sst_selection_radius), "sst_selection_radius must be > 0");
  Require(Positive(sst_pruning_radius), "sst_pruning_radius must be > 0");
}

GlobalPlannerSettings GlobalSettingsFromScenario(const rattle::Scenario& scenario) {
  GlobalPlannerSettings s;
  s.robot_semi_axes = Eigen::Vector3d::Constant(scenario.robot.radius);
  return s;
}

GlobalAlgorithm ParseGlobalAlgorithm(const std::string& name) {
  if (name == "rrt") return GlobalAlgorithm::kRrt;
  if (name == "sst") return GlobalAlgorithm::kSst;
  throw SettingsError("algorithm must be \"rrt\" or \"sst\", not \"" + name + "\"");
}

const char* GlobalAlgorithmName(GlobalAlgorithm algorithm) {
  return algorithm == GlobalAlgorithm::kRrt ? "rrt" : "sst";
}

}  // namespace rattle_planner
