#pragma once
// Unit-quaternion utilities. Hamilton convention, stored as Eigen::Vector4d in ROS order
// [x, y, z, w]; q rotates body vectors into the world frame (world <- body), as in
// geometry_msgs/Pose and Astrobee's EKF.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rattle {

using Quat = Eigen::Vector4d;

// Identity rotation.
Quat QuatIdentity();

// Hamilton product a * b (apply b first, then a).
Quat QuatMultiply(const Quat& a, const Quat& b);

// Conjugate (inverse of a unit quaternion).
Quat QuatConjugate(const Quat& q);

// q / |q|; the identity when |q| is zero or not finite.
Quat QuatNormalized(const Quat& q);

// Rotation of `angle` radians about the unit `axis`.
Quat QuatFromAxisAngle(const Eigen::Vector3d& axis, double angle);

// Rotation matrix R(q) from the quaternion polynomial (exact for unit q; used consistently with its
// Jacobian below, so finite differences off the unit sphere agree).
Eigen::Matrix3d QuatToRotation(const Quat& q);

// R(q) * v.
Eigen::Vector3d QuatRotate(const Quat& q, const Eigen::Vector3d& v);

// d(R(q) v)/dq, 3 x 4, columns in [x, y, z, w] order.
Eigen::Matrix<double, 3, 4> QuatRotateJacobian(const Quat& q, const Eigen::Vector3d& v);

// Kinematics q_dot = 0.5 * q * [omega; 0] with omega in the body frame.
Quat QuatDerivative(const Quat& q, const Eigen::Vector3d& omega_body);

// d(q_dot)/dq (4 x 4) and d(q_dot)/d(omega) (4 x 3).
Eigen::Matrix4d QuatDerivativeJacobianQ(const Eigen::Vector3d& omega_body);
Eigen::Matrix<double, 4, 3> QuatDerivativeJacobianOmega(const Quat& q);

// Smallest rotation angle between two unit quaternions [rad], in [0, pi].
double QuatAngleBetween(const Quat& a, const Quat& b);

// Rotation vector (axis * angle) of a unit quaternion, angle in [0, pi].
Eigen::Vector3d QuatToRotationVector(const Quat& q);

}  // namespace rattle
