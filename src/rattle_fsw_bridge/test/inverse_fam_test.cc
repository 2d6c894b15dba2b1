// The inverse FAM against the FAM: a wrench the FAM allocates (inside the achievable set), rounded to the
// PMC command's servo counts, comes back within the rounding's effect; saturated commands come back as
// what the nozzles can blow, not as what was asked.
#include "rattle_fsw_bridge/inverse_fam.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rattle_fsw_bridge {
namespace {

namespace fam = rattle::fam;
const Eigen::Vector3d kIssCom(0.003713818, -0.000326347, -0.002532192);  // iss.config
constexpr double kRoundingForce = 2e-3;                                  // [N]: servo counts are integers
constexpr double kRoundingTorque = 2e-4;                                 // [N m]

NozzleCommand CommandFor(const rattle::Input& wrench, const Eigen::Vector3d& com, int gain) {
  const fam::FamAllocator allocator(com);
  const double speed = fam::ImpellerSpeed(gain);
  const fam::Allocation a = allocator.Allocate(wrench, speed);
  NozzleCommand c;
  c.motor_speed = {fam::ImpellerSpeedToCommand(speed), fam::ImpellerSpeedToCommand(speed)};
  for (int i = 0; i < fam::kNozzles; ++i) c.nozzle_positions(i) = std::round(a.positions(i));
  return c;
}

TEST(InverseFam, NoWrenchWithoutCentreOfMass) {
  InverseFam inv;
  const InverseFamOutput out = inv.Apply(CommandFor(rattle::Input::Zero(), kIssCom, fam::kSpeedNominal), 0.0);
  EXPECT_EQ(out.status, InverseFamStatus::kNoInertia);
  EXPECT_TRUE(out.wrench.isZero());
}

TEST(InverseFam, RecoversAchievableWrenches) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  ASSERT_TRUE(inv.SetSpeedGain(fam::kSpeedNominal));
  const fam::WrenchBox box =
      fam::AchievableBox(fam::FamAllocator(kIssCom), fam::ImpellerSpeed(fam::kSpeedNominal), 0.25);
  const rattle::Input wrenches[] = {(rattle::Input() << 0.5 * box.force, 0.5 * box.torque).finished(),
                                    (rattle::Input() << -0.8 * box.force.x(), 0.3 * box.force.y(), 0.0, 0.0,
                                     -0.6 * box.torque.y(), 0.2 * box.torque.z())
                                        .finished(),
                                    rattle::Input::Zero()};
  for (const rattle::Input& w : wrenches) {
    const InverseFamOutput out = inv.Apply(CommandFor(w, kIssCom, fam::kSpeedNominal), 0.0);
    EXPECT_EQ(out.status, InverseFamStatus::kOk);
    EXPECT_LT((out.wrench.head<3>() - w.head<3>()).cwiseAbs().maxCoeff(), kRoundingForce) << out.wrench.transpose();
    EXPECT_LT((out.wrench.tail<3>() - w.tail<3>()).cwiseAbs().maxCoeff(), kRoundingTorque) << out.wrench.transpose();
  }
}

TEST(InverseFam, SaturatedCommandGivesWhatTheNozzlesBlow) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  rattle::Input asked = rattle::Input::Zero();
  asked(0) = 2.0;  // far beyond the nozzles (about 0.11 N along x at nominal speed)
  const NozzleCommand c = CommandFor(asked, kIssCom, fam::kSpeedNominal);
  const InverseFamOutput out = inv.Apply(c, 0.0);
  const fam::BlowerOutput blown =
      fam::BlowerWrench(c.nozzle_positions, Eigen::Vector2d::Constant(fam::ImpellerCommandToSpeed(c.motor_speed[0])));
  const rattle::Input expected = fam::ShiftWrench(blown.wrench, Eigen::Vector3d::Zero(), kIssCom);
  EXPECT_LT((out.wrench - expected).norm(), 1e-12);
  EXPECT_LT(out.wrench(0), 0.5);
  EXPECT_GT(out.wrench(0), 0.05);
}

TEST(InverseFam, ImpellersOffBlowNothing) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  ASSERT_TRUE(inv.SetSpeedGain(fam::kSpeedOff));
  NozzleCommand c;
  c.nozzle_positions.setConstant(255.0);
  EXPECT_LT(inv.Apply(c, 0.0).wrench.norm(), 1e-12);
}

TEST(InverseFam, SpeedMismatchReported) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  ASSERT_TRUE(inv.SetSpeedGain(fam::kSpeedQuiet));
  EXPECT_EQ(inv.Apply(CommandFor(rattle::Input::Zero(), kIssCom, fam::kSpeedNominal), 0.0).status,
            InverseFamStatus::kSpeedMismatch);
  EXPECT_FALSE(inv.SetSpeedGain(7));
  EXPECT_TRUE(inv.SetSpeedGain(fam::kSpeedNominal));  // 7 was ignored
  EXPECT_FALSE(inv.SetCenterOfMass(Eigen::Vector3d(NAN, 0, 0)));
}

TEST(InverseFam, ImpellerRampsFromRestAfterFlightModeOff) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  ASSERT_TRUE(inv.SetSpeedGain(fam::kSpeedOff));  // the ISS starts with the impellers off
  ASSERT_TRUE(inv.SetSpeedGain(fam::kSpeedNominal));
  rattle::Input push = rattle::Input::Zero();
  push(0) = 0.05;
  const NozzleCommand c = CommandFor(push, kIssCom, fam::kSpeedNominal);
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  const double spinup = nominal / InverseFam::kFswImpellerRampRate;  // 12.5 s for 2500 rpm
  EXPECT_NEAR(spinup, 12.5, 1e-9);
  InverseFamOutput out = inv.Apply(c, 10.0);
  EXPECT_EQ(out.status, InverseFamStatus::kRamping);
  EXPECT_LT(out.wrench.norm(), 1e-12);  // at rest: nothing blows yet
  // Commands at FSW's 62.5 Hz (a gap longer than the PMC watchdog would shut the PMCs down).
  const auto command_until = [&](double end) {
    for (double t = 10.016; t < end - 1e-9; t += 0.016) inv.Apply(c, t);
    return inv.Apply(c, end);
  };
  out = command_until(10.0 + 0.5 * spinup);
  EXPECT_EQ(out.status, InverseFamStatus::kRamping);
  EXPECT_NEAR(inv.impeller_speeds()(0), 0.5 * nominal, 1e-9);
  EXPECT_GT(out.wrench(0), 0.0);
  EXPECT_LT(out.wrench(0), 0.05);
  EXPECT_EQ(inv.pmc_timeouts(), 0u);
  out = command_until(10.0 + spinup + 0.1);
  EXPECT_EQ(out.status, InverseFamStatus::kOk);
  EXPECT_NEAR(out.wrench(0), 0.05, kRoundingForce);
}

// The PMC begins to act on the first command 0.12 s after its stamp (as in a simulated run): the model,
// ramping from the stamp, runs ahead of the impeller by the ramp over that delay; the PMCs' telemetry (the
// measured speed, rounded to counts) pulls it back to within a count's half width plus one step's ramp.
double WorstSpeedErrorDuringSpinup(bool with_telemetry) {
  InverseFam inv;
  EXPECT_TRUE(inv.SetCenterOfMass(kIssCom));
  EXPECT_TRUE(inv.SetSpeedGain(fam::kSpeedOff));
  EXPECT_TRUE(inv.SetSpeedGain(fam::kSpeedNominal));
  const NozzleCommand c = CommandFor(rattle::Input::Zero(), kIssCom, fam::kSpeedNominal);
  const double target = fam::ImpellerCommandToSpeed(c.motor_speed[0]);
  const double delay = 0.12, dt = 0.016;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * dt;
    const double truth = std::clamp((t - delay) * InverseFam::kFswImpellerRampRate, 0.0, target);
    if (with_telemetry && k > 0) {
      inv.ObserveSpeeds({fam::ImpellerSpeedToTelemetry(truth), fam::ImpellerSpeedToTelemetry(truth)}, t);
    }
    inv.Apply(c, t);
    if (t > 1.0) worst = std::max(worst, std::abs(inv.impeller_speeds()(0) - truth));
  }
  return worst;
}

TEST(InverseFam, TelemetryKeepsTheModelledSpeedOnTheImpeller) {
  const double without = WorstSpeedErrorDuringSpinup(false);
  const double with = WorstSpeedErrorDuringSpinup(true);
  std::printf("worst modelled speed error during the spin-up: %.3f rad/s without telemetry, %.3f with\n", without,
              with);
  EXPECT_NEAR(without, 0.12 * InverseFam::kFswImpellerRampRate, 0.05);
  EXPECT_LE(with, fam::ImpellerTelemetryResolution() + 0.016 * InverseFam::kFswImpellerRampRate + 1e-9);
  // Telemetry before any command starts the model at the measured speed.
  InverseFam inv;
  EXPECT_EQ(inv.ObserveSpeeds({0, 0}, 0.0), 0.0);  // before any command: starts the model
  EXPECT_EQ(inv.impeller_speeds()(0), 0.0);
}

TEST(InverseFam, BridgeStartedOnAFlyingRobotAssumesSteadySpeed) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  const NozzleCommand c = CommandFor(rattle::Input::Zero(), kIssCom, fam::kSpeedNominal);
  EXPECT_EQ(inv.Apply(c, 5.0).status, InverseFamStatus::kOk);
  // The command carries the speed in counts of 1.26 rad/s (pmc_actuator.config).
  EXPECT_NEAR(inv.impeller_speeds()(1), fam::ImpellerSpeed(fam::kSpeedNominal), 1.27);
}

TEST(InverseFam, WrenchAboutOriginUndoesTheShift) {
  const rattle::Input about_com = (rattle::Input() << 0.1, -0.05, 0.02, 0.001, 0.002, -0.003).finished();
  const rattle::Input about_origin = WrenchAboutOrigin(about_com, kIssCom);
  EXPECT_LT((about_origin.head<3>() - about_com.head<3>()).norm(), 1e-15);
  // tau_origin = tau_com + c x F
  EXPECT_LT((about_origin.tail<3>() - (about_com.tail<3>() + kIssCom.cross(about_com.head<3>()))).norm(), 1e-15);
}

}  // namespace
}  // namespace rattle_fsw_bridge
