// YAML -> Scenario. Every key is checked against the schema; errors name the key path.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "rattle_core/fam_model.h"
#include "rattle_core/flight_modes.h"
#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"
#include "rattle_core/utf8.h"
#include "rattle_core/yaml_read.h"

namespace rattle {
namespace {

using yaml::CheckKeys;
using yaml::Fail;
using yaml::Index;
using yaml::Join;
using yaml::Optional;
using yaml::ReadBool;
using yaml::ReadDouble;
using yaml::ReadInt;
using yaml::ReadString;
using yaml::Required;
using yaml::RequireMap;

template <int N>
Eigen::Matrix<double, N, 1> ReadVector(const YAML::Node& node, const std::string& path) {
  return yaml::ReadFixed<N>(node, path);
}

// `perceived` defaults to false for the scenario's obstacles (the module's fixtures, known in the map) and
// to true for an add_obstacle event's (crew, cargo: seen by the robot when they appear).
Ellipsoid ReadEllipsoid(const YAML::Node& node, const std::string& path, bool perceived) {
  CheckKeys(node, path, {"name", "center", "semi_axes", "perceived"});
  Ellipsoid e;
  e.name = ReadString(Required(node, path, "name"), Join(path, "name"));
  e.center = ReadVector<3>(Required(node, path, "center"), Join(path, "center"));
  e.semi_axes = ReadVector<3>(Required(node, path, "semi_axes"), Join(path, "semi_axes"));
  e.perceived = perceived;
  Optional(node, path, "perceived", [&e](const YAML::Node& n, const std::string& p) { e.perceived = ReadBool(n, p); });
  return e;
}

void ReadPose(const YAML::Node& node, const std::string& path, PoseSpec* pose) {
  pose->position = ReadVector<3>(Required(node, path, "position"), Join(path, "position"));
  Optional(node, path, "orientation",
           [pose](const YAML::Node& n, const std::string& p) { pose->orientation = ReadVector<4>(n, p); });
}

void ReadInertial(const YAML::Node& node, const std::string& path, InertialParams* params) {
  CheckKeys(node, path, {"mass", "inertia", "com_offset"});
  Optional(node, path, "mass",
           [params](const YAML::Node& n, const std::string& p) { params->mass = ReadDouble(n, p); });
  Optional(node, path, "inertia",
           [params](const YAML::Node& n, const std::string& p) { params->inertia = ReadVector<3>(n, p); });
  Optional(node, path, "com_offset",
           [params](const YAML::Node& n, const std::string& p) { params->com_offset = ReadVector<3>(n, p); });
}

void ReadRobot(const YAML::Node& node, const std::string& path, RobotSpec* robot) {
  CheckKeys(node, path, {"radius", "truth", "estimate", "force_limit", "torque_limit", "max_payload"});
  Optional(node, path, "radius",
           [robot](const YAML::Node& n, const std::string& p) { robot->radius = ReadDouble(n, p); });
  Optional(node, path, "truth",
           [robot](const YAML::Node& n, const std::string& p) { ReadInertial(n, p, &robot->truth); });
  Optional(node, path, "estimate", [robot](const YAML::Node& n, const std::string& p) {
    CheckKeys(n, p, {"mass", "inertia", "sigma"});
    Optional(n, p, "mass",
             [robot](const YAML::Node& m, const std::string& q) { robot->estimate(0) = ReadDouble(m, q); });
    Optional(n, p, "inertia",
             [robot](const YAML::Node& m, const std::string& q) { robot->estimate.tail<3>() = ReadVector<3>(m, q); });
    Optional(n, p, "sigma", [robot](const YAML::Node& m, const std::string& q) { robot->sigma = ReadVector<4>(m, q); });
  });
  Optional(node, path, "force_limit",
           [robot](const YAML::Node& n, const std::string& p) { robot->force_limit = ReadVector<3>(n, p); });
  Optional(node, path, "torque_limit",
           [robot](const YAML::Node& n, const std::string& p) { robot->torque_limit = ReadVector<3>(n, p); });
  Optional(node, path, "max_payload",
           [robot](const YAML::Node& n, const std::string& p) { robot->max_payload = ReadDouble(n, p); });
}

ScenarioEvent ReadEvent(const YAML::Node& node, const std::string& path) {
  RequireMap(node, path);
  ScenarioEvent ev;
  const std::string type = ReadString(Required(node, path, "type"), Join(path, "type"));
  if (type == "add_obstacle") {
    CheckKeys(node, path, {"t", "type", "obstacle"});
    ev.action = AddObstacleEvent{ReadEllipsoid(Required(node, path, "obstacle"), Join(path, "obstacle"), true)};
  } else if (type == "remove_obstacle") {
    CheckKeys(node, path, {"t", "type", "name"});
    ev.action = RemoveObstacleEvent{ReadString(Required(node, path, "name"), Join(path, "name"))};
  } else if (type == "attach_payload") {
    CheckKeys(node, path, {"t", "type", "mass", "inertia", "com_offset"});
    AttachPayloadEvent payload;
    payload.mass = ReadDouble(Required(node, path, "mass"), Join(path, "mass"));
    payload.inertia = ReadVector<3>(Required(node, path, "inertia"), Join(path, "inertia"));
    Optional(node, path, "com_offset",
             [&payload](const YAML::Node& n, const std::string& p) { payload.com_offset = ReadVector<3>(n, p); });
    ev.action = payload;
  } else {
    Fail(Join(path, "type"), "unknown event type '" + type + "' (add_obstacle, remove_obstacle, attach_payload)");
  }
  ev.t = ReadDouble(Required(node, path, "t"), Join(path, "t"));
  return ev;
}

// With the FAM as actuator, RATTLE's force and torque box is what the nozzles can produce at the flight
// mode RATTLE flies in, about the centre of mass the FAM is told. Limits a scenario gives must fit inside.
void DeriveFamLimits(const YAML::Node& root, Scenario* s) {
  const FlightModeSpec* mode = FindFlightMode(s->fsw.default_flight_mode);
  if (mode->speed == 0) {
    Fail("fsw.default_flight_mode", "'" + mode->name + "' has the impellers off: RATTLE cannot fly in it");
  }
  const fam::FamAllocator allocator(s->fsw.inertia.com_offset);
  const fam::WrenchBox box = fam::AchievableBox(allocator, fam::ImpellerSpeed(mode->speed), s->fsw.torque_share);
  const YAML::Node robot = root["robot"];
  const auto derive = [&](const char* key, const Eigen::Vector3d& achievable, Eigen::Vector3d* limit) {
    if (!robot || !robot[key]) {
      *limit = achievable;
      return;
    }
    for (int i = 0; i < 3; ++i) {
      if ((*limit)(i) > achievable(i) * (1.0 + 1e-9)) {
        std::ostringstream msg;
        msg.precision(3);
        msg << "exceeds what the FAM can produce at flight mode '" << mode->name << "' ([" << achievable(0) << ", "
            << achievable(1) << ", " << achievable(2) << "]); lower it, or leave it out to use the FAM's box";
        Fail(Index(std::string("robot.") + key, i), msg.str());
      }
    }
  };
  derive("force_limit", box.force, &s->robot.force_limit);
  derive("torque_limit", box.torque, &s->robot.torque_limit);
}

Scenario FromYaml(const YAML::Node& root) {
  CheckKeys(root, "",
            {"name", "seed", "duration_limit", "real_time_factor", "bounds", "start", "goal", "robot", "obstacles",
             "events", "noise", "sim", "rattle", "actuator", "fsw", "nav"});
  Scenario s;
  s.name = ReadString(Required(root, "", "name"), "name");
  Optional(root, "", "seed", [&s](const YAML::Node& n, const std::string& p) { s.seed = ReadInt(n, p); });
  Optional(root, "", "duration_limit",
           [&s](const YAML::Node& n, const std::string& p) { s.duration_limit = ReadDouble(n, p); });
  Optional(root, "", "real_time_factor",
           [&s](const YAML::Node& n, const std::string& p) { s.real_time_factor = ReadDouble(n, p); });
  Optional(root, "", "bounds", [&s](const YAML::Node& n, const std::string& p) {
    CheckKeys(n, p, {"min", "max"});
    s.bounds.min = ReadVector<3>(Required(n, p, "min"), Join(p, "min"));
    s.bounds.max = ReadVector<3>(Required(n, p, "max"), Join(p, "max"));
  });
  {
    const YAML::Node start = Required(root, "", "start");
    CheckKeys(start, "start", {"position", "orientation"});
    ReadPose(start, "start", &s.start);
  }
  {
    const YAML::Node goal = Required(root, "", "goal");
    CheckKeys(goal, "goal", {"position", "orientation", "tolerance", "attitude_tolerance"});
    ReadPose(goal, "goal", &s.goal);
    Optional(goal, "goal", "tolerance",
             [&s](const YAML::Node& n, const std::string& p) { s.goal.tolerance = ReadDouble(n, p); });
    Optional(goal, "goal", "attitude_tolerance",
             [&s](const YAML::Node& n, const std::string& p) { s.goal.attitude_tolerance = ReadDouble(n, p); });
  }
  Optional(root, "", "robot", [&s](const YAML::Node& n, const std::string& p) { ReadRobot(n, p, &s.robot); });
  Optional(root, "", "obstacles", [&s](const YAML::Node& n, const std::string& p) {
    if (!n.IsSequence()) Fail(p, "must be a list of obstacles");
    for (std::size_t i = 0; i < n.size(); ++i) s.obstacles.push_back(ReadEllipsoid(n[i], Index(p, i), false));
  });
  Optional(root, "", "events", [&s](const YAML::Node& n, const std::string& p) {
    if (!n.IsSequence()) Fail(p, "must be a list of events");
    for (std::size_t i = 0; i < n.size(); ++i) s.events.push_back(ReadEvent(n[i], Index(p, i)));
  });
  Optional(root, "", "noise", [&s](const YAML::Node& n, const std::string& p) {
    CheckKeys(n, p, {"process", "measurement", "imu"});
    Optional(n, p, "process",
             [&s](const YAML::Node& m, const std::string& q) { s.noise.process = ReadVector<6>(m, q); });
    Optional(n, p, "measurement",
             [&s](const YAML::Node& m, const std::string& q) { s.noise.measurement = ReadVector<4>(m, q); });
    Optional(n, p, "imu", [&s](const YAML::Node& m, const std::string& q) { s.noise.imu = ReadVector<2>(m, q); });
  });
  Optional(root, "", "sim", [&s](const YAML::Node& n, const std::string& p) {
    CheckKeys(n, p, {"rate", "publish_rate", "drag_coefficient", "watchdog_timeout"});
    Optional(n, p, "rate", [&s](const YAML::Node& m, const std::string& q) { s.sim.rate = ReadDouble(m, q); });
    Optional(n, p, "publish_rate",
             [&s](const YAML::Node& m, const std::string& q) { s.sim.publish_rate = ReadDouble(m, q); });
    Optional(n, p, "drag_coefficient",
             [&s](const YAML::Node& m, const std::string& q) { s.sim.drag_coefficient = ReadDouble(m, q); });
    Optional(n, p, "watchdog_timeout",
             [&s](const YAML::Node& m, const std::string& q) { s.sim.watchdog_timeout = ReadDouble(m, q); });
  });
  Optional(root, "", "rattle", [&s](const YAML::Node& n, const std::string& p) {
    SettingsTable table(p);
    table.Add("info_aware", &s.rattle.info_aware);
    table.Add("thrust_calibration", &s.rattle.thrust_calibration);
    DescribeInfoWeights(&s.rattle, &table);
    table.Load(n);
  });
  Optional(root, "", "actuator", [&s](const YAML::Node& n, const std::string& p) {
    const std::string name = ReadString(n, p);
    if (name != "fam" && name != "fsw_sim" && name != "ideal") {
      Fail(p, "must be one of fam, fsw_sim, ideal, got '" + name + "'");
    }
    s.actuator = name == "ideal" ? Actuator::kIdeal : name == "fsw_sim" ? Actuator::kFswSim : Actuator::kFam;
  });
  Optional(root, "", "fsw", [&s](const YAML::Node& n, const std::string& p) {
    SettingsTable table(p);
    std::vector<std::string> modes;
    for (const FlightModeSpec& m : IssFlightModes()) modes.push_back(m.name);
    table.Add("initial_flight_mode", &s.fsw.initial_flight_mode, modes);
    table.Add("default_flight_mode", &s.fsw.default_flight_mode, modes);
    table.Add("pmc_timeout", &s.fsw.pmc_timeout, Range::Positive());
    table.Add("impeller_spinup", &s.fsw.impeller_spinup, Range::Positive());
    table.Add("servo_rate", &s.fsw.servo_rate, Range::Positive());
    table.Add("pmc_arrive_tolerance", &s.fsw.pmc_arrive_tolerance, Range::Positive());
    table.Add("torque_share", &s.fsw.torque_share, Range::Between(0.01, 0.99));
    table.Add("pmc_telemetry", &s.fsw.pmc_telemetry, {"counts", "gazebo_rpm"});
    table.Add("ctl_version", &s.fsw.ctl_version, {"new", "old"});
    table.Add("robot_config", &s.fsw.robot_config);
    table.AddCustom("inertia", [&s](const YAML::Node& m, const std::string& q) { ReadInertial(m, q, &s.fsw.inertia); });
    table.Load(n);
  });
  Optional(root, "", "nav", [&s](const YAML::Node& n, const std::string& p) {
    SettingsTable table(p);
    table.Add("position_bias", &s.nav.position_bias, Range::NonNegative());
    table.Add("attitude_bias", &s.nav.attitude_bias, Range::NonNegative());
    table.Add("bias_time_constant", &s.nav.bias_time_constant, Range::Positive());
    table.Add("latency", &s.nav.latency, Range::Between(0.0, 1.0));
    table.Add("drop_rate", &s.nav.drop_rate, Range::Between(0.0, 0.5));
    table.Load(n);
  });
  if (FliesThroughFam(s.actuator)) DeriveFamLimits(root, &s);
  // rattle.thrust_calibration's default: the robot starts as FSW's configuration knows it when its true mass is
  // the configured one (the scenario says so by not giving the two apart).
  const YAML::Node rattle = root["rattle"];
  if (!(rattle && rattle.IsMap() && rattle["thrust_calibration"])) {
    s.rattle.thrust_calibration = s.robot.truth.mass == s.fsw.inertia.mass;
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
  return s;
}

}  // namespace

const char* ActuatorName(Actuator actuator) {
  switch (actuator) {
    case Actuator::kFam:
      return "fam";
    case Actuator::kFswSim:
      return "fsw_sim";
    case Actuator::kIdeal:
      return "ideal";
  }
  return "fam";
}

bool FliesThroughFam(Actuator actuator) { return actuator != Actuator::kIdeal; }

const char* ScenarioEvent::TypeName() const {
  return std::visit(Overloaded{[](const AddObstacleEvent&) { return "add_obstacle"; },
                               [](const RemoveObstacleEvent&) { return "remove_obstacle"; },
                               [](const AttachPayloadEvent&) { return "attach_payload"; }},
                    action);
}

Scenario ParseScenario(const std::string& yaml_text) {
  const TextProblem problem = FirstTextProblem(yaml_text);
  if (problem.kind == TextProblem::Kind::kInvalidUtf8) {
    throw ScenarioError("<encoding>", "the file is not valid UTF-8 at " + DescribeByteAt(yaml_text, problem.offset) +
                                          " (scenario files are UTF-8 text)");
  }
  if (problem.kind == TextProblem::Kind::kNonPrintable) {
    throw ScenarioError("<encoding>",
                        "a control character YAML does not allow at " + DescribeByteAt(yaml_text, problem.offset));
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("<yaml>", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) throw ScenarioError("<root>", "the scenario is empty");
  Scenario s;
  try {
    s = FromYaml(root);
    ValidateScenario(s);
  } catch (const ScenarioError&) {
    throw;
  } catch (const SettingsError& e) {
    throw ScenarioError(e.key(), e.problem());
  } catch (const YAML::Exception& e) {
    throw ScenarioError("<yaml>", e.what());
  }
  s.start.orientation.normalize();
  s.goal.orientation.normalize();
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("<file>", "cannot read scenario file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Scenario s = ParseScenario(buffer.str());
  if (!s.fsw.robot_config.empty()) {
    if (s.fsw.robot_config.front() != '/') {
      const std::size_t slash = path.find_last_of('/');
      s.fsw.robot_config =
          (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/" + s.fsw.robot_config;
    }
    try {
      s.fsw.nozzle_trims = fam::ReadFswNozzleTrims(s.fsw.robot_config);
    } catch (const SettingsError& e) {
      throw ScenarioError("fsw.robot_config", e.what());
    }
  }
  return s;
}

}  // namespace rattle
