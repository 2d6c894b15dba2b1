// Benchmark of one internal simulator step (RK4 + disturbance + events), the 250 Hz hot path, with the
// ideal actuator and with the PMC model; and of one FAM allocation (62.5 Hz in the Fam node).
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
  rattle::Scenario scenario = rattle::LoadScenarioFile(argv[2]);
  scenario.actuator = rattle::Actuator::kIdeal;
  astrobee_sim_lite::Simulator sim(scenario);
  scenario.actuator = rattle::Actuator::kFam;
  astrobee_sim_lite::Simulator fam_sim(scenario);
  rattle::Input u;
  u << 0.05, 0.02, 0.0, 0.001, 0.0, 0.0;
  sim.SetCommand(u);
  std::map<std::string, rattle::BenchStats> results;
  results["sim_step"] = rattle::TimeIt(2000, 100, 1000, [&] {
    sim.SetCommand(u);
    sim.Step();
  });
  // The same step through the PMC model (servo and impeller dynamics, blower), commanded at 62.5 Hz.
  const rattle::fam::FamAllocator fam(scenario.fsw.inertia.com_offset);
  astrobee_sim_lite::PmcCommand pmc;
  pmc.motor_speed = {207, 207};
  pmc.nozzle_positions = fam.Allocate(u, rattle::fam::ImpellerSpeed(2)).positions;
  results["sim_step_fam"] = rattle::TimeIt(2000, 100, 1000, [&] {
    fam_sim.SetPmcCommand(pmc);
    fam_sim.Step();
  });
  results["fam_allocate"] = rattle::TimeIt(2000, 100, 1000, [&] { fam.Allocate(u, 261.8); });
  results["sim_measure_nav"] = rattle::TimeIt(2000, 100, 100, [&] {
    astrobee_sim_lite::NavMeasurement m;
    sim.MeasureNav(&m);
  });
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
