#include "rattle_core/scenario_json.h"

#include <iomanip>
#include <sstream>

namespace rattle {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <typename Vec>
std::string List(const Vec& v) {
  std::ostringstream os;
  os << std::setprecision(17) << "[";
  for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v(i);
  os << "]";
  return os.str();
}

std::string Num(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

std::string EllipsoidJson(const Ellipsoid& e) {
  return "{\"name\": " + Quote(e.name) + ", \"center\": " + List(e.center) + ", \"semi_axes\": " + List(e.semi_axes) +
         ", \"perceived\": " + (e.perceived ? "true" : "false") + "}";
}

std::string EventJson(const ScenarioEvent& ev) {
  const std::string head = "{\"t\": " + Num(ev.t) + ", \"type\": \"" + ev.TypeName() + "\", ";
  return head +
         std::visit(Overloaded{[](const AddObstacleEvent& e) { return "\"obstacle\": " + EllipsoidJson(e.obstacle); },
                               [](const RemoveObstacleEvent& e) { return "\"name\": " + Quote(e.name); },
                               [](const AttachPayloadEvent& e) {
                                 std::string out = "\"mass\": " + Num(e.mass) + ", \"inertia\": " + List(e.inertia);
                                 if (e.com_offset) out += ", \"com_offset\": " + List(*e.com_offset);
                                 return out;
                               }},
                    ev.action) +
         "}";
}

}  // namespace

std::string ScenarioToJson(const Scenario& s) {
  std::ostringstream os;
  os << "{\n";
  os << "  \"name\": " << Quote(s.name) << ",\n";
  os << "  \"seed\": " << s.seed << ",\n";
  os << "  \"duration_limit\": " << Num(s.duration_limit) << ",\n";
  os << "  \"real_time_factor\": " << Num(s.real_time_factor) << ",\n";
  os << "  \"bounds\": {\"min\": " << List(s.bounds.min) << ", \"max\": " << List(s.bounds.max) << "},\n";
  os << "  \"start\": {\"position\": " << List(s.start.position) << ", \"orientation\": " << List(s.start.orientation)
     << "},\n";
  os << "  \"goal\": {\"position\": " << List(s.goal.position) << ", \"orientation\": " << List(s.goal.orientation)
     << ", \"tolerance\": " << Num(s.goal.tolerance) << ", \"attitude_tolerance\": " << Num(s.goal.attitude_tolerance)
     << "},\n";
  os << "  \"robot\": {\"radius\": " << Num(s.robot.radius) << ", \"truth\": {\"mass\": " << Num(s.robot.truth.mass)
     << ", \"inertia\": " << List(s.robot.truth.inertia) << ", \"com_offset\": " << List(s.robot.truth.com_offset)
     << "}, \"estimate\": {\"mass\": " << Num(s.robot.estimate(0))
     << ", \"inertia\": " << List(s.robot.estimate.tail<3>()) << ", \"sigma\": " << List(s.robot.sigma)
     << "}, \"force_limit\": " << List(s.robot.force_limit) << ", \"torque_limit\": " << List(s.robot.torque_limit)
     << ", \"max_payload\": " << Num(s.robot.max_payload) << "},\n";
  os << "  \"obstacles\": [";
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) os << (i ? ", " : "") << EllipsoidJson(s.obstacles[i]);
  os << "],\n  \"events\": [";
  for (std::size_t i = 0; i < s.events.size(); ++i) os << (i ? ", " : "") << EventJson(s.events[i]);
  os << "],\n";
  os << "  \"noise\": {\"process\": " << List(s.noise.process) << ", \"measurement\": " << List(s.noise.measurement)
     << ", \"imu\": " << List(s.noise.imu) << "},\n";
  os << "  \"sim\": {\"rate\": " << Num(s.sim.rate) << ", \"publish_rate\": " << Num(s.sim.publish_rate)
     << ", \"drag_coefficient\": " << Num(s.sim.drag_coefficient)
     << ", \"watchdog_timeout\": " << Num(s.sim.watchdog_timeout) << "},\n";
  os << "  \"rattle\": {\"info_aware\": " << (s.rattle.info_aware ? "true" : "false")
     << ", \"gamma0\": " << List(s.rattle.gamma0) << ", \"alpha\": " << Num(s.rattle.alpha)
     << ", \"beta\": " << Num(s.rattle.beta) << ", \"sigma_floor\": " << List(s.rattle.sigma_floor)
     << ", \"thrust_calibration\": " << (s.rattle.thrust_calibration ? "true" : "false") << "},\n";
  os << "  \"actuator\": " << Quote(ActuatorName(s.actuator)) << ",\n";
  os << "  \"fsw\": {\"initial_flight_mode\": " << Quote(s.fsw.initial_flight_mode)
     << ", \"default_flight_mode\": " << Quote(s.fsw.default_flight_mode)
     << ", \"pmc_timeout\": " << Num(s.fsw.pmc_timeout) << ", \"impeller_spinup\": " << Num(s.fsw.impeller_spinup)
     << ", \"servo_rate\": " << Num(s.fsw.servo_rate)
     << ", \"pmc_arrive_tolerance\": " << Num(s.fsw.pmc_arrive_tolerance)
     << ", \"torque_share\": " << Num(s.fsw.torque_share) << ", \"pmc_telemetry\": " << Quote(s.fsw.pmc_telemetry)
     << ", \"ctl_version\": " << Quote(s.fsw.ctl_version) << ", \"robot_config\": " << Quote(s.fsw.robot_config)
     << ", \"inertia\": {\"mass\": " << Num(s.fsw.inertia.mass) << ", \"inertia\": " << List(s.fsw.inertia.inertia)
     << ", \"com_offset\": " << List(s.fsw.inertia.com_offset) << "}},\n";
  os << "  \"nav\": {\"position_bias\": " << Num(s.nav.position_bias)
     << ", \"attitude_bias\": " << Num(s.nav.attitude_bias)
     << ", \"bias_time_constant\": " << Num(s.nav.bias_time_constant) << ", \"latency\": " << Num(s.nav.latency)
     << ", \"drop_rate\": " << Num(s.nav.drop_rate) << "}\n";
  os << "}\n";
  return os.str();
}

}  // namespace rattle
