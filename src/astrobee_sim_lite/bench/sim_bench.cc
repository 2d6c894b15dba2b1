// Benchmark of one internal simulator step (RK4 + disturbance + events), the 250 Hz hot path.
// Usage: astrobee_sim_lite_bench OUT.json SCENARIO.yaml
#include <cstdio>
#include <map>
#include <string>

#include "astrobee_sim_lite/simulator.h"
#include "rattle_core/bench.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: astrobee_sim_lite_bench OUT.json SCENARIO.yaml\n");
    return 2;
  }
  astrobee_sim_lite::Simulator sim(rattle::LoadScenarioFile(argv[2]));
  rattle::Input u;
  u << 0.05, 0.02, 0.0, 0.001, 0.0, 0.0;
  sim.SetCommand(u);
  std::map<std::string, rattle::BenchStats> results;
  results["sim_step"] = rattle::TimeIt(2000, 100, 1000, [&] {
    sim.SetCommand(u);
    sim.Step();
  });
  results["sim_measure_nav"] = rattle::TimeIt(2000, 100, 100, [&] { sim.MeasureNav(); });
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
