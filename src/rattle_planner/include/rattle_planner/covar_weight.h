#pragma once
// COVARWEIGHT (paper Fig. 4): information weights Gamma from the current standard deviations.
//   gamma_i = 0                                      if sigma_i <= alpha * sigma_floor_i
//   gamma_i = gamma0_i * exp(-beta * sigma_floor_i / sigma_i)   otherwise
// The paper prints exp(+beta sigma_floor / sigma), which grows as sigma falls; the reference code
// uses the minus sign, the form that decays toward the shut-off, and so do we.

#include <Eigen/Core>

#include "rattle_core/rigid_body_model.h"

namespace rattle_planner {

struct CovarWeightSettings {
  rattle::Theta gamma0 = rattle::Theta(50, 20, 20, 20);            // Gamma_0 for (m, Ixx, Iyy, Izz)
  double alpha = 2.2;                                              // shut-off tolerance above the floor
  double beta = 5.0;                                               // decay rate
  rattle::Theta sigma_floor = rattle::Theta(0.03, 1e-4, 1e-4, 1e-4);  // noise floors sigma_n

  void Validate() const;  // throws SettingsError
};

struct InfoWeights {
  rattle::Theta gamma = rattle::Theta::Zero();
  Eigen::Matrix<bool, 4, 1> active = Eigen::Matrix<bool, 4, 1>::Constant(false);
};

// Gamma for the standard deviations `sigma` (non-finite or non-positive sigma_i gives gamma_i = 0,
// inactive: nothing sensible to weight).
InfoWeights CovarWeight(const rattle::Theta& sigma, const CovarWeightSettings& settings);

}  // namespace rattle_planner
