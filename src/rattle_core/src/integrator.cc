#include "rattle_core/integrator.h"

#include "rattle_core/quaternion.h"

namespace rattle {

State Rk4Step(const State& x, const Input& u, const InertialParams& p, double dt) {
  State next = Rk4(x, dt, [&u, &p](const State& s) { return StateDerivative(s, u, p); });
  next.segment<4>(kQuat) = QuatNormalized(next.segment<4>(kQuat));
  return next;
}

}  // namespace rattle
