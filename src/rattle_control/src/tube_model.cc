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

void MassInterval(double mass, double sigma, double percentile_z, double* lo, double* hi) {
  *lo = std::max(0.05 * mass, mass - percentile_z * sigma);
  *hi = mass + percentile_z * sigma;
}

Vec2 DisturbanceBound(const DisturbanceSpec& spec) {
  const double h = spec.sample_time;
  const double m = spec.mass_estimate;
  const Vec2 b_unit(0.5 * h * h, h);  // B * mass
  double lo, hi;
  MassInterval(m, spec.mass_sigma, spec.percentile_z, &lo, &hi);
  // Mass somewhere in the interval: B(m) v differs from B(m_hat) v.
  const double inv_change = std::max(std::abs(1.0 / lo - 1.0 / m), std::abs(1.0 / hi - 1.0 / m));
  return b_unit * (spec.force_error / lo + inv_change * spec.nominal_force);
}

std::vector<Vec2> EllipseGenerators(const Mat2& cov, double c, int n) {
  std::vector<Vec2> out;
  if (!(cov.trace() > 0.0) || !(c > 0.0) || n < 2) return out;
  const Eigen::LLT<Mat2> llt(cov + Mat2::Identity() * 1e-30);
  const Mat2 l = llt.matrixL();
  // Unit segments at angles k pi / n sum to a regular 2n-gon of edge 2, whose inradius (its smallest
  // support over directions) is cot(pi / 2n); scaled so that it reaches c.
  const double inradius = 1.0 / std::tan(M_PI / (2.0 * n));
  const double length = c / inradius * (1.0 + 1e-9);
  for (int k = 0; k < n; ++k) {
    out.push_back(l * Vec2(std::cos(k * M_PI / n), std::sin(k * M_PI / n)) * length);
  }
  return out;
}

}  // namespace rattle_control
