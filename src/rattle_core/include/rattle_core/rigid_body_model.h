#pragma once
// 6-DOF rigid-body dynamics of a free-flyer whose body frame is not at the centre of mass
// (paper eq. 4), with parameters theta = [m, Ixx, Iyy, Izz] and a known CoM offset c.
//
// State x (13): r world position of the body origin CM_0 [m]; v its world-frame velocity [m/s];
//               q = [x y z w] attitude (world <- body); omega body angular rate [rad/s].
// Input u (6):  F body-frame force [N] through CM_0, tau body-frame torque about CM_0 [N m].
// Eq. 4 gives the inertial acceleration of CM_0 (body axes) a and the angular acceleration alpha:
//   alpha = I^-1 (tau - c x F - omega x I omega)
//   a     = F / m + c x alpha - omega x (omega x c)
// which is eq. 4's block system solved by elimination (I = I_CM, the inertia about the CoM).

#include <Eigen/Core>

namespace rattle {

constexpr int kStateDim = 13;
constexpr int kInputDim = 6;
constexpr int kParamDim = 4;

// Offsets of the blocks of the state vector.
constexpr int kPos = 0;
constexpr int kVel = 3;
constexpr int kQuat = 6;
constexpr int kOmega = 10;

using State = Eigen::Matrix<double, kStateDim, 1>;
using Input = Eigen::Matrix<double, kInputDim, 1>;
using Theta = Eigen::Matrix<double, kParamDim, 1>;

// Inertial parameters of the rigid body.
struct InertialParams {
  double mass = 9.583788668;                                                        // [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d(0.153427995, 0.14271405, 0.162302759);  // principal, about CoM [kg m^2]
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();                             // CoM in the body frame [m]

  // theta = [m, Ixx, Iyy, Izz].
  Theta ToTheta() const;
  // Parameters with theta replaced and the CoM offset kept.
  InertialParams WithTheta(const Theta& theta) const;
};

// Linear (inertial, body axes) and angular (body) accelerations of CM_0.
struct BodyAcceleration {
  Eigen::Vector3d linear;
  Eigen::Vector3d angular;
};

// Jacobians of the state derivative f(x, u, theta).
struct ModelJacobians {
  Eigen::Matrix<double, kStateDim, kStateDim> A;  // df/dx
  Eigen::Matrix<double, kStateDim, kInputDim> B;  // df/du
  Eigen::Matrix<double, kStateDim, kParamDim> G;  // df/dtheta
};

// Accelerations from eq. 4 for body rate omega and body wrench u.
BodyAcceleration ComputeBodyAcceleration(const Eigen::Vector3d& omega, const Input& u, const InertialParams& p);

// State derivative f(x, u, theta).
State StateDerivative(const State& x, const Input& u, const InertialParams& p);

// Analytic Jacobians of StateDerivative at (x, u, theta).
void LinearizeDynamics(const State& x, const Input& u, const InertialParams& p, ModelJacobians* jac);

// Jacobian of StateDerivative's velocity and rate rows in the CoM offset c, both body-frame accelerations:
// d alpha / d c = I^-1 [F]x, d a / d c = -[alpha]x + [c]x d alpha / d c - [omega]x^2 (the velocity row is R da/dc).
void LinearizeInComOffset(const Eigen::Vector3d& omega, const Input& u, const InertialParams& p, Eigen::Matrix3d* da_dc,
                          Eigen::Matrix3d* dalpha_dc);

// Kinetic energy 0.5 m |v_cm|^2 + 0.5 omega' I omega [J].
double KineticEnergy(const State& x, const InertialParams& p);

// Angular momentum about the centre of mass plus r_cm x m v_cm, world frame [kg m^2/s].
Eigen::Vector3d AngularMomentumWorld(const State& x, const InertialParams& p);

// Linear momentum m v_cm, world frame [kg m/s].
Eigen::Vector3d LinearMomentumWorld(const State& x, const InertialParams& p);

}  // namespace rattle
