#pragma once
// Drives astrobee_sim_lite's core with a wrench profile and hands its outputs to a sink exactly as
// the ROS layer publishes them (measurement every publish tick, applied wrench on change and as a
// heartbeat). Used by the tests and the benchmark to exercise the estimator without a master.

#include <functional>

#include "astrobee_sim_lite/simulator.h"
#include "astrobee_sim_lite/wrench_profile.h"
#include "rattle_estimator/param_estimator.h"

namespace rattle_estimator {

struct SimFeedSink {
  std::function<void(const Measurement&)> on_measurement;
  std::function<void(const WrenchSample&)> on_wrench;
};

// Runs `sim` until sim time `t_end` with commands from `profile` at 62.5 Hz.
void RunSimFeed(astrobee_sim_lite::Simulator* sim, const astrobee_sim_lite::WrenchProfile& profile, double t_end,
                const SimFeedSink& sink);

}  // namespace rattle_estimator
