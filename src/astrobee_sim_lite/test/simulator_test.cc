// Simulator core without ROS: saturation, non-finite commands, watchdog, events, payload, noise-free
// accuracy and determinism.
#include "astrobee_sim_lite/simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "astrobee_sim_lite/wrench_profile.h"

namespace astrobee_sim_lite {
namespace {

constexpr double kTol = 1e-12;

rattle::Scenario QuietScenario() {
  rattle::Scenario s = rattle::ParseScenario(R"(
name: sim_core_test
start: {position: [10.9, -9.6, 4.8]}
robot: {truth: {com_offset: [0, 0, 0]}}   # a force through the origin is a force through the centre of mass
goal: {position: [10.5, -7.8, 4.8]}
noise: {process: [0, 0, 0, 0, 0, 0], measurement: [0, 0, 0, 0], imu: [0, 0]}
actuator: ideal
sim: {drag_coefficient: 0}
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
events:
  - {t: 1.0, type: add_obstacle, obstacle: {name: astronaut, center: [10.6, -8.3, 4.8], semi_axes: [0.2, 0.2, 0.4]}}
  - {t: 2.0, type: attach_payload, mass: 4.0, inertia: [0.05, 0.05, 0.05]}
  - {t: 3.0, type: remove_obstacle, name: astronaut}
)");
  return s;
}

Input Force(double fx, double fy, double fz) {
  Input u = Input::Zero();
  u.head<3>() << fx, fy, fz;
  return u;
}

TEST(Simulator, SaturatesToFamLimits) {
  Simulator sim(QuietScenario());
  Input u;
  u << 5.0, -5.0, 0.1, 1.0, 0.0, -1.0;
  EXPECT_EQ(sim.SetCommand(u), CommandResult::kSaturated);
  sim.Step();
  Input expected;
  expected << 0.849, -0.406, 0.1, 0.0849, 0.0, -0.0486;
  EXPECT_TRUE(sim.applied_wrench().isApprox(expected, kTol));
  EXPECT_EQ(sim.counters().saturated, 1u);
  EXPECT_EQ(sim.SetCommand(Force(0.1, 0, 0)), CommandResult::kAccepted);
}

TEST(Simulator, NonFiniteCommandIsIgnoredAndCounted) {
  Simulator sim(QuietScenario());
  sim.SetCommand(Force(0.2, 0, 0));
  sim.Step();
  EXPECT_EQ(sim.SetCommand(Force(NAN, 0, 0)), CommandResult::kNonFinite);
  const rattle::State before = sim.state();
  sim.Step();
  EXPECT_TRUE(sim.applied_wrench().isZero());
  EXPECT_TRUE(sim.state().allFinite());
  EXPECT_EQ(sim.counters().rejected_nonfinite, 1u);
  EXPECT_EQ(sim.SetCommand(Force(0, INFINITY, 0)), CommandResult::kNonFinite);
  EXPECT_EQ(sim.counters().rejected_nonfinite, 2u);
  // Velocity unchanged over the step (no force acted).
  EXPECT_TRUE(sim.state().segment<3>(rattle::kVel).isApprox(before.segment<3>(rattle::kVel), kTol));
}

TEST(Simulator, WatchdogZeroesWrenchAfterTimeout) {
  Simulator sim(QuietScenario());
  sim.SetCommand(Force(0.2, 0, 0));
  while (sim.time() < 0.5 - 1e-9) {
    sim.Step();
    EXPECT_FALSE(sim.applied_wrench().isZero()) << "t = " << sim.time();
  }
  for (int i = 0; i < 3; ++i) sim.Step();
  EXPECT_TRUE(sim.applied_wrench().isZero());
  EXPECT_EQ(sim.counters().watchdog_trips, 1u);
  sim.SetCommand(Force(0.2, 0, 0));
  sim.Step();
  EXPECT_FALSE(sim.applied_wrench().isZero());
}

TEST(Simulator, EventsChangeObstaclesAndDynamicsOnTime) {
  const rattle::Scenario scenario = QuietScenario();
  Simulator sim(scenario);
  const double m0 = sim.params().mass;
  bool added = false, removed = false;
  while (sim.time() < 3.5) {
    sim.SetCommand(Force(0.2, 0, 0));
    const bool changed = sim.Step();
    if (changed && !added) {
      added = true;
      EXPECT_GE(sim.time(), 1.0 - 1e-9);
      EXPECT_LE(sim.time(), 1.0 + sim.dt() + 1e-9);  // within one internal tick
      EXPECT_EQ(sim.obstacles().size(), 1u);
    } else if (changed) {
      removed = true;
      EXPECT_NEAR(sim.time(), 3.0, sim.dt());
      EXPECT_TRUE(sim.obstacles().empty());
    }
    if (sim.time() < 2.0 - 1e-9) {
      EXPECT_DOUBLE_EQ(sim.params().mass, m0);
    }
  }
  EXPECT_TRUE(added && removed);
  EXPECT_DOUBLE_EQ(sim.params().mass, m0 + 4.0);
  EXPECT_NEAR(sim.params().inertia.x(), scenario.robot.truth.inertia.x() + 0.05, kTol);
  EXPECT_EQ(sim.obstacle_revision(), 2u);
  // After the grasp a = F / (m0 + 4).
  EXPECT_NEAR(sim.body_acceleration().linear.x(), 0.2 / (m0 + 4.0), 1e-12);
}

// rattle/obstacles tells the robot where it sees a perceived obstacle: in its navigation frame, the truth
// plus the position bias at its last detection, re-detected (a new revision) whenever the bias has moved
// kRedetectShift since. The module's own obstacles are reported where they are.
TEST(Simulator, PerceivedObstaclesAreReportedInTheNavigationFrame) {
  rattle::Scenario scenario = QuietScenario();
  scenario.nav.position_bias = 0.02;
  scenario.obstacles.push_back(scenario.obstacles.empty() ? rattle::Ellipsoid() : scenario.obstacles[0]);
  scenario.obstacles.back().name = "rack";
  scenario.obstacles.back().center = Eigen::Vector3d(11.0, -9.0, 4.8);
  scenario.obstacles.back().perceived = false;
  Simulator sim(scenario);
  NavMeasurement m;
  std::uint32_t revision = sim.obstacle_revision();
  int redetections = 0, steps = 0;
  while (sim.time() < 2.9) {
    const bool changed = sim.Step();  // re-detects against the bias of the last measurement
    const std::vector<rattle::Ellipsoid> reported = sim.ReportedObstacles();
    ASSERT_EQ(reported.size(), sim.obstacles().size());
    for (std::size_t i = 0; i < reported.size(); ++i) {
      const Eigen::Vector3d shift = reported[i].center - sim.obstacles()[i].center;
      if (!sim.obstacles()[i].perceived) {
        EXPECT_EQ(shift.norm(), 0.0) << sim.obstacles()[i].name;
        continue;
      }
      EXPECT_EQ(sim.obstacles()[i].name, "astronaut");
      // the report stays within the re-detection shift of the bias now
      EXPECT_LE((shift - sim.position_bias()).norm(), Simulator::kRedetectShift + 1e-12);
    }
    if (++steps % 4 == 0) sim.MeasureNav(&m);  // gnc/ekf's rate: the bias moves then
    if (changed) {
      EXPECT_GT(sim.obstacle_revision(), revision);
      revision = sim.obstacle_revision();
      if (sim.time() > 1.0 + sim.dt() && sim.time() < 3.0 - sim.dt()) ++redetections;
    }
  }
  EXPECT_GT(redetections, 0);  // a 2 cm bias moves 5 mm within the 2 s the astronaut is there
}

TEST(Simulator, ConstantForceGivesExpectedVelocity) {
  Simulator sim(QuietScenario());
  const double m = sim.params().mass;
  for (int k = 0; k < 200; ++k) {
    sim.SetCommand(Force(0.3, -0.1, 0.05));
    sim.Step();
  }
  const Eigen::Vector3d v = sim.state().segment<3>(rattle::kVel);
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(0.3, -0.1, 0.05) / m * sim.time(), 1e-12));
}

TEST(Simulator, DeterministicForASeedAndNoisy) {
  rattle::Scenario scenario = QuietScenario();
  scenario.noise.process << 0.01, 0.01, 0.01, 0.001, 0.001, 0.001;
  scenario.noise.measurement << 0.01, 0.001, 0.01, 0.001;
  Simulator a(scenario), b(scenario);
  for (int k = 0; k < 100; ++k) {
    a.Step();
    b.Step();
  }
  EXPECT_EQ(a.state(), b.state());
  EXPECT_FALSE(a.state().segment<3>(rattle::kVel).isZero());
  NavMeasurement na, nb;
  ASSERT_TRUE(a.MeasureNav(&na));
  ASSERT_TRUE(b.MeasureNav(&nb));
  EXPECT_EQ(na.position, nb.position);
  EXPECT_GT((na.position - a.state().segment<3>(rattle::kPos)).norm(), 0.0);
  EXPECT_NEAR(na.orientation.norm(), 1.0, 1e-12);
  for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(a.disturbance()(i)), scenario.noise.process(i));
}

TEST(WrenchProfile, SumsActiveSegments) {
  WrenchSegment s1{1.0, 3.0, Force(0.1, 0, 0)}, s2{2.0, 4.0, Force(0, 0.2, 0)};
  const WrenchProfile p({s1, s2});
  EXPECT_TRUE(p.At(0.5).isZero());
  EXPECT_TRUE(p.At(2.5).isApprox(Force(0.1, 0.2, 0)));
  EXPECT_TRUE(p.At(3.0).isApprox(Force(0, 0.2, 0)));
  EXPECT_DOUBLE_EQ(p.EndTime(), 4.0);
}

}  // namespace
}  // namespace astrobee_sim_lite
