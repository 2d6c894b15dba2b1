#pragma once
// The local planner's discrete model: the 6-DOF dynamics (paper eq. 4, CoM at the body origin)
// augmented with the forward sensitivities of the measured states to theta, one RK4 step over dt
// with the input held. Templated on the scalar so the step can be differentiated exactly by
// automatic differentiation.
//
// Input u (6): world-frame force F [N] and body torque tau [N m]. Planning the force in the world
// frame decouples translation from attitude (the body force is R(q)^T F); the plan reports both.
// Augmented state z (25):
//   [0..2] r, [3..5] v (world), [6..8] psi_v = dv/dm,
//   [9..12] q = [x y z w] (world <- body), [13..15] omega (body), [16..24] psi_w = d omega / d(Ixx, Iyy, Izz)
//   row-major (psi_w(i, j) = d omega_i / d I_j).
// The velocity and the rate are what the estimator measures, so the Fisher information uses them.

#include <Eigen/Core>
#include <cmath>

namespace rattle_planner {

constexpr int kZ = 25;
constexpr int kU = 6;
constexpr int kZr = 0, kZv = 3, kZpv = 6, kZq = 9, kZw = 13, kZpw = 16;

template <typename T>
using ZVec = Eigen::Matrix<T, kZ, 1>;
template <typename T>
using UVec = Eigen::Matrix<T, kU, 1>;

// The rotational part of z: [q (4), omega (3), psi_w (9)] = z[9 .. 24].
constexpr int kZrot = 16;
template <typename T>
using RotVec = Eigen::Matrix<T, kZrot, 1>;

// Continuous-time derivative of the rotational part for the body torque tau and principal inertia I.
template <typename T>
RotVec<T> RotationalDerivative(const RotVec<T>& z, const Eigen::Matrix<T, 3, 1>& tau, const Eigen::Vector3d& inertia) {
  RotVec<T> d;
  const T qx = z(0), qy = z(1), qz = z(2), qw = z(3);
  const T wx = z(4), wy = z(5), wz = z(6);
  // q_dot = 1/2 q (x) [omega; 0] (Hamilton, x y z w).
  d(0) = T(0.5) * (qw * wx + qy * wz - qz * wy);
  d(1) = T(0.5) * (qw * wy + qz * wx - qx * wz);
  d(2) = T(0.5) * (qw * wz + qx * wy - qy * wx);
  d(3) = T(-0.5) * (qx * wx + qy * wy + qz * wz);
  const double ix = inertia(0), iy = inertia(1), iz = inertia(2);
  // Euler's equations, omega_dot = I^-1 (tau - omega x I omega).
  const T fx = (tau(0) - T(iz - iy) * wy * wz) / T(ix);
  const T fy = (tau(1) - T(ix - iz) * wz * wx) / T(iy);
  const T fz = (tau(2) - T(iy - ix) * wx * wy) / T(iz);
  d(4) = fx;
  d(5) = fy;
  d(6) = fz;
  // Variational equation psi_dot = (df/d omega) psi + df/dI, psi row-major.
  Eigen::Matrix<T, 3, 3> a;
  a << T(0), -T((iz - iy) / ix) * wz, -T((iz - iy) / ix) * wy,  //
      -T((ix - iz) / iy) * wz, T(0), -T((ix - iz) / iy) * wx,   //
      -T((iy - ix) / iz) * wy, -T((iy - ix) / iz) * wx, T(0);
  Eigen::Matrix<T, 3, 3> g;
  g << -fx / T(ix), wy * wz / T(ix), -wy * wz / T(ix),  //
      -wz * wx / T(iy), -fy / T(iy), wz * wx / T(iy),   //
      wx * wy / T(iz), -wx * wy / T(iz), -fz / T(iz);
  Eigen::Matrix<T, 3, 3> psi;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) psi(i, j) = z(7 + 3 * i + j);
  }
  const Eigen::Matrix<T, 3, 3> psi_dot = a * psi + g;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) d(7 + 3 * i + j) = psi_dot(i, j);
  }
  return d;
}

// One RK4 step of the rotational part; the quaternion is renormalised (keeps it unit norm).
template <typename T>
RotVec<T> RotationalStep(const RotVec<T>& z, const Eigen::Matrix<T, 3, 1>& tau, const Eigen::Vector3d& inertia,
                         double dt) {
  const T h(dt);
  const RotVec<T> k1 = RotationalDerivative<T>(z, tau, inertia);
  const RotVec<T> k2 = RotationalDerivative<T>(z + (h * T(0.5)) * k1, tau, inertia);
  const RotVec<T> k3 = RotationalDerivative<T>(z + (h * T(0.5)) * k2, tau, inertia);
  const RotVec<T> k4 = RotationalDerivative<T>(z + h * k3, tau, inertia);
  RotVec<T> out = z + (h / T(6.0)) * (k1 + T(2.0) * k2 + T(2.0) * k3 + k4);
  using std::sqrt;
  const T n = sqrt(out(0) * out(0) + out(1) * out(1) + out(2) * out(2) + out(3) * out(3));
  for (int i = 0; i < 4; ++i) out(i) /= n;
  return out;
}

// One step of the augmented dynamics over dt with the input held: the translational part in closed
// form (RK4 integrates its constant acceleration exactly), the rotational part by RK4. `forget` (0 < f
// <= 1) scales the rate's sensitivities to the inertias after the step: exp(-dt / memory) gives them a
// fading memory, the sensitivity of a filter that remembers `memory` seconds (1: the sensitivity since
// the horizon's start).
template <typename T>
ZVec<T> AugmentedStep(const ZVec<T>& z, const UVec<T>& u, double m, const Eigen::Vector3d& inertia, double dt,
                      double forget = 1.0) {
  ZVec<T> out;
  for (int i = 0; i < 3; ++i) {
    out(kZr + i) = z(kZr + i) + z(kZv + i) * T(dt) + u(i) * T(0.5 * dt * dt / m);
    out(kZv + i) = z(kZv + i) + u(i) * T(dt / m);
    out(kZpv + i) = z(kZpv + i) - u(i) * T(dt / (m * m));
  }
  const RotVec<T> rot = RotationalStep<T>(z.template segment<kZrot>(kZq), u.template tail<3>(), inertia, dt);
  out.template segment<kZrot>(kZq) = rot;
  for (int j = 0; j < 9; ++j) out(kZpw + j) *= T(forget);
  return out;
}

// The translational blocks of the step's Jacobians (constant: the force is held over the step); the
// rotational blocks are left zero.
void TranslationalStepJacobians(double m, double dt, Eigen::Matrix<double, kZ, kZ>* a,
                                Eigen::Matrix<double, kZ, kU>* b);

// The step and its exact Jacobians A = dz'/dz (25 x 25) and B = dz'/du (25 x 6): the
// translational blocks in closed form, the rotational ones by carrying the tangent through the RK4 stages.
void AugmentedStepJacobians(const ZVec<double>& z, const UVec<double>& u, double m, const Eigen::Vector3d& inertia,
                            double dt, ZVec<double>* next, Eigen::Matrix<double, kZ, kZ>* a,
                            Eigen::Matrix<double, kZ, kU>* b, double forget = 1.0);

}  // namespace rattle_planner
