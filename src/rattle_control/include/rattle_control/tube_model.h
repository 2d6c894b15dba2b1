#pragma once
// Translational model of the tube MPC (paper section III-C): per world axis a double integrator
// x = [p, v] driven by the force u with the current mass estimate, sampled at the ancillary rate.
// The three axes are decoupled, so the ancillary gain, the disturbance box and the invariant set
// are computed per axis in 2-D and combined as products.

#include <Eigen/Core>

namespace rattle_control {

using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;

struct AxisModel {
  Mat2 A = Mat2::Identity();  // x_{k+1} = A x_k + B u_k
  Vec2 B = Vec2::Zero();
};

// Zero-order-hold discretisation of p'' = u / mass with sample time h.
AxisModel DiscreteDoubleIntegrator(double mass, double h);

// Infinite-horizon discrete LQR gain (u = K x, so A + B K is stable) by Riccati iteration.
// Returns false if it did not converge in `max_iterations`.
bool DiscreteLqr(const AxisModel& model, const Mat2& q, double r, Eigen::RowVector2d* k, int max_iterations = 100000);

// Inputs of the disturbance bound (paper eq. 8).
struct DisturbanceSpec {
  double mass_estimate = 9.58;    // [kg]
  double mass_sigma = 0.0;        // [kg]
  double force_noise = 0.002;     // bound of the unmodelled force disturbance per axis [N]
  double force_max = 0.15;        // largest force the controller applies per axis [N]
  double sample_time = 0.016;     // [s]
  double percentile_z = 1.959964; // 95th percentile of the two-sided normal
};

// Box half-widths w_max = [w_p, w_v] of W per axis: the process noise through B(m_hat), plus the
// largest change of B u over the 95 % interval of the mass for |u| <= force_max.
Vec2 DisturbanceBound(const DisturbanceSpec& spec);

}  // namespace rattle_control
