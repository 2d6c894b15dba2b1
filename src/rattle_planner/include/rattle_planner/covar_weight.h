#pragma once
// COVARWEIGHT (paper Fig. 4): information weights Gamma from the current standard deviations.
//   gamma_i = 0                                      if sigma_i <= alpha * sigma_floor_i
//   gamma_i = gamma0_i * exp(-beta * sigma_floor_i / sigma_i)   otherwise
// The paper prints exp(+beta sigma_floor / sigma), which grows as sigma falls; the reference code
// uses the minus sign, the form that decays toward the shut-off, and so do we.

#include <Eigen/Core>

#include "rattle_core/info_weight_settings.h"
#include "rattle_core/rigid_body_model.h"

namespace rattle_planner {

// Gamma_0, alpha, beta, sigma_floor: defined (with the tuned defaults) in rattle_core, because the
// scenario's `rattle:` block sets them too.
using CovarWeightSettings = rattle::InfoWeightSettings;

struct InfoWeights {
  rattle::Theta gamma = rattle::Theta::Zero();
  Eigen::Matrix<bool, 4, 1> active = Eigen::Matrix<bool, 4, 1>::Constant(false);
};

// Gamma for the standard deviations `sigma` (non-finite or non-positive sigma_i gives gamma_i = 0,
// inactive: nothing sensible to weight).
InfoWeights CovarWeight(const rattle::Theta& sigma, const CovarWeightSettings& settings);

}  // namespace rattle_planner
