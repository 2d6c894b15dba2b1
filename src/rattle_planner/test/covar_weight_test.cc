// COVARWEIGHT (paper Fig. 4): shut-off below alpha sigma_floor, monotone in sigma, per-parameter.
#include "rattle_planner/covar_weight.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rattle_planner {
namespace {

TEST(CovarWeight, ZeroAtAndBelowAlphaTimesTheFloor) {
  const CovarWeightSettings s;
  for (int i = 0; i < 4; ++i) {
    rattle::Theta sigma = rattle::Theta(1, 1, 1, 1);
    sigma(i) = s.alpha * s.sigma_floor(i);
    InfoWeights w = CovarWeight(sigma, s);
    EXPECT_EQ(w.gamma(i), 0.0);
    EXPECT_FALSE(w.active(i));
    sigma(i) = 0.5 * s.alpha * s.sigma_floor(i);
    EXPECT_EQ(CovarWeight(sigma, s).gamma(i), 0.0);
    sigma(i) = 1.001 * s.alpha * s.sigma_floor(i);
    w = CovarWeight(sigma, s);
    EXPECT_GT(w.gamma(i), 0.0);
    EXPECT_TRUE(w.active(i));
    // Just above the shut-off the weight is gamma0 exp(-beta / alpha).
    EXPECT_NEAR(w.gamma(i), s.gamma0(i) * std::exp(-s.beta / (1.001 * s.alpha)), 1e-9 * s.gamma0(i));
  }
}

TEST(CovarWeight, MonotoneInSigmaAndBoundedByGamma0) {
  const CovarWeightSettings s;
  for (int i = 0; i < 4; ++i) {
    double previous = -1.0;
    for (double f = 2.3; f < 1e5; f *= 1.3) {
      rattle::Theta sigma = s.sigma_floor * f;
      const double g = CovarWeight(sigma, s).gamma(i);
      EXPECT_GT(g, previous) << "parameter " << i << " at " << f << " floors";
      EXPECT_LT(g, s.gamma0(i));
      previous = g;
    }
    EXPECT_GT(previous, 0.999 * s.gamma0(i));  // far above the floor: gamma0
  }
}

TEST(CovarWeight, EachParameterOnlyDependsOnItsOwnSigma) {
  const CovarWeightSettings s;
  const rattle::Theta base(1.0, 0.01, 0.01, 0.01);
  const InfoWeights w0 = CovarWeight(base, s);
  for (int i = 0; i < 4; ++i) {
    rattle::Theta sigma = base;
    sigma(i) = s.sigma_floor(i);  // below the shut-off
    const InfoWeights w = CovarWeight(sigma, s);
    for (int j = 0; j < 4; ++j) {
      if (j == i) {
        EXPECT_EQ(w.gamma(j), 0.0);
      } else {
        EXPECT_EQ(w.gamma(j), w0.gamma(j));
      }
    }
  }
}

TEST(CovarWeight, BadSigmaGivesNoWeight) {
  const CovarWeightSettings s;
  const InfoWeights w = CovarWeight(rattle::Theta(std::nan(""), -1.0, 0.0, 1.0), s);
  EXPECT_EQ(w.gamma(0), 0.0);
  EXPECT_EQ(w.gamma(1), 0.0);
  EXPECT_EQ(w.gamma(2), 0.0);
  EXPECT_GT(w.gamma(3), 0.0);
}

}  // namespace
}  // namespace rattle_planner
