// LQR, disturbance bound, Rakovic mRPI (invariance, (1 + epsilon) accuracy against a long Minkowski
// sum computed independently) and the paper's Fig. 7 behaviour (Z shrinks as sigma_m falls).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>

#include "rattle_control/tube.h"

namespace rattle_control {
namespace {

constexpr double kMass = 9.583788668;
constexpr int kInvarianceSteps = 100000;
constexpr int kExactTerms = 200000;

TEST(Lqr, StabilisesAndSolvesTheRiccatiEquation) {
  const AxisModel m = DiscreteDoubleIntegrator(kMass, 0.016);
  Mat2 q = Mat2::Zero();
  q(0, 0) = 50;
  q(1, 1) = 5;
  Eigen::RowVector2d k;
  ASSERT_TRUE(DiscreteLqr(m, q, 0.1, &k));
  const Mat2 a_k = m.A + m.B * k;
  const double rho = a_k.eigenvalues().cwiseAbs().maxCoeff();
  std::printf("LQR K = [%.4f, %.4f], spectral radius %.6f\n", k(0), k(1), rho);
  EXPECT_LT(rho, 1.0);
  EXPECT_LT(k(0), 0.0);
  EXPECT_LT(k(1), 0.0);
}

TEST(DisturbanceBound, GrowsWithMassUncertainty) {
  DisturbanceSpec spec;
  spec.mass_estimate = kMass;
  spec.mass_sigma = 0.0;
  const Vec2 w0 = DisturbanceBound(spec);
  EXPECT_NEAR(w0(1), spec.force_noise / kMass * spec.sample_time, 1e-15);
  spec.mass_sigma = 1.0;
  const Vec2 w1 = DisturbanceBound(spec);
  EXPECT_GT(w1(0), w0(0));
  EXPECT_GT(w1(1), w0(1));
}

Tube DefaultTube(double sigma) { return DesignTube(kMass, sigma, TubeSettings()); }

TEST(Mrpi, ClosedLoopErrorNeverLeavesZ) {
  const Tube t = DefaultTube(0.5);
  ASSERT_TRUE(t.ok);
  const AxisModel m = DiscreteDoubleIntegrator(kMass, 0.016);
  const Mat2 a_k = m.A + m.B * t.k;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution vertex(0.5);
  Vec2 e = Vec2::Zero();
  int outside = 0;
  for (int k = 0; k < kInvarianceSteps; ++k) {
    Vec2 w;
    for (int j = 0; j < 2; ++j) w(j) = t.w_max(j) * (vertex(rng) ? (u(rng) < 0 ? -1.0 : 1.0) : u(rng));
    e = a_k * e + w;
    outside += t.mrpi.set.Contains(e, 1e-12) ? 0 : 1;
  }
  std::printf("mRPI: s = %d, alpha = %.5f, Z half-widths %.3e m, %.3e m/s; %d of %d steps outside\n", t.mrpi.terms,
              t.mrpi.alpha, t.z_max(0), t.z_max(1), outside, kInvarianceSteps);
  EXPECT_EQ(outside, 0);
}

TEST(Mrpi, SupportWithinOnePlusEpsilonOfTheExactSet) {
  const Tube t = DefaultTube(0.5);
  ASSERT_TRUE(t.ok);
  const AxisModel m = DiscreteDoubleIntegrator(kMass, 0.016);
  const Mat2 a_k = m.A + m.B * t.k;
  // Independent: support of the long Minkowski sum (+)_{i < N} A_K^i W, N >> s.
  const Vec2 dirs[4] = {Vec2(1, 0), Vec2(0, 1), Vec2(1, 1).normalized(), Vec2(1, -3).normalized()};
  for (const Vec2& a : dirs) {
    double exact = 0.0;
    Vec2 d = a;  // (A_K^i)' a
    for (int i = 0; i < kExactTerms; ++i) {
      exact += std::abs(d(0)) * t.w_max(0) + std::abs(d(1)) * t.w_max(1);
      d = a_k.transpose() * d;
    }
    const double ratio = t.mrpi.set.Support(a) / exact;
    std::printf("direction [%.3f %.3f]: h_Z / h_exact = %.6f\n", a(0), a(1), ratio);
    EXPECT_GE(ratio, 1.0 - 1e-9);
    EXPECT_LE(ratio, 1.0 + TubeSettings().mrpi.epsilon);
  }
}

TEST(Tube, ShrinksMonotonicallyAsMassSigmaFalls) {
  double prev_p = INFINITY, prev_v = INFINITY, prev_u = -INFINITY;
  for (double sigma : {3.87, 2.0, 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.0}) {
    const Tube t = DefaultTube(sigma);
    ASSERT_TRUE(t.ok) << sigma;
    std::printf("sigma_m %.2f kg: Z %.3e m, %.3e m/s, nominal force bound %.4f N\n", sigma, t.z_max(0), t.z_max(1),
                t.u_tightened);
    EXPECT_LT(t.z_max(0), prev_p);
    EXPECT_LT(t.z_max(1), prev_v);
    EXPECT_GT(t.u_tightened, prev_u);
    prev_p = t.z_max(0);
    prev_v = t.z_max(1);
    prev_u = t.u_tightened;
  }
}

}  // namespace
}  // namespace rattle_control
