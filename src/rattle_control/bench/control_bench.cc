// mrpi: one tube design (LQR + W + Rakovic mRPI) for the default scenario's mass and prior sigma.
// Usage: rattle_control_bench OUT.json SCENARIO.yaml
#include <cstdio>
#include <map>
#include <string>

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
  results["mrpi"] = rattle::TimeIt(200, 1, 10, [&] {
    terms = rattle_control::DesignTube(scenario.robot.truth.mass, 0.5, settings).mrpi.terms;
  });
  results["mrpi"].extra["terms"] = terms;
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
