#include "rattle_control/tube.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rattle_control {

namespace {

// The factor by which covariance `inner` must grow for its ellipse to contain `outer`'s (>= 1).
double GrowthToContain(const Mat2& outer, const Mat2& inner) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat2> solver(outer, inner + Mat2::Identity() * 1e-30,
                                                              Eigen::EigenvaluesOnly);
  return std::max(1.0, solver.eigenvalues().maxCoeff());
}

}  // namespace

double BiasExceedanceRate(double u, double time_constant) {
  const double tail = 0.5 * std::erfc(u / std::sqrt(2.0));
  return 6.0 * u * u * tail / time_constant;
}

double BiasConfidence(double time_constant, double interval, double floor) {
  if (!(time_constant > 0.0) || !(interval > 0.0)) return floor;
  const double target = 1.0 / interval;
  if (BiasExceedanceRate(std::max(floor, 1.0), time_constant) <= target) return floor;
  double lo = std::max(floor, 1.0), hi = 12.0;  // the rate falls with u above 1
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (BiasExceedanceRate(mid, time_constant) > target ? lo : hi) = mid;
  }
  return hi;
}

Tube DesignTube(double mass, double sigma, const TubeSettings& settings) {
  // The ancillary gain is chosen, not fixed: softer gains follow the navigation bias's wander less and
  // spend less force on it (at the 2 cm default and a known mass, r = 0.1 left the nominal 0.009 N of a
  // 0.066 N box, r = 1 leaves 0.040 N with a Z 1 mm smaller), but the mass term grows with softness while
  // the mass is uncertain, and a grasp (a mass the tube did not know) pushes a softer loop further: with
  // r up to 10 iss_payload's true error left Z on 31 ticks after its 4 kg grasp, with r up to 1 on none.
  // Among the candidates whose Z is within z_tolerance of the smallest, the one leaving the most force.
  const int count = std::min(std::max(1, settings.gain_candidates), 16);
  std::vector<Tube> tubes(count);
  double z_min = INFINITY;
  for (int i = 0; i < count; ++i) {
    const double r = count == 1
                         ? settings.r
                         : settings.r * std::pow(std::max(settings.r_max / settings.r, 1.0), double(i) / (count - 1));
    tubes[i] = DesignTubeWithGain(mass, sigma, settings, r);
    if (tubes[i].ok && tubes[i].robustly_stable) z_min = std::min(z_min, tubes[i].z_max(0));
  }
  int chosen = -1;
  for (int i = 0; i < count; ++i) {
    const Tube& t = tubes[i];
    if (!t.ok || !t.robustly_stable || t.z_max(0) > z_min + settings.z_tolerance) continue;
    if (chosen < 0 || t.u_nominal > tubes[chosen].u_nominal) chosen = i;
  }
  if (chosen < 0) return tubes[0];  // none feasible: the stiffest gain's tube says why
  return tubes[chosen];
}

Tube DesignTubeWithGain(double mass, double sigma, const TubeSettings& settings, double r) {
  Tube t;
  t.mass = mass;
  t.mass_sigma = sigma;
  t.r = r;
  const double h = settings.sample_time;
  const AxisModel model = DiscreteDoubleIntegrator(mass, h);
  Mat2 q = Mat2::Zero();
  q(0, 0) = settings.q_pos;
  q(1, 1) = settings.q_vel;
  if (!DiscreteLqr(model, q, r, &t.k)) return t;
  const Mat2 a_k = model.A + model.B * t.k;
  const Vec2 k = t.k.transpose();

  DisturbanceSpec spec;
  spec.mass_estimate = mass;
  spec.mass_sigma = sigma;
  spec.sample_time = h;
  double m_lo, m_hi;
  MassInterval(mass, sigma, spec.percentile_z, &m_lo, &m_hi);
  // A + B(m) K stable at a mass m of the interval.
  auto stable = [&](double m) {
    const AxisModel plant = DiscreteDoubleIntegrator(m, h);
    return (plant.A + plant.B * t.k).eigenvalues().cwiseAbs().maxCoeff() < 1.0;
  };
  const bool stable_lo = stable(m_lo), stable_hi = stable(m_hi);
  t.robustly_stable = stable_lo && stable_hi;

  // Deterministic part, linear in the nominal force bound v_max: Z_det = Z_0 (+) v_max Z_1.
  spec.force_error = settings.force_error;
  spec.nominal_force = 0.0;
  const MrpiResult z0 = ComputeMrpi(a_k, DisturbanceBound(spec), settings.mrpi);
  spec.force_error = 0.0;
  spec.nominal_force = 1.0;
  const Vec2 w1 = DisturbanceBound(spec);
  const MrpiResult z1 = ComputeMrpi(a_k, w1, settings.mrpi);
  if (!z0.ok || !z1.ok) return t;

  // Stochastic part, with the bias as a state of its own. The controller acts on x_hat = x + b + eta, so
  // the true error e = x - z_bar and the bias b evolve together (plant mass m):
  //   [e; b]+ = [A + B(m) K, B(m) k_p; 0, rho] [e; b] + [B(m) (K eta + d); w_b],  rho = exp(-h / tau),
  // d the uniform force disturbance (variance b^2 / 3), w_b the bias's white increment. The loop follows
  // the bias (e -> -b at low frequency), so the true error's covariance holds the bias once, not as a
  // box c sigma_b added to an ellipse that also carries its increments (that counted it ~1.4 times:
  // Z's position bound 0.107 m at the 2 cm default bias, now ~0.08 m). Its stationary covariance at the
  // estimate and at both ends of the mass's interval (where stable), the first scaled to contain the others.
  const NavErrorSpec& nav = settings.nav;
  const Vec2 noise_var(nav.sigma_position * nav.sigma_position, nav.sigma_velocity * nav.sigma_velocity);
  const double k_noise = k(0) * k(0) * noise_var(0) + k(1) * k(1) * noise_var(1);  // var(K eta)
  const double rho = std::exp(-h / nav.bias_time_constant);
  const double white_var = settings.force_noise * settings.force_noise / 3.0 + k_noise;
  // The white terms at c per tick; the bias, whose samples are ~tau apart, at the c_b for which it leaves
  // its bound once per bias_exceedance_hours of flight (BiasConfidence): its variance is scaled by
  // (c_b / c)^2 below, so the covariances here hold each part at its own confidence under one ellipse at c.
  const double c = settings.confidence;
  t.bias_confidence = BiasConfidence(nav.bias_time_constant, 3600.0 * settings.bias_exceedance_hours, c);
  const double bias_scale = (t.bias_confidence / c) * (t.bias_confidence / c);
  const double bias_var = bias_scale * nav.position_bias * nav.position_bias * (1.0 - rho * rho);
  auto joint = [&](double m, double white, double bias) {
    const AxisModel plant = DiscreteDoubleIntegrator(m, h);
    Mat3 a = Mat3::Zero(), q = Mat3::Zero();
    a.topLeftCorner<2, 2>() = plant.A + plant.B * t.k;
    a.block<2, 1>(0, 2) = plant.B * k(0);
    a(2, 2) = rho;
    q.topLeftCorner<2, 2>() = plant.B * plant.B.transpose() * white;
    q(2, 2) = bias;
    return StationaryCovariance(a, q);
  };
  Eigen::Matrix<double, 2, 3> to_nav;  // e_f = e + [b; 0]: the error in the navigation frame
  to_nav << 1.0, 0.0, 1.0, 0.0, 1.0, 0.0;
  auto covariances = [&](double white, double bias, Mat2* s_true, Mat2* s_nav) {
    const Mat3 at_estimate = joint(mass, white, bias);
    *s_true = at_estimate.topLeftCorner<2, 2>();
    *s_nav = to_nav * at_estimate * to_nav.transpose();
    double grow_true = 1.0, grow_nav = 1.0;
    for (const auto& [m, stable_there] : {std::pair<double, bool>{m_lo, stable_lo}, {m_hi, stable_hi}}) {
      if (!stable_there) continue;
      const Mat3 other = joint(m, white, bias);
      const Mat2 other_true = other.topLeftCorner<2, 2>(), other_nav = to_nav * other * to_nav.transpose();
      grow_true = std::max(grow_true, GrowthToContain(other_true, *s_true));
      grow_nav = std::max(grow_nav, GrowthToContain(other_nav, *s_nav));
    }
    *s_true *= grow_true;
    *s_nav *= grow_nav;
  };
  Mat2 s_true, s_nav;
  covariances(white_var, bias_var, &s_true, &s_nav);
  // The navigation-frame error (what the controller measures, checked against Z_meas) keeps the
  // conservative form: the white terms through B at the lowest mass and the bias's increments as white
  // noise, 3-4 % above the joint system's (which is exact only for the modelled noise).
  {
    const Vec2 b_lo(0.5 * h * h / m_lo, h / m_lo);
    Mat2 qs = b_lo * b_lo.transpose() * white_var;
    qs(0, 0) += bias_var;
    const Mat2 conservative = StationaryCovariance(a_k, qs);
    s_nav = conservative * GrowthToContain(s_nav, conservative);
  }
  t.covariance = s_nav;
  t.true_covariance = s_true;
  t.control_sigma = std::sqrt(std::max(0.0, k.dot(t.covariance * k) + k_noise));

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
  const double a_max = settings.force_max / m_lo;
  const Vec2 latency_box(settings.speed_limit * nav.latency, a_max * nav.latency);  // the state's age
  t.z = z_det.Plus(Zonotope2(EllipseGenerators(s_true, c))).Plus(Zonotope2::Box(latency_box));
  t.z_measured = t.z_f.Plus(Zonotope2::Box(c * noise_var.cwiseSqrt()));
  // Build Z_meas's half-spaces here (the controller checks it every tick; built lazily, the first check
  // after a redesign took up to 18 ms on the control thread).
  t.z_measured.Contains(Vec2::Zero());
  t.z_max = t.z.BoxBounds();
  t.z_measured_max = t.z_measured.BoxBounds();
  t.z_box_position = z_det.Support(Vec2::UnitX());
  t.z_round_position = t.z_max(0) - t.z_box_position;
  t.z_round_perceived = t.z_f.BoxBounds()(0) - t.z_box_position + latency_box(0);
  // What Z's position bound is made of, each part alone.
  Mat2 white_true, bias_true, unused;
  covariances(white_var, 0.0, &white_true, &unused);
  covariances(0.0, bias_var, &bias_true, &unused);
  t.parts.force_error = z0.set.BoxBounds()(0);
  t.parts.mass = t.u_nominal * z1.set.BoxBounds()(0);
  t.parts.white = c * std::sqrt(white_true(0, 0));
  t.parts.bias = c * std::sqrt(bias_true(0, 0));
  t.parts.latency = latency_box(0);
  t.ok = limit > 0.0 && t.u_nominal > 0.0;
  return t;
}

}  // namespace rattle_control
