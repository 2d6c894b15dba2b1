// Attitude PD on the full rigid-body model (rattle_core RK4): a 90 degree slew settles with less than
// 10 % overshoot, torques stay within limits, and a bad state gives a zero torque.
#include "rattle_control/attitude_pd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"

namespace rattle_control {
namespace {

void Slew(const Eigen::Vector3d& axis, double angle) {
  rattle::InertialParams p;  // Astrobee's
  rattle::State x = rattle::State::Zero();
  x.segment<4>(rattle::kQuat) = rattle::QuatIdentity();
  const Eigen::Vector4d q_ref = rattle::QuatFromAxisAngle(axis, angle);
  const AttitudePdSettings settings;
  double max_overshoot = 0.0, max_torque_ratio = 0.0, settled_at = -1.0;
  const double dt = 0.016;
  for (int k = 0; k < static_cast<int>(120.0 / dt); ++k) {
    const Eigen::Vector4d q = x.segment<4>(rattle::kQuat);
    const Eigen::Vector3d w = x.segment<3>(rattle::kOmega);
    rattle::Input u = rattle::Input::Zero();
    u.tail<3>() = AttitudePdTorque(q, w, q_ref, Eigen::Vector3d::Zero(), p.inertia, settings);
    max_torque_ratio =
        std::max(max_torque_ratio, u.tail<3>().cwiseQuotient(settings.torque_limit).cwiseAbs().maxCoeff());
    for (int i = 0; i < 4; ++i) x = rattle::Rk4Step(x, u, p, dt / 4);
    // Progress along the slew: the angle travelled from the start, signed about the slew axis.
    const Eigen::Vector3d rv = rattle::QuatToRotationVector(x.segment<4>(rattle::kQuat));
    const double travelled = rv.dot(axis.normalized());
    max_overshoot = std::max(max_overshoot, (travelled - angle) / angle);
    const double remaining = rattle::QuatAngleBetween(x.segment<4>(rattle::kQuat), q_ref);
    if (settled_at < 0 && remaining < 0.02 * angle) settled_at = k * dt;
    if (settled_at >= 0 && remaining >= 0.02 * angle) settled_at = -1.0;
  }
  std::printf(
      "slew %.0f deg about [%.1f %.1f %.1f]: overshoot %.2f%%, 2%% settling %.1f s, peak torque %.0f%% of limit\n",
      angle * 180 / M_PI, axis.x(), axis.y(), axis.z(), 100 * max_overshoot, settled_at, 100 * max_torque_ratio);
  EXPECT_LT(max_overshoot, 0.10);
  EXPECT_GE(settled_at, 0.0) << "did not settle";
  EXPECT_LE(max_torque_ratio, 1.0 + 1e-12);
}

TEST(AttitudePd, NinetyDegreeSlewsSettleWithSmallOvershoot) {
  Slew(Eigen::Vector3d::UnitZ(), M_PI / 2);
  Slew(Eigen::Vector3d::UnitX(), M_PI / 2);
  Slew(Eigen::Vector3d(1, -1, 1).normalized(), M_PI / 2);
}

TEST(AttitudePd, ErrorTakesTheShortWayAndBadInputGivesZero) {
  const Eigen::Vector4d q = rattle::QuatFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.3);
  EXPECT_TRUE(AttitudeError(q, rattle::QuatIdentity()).isApprox(AttitudeError(-q, rattle::QuatIdentity()), 1e-12));
  EXPECT_NEAR(AttitudeError(q, rattle::QuatIdentity()).z(), 2 * std::sin(0.15), 1e-12);
  const Eigen::Vector3d tau =
      AttitudePdTorque(q, Eigen::Vector3d(NAN, 0, 0), rattle::QuatIdentity(), Eigen::Vector3d::Zero(),
                       Eigen::Vector3d(0.15, 0.14, 0.16), AttitudePdSettings());
  EXPECT_TRUE(tau.isZero());
}

}  // namespace
}  // namespace rattle_control
