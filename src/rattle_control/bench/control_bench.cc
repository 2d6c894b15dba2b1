// mrpi: one tube design (LQR + W + Rakovic mRPI) for the default scenario's mass and prior sigma.
// Usage: rattle_control_bench OUT.json SCENARIO.yaml
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "rattle_control/nominal_mpc.h"
#include "rattle_control/tube.h"
#include "rattle_core/bench.h"
#include "rattle_core/scenario.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: rattle_control_bench OUT.json SCENARIO.yaml\n");
    return 2;
  }
  const rattle::Scenario scenario = rattle::LoadScenarioFile(argv[2]);
  const rattle_control::TubeSettings settings;
  int terms = 0;
  std::map<std::string, rattle::BenchStats> results;
  results["mrpi"] = rattle::TimeIt(
      200, 1, 10, [&] { terms = rattle_control::DesignTube(scenario.robot.truth.mass, 0.5, settings).mrpi.terms; });
  results["mrpi"].extra["terms"] = terms;

  // tube_mpc: one nominal MPC solve per axis (3 axes, N = 5, warm-started from the previous tick),
  // tracking a moving reference as the controller does every 0.2 s.
  const rattle_control::Tube tube = rattle_control::DesignTube(scenario.robot.truth.mass, 0.5, settings);
  rattle_control::AxisBounds bounds;
  bounds.force = tube.u_tightened;
  bounds.p_min = scenario.bounds.min.x() + tube.z_max(0);
  bounds.p_max = scenario.bounds.max.x() - tube.z_max(0);
  bounds.speed = 0.05 - tube.z_max(1);
  rattle_control::AxisMpc axes[3];
  for (auto& a : axes) a.Configure(scenario.robot.truth.mass, bounds, rattle_control::NominalMpcSettings());
  Eigen::MatrixX2d ref(5, 2);
  Eigen::VectorXd forces(5);
  Eigen::Vector2d z(10.5, 0.0);
  double t = 0.0;
  int unsolved = 0;
  results["tube_mpc"] = rattle::TimeIt(2000, 1, 50, [&] {
    t += 0.2;
    for (int k = 0; k < 5; ++k)
      ref.row(k) << 10.75 + 0.3 * std::sin(0.05 * (t + k + 1)), 0.015 * std::cos(0.05 * (t + k + 1));
    for (auto& a : axes) {
      unsolved += a.Solve(z, ref, &forces) == rattle_control::MpcStatus::kSolved ? 0 : 1;
    }
    z = axes[0].Predicted(1);
  });
  results["tube_mpc"].extra["unsolved"] = unsolved;
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
