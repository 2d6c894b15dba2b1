#pragma once
// COVARWEIGHT's settings (paper Fig. 4): Gamma_0, alpha, beta and the noise floors. They belong to
// both the scenario's `rattle:` block and the local planner's parameters, so they live here, once,
// with the tuned values as defaults (docs/running.md, "Tuning Γ₀, α, β").

#include "rattle_core/rigid_body_model.h"
#include "rattle_core/settings_table.h"

namespace rattle {

struct InfoWeightSettings {
  // Gamma_0 for (m, Ixx, Iyy, Izz). Izz gets four times the other inertias (and a lower floor): even a
  // plain plan learns Izz from its final 90 deg yaw, and weaker weights shut off before the informative
  // runs pulled ahead (docs/running.md, "Tuning").
  Theta gamma0 = Theta(50, 20, 20, 80);
  double alpha = 2.2;  // shut-off tolerance above the floor: Gamma_i = 0 once sigma_i <= alpha sigma_floor_i
  double beta = 2.0;   // decay rate of Gamma as sigma approaches the floor (5 in the paper; 2 keeps exciting longer)
  // Noise floors sigma_n [kg, kg m^2 x3]: the precision the weighting aims for (shut-off alpha x floor:
  // 6.6e-5 kg m^2 for Ixx, Iyy; 4.0e-5 for Izz, where the informative runs ended at 6e-5 with 3e-5).
  Theta sigma_floor = Theta(0.03, 3e-5, 3e-5, 1.8e-5);
};

// The keys gamma0, alpha, beta, sigma_floor bound to `s`.
void DescribeInfoWeights(InfoWeightSettings* s, SettingsTable* table);

}  // namespace rattle
