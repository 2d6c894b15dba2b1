// The local planner's augmented step: its sensitivities against finite differences of the
// simulation in theta, its AD Jacobians against finite differences, and its rotational part
// against rattle_core's RK4 of the full model.
#include <gtest/gtest.h>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"
#include "rattle_planner/local_model.h"

namespace rattle_planner {
namespace {

constexpr double kDt = 0.3;
constexpr int kSteps = 40;

std::vector<UVec<double>> Excitation() {
  std::vector<UVec<double>> u(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    u[k] << 0.1 * std::sin(0.3 * k), -0.05, 0.08 * std::cos(0.2 * k), 0.01 * std::sin(0.5 * k),
        -0.008 * std::cos(0.4 * k), 0.012;
  }
  return u;
}

ZVec<double> Start() {
  ZVec<double> z = ZVec<double>::Zero();
  z.segment<3>(kZr) << 10.9, -9.6, 4.8;
  z.segment<3>(kZv) << 0.01, 0.0, -0.01;
  z.segment<4>(kZq) = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, 2, 3).normalized(), 0.4);
  z.segment<3>(kZw) << 0.02, -0.01, 0.03;
  return z;
}

ZVec<double> Simulate(double m, const Eigen::Vector3d& inertia) {
  ZVec<double> z = Start();
  for (const auto& u : Excitation()) z = AugmentedStep<double>(z, u, m, inertia, kDt);
  return z;
}

TEST(LocalModel, SensitivitiesMatchFiniteDifferencesInTheta) {
  const double m = 9.58;
  const Eigen::Vector3d inertia(0.153, 0.143, 0.162);
  const ZVec<double> z = Simulate(m, inertia);
  const double hm = 1e-4;
  const Eigen::Vector3d dv_dm = (Simulate(m + hm, inertia).segment<3>(kZv) - Simulate(m - hm, inertia).segment<3>(kZv)) / (2 * hm);
  EXPECT_LT((z.segment<3>(kZpv) - dv_dm).norm(), 1e-6 * dv_dm.norm());
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-6;
    Eigen::Vector3d ip = inertia, im = inertia;
    ip(j) += h;
    im(j) -= h;
    const Eigen::Vector3d fd = (Simulate(m, ip).segment<3>(kZw) - Simulate(m, im).segment<3>(kZw)) / (2 * h);
    Eigen::Vector3d psi;
    for (int i = 0; i < 3; ++i) psi(i) = z(kZpw + 3 * i + j);
    // The continuous variational equation integrated by RK4 vs the derivative of the RK4 map:
    // equal to the integration error, far below the 1e-3 relative that matters for the FIM.
    EXPECT_LT((psi - fd).norm(), 1e-3 * fd.norm()) << "inertia " << j << ": " << psi.transpose() << " vs "
                                                   << fd.transpose();
  }
}

TEST(LocalModel, StepJacobiansMatchFiniteDifferences) {
  const double m = 9.58;
  const Eigen::Vector3d inertia(0.153, 0.143, 0.162);
  ZVec<double> z = Simulate(m, inertia);
  const UVec<double> u = Excitation()[3];
  ZVec<double> next;
  Eigen::Matrix<double, kZ, kZ> a;
  Eigen::Matrix<double, kZ, kU> b;
  AugmentedStepJacobians(z, u, m, inertia, kDt, &next, &a, &b);
  EXPECT_LT((next - AugmentedStep<double>(z, u, m, inertia, kDt)).norm(), 1e-15);
  const double h = 1e-7;
  for (int j = 0; j < kZ; ++j) {
    ZVec<double> zp = z, zm = z;
    zp(j) += h;
    zm(j) -= h;
    const ZVec<double> fd = (AugmentedStep<double>(zp, u, m, inertia, kDt) - AugmentedStep<double>(zm, u, m, inertia, kDt)) / (2 * h);
    EXPECT_LT((a.col(j) - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << "column " << j;
  }
  for (int j = 0; j < kU; ++j) {
    UVec<double> up = u, um = u;
    up(j) += h;
    um(j) -= h;
    const ZVec<double> fd = (AugmentedStep<double>(z, up, m, inertia, kDt) - AugmentedStep<double>(z, um, m, inertia, kDt)) / (2 * h);
    EXPECT_LT((b.col(j) - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << "input " << j;
  }
}

TEST(LocalModel, RotationMatchesTheCoreModelAndStaysUnitNorm) {
  rattle::InertialParams params;
  params.mass = 9.58;
  params.inertia = Eigen::Vector3d(0.153, 0.143, 0.162);
  ZVec<double> z = Start();
  rattle::State x;
  x << z.segment<3>(kZr), z.segment<3>(kZv), z.segment<4>(kZq), z.segment<3>(kZw);
  for (const auto& u0 : Excitation()) {
    UVec<double> u = u0;
    u.head<3>().setZero();  // body and world forces agree only at zero force
    rattle::Input ub;
    ub << 0, 0, 0, u.tail<3>();
    z = AugmentedStep<double>(z, u, params.mass, params.inertia, kDt);
    x = rattle::Rk4Step(x, ub, params, kDt);
    EXPECT_NEAR(z.segment<4>(kZq).norm(), 1.0, 1e-14);
  }
  EXPECT_LT((z.segment<4>(kZq) - x.segment<4>(rattle::kQuat)).norm(), 1e-12);
  EXPECT_LT((z.segment<3>(kZw) - x.segment<3>(rattle::kOmega)).norm(), 1e-12);
}

}  // namespace
}  // namespace rattle_planner
