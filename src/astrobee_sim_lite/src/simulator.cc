#include "astrobee_sim_lite/simulator.h"

#include <algorithm>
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
      pmc_(scenario.fsw, scenario.actuator == rattle::Actuator::kFswSim),
      obstacles_(scenario.obstacles),
      process_rng_(static_cast<std::uint64_t>(scenario.seed)),
      measurement_rng_(static_cast<std::uint64_t>(scenario.seed) ^ 0x9e3779b97f4a7c15ULL),
      nav_rng_(static_cast<std::uint64_t>(scenario.seed) ^ 0x5851f42d4c957f2dULL) {
  x_.setZero();
  x_.segment<3>(kPos) = scenario.start.position;
  x_.segment<4>(kQuat) = rattle::QuatNormalized(scenario.start.orientation);
  // The bias starts from its stationary distribution.
  for (int i = 0; i < 3; ++i) {
    position_bias_(i) = scenario.nav.position_bias * normal_(nav_rng_);
    attitude_bias_(i) = scenario.nav.attitude_bias * normal_(nav_rng_);
  }
  history_.resize(static_cast<std::size_t>(std::ceil(scenario.nav.latency * scenario.sim.rate)) + 2);
  RecordHistory();
  ApplyDueEvents();
}

void Simulator::RecordHistory() {
  Snapshot& slot = history_[step_index_ % history_.size()];
  slot.t = t_;
  slot.x = x_;
  slot.accel = accel_.linear;
}

CommandResult Simulator::SetPmcCommand(const PmcCommand& command) {
  ++counters_.commands;
  if (!fam_actuator()) {
    ++counters_.wrong_actuator;
    return CommandResult::kWrongActuator;
  }
  if (!command.nozzle_positions.allFinite()) {
    ++counters_.rejected_nonfinite;
    return CommandResult::kNonFinite;
  }
  pmc_.Command(command, t_);
  return CommandResult::kAccepted;
}

CommandResult Simulator::SetCommand(const Input& wrench) {
  ++counters_.commands;
  if (fam_actuator()) {
    ++counters_.wrong_actuator;
    return CommandResult::kWrongActuator;
  }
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
  if (fam_actuator()) {
    // The PMC's own timeout (fsw.pmc_timeout) stops the impellers; the nozzles blow what they reach.
    pmc_.Step(dt_, t_ + dt_, x_.segment<3>(rattle::kOmega));
    counters_.watchdog_trips = pmc_.timeouts();
    applied_ = pmc_.output().wrench;
  } else {
    const bool commands_stale =
        last_command_time_ < 0.0 || t_ - last_command_time_ > scenario_.sim.watchdog_timeout + kEventTimeSlack;
    if (commands_stale && last_command_time_ >= 0.0 && !watchdog_tripped_) {
      watchdog_tripped_ = true;
      ++counters_.watchdog_trips;
    }
    applied_ = commands_stale ? Input::Zero() : commanded_;
  }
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
  RecordHistory();
  if (ApplyDueEvents()) {
    detected_bias_ = position_bias_;  // a new set: every perceived obstacle seen now
    return true;
  }
  const bool perceived =
      std::any_of(obstacles_.begin(), obstacles_.end(), [](const rattle::Ellipsoid& o) { return o.perceived; });
  if (!perceived || (position_bias_ - detected_bias_).norm() <= kRedetectShift) return false;
  detected_bias_ = position_bias_;
  ++obstacle_revision_;
  return true;
}

std::vector<rattle::Ellipsoid> Simulator::ReportedObstacles() const {
  std::vector<rattle::Ellipsoid> out = obstacles_;
  for (rattle::Ellipsoid& o : out) {
    if (o.perceived) o.center += detected_bias_;
  }
  return out;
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

bool Simulator::MeasureNav(NavMeasurement* m) {
  const rattle::NavSpec& nav = scenario_.nav;
  // Bias: first-order Gauss-Markov, advanced over the time since the last measurement.
  const double elapsed = t_ - bias_time_;
  bias_time_ = t_;
  if (elapsed > 0.0) {
    const double decay = std::exp(-elapsed / nav.bias_time_constant);
    const double drive = std::sqrt(std::max(0.0, 1.0 - decay * decay));
    for (int i = 0; i < 3; ++i) {
      position_bias_(i) = decay * position_bias_(i) + nav.position_bias * drive * normal_(nav_rng_);
      attitude_bias_(i) = decay * attitude_bias_(i) + nav.attitude_bias * drive * normal_(nav_rng_);
    }
  }
  if (nav.drop_rate > 0.0 && 0.5 * (uniform_(nav_rng_) + 1.0) < nav.drop_rate) {
    ++counters_.nav_dropped;
    return false;
  }
  // The state nav.latency ago (whole steps; the ring holds enough of them).
  const std::uint64_t lag = std::min<std::uint64_t>(static_cast<std::uint64_t>(std::lround(nav.latency / dt_)),
                                                    std::min<std::uint64_t>(step_index_, history_.size() - 1));
  const Snapshot& then = history_[(step_index_ - lag) % history_.size()];
  const Eigen::Vector4d& sigma = scenario_.noise.measurement;
  auto noise3 = [this](double s) {
    return Eigen::Vector3d(s * normal_(measurement_rng_), s * normal_(measurement_rng_), s * normal_(measurement_rng_));
  };
  m->t = then.t;
  m->position = then.x.segment<3>(kPos) + position_bias_ + noise3(sigma(0));
  m->velocity = then.x.segment<3>(kVel) + noise3(sigma(1));
  const Eigen::Vector3d dtheta = attitude_bias_ + noise3(sigma(2));
  m->orientation = rattle::QuatNormalized(
      rattle::QuatMultiply(then.x.segment<4>(kQuat), rattle::QuatFromAxisAngle(dtheta, dtheta.norm())));
  m->omega = then.x.segment<3>(kOmega) + noise3(sigma(3));
  m->accel = then.accel + noise3(scenario_.noise.imu(0));
  return true;
}

Eigen::Vector4d Simulator::NavSigma() const {
  const Eigen::Vector4d& white = scenario_.noise.measurement;
  const rattle::NavSpec& nav = scenario_.nav;
  return Eigen::Vector4d(std::hypot(white(0), nav.position_bias), white(1), std::hypot(white(2), nav.attitude_bias),
                         white(3));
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
