#pragma once
// Fixed-step classical Runge-Kutta (RK4) integration with a zero-order-hold input.

#include "rattle_core/rigid_body_model.h"

namespace rattle {

// Generic RK4 step for x_dot = f(x); f takes and returns the same fixed-size vector type.
template <typename Vec, typename Func>
Vec Rk4(const Vec& x, double dt, const Func& f) {
  const Vec k1 = f(x);
  const Vec k2 = f(x + 0.5 * dt * k1);
  const Vec k3 = f(x + 0.5 * dt * k2);
  const Vec k4 = f(x + dt * k3);
  return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// One RK4 step of the 6-DOF model with input u held over dt; the quaternion is renormalised.
State Rk4Step(const State& x, const Input& u, const InertialParams& p, double dt);

}  // namespace rattle
