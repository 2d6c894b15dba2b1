// rattle_estimator_replay BAG [--scenario FILE] [--robot FILE] [--robot-config FILE] [--ns NS] [--until T] [--json OUT]
// Runs the estimator over a recorded bag offline and prints (and optionally writes) the final
// estimate. The prior and noise come from the scenario, or from a robot file (a mapping of the
// estimator's settings keys: prior_theta, prior_sigma, com_offset, sigma_velocity ...; over the scenario's
// when both are given): a bag from the robot has no scenario. Exit 0 on success, 2 on bad input (message
// names the problem).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

#include "rattle_estimator/bag_replay.h"
#include "rattle_estimator/settings.h"

int main(int argc, char** argv) {
  using namespace rattle_estimator;
  std::string bag, scenario, robot, robot_config, json, ns;
  double until = std::numeric_limits<double>::infinity();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "error: " << name << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--scenario") {
      scenario = value("--scenario");
    } else if (a == "--robot") {
      robot = value("--robot");
    } else if (a == "--robot-config") {
      robot_config = value("--robot-config");
    } else if (a == "--json") {
      json = value("--json");
    } else if (a == "--ns") {
      ns = value("--ns");
    } else if (a == "--until") {
      until = std::atof(value("--until").c_str());
    } else if (bag.empty() && a.rfind("--", 0) != 0) {
      bag = a;
    } else {
      std::cerr << "error: unexpected argument '" << a << "'\n";
      return 2;
    }
  }
  if (bag.empty()) {
    std::cerr << "usage: rattle_estimator_replay BAG [--scenario FILE] [--robot FILE] [--robot-config FILE] [--ns NS] "
                 "[--until T] [--json OUT]\n";
    return 2;
  }
  try {
    EstimatorSettings settings;
    ReplayOptions options{ns, until, {}};
    if (!scenario.empty()) {
      const rattle::Scenario loaded = rattle::LoadScenarioFile(scenario);
      settings = SettingsFromScenario(loaded);
      options.nozzle_trims = loaded.fsw.nozzle_trims;  // the simulated robot's (fsw.robot_config)
    }
    // FSW's robot config file (astrobee/config/robots/NAME.config), as the bridge's ~robot_config on the robot.
    if (!robot_config.empty()) options.nozzle_trims = rattle::fam::ReadFswNozzleTrims(robot_config);
    if (!robot.empty()) {
      YAML::Node file;
      try {
        file = YAML::LoadFile(robot);
      } catch (const YAML::Exception& e) {
        throw std::runtime_error("cannot read robot file " + robot + ": " + e.what());
      }
      rattle::SettingsTable table(robot + ": ");
      DescribeEstimatorSettings(&settings, &table);
      table.Load(file);
      table.ValidateWith([&settings] { settings.Validate(); });
    }
    const ReplayResult r = ReplayBag(bag, settings, options);
    const double speedup = r.wall_time > 0 ? r.span / r.wall_time : 0.0;
    std::printf("replay: %zu messages, %.2f s of data in %.4f s wall (%.0fx real time); wrench from %s\n", r.messages,
                r.span, r.wall_time, speedup, WrenchSourceName(r.wrench_source));
    std::printf("theta  = [%.9g, %.9g, %.9g, %.9g] at t = %.3f\n", r.theta(0), r.theta(1), r.theta(2), r.theta(3),
                r.time);
    std::printf("sigma  = [%.3g, %.3g, %.3g, %.3g]\n", std::sqrt(r.covariance(0, 0)), std::sqrt(r.covariance(1, 1)),
                std::sqrt(r.covariance(2, 2)), std::sqrt(r.covariance(3, 3)));
    std::printf("wrenches %u, forced without wrench %u, rejected %u, resets %u, model changes %u\n",
                r.counters.wrenches_used, r.counters.forced, r.counters.rejected(), r.counters.resets,
                r.counters.model_changes);
    if (!json.empty()) {
      std::ofstream out(json);
      char buf[2048];
      std::snprintf(
          buf, sizeof(buf),
          "{\"theta\": [%.17g, %.17g, %.17g, %.17g], \"sigma\": [%.17g, %.17g, %.17g, %.17g], "
          "\"time\": %.17g, \"span_s\": %.17g, \"wall_s\": %.17g, \"speedup\": %.17g, "
          "\"measurements_used\": %u, \"wrenches_used\": %u, \"forced\": %u, \"rejected\": %u, \"resets\": %u, "
          "\"model_changes\": %u, \"wrench_source\": \"%s\"}\n",
          r.theta(0), r.theta(1), r.theta(2), r.theta(3), std::sqrt(r.covariance(0, 0)), std::sqrt(r.covariance(1, 1)),
          std::sqrt(r.covariance(2, 2)), std::sqrt(r.covariance(3, 3)), r.time, r.span, r.wall_time, speedup,
          r.counters.measurements_used, r.counters.wrenches_used, r.counters.forced, r.counters.rejected(),
          r.counters.resets, r.counters.model_changes, WrenchSourceName(r.wrench_source));
      out << buf;
      if (!out) {
        std::cerr << "error: cannot write " << json << "\n";
        return 2;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
