#include "rattle_estimator/sim_feed.h"

#include <cmath>

namespace rattle_estimator {

void RunSimFeed(astrobee_sim_lite::Simulator* sim, const astrobee_sim_lite::WrenchProfile& profile, double t_end,
                const SimFeedSink& sink) {
  const auto& scenario = sim->scenario();
  const int steps_per_publish = static_cast<int>(std::lround(scenario.sim.rate / scenario.sim.publish_rate));
  const int steps_per_command = steps_per_publish;  // commands at the publish rate, as the controller sends them
  Vec6 variance;
  variance << Eigen::Vector3d::Constant(std::pow(scenario.noise.measurement(1), 2)),
      Eigen::Vector3d::Constant(std::pow(scenario.noise.measurement(3), 2));
  std::uint64_t step = 0;
  while (sim->time() < t_end - 1e-9) {
    if (step % steps_per_command == 0) sim->SetCommand(profile.At(sim->time()));
    const rattle::Input before = sim->applied_wrench();
    sim->Step();
    ++step;
    const double t = sim->time();
    if (step % steps_per_publish == 0) {
      const astrobee_sim_lite::NavMeasurement nav = sim->MeasureNav();
      Measurement m;
      m.t = t;
      m.velocity = nav.velocity;
      m.omega = nav.omega;
      m.orientation = nav.orientation;
      m.variance = variance;
      if (sink.on_measurement) sink.on_measurement(m);
      if (sink.on_wrench) sink.on_wrench({t - sim->dt(), sim->applied_wrench()});
    } else if (sim->applied_wrench() != before && sink.on_wrench) {
      sink.on_wrench({t - sim->dt(), sim->applied_wrench()});
    }
  }
}

}  // namespace rattle_estimator
