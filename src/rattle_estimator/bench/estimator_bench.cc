// estimator_update: processing one gnc/ekf measurement (propagation over its 16 ms interval with the
// applied wrenches, update, guards, model-change test), on a recorded-in-memory 120 s excitation run.
// replay_speedup: the same run written to a real bag, replayed offline: data span / wall time.
// Usage: rattle_estimator_bench OUT.json SCENARIO.yaml PROFILE.yaml
#include <ff_msgs/EkfState.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rosbag/bag.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rattle_core/bench.h"
#include "rattle_estimator/bag_replay.h"
#include "rattle_estimator_fixtures/sim_feed.h"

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

  // Write the run as a bag (the topics and types the sim publishes) and replay it offline.
  const std::string bag_path = std::string(argv[1]) + ".replay-" + std::to_string(getpid()) + ".bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (const Event& e : events) {
      if (e.is_measurement) {
        // gnc/ekf describes the state nav.latency ago: the first samples describe t <= 0, which a bag
        // cannot hold (rosbag's TIME_MIN); a robot's bag starts later anyway.
        if (!(e.m.t > 0.0)) continue;
        ff_msgs::EkfState msg;
        msg.header.stamp = ros::Time(e.m.t);
        msg.velocity.x = e.m.velocity.x();
        msg.velocity.y = e.m.velocity.y();
        msg.velocity.z = e.m.velocity.z();
        msg.omega.x = e.m.omega.x();
        msg.omega.y = e.m.omega.y();
        msg.omega.z = e.m.omega.z();
        msg.pose.orientation.x = e.m.orientation(0);
        msg.pose.orientation.y = e.m.orientation(1);
        msg.pose.orientation.z = e.m.orientation(2);
        msg.pose.orientation.w = e.m.orientation(3);
        for (int i = 0; i < 3; ++i) msg.cov_diag[6 + i] = static_cast<float>(e.m.variance(i));
        bag.write("/gnc/ekf", msg.header.stamp, msg);
      } else {
        geometry_msgs::WrenchStamped msg;
        msg.header.stamp = ros::Time(std::max(e.w.t, 1e-6));
        msg.wrench.force.x = e.w.wrench(0);
        msg.wrench.force.y = e.w.wrench(1);
        msg.wrench.force.z = e.w.wrench(2);
        msg.wrench.torque.x = e.w.wrench(3);
        msg.wrench.torque.y = e.w.wrench(4);
        msg.wrench.torque.z = e.w.wrench(5);
        bag.write("/sim/applied_wrench", msg.header.stamp, msg);
      }
    }
  }
  std::vector<double> speedups;
  double replay_vs_live = 0.0;
  for (int i = 0; i < 5; ++i) {
    const ReplayResult r = ReplayBag(bag_path, SettingsFromScenario(scenario), ReplayOptions{});
    speedups.push_back(r.span / r.wall_time);
    replay_vs_live = ((r.theta - est.theta()).cwiseQuotient(est.theta())).cwiseAbs().maxCoeff();
  }
  std::remove(bag_path.c_str());
  std::sort(speedups.begin(), speedups.end());
  rattle::BenchStats speed;
  speed.timing = false;
  speed.extra["runs"] = static_cast<double>(speedups.size());
  speed.extra["value"] = speedups[speedups.size() / 2];
  speed.extra["max_rel_diff_vs_in_memory"] = replay_vs_live;
  results["replay_speedup"] = speed;
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
