#pragma once
// Translational model of the tube MPC (paper section III-C): per world axis a double integrator
// x = [p, v] driven by the force u with the current mass estimate, sampled at the ancillary rate.
// The three axes are decoupled, so the ancillary gain, the disturbance box and the invariant set
// are computed per axis in 2-D and combined as products.

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace rattle_control {

using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;
using Mat3 = Eigen::Matrix3d;

struct AxisModel {
  Mat2 A = Mat2::Identity();  // x_{k+1} = A x_k + B u_k
  Vec2 B = Vec2::Zero();
};

// Zero-order-hold discretisation of p'' = u / mass with sample time h.
AxisModel DiscreteDoubleIntegrator(double mass, double h);

// Infinite-horizon discrete LQR gain (u = K x, so A + B K is stable) by Riccati iteration.
// Returns false if it did not converge in `max_iterations`.
bool DiscreteLqr(const AxisModel& model, const Mat2& q, double r, Eigen::RowVector2d* k, int max_iterations = 100000);

// Inputs of the deterministic disturbance bound (paper eq. 8).
struct DisturbanceSpec {
  double mass_estimate = 9.58;     // [kg]
  double mass_sigma = 0.0;         // [kg]
  double force_error = 0.0;        // bound of the bounded force error per axis [N]
  double nominal_force = 0.15;     // bound of the nominal force |v| per axis [N]
  double sample_time = 0.016;      // [s]
  double percentile_z = 1.959964;  // 95th percentile of the two-sided normal
};

// The 95 % interval of the mass (floored at 5 % of the estimate to stay physical).
void MassInterval(double mass, double sigma, double percentile_z, double* lo, double* hi);

// Box half-widths w_max = [w_p, w_v] of W per axis: the bounded force error through B at the lowest
// mass of the interval, plus the largest change of B v over the interval for |v| <= nominal_force.
Vec2 DisturbanceBound(const DisturbanceSpec& spec);

// Stationary covariance S = a S a' + q of a stable a (doubling: exact to rounding in ~40 squarings).
template <typename M>
M StationaryCovariance(const M& a, const M& q) {
  M s = q, power = a;
  for (int i = 0; i < 60; ++i) {
    const M next = s + power * s * power.transpose();
    power = power * power;
    const double change = (next - s).cwiseAbs().maxCoeff();
    s = 0.5 * (next + next.transpose());
    if (change <= 1e-15 * std::max(1e-300, s.cwiseAbs().maxCoeff())) break;
  }
  return s;
}

// Generators of a zonotope (a regular 2n-gon mapped by chol(cov)) that contains the ellipse
// {e : e' cov^-1 e <= c^2}; empty for a zero covariance.
std::vector<Vec2> EllipseGenerators(const Mat2& cov, double c, int n = 8);

}  // namespace rattle_control
