// hw/pmc/telemetry under the real PMC's counts and FSW's Gazebo rpm convention: detected, not configured,
// and the inverse FAM's wrench the same under both (ROS-free).
#include "rattle_fsw_bridge/pmc_telemetry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rattle_fsw_bridge/inverse_fam.h"

namespace rattle_fsw_bridge {
namespace {

namespace fam = rattle::fam;
const Eigen::Vector3d kIssCom(0.003713818, -0.000326347, -0.002532192);  // iss.config

// What a PMC's telemetry reads for a true impeller speed, under each convention.
std::uint8_t Reading(double speed, bool gazebo) {
  return gazebo ? fam::ImpellerSpeedToGazeboRpm(speed) : fam::ImpellerSpeedToTelemetry(speed);
}

TEST(PmcTelemetry, GazeboReadsZeroAtFlightSpeeds) {
  // gazebo_model_plugin_pmc.cc: rpm, and 0 above 255.
  EXPECT_EQ(fam::ImpellerSpeedToGazeboRpm(fam::ImpellerSpeed(fam::kSpeedNominal)), 0);
  EXPECT_EQ(fam::ImpellerSpeedToGazeboRpm(200.0 * 2.0 * M_PI / 60.0), 200);
  EXPECT_GT(fam::ImpellerSpeedToTelemetry(fam::ImpellerSpeed(fam::kSpeedNominal)), 150);
}

TEST(PmcTelemetry, DetectsEachConventionDuringASpinUpAndAtSpeed) {
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  for (int gazebo = 0; gazebo < 2; ++gazebo) {
    for (int at_speed = 0; at_speed < 2; ++at_speed) {
      TelemetryDecoder d;
      for (int k = 0; k < 1000 && d.convention() == TelemetryConvention::kUnknown; ++k) {
        const double truth = at_speed ? nominal : std::min(nominal, k * 0.016 * InverseFam::kFswImpellerRampRate);
        d.Observe(Reading(truth, gazebo), truth + 2.0);  // a model 2 rad/s off
      }
      EXPECT_EQ(d.convention(), gazebo ? TelemetryConvention::kGazeboRpm : TelemetryConvention::kCounts)
          << "gazebo " << gazebo << " at speed " << at_speed;
      EXPECT_EQ(d.contradictions(), 0u);
    }
  }
  // At rest both read 0: no evidence either way.
  TelemetryDecoder rest;
  for (int k = 0; k < 100; ++k) rest.Observe(0, 0.0);
  EXPECT_EQ(rest.convention(), TelemetryConvention::kUnknown);
  double speed = 0.0, half = 0.0;
  EXPECT_FALSE(rest.Speed(0, &speed, &half));
}

// A spin-up from rest, FAM commands at 62.5 Hz, telemetry reaching the bridge with each command and the
// PMC acting 0.12 s after a command's stamp (as in a simulated run): the wrench of every command under
// FSW's Gazebo telemetry equals the one under the real PMC's counts to within what the counts' resolution
// lets the model move.
TEST(PmcTelemetry, InverseFamWrenchIsTheSameUnderBothConventions) {
  const fam::FamAllocator allocator(kIssCom);
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  const rattle::Input wrench = (rattle::Input() << 0.05, -0.03, 0.02, 0.001, 0.0, -0.001).finished();
  const fam::Allocation a = allocator.Allocate(wrench, nominal);
  NozzleCommand c;
  c.motor_speed = {fam::ImpellerSpeedToCommand(nominal), fam::ImpellerSpeedToCommand(nominal)};
  for (int i = 0; i < fam::kNozzles; ++i) c.nozzle_positions(i) = std::round(a.positions(i));
  InverseFam counts, gazebo;
  for (InverseFam* inv : {&counts, &gazebo}) {
    ASSERT_TRUE(inv->SetCenterOfMass(kIssCom));
    ASSERT_TRUE(inv->SetSpeedGain(fam::kSpeedOff));
    ASSERT_TRUE(inv->SetSpeedGain(fam::kSpeedNominal));
  }
  const double commanded = fam::ImpellerCommandToSpeed(c.motor_speed[0]);  // what the PMC spins up to
  double worst = 0.0, worst_late = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * 0.016;
    const double truth = std::clamp((t - 0.12) * InverseFam::kFswImpellerRampRate, 0.0, commanded);
    if (k > 0) {
      counts.ObserveSpeeds({Reading(truth, false), Reading(truth, false)}, t);
      gazebo.ObserveSpeeds({Reading(truth, true), Reading(truth, true)}, t);
    }
    const double diff = (counts.Apply(c, t).wrench - gazebo.Apply(c, t).wrench).norm();
    worst = std::max(worst, diff);
    if (t > 14.0) worst_late = std::max(worst_late, diff);
  }
  std::printf("inverse FAM wrench, Gazebo rpm against counts: worst %.2e over the spin-up, %.2e at speed\n", worst,
              worst_late);
  EXPECT_EQ(counts.telemetry_convention(), TelemetryConvention::kCounts);
  EXPECT_EQ(gazebo.telemetry_convention(), TelemetryConvention::kGazeboRpm);
  EXPECT_LT(worst_late, 1e-12);  // at speed both models sit on the command's speed
  EXPECT_LT(worst, 0.01);        // during the ramp they differ by what the counts' resolution corrects
}

// The old behaviour, for the record: Gazebo's rpm read as counts drags the model to rest at flight speed.
TEST(PmcTelemetry, GazeboReadAsCountsWouldCollapseTheSpeed) {
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  EXPECT_LT(fam::ImpellerTelemetryToSpeed(fam::ImpellerSpeedToGazeboRpm(nominal)), 1.0);
}

// FSW's PMC watchdog: a command gap longer than 0.32 s shuts the PMCs down (null speed); the model ramps
// down from then, and a new command ramps up from there.
TEST(PmcTelemetry, InverseFamSpinsDownAfterThePmcWatchdog) {
  InverseFam inv;
  ASSERT_TRUE(inv.SetCenterOfMass(kIssCom));
  NozzleCommand c;
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  c.motor_speed = {fam::ImpellerSpeedToCommand(nominal), fam::ImpellerSpeedToCommand(nominal)};
  c.nozzle_positions.setConstant(200.0);
  inv.Apply(c, 0.0);
  inv.Apply(c, 0.016);
  const double at_speed = inv.impeller_speeds()(0);
  inv.Apply(c, 0.016 + 0.3);  // inside the watchdog: no change
  EXPECT_NEAR(inv.impeller_speeds()(0), at_speed, 1e-9);
  EXPECT_EQ(inv.pmc_timeouts(), 0u);
  const double gap = 2.0;
  inv.Apply(c, 0.316 + gap);
  EXPECT_EQ(inv.pmc_timeouts(), 1u);
  EXPECT_NEAR(inv.impeller_speeds()(0),
              at_speed - InverseFam::kFswImpellerRampRate * (gap - InverseFam::kFswPmcTimeout), 1e-6);
}

// FSW's pmc_actuator trims every commanded position (queen.config's trims here): the inverse FAM, told the
// same trims, blows what the trimmed servos blow; without them it is off by the trims' effect.
TEST(PmcTelemetry, InverseFamAppliesTheRobotsNozzleTrims) {
  fam::NozzleTrims trims;
  trims.high = {0, 5, 0, 5, 0, 0, 0, 10, 5, 5, 0, 0};
  NozzleCommand c;
  const double nominal = fam::ImpellerSpeed(fam::kSpeedNominal);
  c.motor_speed = {fam::ImpellerSpeedToCommand(nominal), fam::ImpellerSpeedToCommand(nominal)};
  for (int n = 0; n < fam::kNozzles; ++n) c.nozzle_positions(n) = 40.0 + 17.0 * n;
  const Eigen::Vector2d speeds = Eigen::Vector2d::Constant(fam::ImpellerCommandToSpeed(c.motor_speed[0]));
  const rattle::Input blown =
      fam::ShiftWrench(fam::BlowerWrench(fam::TrimPositions(c.nozzle_positions, trims), speeds).wrench,
                       Eigen::Vector3d::Zero(), kIssCom);
  InverseFam trimmed, untrimmed;
  for (InverseFam* inv : {&trimmed, &untrimmed}) ASSERT_TRUE(inv->SetCenterOfMass(kIssCom));
  trimmed.SetNozzleTrims(trims);
  rattle::Input a, b;
  for (int k = 0; k < 20; ++k) {  // steady: the flaps at their goals
    a = trimmed.Apply(c, k * 0.016).wrench;
    b = untrimmed.Apply(c, k * 0.016).wrench;
  }
  std::printf("queen's trims: the untrimmed inverse FAM is off by %.2e N, the trimmed by %.2e N\n",
              (b - blown).head<3>().norm(), (a - blown).head<3>().norm());
  EXPECT_LT((a - blown).norm(), 1e-12);
  EXPECT_GT((b - blown).head<3>().norm(), 1e-3);
}

}  // namespace
}  // namespace rattle_fsw_bridge
