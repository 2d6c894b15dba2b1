// The local planner's augmented step: its sensitivities against finite differences of the
// simulation in theta, its AD Jacobians against finite differences, and its rotational part
// against rattle_core's RK4 of the full model.
#include "rattle_planner/local_model.h"

#include <gtest/gtest.h>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"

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
  const Eigen::Vector3d dv_dm =
      (Simulate(m + hm, inertia).segment<3>(kZv) - Simulate(m - hm, inertia).segment<3>(kZv)) / (2 * hm);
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
    EXPECT_LT((psi - fd).norm(), 1e-3 * fd.norm())
        << "inertia " << j << ": " << psi.transpose() << " vs " << fd.transpose();
  }
}

// With and without the sensitivities' fading memory (forget < 1 scales the inertia sensitivities).
TEST(LocalModel, StepJacobiansMatchFiniteDifferences) {
  const double m = 9.58;
  const Eigen::Vector3d inertia(0.153, 0.143, 0.162);
  ZVec<double> z = Simulate(m, inertia);
  const UVec<double> u = Excitation()[3];
  for (const double forget : {1.0, 0.8}) {
    ZVec<double> next;
    Eigen::Matrix<double, kZ, kZ> a;
    Eigen::Matrix<double, kZ, kU> b;
    AugmentedStepJacobians(z, u, m, inertia, kDt, &next, &a, &b, forget);
    EXPECT_LT((next - AugmentedStep<double>(z, u, m, inertia, kDt, forget)).norm(), 1e-15);
    // Central differences of the step in state column j (inputs: column kZ + j).
    const auto fd = [&](int j) {
      constexpr double h = 1e-7;
      ZVec<double> zp = z, zm = z;
      UVec<double> up = u, um = u;
      if (j < kZ) {
        zp(j) += h;
        zm(j) -= h;
      } else {
        up(j - kZ) += h;
        um(j - kZ) -= h;
      }
      return ZVec<double>((AugmentedStep<double>(zp, up, m, inertia, kDt, forget) -
                           AugmentedStep<double>(zm, um, m, inertia, kDt, forget)) /
                          (2 * h));
    };
    for (int j = 0; j < kZ + kU; ++j) {
      const ZVec<double> d = fd(j);
      const ZVec<double> exact = j < kZ ? ZVec<double>(a.col(j)) : ZVec<double>(b.col(j - kZ));
      EXPECT_LT((exact - d).norm(), 1e-6 * std::max(1.0, d.norm())) << "column " << j << ", forget " << forget;
    }
  }
  // Fading touches the inertia sensitivities only.
  const ZVec<double> plain = AugmentedStep<double>(z, u, m, inertia, kDt);
  const ZVec<double> faded = AugmentedStep<double>(z, u, m, inertia, kDt, 0.5);
  EXPECT_EQ((plain.head<kZpw>() - faded.head<kZpw>()).norm(), 0.0);
  EXPECT_LT((0.5 * plain.tail<9>() - faded.tail<9>()).norm(), 1e-15);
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
