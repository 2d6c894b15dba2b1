// FSW's simulator's blower (fsw_blower.h, after nasa/astrobee gnc/pmc/src/pmc_sim.cc) against the FAM's model
// (rattle_core/fam_model.h) it differs from: the servo's step response, the impeller's 200 rpm/s spin-up, and
// the steady force of a FAM allocation (FSW's leak areas and its x 1.25).
#include "astrobee_sim_lite/fsw_blower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "astrobee_sim_lite/pmc_model.h"

namespace astrobee_sim_lite {
namespace {

namespace fam = rattle::fam;
const Eigen::Vector3d kIssCom(0.003713818, -0.000326347, -0.002532192);  // iss.config

TEST(FswBlower, PlenumLookupHoldsItsEnds) {
  EXPECT_DOUBLE_EQ(FswPlenumCoefficient(-1.0), 0.0825);
  EXPECT_DOUBLE_EQ(FswPlenumCoefficient(1.0), 0.0057914448);
  EXPECT_NEAR(FswPlenumCoefficient(0.5 * 1.46138646e-5), 0.5 * (0.0825 + 0.082625635), 1e-12);
}

TEST(FswBlower, ServoStepResponseIsAServoNotASlew) {
  FswBlower b;
  const double nominal = fam::ImpellerCommandToSpeed(fam::ImpellerSpeedToCommand(fam::ImpellerSpeed(2)));
  b.Settle(Eigen::Vector2d::Constant(nominal), fam::NozzleVector::Constant(100.0));
  const std::array<std::uint8_t, 2> speed{{fam::ImpellerSpeedToCommand(nominal), fam::ImpellerSpeedToCommand(nominal)}};
  fam::NozzleVector goal = fam::NozzleVector::Constant(100.0);
  goal(0) = 150.0;  // a 50-count step on one nozzle
  double t63 = -1.0, peak = 100.0, t_first = -1.0;
  for (int k = 1; k <= 60; ++k) {
    b.Step(speed, goal, Eigen::Vector3d::Zero());
    const double p = b.servo_positions()(0);
    if (t_first < 0.0 && p > 100.5) t_first = k * FswBlower::kDt;
    if (t63 < 0.0 && p >= 100.0 + 0.63 * 50.0) t63 = k * FswBlower::kDt;
    peak = std::max(peak, p);
  }
  const double overshoot = (peak - 150.0) / 50.0;
  std::printf("servo step of 50 counts: first motion %.3f s, 63 %% at %.3f s, overshoot %.1f %%, final %.2f\n", t_first,
              t63, 100.0 * overshoot, b.servo_positions()(0));
  // FSW's servo model: a DC motor with a PID, tens of milliseconds to 63 %, some overshoot. The slewed servo
  // of the FAM-model world moves 50 counts within one 4 ms simulator step.
  EXPECT_GE(t63, 0.03);
  EXPECT_LE(t63, 0.15);
  EXPECT_GT(overshoot, 0.0);
  EXPECT_LT(overshoot, 0.4);
  EXPECT_NEAR(b.servo_positions()(0), 150.0, 1.0);
  EXPECT_NEAR(b.servo_positions()(1), 100.0, 1.0);
}

TEST(FswBlower, ImpellerSpinsUpAtFswsRamp) {
  FswBlower b;
  const std::uint8_t cmd = fam::ImpellerSpeedToCommand(fam::ImpellerSpeed(2));
  const double target = cmd / 0.792095;
  double t90 = -1.0;
  for (int k = 1; k <= 1250; ++k) {
    b.Step({{cmd, cmd}}, fam::NozzleVector::Constant(128.0), Eigen::Vector3d::Zero());
    if (t90 < 0.0 && b.impeller_speeds()(0) >= 0.9 * target) t90 = k * FswBlower::kDt;
  }
  std::printf("impeller to 90 %% of %.1f rad/s in %.2f s (the 200 rpm/s reference alone: %.2f s); after 20 s %.2f\n",
              target, t90, 0.9 * target / (200.0 * 2.0 * M_PI / 60.0), b.impeller_speeds()(0));
  EXPECT_NEAR(t90, 0.9 * target / (200.0 * 2.0 * M_PI / 60.0), 1.5);
  EXPECT_NEAR(b.impeller_speeds()(0), target, 1.0);
  EXPECT_NEAR(b.impeller_speeds()(1), target, 1.0);
}

TEST(FswBlower, SteadyForceAboveTheFamsModel) {
  // A FAM allocation of a pure force, held: FSW's blower blows about 1.25 x (and the leak areas' share)
  // what the FAM's model says it will.
  const fam::FamAllocator allocator(kIssCom);
  const double speed = fam::ImpellerSpeed(2);
  const std::uint8_t cmd = fam::ImpellerSpeedToCommand(speed);
  const double commanded_speed = fam::ImpellerCommandToSpeed(cmd);
  for (int axis = 0; axis < 3; ++axis) {
    rattle::Input w = rattle::Input::Zero();
    w(axis) = 0.05;
    const fam::Allocation a = allocator.Allocate(w, commanded_speed);
    fam::NozzleVector positions;
    for (int n = 0; n < fam::kNozzles; ++n) positions(n) = std::round(a.positions(n));
    FswBlower b;
    b.Settle(Eigen::Vector2d::Constant(commanded_speed), positions);
    for (int k = 0; k < 200; ++k) b.Step({{cmd, cmd}}, positions, Eigen::Vector3d::Zero());
    const fam::BlowerOutput model = fam::BlowerWrench(positions, Eigen::Vector2d::Constant(commanded_speed));
    const double ratio = b.wrench()(axis) / model.wrench(axis);
    std::printf("axis %d: FSW's blower %.4f N, the FAM's model %.4f N, ratio %.3f\n", axis, b.wrench()(axis),
                model.wrench(axis), ratio);
    EXPECT_GT(ratio, 1.1);
    EXPECT_LT(ratio, 1.45);
  }
}

TEST(FswBlower, PmcActuatorStartsHoveringAndTimesOut) {
  rattle::FswSpec spec;
  spec.initial_flight_mode = "nominal";
  PmcActuator pmc(spec, true);
  const double nominal = fam::ImpellerCommandToSpeed(fam::ImpellerSpeedToCommand(fam::ImpellerSpeed(2)));
  EXPECT_NEAR(pmc.impeller_speed()(0), nominal, 1e-9);
  for (int k = 1; k <= 250; ++k) pmc.Step(0.004, k * 0.004);  // 1 s without a command: watchdog at 0.32 s
  EXPECT_TRUE(pmc.timed_out());
  EXPECT_LT(pmc.impeller_speed()(0), nominal - 5.0);  // spinning down
  EXPECT_EQ(pmc.state(0), PmcState::kRampingDown);
}

// FSW's PMC watchdog: 20 / control_rate_hz = 0.32 s (hardware/pmc_actuator/src/pmc_actuator_nodelet/
// pmc_actuator_nodelet.cc); pmc_actuator.config's max_timeout (2 s) only bounds hw/pmc/set_timeout.
TEST(FswPmc, WatchdogIsFswsAndTrimsAreApplied) {
  rattle::FswSpec spec;
  EXPECT_NEAR(spec.pmc_timeout, 20.0 / 62.5, 1e-12);
  spec.nozzle_trims.high = {0, 5, 0, 5, 0, 0, 0, 10, 5, 5, 0, 0};  // queen.config
  PmcActuator pmc(spec);
  PmcCommand c;
  c.motor_speed = {200, 200};
  c.nozzle_positions.setConstant(255.0);
  pmc.Command(c, 0.0);
  for (int k = 1; k <= 75; ++k) pmc.Step(0.004, k * 0.004);  // 0.30 s
  EXPECT_FALSE(pmc.timed_out());
  EXPECT_EQ(pmc.nozzle_positions()(0), 255.0);
  EXPECT_EQ(pmc.nozzle_positions()(1), 250.0);  // 255 * (255 - 5) / 255: FSW's Trim()
  EXPECT_EQ(pmc.nozzle_positions()(7), 245.0);
  for (int k = 76; k <= 85; ++k) pmc.Step(0.004, k * 0.004);  // past 0.32 s
  EXPECT_TRUE(pmc.timed_out());
}

}  // namespace
}  // namespace astrobee_sim_lite
