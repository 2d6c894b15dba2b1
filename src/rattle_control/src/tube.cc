#include "rattle_control/tube.h"

namespace rattle_control {

Tube DesignTube(double mass, double sigma, const TubeSettings& settings) {
  Tube t;
  t.mass = mass;
  t.mass_sigma = sigma;
  const AxisModel model = DiscreteDoubleIntegrator(mass, settings.sample_time);
  Mat2 q = Mat2::Zero();
  q(0, 0) = settings.q_pos;
  q(1, 1) = settings.q_vel;
  if (!DiscreteLqr(model, q, settings.r, &t.k)) return t;
  DisturbanceSpec spec;
  spec.mass_estimate = mass;
  spec.mass_sigma = sigma;
  spec.force_noise = settings.force_noise;
  spec.force_max = settings.force_max;
  spec.sample_time = settings.sample_time;
  t.w_max = DisturbanceBound(spec);
  const Mat2 a_k = model.A + model.B * t.k;
  t.mrpi = ComputeMrpi(a_k, t.w_max, settings.mrpi);
  if (!t.mrpi.ok) return t;
  t.z_max = t.mrpi.set.BoxBounds();
  t.u_tightened = settings.force_max - t.mrpi.set.Support(t.k.transpose());
  t.ok = true;
  return t;
}

}  // namespace rattle_control
