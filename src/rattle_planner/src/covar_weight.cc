#include "rattle_planner/covar_weight.h"

#include <cmath>

#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {

InfoWeights CovarWeight(const rattle::Theta& sigma, const CovarWeightSettings& s) {
  InfoWeights w;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(sigma(i)) || sigma(i) <= 0.0 || sigma(i) <= s.alpha * s.sigma_floor(i)) continue;
    w.gamma(i) = s.gamma0(i) * std::exp(-s.beta * s.sigma_floor(i) / sigma(i));
    w.active(i) = w.gamma(i) > 0.0;
  }
  return w;
}

}  // namespace rattle_planner
