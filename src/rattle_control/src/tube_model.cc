#include "rattle_control/tube_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rattle_control {

AxisModel DiscreteDoubleIntegrator(double mass, double h) {
  AxisModel m;
  m.A << 1.0, h, 0.0, 1.0;
  m.B << 0.5 * h * h / mass, h / mass;
  return m;
}

bool DiscreteLqr(const AxisModel& model, const Mat2& q, double r, Eigen::RowVector2d* k, int max_iterations) {
  const Mat2& a = model.A;
  const Vec2& b = model.B;
  Mat2 p = q;
  for (int it = 0; it < max_iterations; ++it) {
    const double s = r + b.dot(p * b);
    const Eigen::RowVector2d gain = (b.transpose() * p * a) / s;
    const Mat2 next = q + a.transpose() * p * a - a.transpose() * p * b * gain;
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());
    if (change <= 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff())) {
      *k = -(b.transpose() * p * a) / (r + b.dot(p * b));
      return true;
    }
  }
  *k = -(b.transpose() * p * a) / (r + b.dot(p * b));
  return false;
}

Vec2 DisturbanceBound(const DisturbanceSpec& spec) {
  const double h = spec.sample_time;
  const double m = spec.mass_estimate;
  const Vec2 b_unit(0.5 * h * h, h);  // B * mass
  Vec2 w = b_unit * (spec.force_noise / m);
  // Mass somewhere in the 95 % interval (floored to stay physical): B(m) u differs from B(m_hat) u.
  const double lo = std::max(0.05 * m, m - spec.percentile_z * spec.mass_sigma);
  const double hi = m + spec.percentile_z * spec.mass_sigma;
  const double inv_change = std::max(std::abs(1.0 / lo - 1.0 / m), std::abs(1.0 / hi - 1.0 / m));
  w += b_unit * (inv_change * spec.force_max);
  return w;
}

}  // namespace rattle_control
