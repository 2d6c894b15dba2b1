// The EKF's model and Jacobian (against central differences) and basic filter behaviour.
#include "rattle_estimator/param_ekf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rattle_core/quaternion.h"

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
    ekf.Update(ekf.state().head<6>() + Vec6::Constant(1e-4), Vec6::Constant(1e-6));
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
  const UpdateResult r = ekf.Update(z, var);
  EXPECT_LT(ekf.covariance()(6, 6), p_mass_before);
  EXPECT_TRUE((ekf.covariance().isApprox(ekf.covariance().transpose(), 1e-12)));
  EXPECT_GT(r.nis, 0.0);
  EXPECT_LT(ekf.theta()(0), 15.0);  // the faster-than-predicted velocity says lighter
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
