// Model tests: conservation laws, F = m a, an independent Newton-Euler check of the CoM coupling,
// and the analytic Jacobians against central finite differences.
#include "rattle_core/rigid_body_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"
#include "rattle_core/skew.h"

namespace rattle {
namespace {

constexpr double kSimStep = 1.0 / 250.0;   // astrobee_sim_lite's internal step [s]
constexpr double kConservationTol = 1e-6;  // relative, over 100 s
constexpr double kJacobianTol = 1e-6;      // relative to the largest entry
constexpr double kCouplingTol = 1e-12;

InertialParams AstrobeeParams(const Eigen::Vector3d& com) {
  InertialParams p;
  p.com_offset = com;
  return p;
}

State TumblingState() {
  State x = State::Zero();
  x.segment<3>(kPos) << 10.9, -9.6, 4.8;
  x.segment<3>(kVel) << 0.01, -0.02, 0.005;
  x.segment<4>(kQuat) = QuatFromAxisAngle(Eigen::Vector3d(1, 2, -1), 0.4);
  x.segment<3>(kOmega) << 0.3, -0.5, 0.4;  // tumbling about an unstable-ish mixed axis
  return x;
}

void ExpectConservedOver100s(const InertialParams& p) {
  State x = TumblingState();
  const Input zero = Input::Zero();
  const double e0 = KineticEnergy(x, p);
  const Eigen::Vector3d h0 = AngularMomentumWorld(x, p);
  const Eigen::Vector3d l0 = LinearMomentumWorld(x, p);
  const int steps = static_cast<int>(std::lround(100.0 / kSimStep));
  double worst_e = 0.0, worst_h = 0.0;
  for (int k = 0; k < steps; ++k) {
    x = Rk4Step(x, zero, p, kSimStep);
    worst_e = std::max(worst_e, std::abs(KineticEnergy(x, p) - e0) / e0);
    worst_h = std::max(worst_h, (AngularMomentumWorld(x, p) - h0).norm() / h0.norm());
  }
  std::printf("100 s torque-free: worst relative energy drift %.2e, angular momentum drift %.2e\n", worst_e, worst_h);
  EXPECT_LT(worst_e, kConservationTol);
  EXPECT_LT(worst_h, kConservationTol);
  EXPECT_LT((LinearMomentumWorld(x, p) - l0).norm() / l0.norm(), kConservationTol);
}

TEST(RigidBodyModel, TorqueFreeTumblingConservesEnergyAndMomentum) {
  ExpectConservedOver100s(AstrobeeParams({0, 0, 0}));
}

TEST(RigidBodyModel, TorqueFreeTumblingWithComOffsetConservesEnergyAndMomentum) {
  ExpectConservedOver100s(AstrobeeParams({0.0037, -0.0003, -0.0025}));
}

TEST(RigidBodyModel, ForceThroughCentreOfMassGivesFOverM) {
  const InertialParams p = AstrobeeParams({0, 0, 0});
  State x = TumblingState();
  x.segment<3>(kOmega).setZero();
  Input u = Input::Zero();
  u.head<3>() << 0.3, -0.1, 0.2;
  const State xdot = StateDerivative(x, u, p);
  const Eigen::Vector3d expected = QuatRotate(x.segment<4>(kQuat), u.head<3>()) / p.mass;
  EXPECT_TRUE(xdot.segment<3>(kVel).isApprox(expected, 1e-14));
  EXPECT_LT(xdot.segment<3>(kOmega).norm(), 1e-15);
}

// Independent derivation: solve eq. 4's 6x6 block system directly (spatial inertia about CM_0) and
// compare with the model's closed-form elimination.
TEST(RigidBodyModel, ComOffsetCouplingMatchesNewtonEulerBlockSystem) {
  const Eigen::Vector3d c(0.03, -0.02, 0.05);
  const InertialParams p = AstrobeeParams(c);
  const Eigen::Vector3d w(0.2, -0.4, 0.3);
  Input u;
  u << 0.4, -0.2, 0.1, 0.01, 0.02, -0.015;
  const double m = p.mass;
  const Eigen::Matrix3d icm = p.inertia.asDiagonal();
  const Eigen::Matrix3d cx = Skew(c), wx = Skew(w);
  const Eigen::Matrix3d io = icm - m * cx * cx;
  Eigen::Matrix<double, 6, 6> mass_matrix;
  mass_matrix << m * Eigen::Matrix3d::Identity(), -m * cx, m * cx, io;
  Eigen::Matrix<double, 6, 1> bias;
  bias << m * wx * wx * c, wx * io * w;
  const Eigen::Matrix<double, 6, 1> acc = mass_matrix.partialPivLu().solve(u - bias);
  const BodyAcceleration model = ComputeBodyAcceleration(w, u, p);
  std::printf("CoM coupling vs 6x6 block solve: linear %.2e, angular %.2e\n", (model.linear - acc.head<3>()).norm(),
              (model.angular - acc.tail<3>()).norm());
  EXPECT_LT((model.linear - acc.head<3>()).norm(), kCouplingTol);
  EXPECT_LT((model.angular - acc.tail<3>()).norm(), kCouplingTol);
  // The coupling is real: a pure force through CM_0 spins the body when c != 0.
  Input f_only = Input::Zero();
  f_only.head<3>() = u.head<3>();
  EXPECT_GT(ComputeBodyAcceleration(Eigen::Vector3d::Zero(), f_only, p).angular.norm(), 1e-3);
}

template <typename Mat>
double RelativeError(const Mat& analytic, const Mat& numeric) {
  return (analytic - numeric).cwiseAbs().maxCoeff() / std::max(1e-12, numeric.cwiseAbs().maxCoeff());
}

// Central-difference Jacobian of f at x0 (step h, or h * |x0_i| when relative_step).
template <typename Vec, typename Func>
Eigen::Matrix<double, kStateDim, Vec::RowsAtCompileTime> CentralDifference(const Vec& x0, double h, const Func& f,
                                                                           bool relative_step = false) {
  Eigen::Matrix<double, kStateDim, Vec::RowsAtCompileTime> jac;
  for (int i = 0; i < x0.size(); ++i) {
    const double hi = relative_step ? h * std::abs(x0(i)) : h;
    Vec xp = x0, xm = x0;
    xp(i) += hi;
    xm(i) -= hi;
    jac.col(i) = (f(xp) - f(xm)) / (2 * hi);
  }
  return jac;
}

TEST(RigidBodyModel, AnalyticJacobiansMatchCentralDifferences) {
  const InertialParams p = AstrobeeParams({0.0037, -0.0003, -0.0025});
  const State x = TumblingState();
  Input u;
  u << 0.12, -0.08, 0.05, 0.004, -0.006, 0.003;
  ModelJacobians jac;
  LinearizeDynamics(x, u, p, &jac);

  const auto a_fd = CentralDifference(x, 1e-6, [&](const State& xs) { return StateDerivative(xs, u, p); });
  const auto b_fd = CentralDifference(u, 1e-6, [&](const Input& us) { return StateDerivative(x, us, p); });
  const auto g_fd = CentralDifference(
      p.ToTheta(), 1e-6, [&](const Theta& ts) { return StateDerivative(x, u, p.WithTheta(ts)); },
      /*relative_step=*/true);
  std::printf("Jacobian relative errors: A %.2e, B %.2e\n", RelativeError(jac.A, a_fd), RelativeError(jac.B, b_fd));
  EXPECT_LT(RelativeError(jac.A, a_fd), kJacobianTol) << "A\n" << jac.A - a_fd;
  EXPECT_LT(RelativeError(jac.B, b_fd), kJacobianTol) << "B\n" << jac.B - b_fd;
  // Columns of G differ in scale by ~100 (mass vs inertia): compare each column relative to itself.
  for (int i = 0; i < kParamDim; ++i) {
    EXPECT_LT(RelativeError(Eigen::Matrix<double, kStateDim, 1>(jac.G.col(i)),
                            Eigen::Matrix<double, kStateDim, 1>(g_fd.col(i))),
              kJacobianTol)
        << "G column " << i;
  }
  EXPECT_GT(jac.G.col(0).norm(), 0.0);
}

TEST(RigidBodyModel, ComOffsetJacobianMatchesCentralDifferences) {
  const InertialParams p = AstrobeeParams({0.0037, -0.0003, -0.0025});
  const State x = TumblingState();
  Input u;
  u << 0.12, -0.08, 0.05, 0.004, -0.006, 0.003;
  Eigen::Matrix3d da_dc, dalpha_dc;
  LinearizeInComOffset(x.segment<3>(kOmega), u, p, &da_dc, &dalpha_dc);
  const auto fd = CentralDifference(p.com_offset, 1e-6, [&](const Eigen::Vector3d& c) {
    InertialParams pc = p;
    pc.com_offset = c;
    return StateDerivative(x, u, pc);
  });
  const Eigen::Matrix3d rot = QuatToRotation(x.segment<4>(kQuat));
  const Eigen::Matrix3d dv = rot * da_dc;
  EXPECT_LT(RelativeError(dv, Eigen::Matrix3d(fd.block<3, 3>(kVel, 0))), kJacobianTol) << dv - fd.block<3, 3>(kVel, 0);
  EXPECT_LT(RelativeError(dalpha_dc, Eigen::Matrix3d(fd.block<3, 3>(kOmega, 0))), kJacobianTol);
  EXPECT_GT(dalpha_dc.norm(), 0.0);
}

TEST(RigidBodyModel, Rk4KeepsQuaternionUnit) {
  const InertialParams p = AstrobeeParams({0, 0, 0});
  State x = TumblingState();
  Input u;
  u << 0.1, 0.1, -0.1, 0.01, -0.01, 0.005;
  for (int k = 0; k < 1000; ++k) x = Rk4Step(x, u, p, kSimStep);
  EXPECT_NEAR(x.segment<4>(kQuat).norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace rattle
