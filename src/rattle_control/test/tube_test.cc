// LQR, disturbance bound, Rakovic mRPI (invariance, (1 + epsilon) accuracy against a long Minkowski
// sum computed independently) and the paper's Fig. 7 behaviour (Z shrinks as sigma_m falls).
#include "rattle_control/tube.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>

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

TEST(DisturbanceBound, GrowsWithMassUncertaintyAndTheNominalForce) {
  DisturbanceSpec spec;
  spec.mass_estimate = kMass;
  spec.mass_sigma = 0.0;
  spec.force_error = 0.001;
  spec.nominal_force = 0.05;
  const Vec2 w0 = DisturbanceBound(spec);
  EXPECT_NEAR(w0(1), spec.force_error / kMass * spec.sample_time, 1e-15);
  spec.mass_sigma = 1.0;
  const Vec2 w1 = DisturbanceBound(spec);
  EXPECT_GT(w1(0), w0(0));
  EXPECT_GT(w1(1), w0(1));
  spec.nominal_force = 0.1;
  const Vec2 w2 = DisturbanceBound(spec);
  EXPECT_GT(w2(1), w1(1));
}

TEST(StationaryCovariance, SolvesTheLyapunovEquation) {
  const AxisModel m = DiscreteDoubleIntegrator(kMass, 0.016);
  const Tube t = DesignTube(kMass, 0.1, TubeSettings());
  const Mat2 a_k = m.A + m.B * t.k;
  Mat2 q;
  q << 2e-9, 1e-10, 1e-10, 3e-8;
  const Mat2 s = StationaryCovariance(a_k, q);
  EXPECT_LT((a_k * s * a_k.transpose() + q - s).cwiseAbs().maxCoeff(), 1e-9 * s.cwiseAbs().maxCoeff());
}

TEST(EllipseGenerators, ContainTheEllipseTightly) {
  Mat2 cov;
  cov << 4e-6, 1e-7, 1e-7, 1e-8;
  const double c = 3.9;
  const Zonotope2 z(EllipseGenerators(cov, c));
  const Eigen::LLT<Mat2> llt(cov);
  for (int i = 0; i < 360; ++i) {
    const Vec2 a(std::cos(i * M_PI / 180.0), std::sin(i * M_PI / 180.0));
    const double ellipse = c * std::sqrt(a.dot(cov * a));  // the ellipse's support
    EXPECT_GE(z.Support(a), ellipse * (1.0 - 1e-9)) << i;
    EXPECT_LE(z.Support(a), ellipse * 1.0 / std::cos(M_PI / 16.0) * (1.0 + 1e-9)) << i;  // 16-gon over circle
  }
  EXPECT_TRUE(EllipseGenerators(Mat2::Zero(), c).empty());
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

// As sigma_m falls the tube allows more nominal force and Z ends smaller than at the prior.
TEST(Tube, NominalForceGrowsAsMassSigmaFalls) {
  double prev_u = -INFINITY, first_z = 0.0, last_z = 0.0;
  for (double sigma : {3.87, 2.0, 1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.0}) {
    const Tube t = DefaultTube(sigma);
    ASSERT_TRUE(t.ok) << sigma;
    std::printf("sigma_m %.2f kg: Z %.3e m, %.3e m/s, nominal force bound %.4f N, tightened %.4f N\n", sigma,
                t.z_max(0), t.z_max(1), t.u_nominal, t.u_tightened);
    EXPECT_GT(t.u_nominal, prev_u);
    EXPECT_GE(t.u_tightened, t.u_nominal);
    prev_u = t.u_nominal;
    (sigma == 3.87 ? first_z : last_z) = t.z_max(0);
  }
  EXPECT_LT(last_z, first_z);
}

// The settings a scenario gives (FAM box 0.066 N, gnc/ekf's 2 mm / 0.5 mm/s noise, a 5 mm bias, 16 ms
// latency): the tube exists at the paper's prior (m_hat 15 kg, sigma 3.87 kg) and allows more once
// the mass is learned; the feedback on the measured error stays within the force budget.
TubeSettings ScenarioLikeSettings() {
  TubeSettings s;
  s.force_max = 0.066;
  s.force_noise = std::sqrt(3.0) * 0.002;
  s.nav.sigma_position = 0.002;
  s.nav.sigma_velocity = 0.0005;
  s.nav.position_bias = 0.005;
  s.nav.latency = 0.016;
  return s;
}

TEST(Tube, FeasibleFromThePapersPriorWithNavigationError) {
  const Tube prior = DesignTube(15.0, 3.87, ScenarioLikeSettings());
  const Tube learned = DesignTube(kMass, 0.01, ScenarioLikeSettings());
  for (const Tube* t : {&prior, &learned}) {
    std::printf(
        "m %.2f sigma %.2f: feasible %d, u_nominal %.4f N, u_tightened %.4f N, feedback sigma %.4f N, Z %.4f m "
        "%.5f m/s (box %.4f, round %.4f), Z_meas %.4f m, robustly stable %d\n",
        t->mass, t->mass_sigma, t->ok, t->u_nominal, t->u_tightened, t->control_sigma, t->z_max(0), t->z_max(1),
        t->z_box_position, t->z_round_position, t->z_measured_max(0), t->robustly_stable);
    EXPECT_TRUE(t->ok);
    EXPECT_GT(t->u_nominal, 0.0);
    EXPECT_GE(t->u_tightened, t->u_nominal);
    EXPECT_TRUE(t->robustly_stable);
    EXPECT_GE(t->z_max(0), 3.9 * 0.005);  // the bias alone
  }
  EXPECT_GT(learned.u_nominal, prior.u_nominal);
  EXPECT_LT(learned.z_max(0), prior.z_max(0));
}

// The ancillary gain is chosen: at the schema's 2 cm bias and a known mass the stiffest gain (r = 0.1)
// spends most of the FAM's box following the bias; the chosen one leaves several times the nominal force
// with a Z no larger (beyond the tolerance), and it is one of the candidates, robustly stable. At the
// paper's prior, where the mass term grows with softness, the choice still keeps Z within the tolerance.
TEST(Tube, TheChosenGainLeavesMoreForceForNoLargerZ) {
  TubeSettings s = ScenarioLikeSettings();
  s.nav.position_bias = 0.02;
  for (const auto& [mass, sigma] : {std::pair<double, double>{kMass, 0.01}, {15.0, 3.87}}) {
    const Tube stiff = DesignTubeWithGain(mass, sigma, s, s.r);
    const Tube chosen = DesignTube(mass, sigma, s);
    std::printf("m %.2f sigma %.2f: r %.3f -> %.3f, u_nominal %.4f -> %.4f N, Z %.4f -> %.4f m\n", mass, sigma, s.r,
                chosen.r, stiff.u_nominal, chosen.u_nominal, stiff.z_max(0), chosen.z_max(0));
    ASSERT_TRUE(chosen.ok);
    EXPECT_TRUE(chosen.robustly_stable);
    EXPECT_GE(chosen.r, s.r);
    EXPECT_LE(chosen.r, s.r_max * (1.0 + 1e-12));
    EXPECT_GE(chosen.u_nominal, stiff.u_nominal);
    EXPECT_LE(chosen.z_max(0), stiff.z_max(0) + s.z_tolerance);
    if (sigma < 0.1) {
      EXPECT_GT(chosen.u_nominal, 3.0 * stiff.u_nominal);
    }
  }
  s.gain_candidates = 1;  // the stiffest alone: the tube of r
  EXPECT_EQ(DesignTube(kMass, 0.01, s).r, s.r);
}

// The stochastic part: the loop driven by the noise the tube assumes (Gaussian navigation noise, a
// Gauss-Markov bias in the navigation estimate, uniform force disturbance) and the bounded part at its
// bounds: the true error x - z_bar stays inside Z and the navigation-frame error inside Z_f on >= 99.9 %
// of steps, at the shipped scenarios' bias and at the schema's default (2 cm), where Z's position bound
// is below the bias counted twice (c sigma_b as a box beside the increments' ellipse, 0.107 m before).
TEST(Tube, ErrorDrivenByTheAssumedNoiseStaysInside) {
  for (const double bias : {0.005, 0.02}) {
    TubeSettings s = ScenarioLikeSettings();
    s.nav.position_bias = bias;
    const Tube t = DesignTube(kMass, 0.2, s);
    ASSERT_TRUE(t.ok);
    const AxisModel m = DiscreteDoubleIntegrator(kMass, s.sample_time);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const double rho = std::exp(-s.sample_time / s.nav.bias_time_constant);
    const double bias_step = bias * std::sqrt(1.0 - rho * rho);
    Vec2 e = Vec2::Zero();  // true error x - z_bar
    double b = bias * normal(rng);
    const int steps = 2 * kInvarianceSteps;  // 3200 s: ~100 bias correlation times
    int outside = 0, outside_nav = 0;
    for (int k = 0; k < steps; ++k) {
      const Vec2 eta(s.nav.sigma_position * normal(rng), s.nav.sigma_velocity * normal(rng));
      const Vec2 measured = e + Vec2(b, 0.0) + eta;  // x_hat - z_bar
      const double d = s.force_noise * uniform(rng);
      Vec2 w = t.w_max.cwiseProduct(Vec2(uniform(rng) < 0 ? -1.0 : 1.0, uniform(rng) < 0 ? -1.0 : 1.0));
      e = m.A * e + m.B * (t.k.dot(measured) + d) + w;
      b = rho * b + bias_step * normal(rng);
      outside += t.z.Contains(e, 1e-12) ? 0 : 1;
      outside_nav += t.z_f.Contains(e + Vec2(b, 0.0), 1e-12) ? 0 : 1;
    }
    std::printf(
        "bias %.3f m: Z position %.4f m (force error %.4f, mass %.4f, white %.4f, bias %.4f, latency %.4f); "
        "%d of %d steps outside Z, %d outside Z_f\n",
        bias, t.z_max(0), t.parts.force_error, t.parts.mass, t.parts.white, t.parts.bias, t.parts.latency, outside,
        steps, outside_nav);
    EXPECT_LE(outside, steps / 1000);
    EXPECT_LE(outside_nav, steps / 1000);
    const double cb = t.bias_confidence;
    EXPECT_GE(t.z_max(0), 0.9 * cb * bias);                // the bias is in it ...
    EXPECT_LT(t.z_max(0), cb * bias + 3.9 * 0.01 + 0.01);  // ... once
    EXPECT_NEAR(t.parts.bias, cb * bias, 0.1 * cb * bias);
  }
}

// The bias's level c_b: a Gauss-Markov process simulated at the controller's 62.5 Hz (the simulator's
// model) leaves +-u sigma within a 150 s flight as often as BiasExceedanceRate says (within 20 %, and
// not less often: the asymptotic is slightly conservative at these levels), and BiasConfidence inverts it.
TEST(Tube, TheBiasLeavesItsBoundAsOftenAsStated) {
  const double tau = 30.0, h = 0.016, window = 150.0, u = 3.0;
  const double rho = std::exp(-h / tau), step = std::sqrt(1.0 - rho * rho);
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  double x = normal(rng);
  const int windows = 2000, per_window = static_cast<int>(window / h);
  int hits = 0;
  for (int w = 0; w < windows; ++w) {
    bool hit = false;
    for (int k = 0; k < per_window; ++k) {
      x = rho * x + step * normal(rng);
      hit = hit || std::abs(x) > u;
    }
    hits += hit ? 1 : 0;
  }
  const double simulated = double(hits) / windows;
  const double stated = 1.0 - std::exp(-window * BiasExceedanceRate(u, tau) / 3.0);  // one axis of three
  std::printf("P(|b| > %.1f sigma within %.0f s): simulated %.4f (%d windows), stated %.4f\n", u, window, simulated,
              windows, stated);
  EXPECT_NEAR(simulated, stated, 0.2 * stated);

  const double cb = BiasConfidence(tau, 5.0 * 3600.0, 3.9);
  std::printf("c_b at tau %.0f s, once per 5 h: %.3f\n", tau, cb);
  EXPECT_NEAR(BiasExceedanceRate(cb, tau), 1.0 / (5.0 * 3600.0), 1e-3 / (5.0 * 3600.0));
  EXPECT_GT(cb, BiasConfidence(tau, 3600.0, 0.0));   // a rarer exceedance needs a higher level
  EXPECT_EQ(BiasConfidence(tau, 60.0, 3.9), 3.9);    // never below the per-tick c
  EXPECT_EQ(BiasConfidence(0.0, 3600.0, 3.9), 3.9);  // no time constant: the floor
}

}  // namespace
}  // namespace rattle_control
