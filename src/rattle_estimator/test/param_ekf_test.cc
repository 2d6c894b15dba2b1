// The EKF's model and Jacobian (against central differences) and basic filter behaviour.
#include "rattle_estimator/param_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rattle_core/quaternion.h"
#include "rattle_core/skew.h"

namespace rattle_estimator {
namespace {

constexpr double kJacobianTol = 1e-6;

TEST(ParamEkf, JacobianMatchesCentralDifferences) {
  ParamEkf ekf(Eigen::Vector3d(0.0037, -0.0003, -0.0025));
  ekf.SetDrag(0.0645);
  ekf.SetAttitudeBias(0.0087, 30.0);
  VecS s;
  s << 0.01, -0.02, 0.005, 0.2, -0.1, 0.3, 1 / 9.6, 1 / 0.153, 1 / 0.143, 1 / 0.162,  // phi = 1 / theta
      0.004, -0.007, 0.002,                                                           // delta [rad]
      0.003, -0.004, 0.002;                                                           // dc [m]
  rattle::Input u;
  u << 0.1, -0.05, 0.02, 0.004, -0.006, 0.002;
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 0.8);
  const MatS analytic = ekf.Jacobian(s, u, q);
  MatS numeric;
  for (int i = 0; i < kDim; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(s(i)));
    VecS sp = s, sm = s;
    sp(i) += h;
    sm(i) -= h;
    numeric.col(i) = (ekf.Derivative(sp, u, q) - ekf.Derivative(sm, u, q)) / (2 * h);
  }
  for (int i = 0; i < kDim; ++i) {
    const double scale = std::max(1e-12, numeric.col(i).cwiseAbs().maxCoeff());
    EXPECT_LT((analytic.col(i) - numeric.col(i)).cwiseAbs().maxCoeff() / scale, kJacobianTol) << "column " << i;
  }
}

// Predict propagates P by the transition's dense rows only: without process noise it must equal the dense
// Phi P Phi' (Phi = I + F dt + (F dt)^2 / 2), for a P with every cross-covariance filled in.
TEST(ParamEkf, SparsePropagationEqualsTheDenseTransition) {
  ParamEkf ekf(Eigen::Vector3d(0.0037, -0.0003, -0.0025));
  ekf.SetAttitudeBias(0.0087, 30.0);
  ekf.SetComErrorSigma(0.005);
  ekf.Initialize(Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.2, -0.1, 0.3), Vec6::Constant(1e-6),
                 rattle::Theta(9.6, 0.153, 0.143, 0.162), rattle::Theta(1.0, 1e-3, 1e-3, 1e-3));
  rattle::Input u;
  u << 0.1, -0.05, 0.02, 0.004, -0.006, 0.002;
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 0.8);
  ProcessNoise none;
  none.accel_psd = none.alpha_psd = none.theta_random_walk = none.drag_uncertainty = 0.0;
  none.com_product_correlation = 0.0;
  for (int k = 0; k < 20; ++k) {  // fill the cross-covariances
    ekf.Predict(u, q, 0.016, none);
    ekf.Update(ekf.state().head<6>() + Vec6::Constant(1e-4), Vec6::Constant(1e-6), q);
  }
  const MatS f = ekf.Jacobian(ekf.state(), u, q);
  const double dt = 0.016;
  const MatS phi = MatS::Identity() + f * dt + 0.5 * (f * dt) * (f * dt);
  MatS expected = phi * ekf.covariance() * phi.transpose();
  // delta's Gauss-Markov drive is Predict's only noise left with these settings.
  for (int i = 0; i < 3; ++i) expected(kDelta + i, kDelta + i) += 2.0 * 0.0087 * 0.0087 / 30.0 * dt;
  ekf.Predict(u, q, dt, none);
  EXPECT_LT((ekf.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

TEST(ParamEkf, UpdateShrinksCovarianceAndKeepsItSymmetric) {
  ParamEkf ekf;
  Vec6 var = Vec6::Constant(1e-6);
  ekf.Initialize(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), var, rattle::Theta(15, 0.1, 0.1, 0.1),
                 rattle::Theta(15, 5e-3, 5e-3, 5e-3));
  rattle::Input u;
  u << 0.1, 0, 0, 0.01, 0, 0;
  ProcessNoise noise;
  ekf.Predict(u, Eigen::Vector4d(0, 0, 0, 1), 0.016, noise);
  const double p_mass_before = ekf.covariance()(6, 6);
  Vec6 z;
  z << 0.1 / 9.6 * 0.016, 0, 0, 0.01 / 0.15 * 0.016, 0, 0;
  const UpdateResult r = ekf.Update(z, var, Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_LT(ekf.covariance()(6, 6), p_mass_before);
  EXPECT_TRUE((ekf.covariance().isApprox(ekf.covariance().transpose(), 1e-12)));
  EXPECT_GT(r.nis, 0.0);
  EXPECT_LT(ekf.theta()(0), 15.0);  // the faster-than-predicted velocity says lighter
}

// A filter with every cross-covariance filled in, the centre of mass 4 cm off its belief's origin, rotating.
ParamEkf FilledFilter(const Eigen::Vector4d& q) {
  ParamEkf ekf(Eigen::Vector3d(0.03, -0.02, 0.025));
  ekf.SetAttitudeBias(0.0087, 30.0);
  ekf.SetComErrorSigma(0.01);
  ekf.Initialize(Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.2, -0.1, 0.3), Vec6::Constant(1e-6),
                 rattle::Theta(9.6, 0.153, 0.143, 0.162), rattle::Theta(1.0, 1e-3, 1e-3, 1e-3), q);
  rattle::Input u;
  u << 0.1, -0.05, 0.02, 0.004, -0.006, 0.002;
  ProcessNoise noise;
  for (int k = 0; k < 20; ++k) {
    ekf.Predict(u, q, 0.016, noise);
    Vec6 z;
    z << ekf.MeasuredVelocity(ekf.state()) + Eigen::Vector3d::Constant(1e-4), ekf.state().segment<3>(3);
    ekf.Update(z, Vec6::Constant(1e-6), q);
  }
  return ekf;
}

// MeasuredVelocity is the body origin's velocity; the update's H matches its central differences (and the
// rates' rows are the identity on omega).
TEST(ParamEkf, MeasuredVelocityIsTheOriginsAndHMatchesItsDifferences) {
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 0.8);
  ParamEkf ekf = FilledFilter(q);
  const VecS s = ekf.state();
  const Eigen::Vector3d c = ekf.com_estimate();
  const Eigen::Vector3d v_origin = s.head<3>() - rattle::QuatRotate(q, s.segment<3>(3).cross(c));
  EXPECT_LT((ekf.MeasuredVelocity(s) - v_origin).norm(), 1e-15);
  const Eigen::Matrix<double, kMeasDim, kDim> analytic = ekf.MeasurementJacobian(s);
  for (int i = 0; i < kDim; ++i) {
    const double h = 1e-7;
    VecS sp = s, sm = s;
    sp(i) += h;
    sm(i) -= h;
    const Eigen::Vector3d numeric = (ekf.MeasuredVelocity(sp) - ekf.MeasuredVelocity(sm)) / (2 * h);
    EXPECT_LT((numeric - analytic.block<3, 1>(0, i)).cwiseAbs().maxCoeff(), 1e-8) << "column " << i;
    const Eigen::Vector3d rate_row =
        i >= 3 && i < 6 ? Eigen::Vector3d(Eigen::Matrix3d::Identity().col(i - 3)) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d h_rate = analytic.block<3, 1>(3, i);
    EXPECT_EQ(h_rate, rate_row) << "column " << i;
  }
}

// kKinematic: dc moves with the velocity's innovations alone, by that block's own optimal gain; a rate
// innovation does not move it; the covariance stays symmetric and positive definite.
TEST(ParamEkf, KinematicComLearningUsesTheVelocityInnovationsAlone) {
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 0.8);
  const ParamEkf before = FilledFilter(q);
  Vec6 z;
  z << before.MeasuredVelocity(before.state()), before.state().segment<3>(3) + Eigen::Vector3d(1e-3, 0, 0);
  ParamEkf rates_only = before;
  rates_only.Update(z, Vec6::Constant(1e-6), q, ParamEkf::ComLearning::kKinematic);
  EXPECT_LT((rates_only.com_estimate() - before.com_estimate()).norm(), 1e-15);
  ParamEkf full = before;
  full.Update(z, Vec6::Constant(1e-6), q, ParamEkf::ComLearning::kFull);
  EXPECT_GT((full.com_estimate() - before.com_estimate()).norm(), 1e-9);  // the full update would move it
  z.head<3>() += Eigen::Vector3d(2e-4, -1e-4, 1e-4);
  ParamEkf kinematic = before;
  kinematic.Update(z, Vec6::Constant(1e-6), q, ParamEkf::ComLearning::kKinematic);
  EXPECT_GT((kinematic.com_estimate() - before.com_estimate()).norm(), 1e-9);
  const MatS p = kinematic.covariance();
  EXPECT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatS>(p).eigenvalues().minCoeff(), 0.0);
  const double dc_var_before = before.covariance().block<3, 3>(kCom, kCom).trace();
  const double dc_var_after = p.block<3, 3>(kCom, kCom).trace();
  EXPECT_LE(dc_var_after, dc_var_before);
}

// A new belief of the centre of mass (mob/inertia) while rotating: the origin's velocity, what is measured,
// stays as predicted; dc starts again with its spread, v taking that spread through R [omega]x.
TEST(ParamEkf, MovingTheCentreKeepsTheMeasuredVelocity) {
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, -2, 0.5), 0.8);
  ParamEkf ekf = FilledFilter(q);
  const Eigen::Vector3d v_origin = ekf.MeasuredVelocity(ekf.state());
  const Eigen::Vector3d omega = ekf.state().segment<3>(3);
  ekf.MoveCom(Eigen::Vector3d(-0.01, 0.04, 0.0), 0.02);
  EXPECT_LT((ekf.MeasuredVelocity(ekf.state()) - v_origin).norm(), 1e-15);
  EXPECT_TRUE(ekf.com_estimate().isApprox(Eigen::Vector3d(-0.01, 0.04, 0.0), 1e-15));
  const MatS p = ekf.covariance();
  EXPECT_NEAR(p(kCom, kCom), 4e-4, 1e-15);
  const Eigen::Matrix3d j = rattle::QuatToRotation(q) * rattle::Skew(omega);
  EXPECT_LT((p.block<3, 3>(0, kCom) - j * p.block<3, 3>(kCom, kCom)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatS>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(ParamEkf, ResetAndInflateTheta) {
  ParamEkf ekf;
  ekf.Initialize(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Vec6::Constant(1e-6),
                 rattle::Theta(9, 0.15, 0.15, 0.15), rattle::Theta(1e-4, 1e-8, 1e-8, 1e-8));
  ekf.InflateTheta(rattle::Theta(15, 5e-3, 5e-3, 5e-3));
  EXPECT_NEAR(ekf.theta_covariance()(0, 0), 15.0, 1e-9);
  EXPECT_NEAR(ekf.theta_covariance()(3, 3), 5e-3, 1e-12);
  ekf.ResetTheta(rattle::Theta(15, 0.1, 0.1, 0.1), rattle::Theta(1, 1, 1, 1));
  EXPECT_TRUE(ekf.theta().isApprox(rattle::Theta(15, 0.1, 0.1, 0.1), 1e-14));
  EXPECT_TRUE(ekf.theta_covariance().diagonal().isApprox(Eigen::Vector4d(1, 1, 1, 1), 1e-12));
  const MatS p = ekf.covariance();
  EXPECT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace rattle_estimator
