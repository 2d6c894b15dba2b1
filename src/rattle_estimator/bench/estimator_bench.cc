// estimator_update: processing one gnc/ekf measurement (propagation over its 16 ms interval with the
// applied wrenches, update, guards, model-change test), on a recorded-in-memory 120 s excitation run.
// Usage: rattle_estimator_bench OUT.json SCENARIO.yaml PROFILE.yaml
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rattle_core/bench.h"
#include "rattle_estimator/sim_feed.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: rattle_estimator_bench OUT.json SCENARIO.yaml PROFILE.yaml\n");
    return 2;
  }
  using namespace rattle_estimator;
  const rattle::Scenario scenario = rattle::LoadScenarioFile(argv[2]);
  const astrobee_sim_lite::WrenchProfile profile = astrobee_sim_lite::LoadWrenchProfileFile(argv[3]);

  // Record the run first so that only the estimator is timed.
  struct Event {
    bool is_measurement;
    Measurement m;
    WrenchSample w;
  };
  std::vector<Event> events;
  astrobee_sim_lite::Simulator sim(scenario);
  SimFeedSink sink;
  sink.on_measurement = [&](const Measurement& m) { events.push_back({true, m, {}}); };
  sink.on_wrench = [&](const WrenchSample& w) { events.push_back({false, {}, w}); };
  RunSimFeed(&sim, profile, 120.0, sink);

  std::vector<double> samples;
  samples.reserve(events.size());
  ParamEstimator est(SettingsFromScenario(scenario));
  using Clock = std::chrono::steady_clock;
  for (const Event& e : events) {
    const auto t0 = Clock::now();
    if (e.is_measurement) {
      est.AddMeasurement(e.m);
    } else {
      est.AddWrench(e.w);
    }
    const int processed = est.Process();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (processed > 0) samples.push_back(ms / processed);
  }
  std::map<std::string, rattle::BenchStats> results;
  results["estimator_update"] = rattle::Summarize(samples);
  const rattle::Theta truth = sim.params().ToTheta();
  for (int i = 0; i < 4; ++i) {
    static const char* kNames[] = {"mass", "ixx", "iyy", "izz"};
    results["estimator_update"].extra[std::string("final_rel_error_") + kNames[i]] =
        std::abs(est.theta()(i) - truth(i)) / truth(i);
  }
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
