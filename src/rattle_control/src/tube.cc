#include "rattle_control/tube.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace rattle_control {

Tube DesignTube(double mass, double sigma, const TubeSettings& settings) {
  Tube t;
  t.mass = mass;
  t.mass_sigma = sigma;
  const double h = settings.sample_time;
  const AxisModel model = DiscreteDoubleIntegrator(mass, h);
  Mat2 q = Mat2::Zero();
  q(0, 0) = settings.q_pos;
  q(1, 1) = settings.q_vel;
  if (!DiscreteLqr(model, q, settings.r, &t.k)) return t;
  const Mat2 a_k = model.A + model.B * t.k;
  const Vec2 k = t.k.transpose();

  DisturbanceSpec spec;
  spec.mass_estimate = mass;
  spec.mass_sigma = sigma;
  spec.sample_time = h;
  double m_lo, m_hi;
  MassInterval(mass, sigma, spec.percentile_z, &m_lo, &m_hi);
  t.robustly_stable = true;
  for (const double m : {m_lo, m_hi}) {
    const AxisModel end = DiscreteDoubleIntegrator(m, h);
    t.robustly_stable &= (end.A + end.B * t.k).eigenvalues().cwiseAbs().maxCoeff() < 1.0;
  }

  // Deterministic part, linear in the nominal force bound v_max: Z_det = Z_0 (+) v_max Z_1.
  spec.force_error = settings.force_error;
  spec.nominal_force = 0.0;
  const MrpiResult z0 = ComputeMrpi(a_k, DisturbanceBound(spec), settings.mrpi);
  spec.force_error = 0.0;
  spec.nominal_force = 1.0;
  const Vec2 w1 = DisturbanceBound(spec);
  const MrpiResult z1 = ComputeMrpi(a_k, w1, settings.mrpi);
  if (!z0.ok || !z1.ok) return t;

  // Stochastic part: the uniform force disturbance (variance b^2 / 3), the white navigation noise
  // through K, and the bias's increments, all through B at the lowest mass of the interval.
  const NavErrorSpec& nav = settings.nav;
  const Vec2 b_lo(0.5 * h * h / m_lo, h / m_lo);
  const Vec2 noise_var(nav.sigma_position * nav.sigma_position, nav.sigma_velocity * nav.sigma_velocity);
  const double k_noise = k(0) * k(0) * noise_var(0) + k(1) * k(1) * noise_var(1);  // var(K eta)
  Mat2 qs = b_lo * b_lo.transpose() * (settings.force_noise * settings.force_noise / 3.0 + k_noise);
  qs(0, 0) += nav.position_bias * nav.position_bias * (1.0 - std::exp(-2.0 * h / nav.bias_time_constant));
  t.covariance = StationaryCovariance(a_k, qs);
  t.control_sigma = std::sqrt(std::max(0.0, k.dot(t.covariance * k) + k_noise));
  const double c = settings.confidence;

  // The largest nominal force whose applied force v + K e_hat stays within force_max.
  const double h0 = z0.set.Support(k), h1 = z1.set.Support(k);
  const double limit = (settings.force_max - h0 - c * t.control_sigma) / (1.0 + h1);
  t.u_nominal = std::max(0.0, limit * (1.0 - settings.nominal_margin));
  const Zonotope2 z_det = z0.set.Plus(z1.set.Scaled(t.u_nominal));
  t.mrpi = z1;
  t.mrpi.set = z_det;
  t.w_max = DisturbanceBound([&] {
    DisturbanceSpec s = spec;
    s.force_error = settings.force_error;
    s.nominal_force = t.u_nominal;
    return s;
  }());
  t.u_tightened = settings.force_max - z_det.Support(k) - c * t.control_sigma;

  t.z_f = z_det.Plus(Zonotope2(EllipseGenerators(t.covariance, c)));
  const Zonotope2& z_f = t.z_f;
  const double a_max = settings.force_max / m_lo;
  const Vec2 nav_box(c * nav.position_bias + settings.speed_limit * nav.latency, a_max * nav.latency);
  t.z = z_f.Plus(Zonotope2::Box(nav_box));
  t.z_measured = z_f.Plus(Zonotope2::Box(c * noise_var.cwiseSqrt()));
  // Build Z_meas's half-spaces here (the controller checks it every tick; built lazily, the first check
  // after a redesign took up to 18 ms on the control thread).
  t.z_measured.Contains(Vec2::Zero());
  t.z_max = t.z.BoxBounds();
  t.z_measured_max = t.z_measured.BoxBounds();
  t.z_box_position = z_det.Support(Vec2::UnitX());
  t.z_round_position = t.z_max(0) - t.z_box_position;
  t.ok = limit > 0.0 && t.u_nominal > 0.0;
  return t;
}

}  // namespace rattle_control
