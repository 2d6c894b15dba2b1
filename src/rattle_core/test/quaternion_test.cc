#include "rattle_core/quaternion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rattle {
namespace {

constexpr double kTol = 1e-12;
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-8;

TEST(Quaternion, RotationAboutZ) {
  const Quat q = QuatFromAxisAngle(Eigen::Vector3d::UnitZ(), M_PI / 2);
  const Eigen::Vector3d v = QuatRotate(q, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(v.x(), 0.0, kTol);
  EXPECT_NEAR(v.y(), 1.0, kTol);
  EXPECT_NEAR(v.z(), 0.0, kTol);
  EXPECT_TRUE(QuatToRotation(q).isApprox(Eigen::Matrix3d(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z())), kTol));
}

TEST(Quaternion, MultiplyComposesRotations) {
  const Quat a = QuatFromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.7);
  const Quat b = QuatFromAxisAngle(Eigen::Vector3d(-1, 0.5, 2), -1.1);
  const Eigen::Vector3d v(0.3, -0.2, 0.9);
  EXPECT_TRUE(QuatRotate(QuatMultiply(a, b), v).isApprox(QuatRotate(a, QuatRotate(b, v)), kTol));
  EXPECT_TRUE(QuatMultiply(a, QuatConjugate(a)).isApprox(QuatIdentity(), kTol));
}

TEST(Quaternion, NormalizedHandlesDegenerateInput) {
  EXPECT_EQ(QuatNormalized(Quat::Zero()), QuatIdentity());
  EXPECT_EQ(QuatNormalized(Quat(NAN, 0, 0, 1)), QuatIdentity());
  EXPECT_NEAR(QuatNormalized(Quat(1, 2, 3, 4)).norm(), 1.0, kTol);
}

TEST(Quaternion, AngleAndRotationVector) {
  const Quat q = QuatFromAxisAngle(Eigen::Vector3d(0, 1, 1), 2.5);
  EXPECT_NEAR(QuatAngleBetween(QuatIdentity(), q), 2.5, 1e-9);
  EXPECT_NEAR(QuatAngleBetween(q, -q), 0.0, 1e-6);
  EXPECT_TRUE(QuatToRotationVector(q).isApprox(Eigen::Vector3d(0, 1, 1).normalized() * 2.5, 1e-9));
}

TEST(Quaternion, JacobiansMatchFiniteDifferences) {
  const Quat q = QuatFromAxisAngle(Eigen::Vector3d(0.3, -0.4, 0.8), 0.9);
  const Eigen::Vector3d v(0.5, -1.2, 0.7), w(0.1, -0.3, 0.2);
  Eigen::Matrix<double, 3, 4> rot_fd;
  Eigen::Matrix4d dq_fd;
  for (int i = 0; i < 4; ++i) {
    Quat qp = q, qm = q;
    qp(i) += kFdStep;
    qm(i) -= kFdStep;
    rot_fd.col(i) = (QuatRotate(qp, v) - QuatRotate(qm, v)) / (2 * kFdStep);
    dq_fd.col(i) = (QuatDerivative(qp, w) - QuatDerivative(qm, w)) / (2 * kFdStep);
  }
  Eigen::Matrix<double, 4, 3> dw_fd;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d wp = w, wm = w;
    wp(i) += kFdStep;
    wm(i) -= kFdStep;
    dw_fd.col(i) = (QuatDerivative(q, wp) - QuatDerivative(q, wm)) / (2 * kFdStep);
  }
  EXPECT_LT((QuatRotateJacobian(q, v) - rot_fd).norm(), kFdTol);
  EXPECT_LT((QuatDerivativeJacobianQ(w) - dq_fd).norm(), kFdTol);
  EXPECT_LT((QuatDerivativeJacobianOmega(q) - dw_fd).norm(), kFdTol);
}

}  // namespace
}  // namespace rattle
