#include "rattle_planner/covar_weight.h"

#include <cmath>

#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {

void CovarWeightSettings::Validate() const {
  if (!gamma0.allFinite() || (gamma0.array() < 0.0).any()) throw SettingsError("gamma0 must be >= 0");
  if (!std::isfinite(alpha) || alpha <= 0.0) throw SettingsError("alpha must be > 0");
  if (!std::isfinite(beta) || beta < 0.0) throw SettingsError("beta must be >= 0");
  if (!sigma_floor.allFinite() || (sigma_floor.array() <= 0.0).any()) throw SettingsError("sigma_floor must be > 0");
}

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
