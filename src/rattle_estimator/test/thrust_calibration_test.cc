// The thrust-scale calibration (thrust_calibration.h) and the estimator's model of the PMCs' response.
#include "rattle_estimator/thrust_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rattle_estimator/param_estimator.h"

namespace rattle_estimator {
namespace {

Eigen::Matrix4d Diagonal(double m, double i) { return Eigen::Vector4d(m, i, i, i).asDiagonal(); }

TEST(ThrustCalibration, OffLeavesTheFamsModel) {
  ThrustCalibration c(false, 0.005, 20.0);
  EXPECT_FALSE(c.SetKnownMass(-1.0));
  c.SetKnownMass(9.5);
  const rattle::Theta fam(7.5, 0.12, 0.11, 0.13);
  c.Update(1.0, fam, Diagonal(0.01, 1e-6));
  EXPECT_EQ(c.phase(), CalibrationPhase::kOff);
  EXPECT_EQ(c.scale(), 1.0);
  EXPECT_EQ(c.theta(), fam);
  EXPECT_TRUE(c.covariance().isApprox(Diagonal(0.01, 1e-6)));
}

TEST(ThrustCalibration, CalibratesAgainstTheKnownMassAndFreezesFromBeforeTheChange) {
  ThrustCalibration c(true, 0.005, 20.0);
  EXPECT_EQ(c.phase(), CalibrationPhase::kWaiting);
  ASSERT_TRUE(c.SetKnownMass(9.6));
  EXPECT_EQ(c.phase(), CalibrationPhase::kCalibrating);
  c.SetKnownMass(7.5);  // a later mob/inertia (RATTLE's own estimate forwarded to FSW): not the robot's mass
  EXPECT_EQ(c.known_mass(), 9.6);
  // The FAM-relative mass 7.5 (k = 1.28) until t = 40, then a grasp drags it up before the detection at 55.
  for (int k = 0; k <= 55 * 62; ++k) {
    const double t = k / 62.0;
    const double mf = t < 40.0 ? 7.5 : 7.5 + 0.05 * (t - 40.0);
    c.Update(t, rattle::Theta(mf, 0.12, 0.11, 0.13), Diagonal(1e-4, 1e-8));
  }
  EXPECT_NEAR(c.scale(), 9.6 / (7.5 + 0.05 * 15.0), 1e-9);  // tracking m0 / m_fam
  EXPECT_DOUBLE_EQ(c.theta()(0), 9.6);
  c.OnModelChange(55.0);
  EXPECT_EQ(c.phase(), CalibrationPhase::kCalibrated);
  EXPECT_NEAR(c.scale(), 1.28, 1e-9);  // from t <= 35 s: before the grasp
  const double var_k = 1.28 * 1.28 * (0.005 * 0.005 + 1e-4 / (7.5 * 7.5));
  EXPECT_NEAR(c.scale_sigma(), std::sqrt(var_k), 1e-12);
  // After it: theta = k theta_fam, k's spread in every parameter.
  const rattle::Theta fam(10.0, 0.15, 0.14, 0.16);
  c.Update(60.0, fam, Diagonal(0.01, 1e-6));
  EXPECT_TRUE(c.theta().isApprox(1.28 * fam));
  EXPECT_NEAR(c.covariance()(0, 0), 1.28 * 1.28 * 0.01 + var_k * 100.0, 1e-12);
  EXPECT_NEAR(c.covariance()(0, 1), var_k * 10.0 * 0.15, 1e-12);
  c.SetKnownMass(20.0);  // the operator's new mob/inertia after the grasp: not a calibration any more
  c.Update(61.0, fam, Diagonal(0.01, 1e-6));
  EXPECT_NEAR(c.scale(), 1.28, 1e-9);
}

TEST(ThrustCalibration, CalibratingCovarianceIsTheJacobiansOfTheKnownMassAndTheEstimate) {
  ThrustCalibration c(true, 0.01, 20.0);
  c.SetKnownMass(10.0);
  Eigen::Matrix4d cov = Diagonal(0.04, 1e-6);
  cov(0, 1) = cov(1, 0) = 1e-4;
  c.Update(1.0, rattle::Theta(8.0, 0.1, 0.1, 0.1), cov);
  // Ixx = m0 Ixx_fam / m_fam: d/dm0 = 0.0125, d/dm_fam = -0.015625, d/dIxx_fam = 1.25.
  const Eigen::Vector3d j(0.0125, -0.015625, 1.25);
  Eigen::Matrix3d source = Eigen::Matrix3d::Zero();
  source(0, 0) = 0.01 * 0.01 * 100.0;
  source.bottomRightCorner<2, 2>() = cov.topLeftCorner<2, 2>();
  EXPECT_NEAR(c.covariance()(1, 1), j.dot(source * j), 1e-15);
  EXPECT_NEAR(c.covariance()(0, 0), 0.01, 1e-15);           // the known mass's own spread
  EXPECT_NEAR(c.covariance()(0, 1), 0.01 * 0.0125, 1e-15);  // through m0 alone
  EXPECT_NEAR(c.scale(), 1.25, 1e-12);
  c.Update(2.0, rattle::Theta(-1.0, 0.1, 0.1, 0.1), cov);  // an infeasible estimate: ignored, nothing non-finite
  c.Update(3.0, rattle::Theta(8.0, NAN, 0.1, 0.1), cov);
  EXPECT_NEAR(c.scale(), 1.25, 1e-12);
  EXPECT_TRUE(c.theta().allFinite() && c.covariance().allFinite());
}

TEST(ThrustCalibration, AChangeBeforeAKnownMassLeavesItUncalibrated) {
  ThrustCalibration c(true, 0.005, 20.0);
  c.OnModelChange(10.0);
  EXPECT_EQ(c.phase(), CalibrationPhase::kUncalibrated);
  c.SetKnownMass(9.6);
  c.Update(11.0, rattle::Theta(7.5, 0.1, 0.1, 0.1), Diagonal(0.01, 1e-6));
  EXPECT_EQ(c.phase(), CalibrationPhase::kUncalibrated);
  EXPECT_EQ(c.scale(), 1.0);
  EXPECT_STREQ(CalibrationPhaseName(c.phase()), "uncalibrated");
}

TEST(ParamEstimator, ActuatorResponseDelaysAndLagsTheAppliedWrench) {
  EstimatorSettings s;
  s.actuator_delay = 0.032;
  s.actuator_time_constant = 0.024;
  ParamEstimator est(s);
  for (int k = 0; k <= 70; ++k) {
    WrenchSample w;
    w.t = 0.016 * k;
    w.wrench(0) = k >= 63 ? 1.0 : 0.0;  // a step at 1.008 s
    ASSERT_EQ(est.AddWrench(w), SampleStatus::kAccepted);
  }
  EXPECT_EQ(est.ModelledWrenchAt(1.035)(0), 0.0);           // still the delay
  EXPECT_NEAR(est.ModelledWrenchAt(1.041)(0), 0.4, 1e-12);  // 0.016 / (0.024 + 0.016) of the step
  EXPECT_NEAR(est.ModelledWrenchAt(1.057)(0), 0.64, 1e-12);
  // A superseding command redoes the last step from the state before it.
  WrenchSample again;
  again.t = 0.016 * 70;
  again.wrench(0) = 0.5;
  ASSERT_EQ(est.AddWrench(again), SampleStatus::kAccepted);
  const double before = est.ModelledWrenchAt(0.016 * 69 + 0.033)(0);
  EXPECT_NEAR(est.ModelledWrenchAt(0.016 * 70 + 0.033)(0), before + 0.4 * (0.5 - before), 1e-12);
  // One for an older stamp cannot be redone through the filter: refused, the newest unchanged.
  WrenchSample older;
  older.t = 0.016 * 69;
  older.wrench(0) = -3.0;
  const double newest = est.ModelledWrenchAt(0.016 * 70 + 0.033)(0);
  EXPECT_EQ(est.AddWrench(older), SampleStatus::kDuplicate);
  EXPECT_EQ(est.ModelledWrenchAt(0.016 * 70 + 0.033)(0), newest);
}

TEST(ThrustCalibration, AChangeBeforeAnyCalibratedSampleFreezesNothing) {
  ThrustCalibration c(true, 0.005, 20.0);
  c.SetKnownMass(9.6);
  c.OnModelChange(1.0);
  EXPECT_EQ(c.phase(), CalibrationPhase::kUncalibrated);
  EXPECT_EQ(c.scale(), 1.0);
}

}  // namespace
}  // namespace rattle_estimator
