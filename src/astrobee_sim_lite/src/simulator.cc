#include "astrobee_sim_lite/simulator.h"

#include <cmath>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"

namespace astrobee_sim_lite {

using rattle::kOmega;
using rattle::kPos;
using rattle::kQuat;
using rattle::kVel;
using rattle::ScenarioEvent;

namespace {

constexpr double kEventTimeSlack = 1e-9;  // [s], absorbs rounding of t = k * dt

}  // namespace

Simulator::Simulator(const rattle::Scenario& scenario)
    : scenario_(scenario),
      dt_(1.0 / scenario.sim.rate),
      params_(scenario.robot.truth),
      obstacles_(scenario.obstacles),
      process_rng_(static_cast<std::uint64_t>(scenario.seed)),
      measurement_rng_(static_cast<std::uint64_t>(scenario.seed) ^ 0x9e3779b97f4a7c15ULL) {
  x_.setZero();
  x_.segment<3>(kPos) = scenario.start.position;
  x_.segment<4>(kQuat) = rattle::QuatNormalized(scenario.start.orientation);
  ApplyDueEvents();
}

CommandResult Simulator::SetCommand(const Input& wrench) {
  ++counters_.commands;
  last_command_time_ = t_;
  watchdog_tripped_ = false;
  if (!wrench.allFinite()) {
    ++counters_.rejected_nonfinite;
    commanded_.setZero();
    return CommandResult::kNonFinite;
  }
  Input limit;
  limit << scenario_.robot.force_limit, scenario_.robot.torque_limit;
  commanded_ = wrench.cwiseMax(-limit).cwiseMin(limit);
  if (commanded_ != wrench) {
    ++counters_.saturated;
    return CommandResult::kSaturated;
  }
  return CommandResult::kAccepted;
}

Input Simulator::SampleDisturbance() {
  Input w;
  for (int i = 0; i < 6; ++i) w(i) = scenario_.noise.process(i) * uniform_(process_rng_);
  if (scenario_.sim.drag_coefficient > 0.0) {
    const Eigen::Vector3d v = x_.segment<3>(kVel);
    const Eigen::Vector3d drag_world = -scenario_.sim.drag_coefficient * v.norm() * v;
    w.head<3>() += rattle::QuatRotate(rattle::QuatConjugate(x_.segment<4>(kQuat)), drag_world);
  }
  return w;
}

bool Simulator::Step() {
  const bool commands_stale =
      last_command_time_ < 0.0 || t_ - last_command_time_ > scenario_.sim.watchdog_timeout + kEventTimeSlack;
  if (commands_stale && last_command_time_ >= 0.0 && !watchdog_tripped_) {
    watchdog_tripped_ = true;
    ++counters_.watchdog_trips;
  }
  applied_ = commands_stale ? Input::Zero() : commanded_;
  disturbance_ = SampleDisturbance();
  const Input total = applied_ + disturbance_;

  const State next = rattle::Rk4Step(x_, total, params_, dt_);
  if (next.allFinite()) {
    x_ = next;
  } else {
    ++counters_.state_faults;
  }
  accel_ = rattle::ComputeBodyAcceleration(x_.segment<3>(kOmega), total, params_);
  ++step_index_;
  ++counters_.steps;
  t_ = static_cast<double>(step_index_) * dt_;
  return ApplyDueEvents();
}

bool Simulator::ApplyDueEvents() {
  bool obstacles_changed = false;
  const auto& events = scenario_.events;
  while (next_event_ < events.size() && events[next_event_].t <= t_ + kEventTimeSlack) {
    const ScenarioEvent& ev = events[next_event_++];
    ++counters_.events_applied;
    std::visit(rattle::Overloaded{[&](const rattle::AddObstacleEvent& e) {
                                    obstacles_.push_back(e.obstacle);
                                    obstacles_changed = true;
                                  },
                                  [&](const rattle::RemoveObstacleEvent& e) {
                                    for (auto it = obstacles_.begin(); it != obstacles_.end(); ++it) {
                                      if (it->name == e.name) {
                                        obstacles_.erase(it);
                                        obstacles_changed = true;
                                        break;
                                      }
                                    }
                                  },
                                  [&](const rattle::AttachPayloadEvent& e) {
                                    params_.mass += e.mass;
                                    params_.inertia += e.inertia;
                                    if (e.com_offset) params_.com_offset = *e.com_offset;
                                  }},
               ev.action);
  }
  if (obstacles_changed) ++obstacle_revision_;
  return obstacles_changed;
}

NavMeasurement Simulator::MeasureNav() {
  const Eigen::Vector4d& sigma = scenario_.noise.measurement;
  auto noise3 = [this](double s) {
    return Eigen::Vector3d(s * normal_(measurement_rng_), s * normal_(measurement_rng_), s * normal_(measurement_rng_));
  };
  NavMeasurement m;
  m.t = t_;
  m.position = x_.segment<3>(kPos) + noise3(sigma(0));
  m.velocity = x_.segment<3>(kVel) + noise3(sigma(1));
  const Eigen::Vector3d dtheta = noise3(sigma(2));
  m.orientation = rattle::QuatNormalized(
      rattle::QuatMultiply(x_.segment<4>(kQuat), rattle::QuatFromAxisAngle(dtheta, dtheta.norm())));
  m.omega = x_.segment<3>(kOmega) + noise3(sigma(3));
  m.accel = accel_.linear + noise3(scenario_.noise.imu(0));
  return m;
}

ImuSample Simulator::MeasureImu() {
  ImuSample s;
  for (int i = 0; i < 3; ++i) {
    s.accel(i) = accel_.linear(i) + scenario_.noise.imu(0) * normal_(measurement_rng_);
    s.gyro(i) = x_(kOmega + i) + scenario_.noise.imu(1) * normal_(measurement_rng_);
  }
  return s;
}

}  // namespace astrobee_sim_lite
