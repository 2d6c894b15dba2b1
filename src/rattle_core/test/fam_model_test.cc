// The FAM + blower model: allocation then blower is the identity inside the achievable set, saturates
// per nozzle (never NaN) outside it, gives nothing with the impellers off, and matches the figures
// quoted from the reference implementation.
#include "rattle_core/fam_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rattle {
namespace fam {
namespace {

const Eigen::Vector3d kIssCom(0.003713818, -0.000326347, -0.002532192);  // iss.config world_inertia_com

Input RandomDirection(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Input d;
  for (int j = 0; j < 6; ++j) d(j) = n(*rng);
  d.tail<3>() *= 0.1;  // torques are an order of magnitude below forces (moment arms ~0.15 m)
  return d.normalized();
}

// Error of `got` against `want`, torques weighted by 1 / (0.1 m) so that both halves are in newtons;
// relative to the wrench, with a floor of 25 mN: the closed nozzles' slits (above) blow ~1e-5 N each,
// an absolute error that no allocation can remove and that dominates only for the smallest wrenches.
double RelativeError(const Input& got, const Input& want) {
  Input weight;
  weight << 1, 1, 1, 10, 10, 10;
  return (got - want).cwiseProduct(weight).norm() / std::max(want.cwiseProduct(weight).norm(), 0.025);
}

// The blower's wrench about the CoM the FAM was told.
Input Roundtrip(const FamAllocator& fam, const Input& w, double speed) {
  const Allocation a = fam.Allocate(w, speed);
  const BlowerOutput out = BlowerWrench(a.positions, Eigen::Vector2d(speed, speed));
  return ShiftWrench(out.wrench, Eigen::Vector3d::Zero(), fam.center_of_mass());
}

TEST(FamModel, ImpellerSpeedsFollowTheFlightModeGain) {
  EXPECT_EQ(ImpellerSpeed(kSpeedOff), 0.0);
  EXPECT_NEAR(ImpellerSpeed(kSpeedQuiet), 2000 * 2 * M_PI / 60, 1e-9);
  EXPECT_NEAR(ImpellerSpeed(kSpeedNominal), 261.7994, 1e-3);  // FAM_constants.py impeller_speed
  EXPECT_NEAR(ImpellerSpeed(kSpeedAggressive), 2800 * 2 * M_PI / 60, 1e-9);
  EXPECT_LT(ImpellerSpeed(4), 0.0);
  // 0.792095 counts per rad/s, rounded (FSW's FAM); back to rad/s within one count.
  EXPECT_EQ(ImpellerSpeedToCommand(ImpellerSpeed(kSpeedNominal)), 207);
  EXPECT_NEAR(ImpellerCommandToSpeed(207), ImpellerSpeed(kSpeedNominal), 1.0 / 0.792095);
}

TEST(FamModel, ClosedNozzlesGiveNoThrustAndOpenOnesDo) {
  // 15.68 deg all but closes the intake: FSW's geometry leaves a slit of ~1.3e-7 m^2 per wide nozzle.
  EXPECT_LT(NozzleArea(0, NozzleAngle(0.0)), 2e-7);
  EXPECT_GT(NozzleArea(0, NozzleAngle(255.0)), NozzleArea(2, NozzleAngle(255.0)));  // 5" vs 2.8" wide
  const BlowerOutput closed = BlowerWrench(NozzleVector::Zero(), Eigen::Vector2d::Constant(ImpellerSpeed(2)));
  EXPECT_LT(closed.wrench.norm(), 2e-5);  // the slits' thrust nearly cancels
}

TEST(FamModel, RoundTripWithinTwoPercentInsideTheAchievableSet) {
  const FamAllocator fam(kIssCom);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int gain = kSpeedQuiet; gain <= kSpeedAggressive; ++gain) {
    const double speed = ImpellerSpeed(gain);
    double worst = 0.0;
    const int n = gain == kSpeedNominal ? 10000 : 2000;
    for (int k = 0; k < n; ++k) {
      const Input d = RandomDirection(&rng);
      const Input w = u(rng) * MaxAlong(fam, d, speed) * d;
      ASSERT_EQ(fam.Allocate(w, speed).clamped, 0);
      const Input back = Roundtrip(fam, w, speed);
      ASSERT_TRUE(back.allFinite());
      worst = std::max(worst, RelativeError(back, w));
    }
    EXPECT_LT(worst, 0.02) << "speed gain " << gain;
    RecordProperty("worst_relative_error_gain_" + std::to_string(gain), std::to_string(worst));
  }
}

TEST(FamModel, QuantisedServoCommandsStayCloseToTheWrench) {
  // hw/pmc/command carries whole counts: the error is then bounded by one count per nozzle.
  const FamAllocator fam(kIssCom);
  const double speed = ImpellerSpeed(kSpeedNominal);
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Input d = RandomDirection(&rng);
    const Input w = 0.8 * MaxAlong(fam, d, speed) * d;
    NozzleVector q = fam.Allocate(w, speed).positions.array().round();
    const BlowerOutput out = BlowerWrench(q, Eigen::Vector2d(speed, speed));
    const Input back = ShiftWrench(out.wrench, Eigen::Vector3d::Zero(), kIssCom);
    worst = std::max(worst, (back - w).head<3>().norm());
  }
  EXPECT_LT(worst, 0.01);  // [N]
}

TEST(FamModel, OutsideTheAchievableSetItSaturatesPerNozzleAndReportsIt) {
  const FamAllocator fam(kIssCom);
  const double speed = ImpellerSpeed(kSpeedNominal);
  Input w = Input::Zero();
  w(0) = 5.0;  // far beyond 0.38 N
  const Allocation a = fam.Allocate(w, speed);
  EXPECT_GT(a.clamped, 0);
  EXPECT_TRUE(a.positions.allFinite());
  EXPECT_LE(a.positions.maxCoeff(), 255.0);
  EXPECT_GE(a.positions.minCoeff(), 0.0);
  const Input got = BlowerWrench(a.positions, Eigen::Vector2d(speed, speed)).wrench;
  EXPECT_TRUE(got.allFinite());
  EXPECT_GT(got(0), 0.2);  // pushes the right way, as hard as the nozzles allow
  EXPECT_LT(got(0), 0.5);  // and no harder: the shortfall is real
  // Garbage in: NaN never reaches the nozzles.
  w(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(fam.Allocate(w, speed).positions.allFinite());
}

TEST(FamModel, ImpellersOffGiveZeroForce) {
  const FamAllocator fam(kIssCom);
  Input w = Input::Zero();
  w << 0.2, -0.1, 0.1, 0.01, 0.0, -0.01;
  const Allocation a = fam.Allocate(w, 0.0);
  EXPECT_TRUE(a.impeller_off);
  EXPECT_EQ(BlowerWrench(a.positions, Eigen::Vector2d::Zero()).wrench.norm(), 0.0);
  EXPECT_EQ(MaxAlong(fam, w, 0.0), 0.0);
}

TEST(FamModel, NominalForceLimitsMatchTheReferenceFigures) {
  // Issue 13 quotes ~0.38 N along x, 0.21-0.24 N along y and 0.30 N along z at nominal speed: the force
  // with every nozzle pushing that way wide open (the torque left as it falls).
  const double speed = ImpellerSpeed(kSpeedNominal);
  const auto all_open = [&](int axis, double sign) {
    NozzleVector p = NozzleVector::Zero();
    for (int n = 0; n < kNozzles; ++n) {
      if (-NozzleDirections()(n, axis) * sign > 0.5) p(n) = kServoMax;
    }
    return sign * BlowerWrench(p, Eigen::Vector2d(speed, speed)).wrench(axis);
  };
  EXPECT_NEAR(all_open(0, 1), 0.38, 0.02);
  EXPECT_NEAR(all_open(0, -1), 0.38, 0.02);
  EXPECT_GT(all_open(1, 1), 0.20);
  EXPECT_LT(all_open(1, 1), 0.25);
  EXPECT_GT(all_open(1, -1), 0.20);
  EXPECT_LT(all_open(1, -1), 0.25);
  EXPECT_NEAR(all_open(2, 1), 0.30, 0.02);
  // A pure force (zero torque about the CoM) gets less: the FAM must balance the moments.
  const FamAllocator fam(Eigen::Vector3d::Zero());
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_LT(MaxAlong(fam, Input::Unit(axis), speed), all_open(axis, 1) + 1e-9);
    EXPECT_GT(MaxAlong(fam, Input::Unit(axis), speed), 0.6 * all_open(axis, 1));
  }
  // More speed, more force.
  EXPECT_GT(MaxAlong(fam, Input::Unit(0), ImpellerSpeed(kSpeedAggressive)), MaxAlong(fam, Input::Unit(0), speed));
  EXPECT_LT(MaxAlong(fam, Input::Unit(0), ImpellerSpeed(kSpeedQuiet)), MaxAlong(fam, Input::Unit(0), speed));
}

TEST(FamModel, AchievableBoxCornersAllocateWithoutClamping) {
  const FamAllocator fam(kIssCom);
  const double speed = ImpellerSpeed(kSpeedNominal);
  const WrenchBox box = AchievableBox(fam, speed, 0.25);
  EXPECT_TRUE((box.force.array() > 0.0).all());
  EXPECT_TRUE((box.torque.array() > 0.0).all());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    Input w;
    for (int j = 0; j < 3; ++j) w(j) = u(rng) * box.force(j);
    for (int j = 0; j < 3; ++j) w(3 + j) = u(rng) * box.torque(j);
    EXPECT_EQ(fam.Allocate(w, speed).clamped, 0);
  }
  EXPECT_EQ(AchievableBox(fam, 0.0, 0.25).force.norm(), 0.0);
}

TEST(FamModel, NullSpaceShiftLeavesTheWrenchUnchanged) {
  const FamAllocator fam(kIssCom);
  Input w;
  w << 0.1, -0.05, 0.08, 0.004, -0.003, 0.002;
  const NozzleVector t = fam.Thrusts(w);
  EXPECT_GE(t.minCoeff(), -1e-12);
  EXPECT_LT((ThrustToWrench(kIssCom) * t - w).norm(), 1e-9);
}

}  // namespace
}  // namespace fam
}  // namespace rattle
