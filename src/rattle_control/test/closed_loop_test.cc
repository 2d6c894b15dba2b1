// Closed loop with astrobee_sim_lite's simulator core (no master): the tube controller tracks a
// 5-minute reference with a random disturbance drawn inside W; the tracking error x - z_bar must stay
// inside Z on >= 99.9 % of ticks. Also the fallbacks: no plan, stale plan, bad state, no tube.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "astrobee_sim_lite/simulator.h"
#include "rattle_control/controller.h"
#include "rattle_core/quaternion.h"

namespace rattle_control {
namespace {

constexpr double kTick = 0.016;
constexpr double kRunLength = 300.0;  // 5 minutes
constexpr double kInsideFraction = 0.999;

rattle::Scenario QuietScenario(double force_noise) {
  rattle::Scenario s = rattle::ParseScenario(R"(
name: tube_closed_loop
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
noise: {measurement: [0, 0, 0, 0], imu: [0, 0]}
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
)");
  s.noise.process << force_noise, force_noise, force_noise, 0, 0, 0;
  return s;
}

// Smooth out-and-back along y (0.5 m in 100 s, hold, return), then x-z wiggle; speeds <= 0.05 m/s.
Reference MakeReference(const Eigen::Vector3d& start) {
  Reference r;
  for (double t = 0.0; t <= kRunLength + 1e-9; t += 0.5) {
    Eigen::Vector3d p = start, v = Eigen::Vector3d::Zero();
    const double s = std::min(t, 100.0) / 100.0;
    double dy = 0.25 * (1 - std::cos(M_PI * s));
    double vy = t < 100.0 ? 0.25 * M_PI / 100.0 * std::sin(M_PI * s) : 0.0;
    if (t > 150.0) {
      const double u = std::min(t - 150.0, 100.0) / 100.0;
      dy = 0.5 - 0.25 * (1 - std::cos(M_PI * u));
      vy = t < 250.0 ? -0.25 * M_PI / 100.0 * std::sin(M_PI * u) : 0.0;
    }
    p.y() += dy;
    v.y() = vy;
    p.x() += 0.05 * std::sin(2 * M_PI * t / 60.0);
    v.x() = 0.05 * 2 * M_PI / 60.0 * std::cos(2 * M_PI * t / 60.0);
    r.t.push_back(t);
    r.p.push_back(p);
    r.v.push_back(v);
    r.q.push_back(rattle::QuatIdentity());
  }
  return r;
}

TEST(ClosedLoop, TrackingErrorStaysInsideTheTubeForFiveMinutes) {
  const double bound = 0.001;  // body-frame force disturbance bound per axis [N]
  astrobee_sim_lite::Simulator sim(QuietScenario(bound));
  ControllerSettings settings;
  settings.tube.force_noise = std::sqrt(3.0) * bound;  // a body box rotated into world axes
  TubeController ctl(settings);
  const double m = sim.params().mass;
  ctl.SetMass(m + 0.05, 0.05);
  ctl.SetReference(MakeReference(sim.scenario().start.position));
  int ticks = 0, inside = 0, tracking = 0;
  double worst_ref_error = 0.0;
  for (double t = 0.0; t < kRunLength; t += kTick) {
    const ControlOutput out = ctl.Step(sim.time(), sim.time(), sim.state(), sim.params().inertia);
    ++ticks;
    inside += out.inside_tube ? 1 : 0;
    tracking += out.mode == ControlMode::kTracking ? 1 : 0;
    if (t > 20.0) worst_ref_error = std::max(worst_ref_error, out.position_error.norm());
    sim.SetCommand(out.wrench);
    for (int k = 0; k < 4; ++k) sim.Step();
  }
  const double fraction = static_cast<double>(inside) / ticks;
  std::printf(
      "tube: Z %.2e m / %.2e m/s, W %.2e / %.2e; inside Z on %.3f%% of %d ticks, tracking %d ticks, "
      "worst reference error after 20 s %.3f m, MPC failures %d\n",
      ctl.tube().z_max(0), ctl.tube().z_max(1), ctl.tube().w_max(0), ctl.tube().w_max(1), 100 * fraction, ticks,
      tracking, worst_ref_error, ctl.mpc_failures());
  EXPECT_GE(fraction, kInsideFraction);
  EXPECT_EQ(tracking, ticks);
  EXPECT_LT(worst_ref_error, 0.05);
}

// The same five minutes through the navigation the robot has: the controller sees gnc/ekf (white
// noise 2 mm / 0.5 mm/s, a 5 mm slow bias, 16 ms latency, attitude noise and bias), the plant has
// drag. The true error x - z_bar must stay inside Z (with the navigation terms) on >= 99.9 % of
// ticks, and every excursion of the measured error is counted.
TEST(ClosedLoop, TrueErrorStaysInsideTheTubeThroughNavigation) {
  rattle::Scenario scenario = rattle::ParseScenario(R"(
name: tube_closed_loop_nav
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
actuator: ideal
nav: {position_bias: 0.005, drop_rate: 0}
)");
  astrobee_sim_lite::Simulator sim(scenario);
  ControllerSettings settings;
  settings.tube.force_noise = std::sqrt(3.0) * scenario.noise.process.head<3>().maxCoeff();
  settings.tube.force_error = scenario.sim.drag_coefficient * settings.speed_limit * settings.speed_limit;
  settings.tube.nav.sigma_position = scenario.noise.measurement(0);
  settings.tube.nav.sigma_velocity = scenario.noise.measurement(1);
  settings.tube.nav.position_bias = scenario.nav.position_bias;
  settings.tube.nav.latency = scenario.nav.latency;
  TubeController ctl(settings);
  const double m = sim.params().mass;
  ctl.SetMass(m + 0.05, 0.05);
  ASSERT_TRUE(ctl.tube().ok);
  ctl.SetReference(MakeReference(sim.scenario().start.position));
  int ticks = 0, inside = 0;
  for (double t = 0.0; t < kRunLength; t += kTick) {
    astrobee_sim_lite::NavMeasurement nav;
    ASSERT_TRUE(sim.MeasureNav(&nav));
    rattle::State x_hat = rattle::State::Zero();
    x_hat << nav.position, nav.velocity, nav.orientation, nav.omega;
    const ControlOutput out = ctl.Step(sim.time(), nav.t, x_hat, sim.params().inertia);
    const rattle::State& x = sim.state();
    bool in = true;
    for (int axis = 0; axis < 3; ++axis) {
      const Vec2 e(out.tube_error(axis) + x(rattle::kPos + axis) - x_hat(rattle::kPos + axis),
                   out.tube_error_velocity(axis) + x(rattle::kVel + axis) - x_hat(rattle::kVel + axis));
      in &= ctl.tube().z.Contains(e, 1e-9);
    }
    ++ticks;
    inside += in ? 1 : 0;
    sim.SetCommand(out.wrench);
    for (int k = 0; k < 4; ++k) sim.Step();
  }
  const double fraction = static_cast<double>(inside) / ticks;
  std::printf(
      "tube through navigation: Z %.4f m / %.5f m/s, Z_meas %.4f m; true error inside Z on %.3f%% of %d "
      "ticks; measured excursions %llu (%llu ticks), re-initialisations %llu\n",
      ctl.tube().z_max(0), ctl.tube().z_max(1), ctl.tube().z_measured_max(0), 100 * fraction, ticks,
      static_cast<unsigned long long>(ctl.excursions()), static_cast<unsigned long long>(ctl.excursion_ticks()),
      static_cast<unsigned long long>(ctl.reinitialisations()));
  EXPECT_GE(fraction, kInsideFraction);
  EXPECT_LE(ctl.excursion_ticks(), static_cast<std::uint64_t>(ticks / 1000));
}

TEST(ClosedLoop, FallbacksHoldOrZeroAndNeverNaN) {
  astrobee_sim_lite::Simulator sim(QuietScenario(0.0));
  TubeController ctl{ControllerSettings()};
  const rattle::State x = sim.state();
  const Eigen::Vector3d inertia = sim.params().inertia;
  // No mass yet: zero wrench.
  ControlOutput out = ctl.Step(0.0, 0.0, x, inertia);
  EXPECT_EQ(out.mode, ControlMode::kNoTube);
  EXPECT_TRUE(out.wrench.isZero());
  ctl.SetMass(9.6, 0.05);
  // No plan: hold the current position.
  out = ctl.Step(0.016, 0.016, x, inertia);
  EXPECT_EQ(out.mode, ControlMode::kHoldNoPlan);
  EXPECT_LT(out.position_error.norm(), 1e-12);
  // Stale plan: a plan that ended long ago also holds.
  Reference old;
  old.t = {0.0, 1.0};
  old.p = {x.segment<3>(rattle::kPos), x.segment<3>(rattle::kPos)};
  old.v = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  old.q = {rattle::QuatIdentity(), rattle::QuatIdentity()};
  ctl.SetReference(old);
  out = ctl.Step(10.0, 10.0, x, inertia);
  EXPECT_EQ(out.mode, ControlMode::kHoldStalePlan);
  EXPECT_TRUE(out.wrench.allFinite());
  // NaN state and stale state: zero wrench, flagged.
  rattle::State bad = x;
  bad(rattle::kVel) = NAN;
  out = ctl.Step(10.016, 10.016, bad, inertia);
  EXPECT_EQ(out.mode, ControlMode::kBadState);
  EXPECT_TRUE(out.wrench.isZero());
  out = ctl.Step(11.0, 10.0, x, inertia);
  EXPECT_EQ(out.mode, ControlMode::kBadState);
  // Navigation noise so large that the feedback alone needs more than the force budget: no tube (no
  // nominal force is left), hold with the ancillary law.
  ControllerSettings noisy;
  noisy.tube.nav.sigma_position = 1.0;  // even the softest gain (r_max) spends more than the box on it
  TubeController infeasible(noisy);
  infeasible.SetMass(9.6, 0.05);
  EXPECT_FALSE(infeasible.tube().ok);
  EXPECT_LE(infeasible.tube().u_nominal, 0.0);
  rattle::State pushed = x;
  pushed(rattle::kVel) = 0.01;
  infeasible.Step(11.0, 11.0, x, inertia);
  out = infeasible.Step(11.016, 11.016, pushed, inertia);
  EXPECT_EQ(out.mode, ControlMode::kHoldInfeasible);
  EXPECT_TRUE(out.wrench.allFinite());
  EXPECT_LE(out.force_world.cwiseAbs().maxCoeff(), ControllerSettings().tube.force_max + 1e-12);
}

// A straight reference from `from`, moving along x at `speed` from t0 for `duration`, then at rest.
Reference Line(const Eigen::Vector3d& from, double t0, double duration, double speed) {
  Reference r;
  for (int k = 0; k <= 10; ++k) {
    const double s = duration * k / 10.0;
    r.t.push_back(t0 + s);
    r.p.push_back(from + Eigen::Vector3d(speed * s, 0, 0));
    r.v.push_back(Eigen::Vector3d(k < 10 ? speed : 0.0, 0, 0));
    r.q.push_back(rattle::QuatIdentity());
  }
  return r;
}

// The coordinator's STOPPING: the robot, flying a plan at 3 cm/s, brakes to rest along its line and holds
// there; plans arriving afterwards are not flown. With the mass known, no farther than the nominal's
// braking distance (u_tightened pushing mass + 3 sigma) plus the tube; a robot twice as heavy as believed
// (a grasp not yet detected) also comes to rest, no farther than that force would stop it.
TEST(ClosedLoop, StopBrakesToRestAndIgnoresLaterPlans) {
  for (const double truth : {9.6, 19.6}) {
    rattle::Scenario scenario = QuietScenario(0.0);
    scenario.robot.truth.mass = truth;
    astrobee_sim_lite::Simulator sim(scenario);
    ControllerSettings settings;
    settings.bounds.min << 0, -20, 0;  // room for the 3 cm/s line
    settings.bounds.max << 20, 0, 10;
    TubeController ctl(settings);
    const Eigen::Vector3d inertia = sim.params().inertia;
    const Eigen::Vector3d p0 = sim.state().segment<3>(rattle::kPos);
    const double speed = 0.03;
    ctl.SetMass(9.6, 0.05);
    ASSERT_TRUE(ctl.tube().ok);
    ctl.SetReference(Line(p0, 0.0, 200.0, speed));
    ControlOutput out;
    double t = 0.0;
    const auto fly = [&](double until) {
      for (; t < until; t += kTick) {
        out = ctl.Step(sim.time(), sim.time(), sim.state(), inertia);
        sim.SetCommand(out.wrench);
        for (int k = 0; k < 4; ++k) sim.Step();
      }
    };
    fly(40.0);
    ASSERT_EQ(out.mode, ControlMode::kTracking);
    ASSERT_NEAR(sim.state()(rattle::kVel), speed, 0.01) << truth;
    const Eigen::Vector3d at_stop = sim.state().segment<3>(rattle::kPos);
    const double v0 = sim.state().segment<3>(rattle::kVel).norm();
    ctl.Stop();
    EXPECT_TRUE(ctl.stopping());
    fly(45.0);
    ctl.SetReference(Line(sim.state().segment<3>(rattle::kPos), t, 100.0, speed));  // not flown
    fly(100.0);
    EXPECT_EQ(out.mode, ControlMode::kStopping);
    const double travelled = (sim.state().segment<3>(rattle::kPos) - at_stop).norm();
    EXPECT_LT(sim.state().segment<3>(rattle::kVel).norm(), 1e-3) << truth;
    const double brake = ctl.tube().u_tightened;
    const double nominal_distance = v0 * v0 * (9.6 + 3 * 0.05) / (2.0 * brake);
    std::printf("stop: truth %.1f kg, %.3f m/s -> rest after %.3f m (nominal's braking distance %.3f m)\n", truth, v0,
                travelled, nominal_distance);
    if (truth == 9.6) {
      EXPECT_LT(travelled, nominal_distance + ctl.tube().z_max(0)) << truth;
    } else {
      EXPECT_LT(travelled, v0 * v0 * truth / (2.0 * brake) + ctl.tube().z_max(0)) << truth;
    }
    // at rest where it stopped: the plan given after the stop moved nothing
    EXPECT_LT(travelled, 0.5);
  }
}

// Local plans start ahead of time (the planner's lead): a plan stamped in the future waits for its
// start; one arriving late after the flown plan ended (the robot held its end, where the new plan
// starts) is flown from its beginning, shifted to now.
TEST(ClosedLoop, FuturePlansWaitAndLatePlansAreShifted) {
  astrobee_sim_lite::Simulator sim(QuietScenario(0.0));
  TubeController ctl{ControllerSettings()};
  const rattle::State x = sim.state();
  const Eigen::Vector3d p0 = x.segment<3>(rattle::kPos);
  const Eigen::Vector3d inertia = sim.params().inertia;
  ctl.SetMass(9.6, 0.01);
  ctl.SetReference(Line(p0, 0.0, 10.0, 0.0));  // hold p0 until t = 10
  ControlOutput out = ctl.Step(0.0, 0.0, x, inertia);
  ASSERT_EQ(out.mode, ControlMode::kTracking);
  // A plan from t = 12 that starts 0.1 m away: not flown before 12.
  ctl.SetReference(Line(p0 + Eigen::Vector3d(0.1, 0, 0), 12.0, 10.0, 0.0));
  out = ctl.Step(10.5, 10.5, x, inertia);
  EXPECT_EQ(out.mode, ControlMode::kTracking);
  EXPECT_LT(out.position_error.norm(), 1e-9);
  out = ctl.Step(12.016, 12.016, x, inertia);
  EXPECT_NEAR(out.position_error.x(), 0.1, 1e-9);
  // That plan ends at 22; at 25 a plan stamped 20 arrives (5 s late) starting where the robot holds.
  const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(0.1, 0, 0);
  rattle::State x1 = x;
  x1.segment<3>(rattle::kPos) = p1;
  out = ctl.Step(22.5, 22.5, x1, inertia);
  ctl.SetReference(Line(p1, 22.0, 10.0, 0.03));
  out = ctl.Step(22.516, 22.516, x1, inertia);  // 0.5 s late: flown from its start
  EXPECT_EQ(out.mode, ControlMode::kTracking);
  EXPECT_NEAR(out.position_error.x(), 0.03 * 0.016, 1e-6);
  // A late plan that does not continue an ended one (it starts before the flown plan ends) is not
  // shifted: its time is the world's.
  ctl.SetReference(Line(p1, 23.0, 10.0, 0.03));
  out = ctl.Step(24.0, 24.0, x1, inertia);
  EXPECT_NEAR(out.position_error.x(), 0.03 * 1.0, 1e-6);
}

}  // namespace
}  // namespace rattle_control

namespace rattle_control {
namespace {

TEST(IcdCodes, AsFswsController) {
  std::uint8_t status = 99, mode = 99;
  IcdCodes(ControlMode::kTracking, &status, &mode);
  EXPECT_EQ(status, 2);  // ctl_nominal_mode
  EXPECT_EQ(mode, 2);    // ff_msgs/ControlCommand MODE_NOMINAL
  for (ControlMode hold : {ControlMode::kHoldNoPlan, ControlMode::kHoldStalePlan, ControlMode::kHoldInfeasible}) {
    IcdCodes(hold, &status, &mode);
    EXPECT_EQ(status, 1);  // stopping
    EXPECT_EQ(mode, 1);    // MODE_STOP
  }
  for (ControlMode idle : {ControlMode::kBadState, ControlMode::kNoTube}) {
    IcdCodes(idle, &status, &mode);
    EXPECT_EQ(status, 0);
    EXPECT_EQ(mode, 0);
  }
}

}  // namespace
}  // namespace rattle_control
