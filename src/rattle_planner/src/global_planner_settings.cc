#include "rattle_planner/global_planner_settings.h"

#include <cmath>

#include "rattle_core/yaml_read.h"

namespace rattle_planner {
namespace {

void Require(bool ok, const std::string& key, const std::string& problem) {
  if (!ok) throw SettingsError(key, problem);
}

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

void DescribeGlobalPlannerSettings(GlobalPlannerSettings* s, rattle::SettingsTable* t) {
  using rattle::Range;
  t->AddCustom("algorithm", [s](const YAML::Node& n, const std::string& p) {
    try {
      s->algorithm = ParseGlobalAlgorithm(rattle::yaml::ReadString(n, p));
    } catch (const SettingsError& e) {
      throw SettingsError(p, e.problem());
    }
  });
  t->Add("primitive_force", &s->primitive_force, Range::Positive());
  t->Add("primitives", &s->primitives);
  t->Add("hold_time", &s->hold_time, Range::Positive());
  t->Add("integration_step", &s->integration_step, Range::Positive());
  t->Add("max_iterations", &s->max_iterations, Range::AtLeast(1));
  t->Add("time_limit", &s->time_limit, Range::Positive());
  t->Add("goal_bias", &s->goal_bias, Range::Between(0.0, 1.0));
  t->Add("goal_tolerance", &s->goal_tolerance, Range::Positive());
  t->Add("velocity_weight", &s->velocity_weight, Range::NonNegative());
  t->Add("max_speed", &s->max_speed, Range::Positive());
  t->AddCustom("robot_radius", [s](const YAML::Node& n, const std::string& p) {
    const double r = rattle::yaml::ReadDouble(n, p);
    if (!(r > 0.0)) throw SettingsError(p, "must be > 0");
    s->robot_semi_axes = Eigen::Vector3d::Constant(r);
  });
  t->Add("robot_semi_axes", &s->robot_semi_axes, Range::Positive());
  t->Add("collision_margin", &s->collision_margin, Range::NonNegative());
  t->Add("steer_best_primitive", &s->steer_best_primitive);
  t->Add("steer_checked_candidates", &s->steer_checked_candidates, Range::AtLeast(0));
  t->Add("shortcut", &s->shortcut);
  t->Add("shortcut_candidates", &s->shortcut_candidates, Range::AtLeast(0));
  t->Add("sst_selection_radius", &s->sst_selection_radius, Range::Positive());
  t->Add("sst_pruning_radius", &s->sst_pruning_radius, Range::Positive());
  t->Add("kpiece_cell_size", &s->kpiece_cell_size, Range::Positive());
}

void GlobalPlannerSettings::Validate() const {
  rattle::ValidateRanges(*this, &DescribeGlobalPlannerSettings);
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    Require(primitives[i].allFinite(), "primitives[" + std::to_string(i) + "]", "must be finite");
  }
  Require(integration_step <= hold_time, "integration_step", "must be <= hold_time");
  Require(std::abs(StepsPerPrimitive() * integration_step - hold_time) < 1e-9 * hold_time, "hold_time",
          "must be a whole multiple of integration_step");
}

GlobalPlannerSettings GlobalSettingsFromScenario(const rattle::Scenario& scenario) {
  GlobalPlannerSettings s;
  s.robot_semi_axes = Eigen::Vector3d::Constant(scenario.robot.radius);
  return s;
}

GlobalAlgorithm ParseGlobalAlgorithm(const std::string& name) {
  if (name == "rrt") return GlobalAlgorithm::kRrt;
  if (name == "sst") return GlobalAlgorithm::kSst;
  if (name == "kpiece") return GlobalAlgorithm::kKpiece;
  if (name == "control_rrt") return GlobalAlgorithm::kControlRrt;
  throw SettingsError("algorithm", "must be \"rrt\", \"sst\", \"kpiece\" or \"control_rrt\", not \"" + name + "\"");
}

const char* GlobalAlgorithmName(GlobalAlgorithm algorithm) {
  switch (algorithm) {
    case GlobalAlgorithm::kRrt:
      return "rrt";
    case GlobalAlgorithm::kSst:
      return "sst";
    case GlobalAlgorithm::kKpiece:
      return "kpiece";
    case GlobalAlgorithm::kControlRrt:
      return "control_rrt";
  }
  return "unknown";
}

}  // namespace rattle_planner
