// sim_scenario_load_harness FILE: what the Sim nodelet does with its scenario file on load (SimRos:
// rattle::LoadScenarioFile, then a Simulator on it), and a short flight: up to 2000 steps (2 s at most)
// with the navigation and IMU samples taken as the nodelet takes them. Built with AddressSanitizer and
// UBSan for the scenario fuzz test (rattle_tools/test/scenario_fuzz_test.py). Exit 0: loaded and flew
// with finite state; 2: refused, the message names the key (as the nodelet reports it); 3: accepted but
// the flight went non-finite (a validator gap). Any other exit or a signal is a defect.
#include <iostream>

#include "astrobee_sim_lite/simulator.h"
#include "rattle_core/scenario.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sim_scenario_load_harness FILE\n";
    return 2;
  }
  rattle::Scenario scenario;
  try {
    scenario = rattle::LoadScenarioFile(argv[1]);
  } catch (const rattle::ScenarioError& e) {
    std::cerr << "error: " << argv[1] << ": " << e.what() << "\n";
    return 2;
  }
  astrobee_sim_lite::Simulator sim(scenario);
  astrobee_sim_lite::NavMeasurement nav;
  for (int k = 0; k < 2000 && sim.time() < 2.0; ++k) {
    sim.Step();
    const bool measured = sim.MeasureNav(&nav);
    const astrobee_sim_lite::ImuSample imu = sim.MeasureImu();
    const bool finite = sim.state().allFinite() && sim.counters().state_faults == 0 && imu.accel.allFinite() &&
                        imu.gyro.allFinite() &&
                        (!measured || (nav.position.allFinite() && nav.velocity.allFinite() &&
                                       nav.orientation.allFinite() && nav.omega.allFinite()));
    if (!finite) {
      std::cerr << "error: " << argv[1] << ": accepted, but the simulated state is not finite at t = " << sim.time()
                << "\n";
      return 3;
    }
  }
  std::cout << argv[1] << ": ok, flew " << sim.time() << " s\n";
  return 0;
}
