// The nominal MPC's ADMM solution against an independent exact solver (enumeration of active sets
// with KKT checks), feasibility of the result, warm starts, and infeasibility detection.
#include "rattle_control/nominal_mpc.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rattle_control {
namespace {

constexpr double kMass = 9.583788668;

// Exact minimiser of 0.5 x'Hx + f'x s.t. l <= Cx <= u by enumerating active sets (small N only).
double ExactQp(const Eigen::MatrixXd& h, const Eigen::VectorXd& f, const Eigen::MatrixXd& c, const Eigen::VectorXd& l,
               const Eigen::VectorXd& u, Eigen::VectorXd* best_x) {
  const int m = static_cast<int>(c.rows()), n = static_cast<int>(h.rows());
  double best = std::numeric_limits<double>::infinity();
  // Each constraint: inactive (0), at lower (1), at upper (2). Rows of the same index cannot be both.
  std::vector<int> state(m, 0);
  const long total = static_cast<long>(std::pow(3, m));
  for (long code = 0; code < total; ++code) {
    long rest = code;
    int active = 0;
    for (int i = 0; i < m; ++i) {
      state[i] = static_cast<int>(rest % 3);
      rest /= 3;
      active += state[i] ? 1 : 0;
    }
    if (active > n) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + active, n + active);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + active);
    kkt.topLeftCorner(n, n) = h;
    rhs.head(n) = -f;
    int row = 0;
    for (int i = 0; i < m; ++i) {
      if (!state[i]) continue;
      kkt.block(n + row, 0, 1, n) = c.row(i);
      kkt.block(0, n + row, n, 1) = c.row(i).transpose();
      rhs(n + row) = state[i] == 1 ? l(i) : u(i);
      ++row;
    }
    const Eigen::VectorXd sol = kkt.fullPivLu().solve(rhs);
    if (!((kkt * sol - rhs).norm() < 1e-9 * (1 + rhs.norm()))) continue;
    const Eigen::VectorXd x = sol.head(n);
    const Eigen::VectorXd cx = c * x;
    if (((cx - l).array() < -1e-9).any() || ((cx - u).array() > 1e-9).any()) continue;
    const double obj = 0.5 * x.dot(h * x) + f.dot(x);
    if (obj < best) {
      best = obj;
      *best_x = x;
    }
  }
  return best;
}

TEST(NominalMpc, MatchesAnExactSolverWithActiveConstraints) {
  NominalMpcSettings settings;
  settings.horizon = 3;  // 9 constraints: 3^9 active-set patterns for the exact solver
  AxisBounds bounds;
  bounds.force = 0.05;
  bounds.p_min = 10.3;
  bounds.p_max = 11.0;
  bounds.speed = 0.04;
  AxisMpc mpc;
  mpc.Configure(kMass, bounds, settings);
  const Eigen::Vector2d z0(10.5, 0.0);
  Eigen::MatrixX2d ref(3, 2);
  ref << 10.8, 0.05, 11.1, 0.05, 11.2, 0.0;  // beyond the position and speed bounds: constraints bind
  Eigen::VectorXd forces;
  ASSERT_EQ(mpc.Solve(z0, ref, &forces), MpcStatus::kSolved);
  Eigen::VectorXd exact;
  const double best = ExactQp(mpc.hessian(), mpc.linear(), mpc.constraints(), mpc.lower(), mpc.upper(), &exact);
  std::printf("ADMM %d iterations, objective %.9f vs exact %.9f, max force difference %.2e N\n", mpc.iterations(),
              mpc.objective(), best, (forces - exact).cwiseAbs().maxCoeff());
  EXPECT_LT((forces - exact).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_NEAR(mpc.objective(), best, 1e-6 * (1 + std::abs(best)));
  for (int k = 1; k <= 3; ++k) {
    const Eigen::Vector2d z = mpc.Predicted(k);
    EXPECT_LE(z(0), bounds.p_max + 1e-5);
    EXPECT_LE(std::abs(z(1)), bounds.speed + 1e-5);
  }
}

TEST(NominalMpc, UnconstrainedCaseIsTheLeastSquaresSolution) {
  NominalMpcSettings settings;
  AxisMpc mpc;
  mpc.Configure(kMass, AxisBounds(), settings);  // effectively unbounded (force 0.15 N does not bind)
  Eigen::MatrixX2d ref = Eigen::MatrixX2d::Zero(5, 2);
  for (int k = 0; k < 5; ++k) ref(k, 0) = 10.9 + 0.002 * (k + 1);
  Eigen::VectorXd forces;
  ASSERT_EQ(mpc.Solve(Eigen::Vector2d(10.9, 0.0), ref, &forces), MpcStatus::kSolved);
  const Eigen::VectorXd ls = -mpc.hessian().ldlt().solve(mpc.linear());
  EXPECT_LT((forces - ls).cwiseAbs().maxCoeff(), 1e-6);
}

// A nominal on a reference flown with forces the bounds allow stays on it when the MPC weighs its force
// against the reference's; weighed against zero (the tube's weights: r 0.1, q 1) it saves force and lags.
TEST(NominalMpc, ANominalOnTheReferenceStaysOnItWithTheReferenceForces) {
  NominalMpcSettings settings;
  settings.q_pos = 1.0;
  settings.q_vel = 1.0;
  settings.r = 0.1;
  AxisBounds bounds;
  bounds.force = 0.032;
  AxisMpc mpc;
  mpc.Configure(kMass, bounds, settings);
  // The reference: from rest, +0.03 N for 2 s, then -0.02 N for 3 s (double integrator, 1 s steps).
  const double force[5] = {0.03, 0.03, -0.02, -0.02, -0.02};
  Eigen::MatrixX2d ref(5, 2);
  Eigen::VectorXd force_ref(5);
  Eigen::Vector2d z(10.9, 0.0);
  for (int k = 0; k < 5; ++k) {
    const double a = force[k] / kMass;
    z = Eigen::Vector2d(z(0) + z(1) + 0.5 * a, z(1) + a);
    ref.row(k) = z.transpose();
    force_ref(k) = force[k];
  }
  Eigen::VectorXd with, without;
  ASSERT_EQ(mpc.Solve(Eigen::Vector2d(10.9, 0.0), ref, &with, &force_ref), MpcStatus::kSolved);
  double deviation = 0.0;
  for (int k = 1; k <= 5; ++k) deviation = std::max(deviation, std::abs(mpc.Predicted(k)(0) - ref(k - 1, 0)));
  AxisMpc plain;
  plain.Configure(kMass, bounds, settings);
  ASSERT_EQ(plain.Solve(Eigen::Vector2d(10.9, 0.0), ref, &without), MpcStatus::kSolved);
  double lag = 0.0;
  for (int k = 1; k <= 5; ++k) lag = std::max(lag, std::abs(plain.Predicted(k)(0) - ref(k - 1, 0)));
  std::printf("nominal off the reference: %.2e m with the reference forces, %.2e m weighed against zero\n", deviation,
              lag);
  EXPECT_LT((with - force_ref).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT(deviation, 1e-5);
  EXPECT_GT(lag, 1e-3);  // the lag the reference forces remove is real at these weights
}

TEST(NominalMpc, WarmStartNeedsFewerIterations) {
  AxisBounds bounds;
  bounds.force = 0.05;
  AxisMpc mpc;
  mpc.Configure(kMass, bounds, NominalMpcSettings());
  Eigen::MatrixX2d ref = Eigen::MatrixX2d::Zero(5, 2);
  for (int k = 0; k < 5; ++k) ref.row(k) << 11.0 + 0.01 * k, 0.01;
  Eigen::VectorXd forces;
  ASSERT_EQ(mpc.Solve(Eigen::Vector2d(10.9, 0.0), ref, &forces), MpcStatus::kSolved);
  const int cold = mpc.iterations();
  ASSERT_EQ(mpc.Solve(mpc.Predicted(1), ref, &forces), MpcStatus::kSolved);
  std::printf("iterations: cold %d, warm %d\n", cold, mpc.iterations());
  EXPECT_LE(mpc.iterations(), cold);
}

// A nominal that cannot keep the bounds from where it is (moving at 0.2 m/s toward a bound 5 cm away with
// 0.01 N; the bounds tightened past it) was infeasible on every tick, and the nominal coasted on. The
// bounds now widen to where it can stop: it brakes at full force, the forces stay bounded, and it says so.
// Once inside again, the bounds are the given ones.
TEST(NominalMpc, ANominalOutsideItsBoundsBrakesAndComesBack) {
  AxisBounds bounds;
  bounds.force = 0.01;
  bounds.p_min = 10.3;
  bounds.p_max = 11.2;
  bounds.speed = 0.05;
  AxisMpc mpc;
  mpc.Configure(kMass, bounds, NominalMpcSettings());
  Eigen::MatrixX2d ref = Eigen::MatrixX2d::Zero(5, 2);
  ref.col(0).setConstant(11.1);
  Eigen::VectorXd forces;
  EXPECT_EQ(mpc.Solve(Eigen::Vector2d(11.15, 0.2), ref, &forces), MpcStatus::kSolved);
  EXPECT_TRUE(mpc.relaxed());
  EXPECT_TRUE(forces.allFinite());
  EXPECT_LE(forces.cwiseAbs().maxCoeff(), bounds.force + 1e-12);
  EXPECT_NEAR(forces(0), -bounds.force, 1e-6);  // brakes
  // Outside and at rest: it comes back toward the bound, never farther out.
  EXPECT_EQ(mpc.Solve(Eigen::Vector2d(11.3, 0.0), ref, &forces), MpcStatus::kSolved);
  EXPECT_TRUE(mpc.relaxed());
  for (int k = 1; k <= 5; ++k) EXPECT_LE(mpc.Predicted(k)(0), 11.3 + 1e-9) << k;
  EXPECT_LT(forces(0), 0.0);
  EXPECT_EQ(mpc.Solve(Eigen::Vector2d(11.0, 0.0), ref, &forces), MpcStatus::kSolved);
  EXPECT_FALSE(mpc.relaxed());
}

}  // namespace
}  // namespace rattle_control
