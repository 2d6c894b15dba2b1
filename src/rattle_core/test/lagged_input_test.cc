// Deterministic mode's rule for another component's input: it takes effect at the first update stamped at
// least the lag after it, whenever it arrived; one that arrives after that update was handled is counted.
#include "rattle_core/lagged_input.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

TEST(LaggedInput, TakesEffectAtTheFirstUpdateALagAfterItsStamp) {
  rattle::LaggedInput<int> in(0.1);
  std::vector<int> applied;
  const auto apply = [&](int v) { applied.push_back(v); };
  in.Push(1.0, 7);
  EXPECT_EQ(in.ApplyDue(1.016, apply), 0);
  EXPECT_EQ(in.ApplyDue(1.096, apply), 0);
  in.Push(1.05, 8);
  EXPECT_EQ(in.ApplyDue(1.112, apply), 1);  // 7 only: 8 is due at 1.15
  EXPECT_EQ(applied, std::vector<int>{7});
  EXPECT_EQ(in.ApplyDue(1.16, apply), 1);
  EXPECT_EQ(applied, (std::vector<int>{7, 8}));
  EXPECT_TRUE(in.empty());
  EXPECT_EQ(in.late(), 0u);
}

TEST(LaggedInput, NextUpdateMeansTheUpdateAfterTheStamp) {
  rattle::LaggedInput<int> in(rattle::kNextUpdate);
  int n = 0;
  in.Push(2.0, 1);
  EXPECT_EQ(in.ApplyDue(2.0, [&](int) { ++n; }), 0);  // the update it was sent while answering
  EXPECT_EQ(in.ApplyDue(2.016, [&](int) { ++n; }), 1);
  EXPECT_EQ(n, 1);
}

TEST(LaggedInput, AnInputDueAtAnUpdateAlreadyHandledIsLate) {
  rattle::LaggedInput<int> in(rattle::kNextUpdate);
  int n = 0;
  EXPECT_EQ(in.ApplyDue(3.016, [&](int) { ++n; }), 0);
  in.Push(3.016, 1);  // sent while answering 3.016: due at the next update, not late
  EXPECT_EQ(in.late(), 0u);
  in.Push(3.0, 2);  // was due at 3.016, which is handled: late, applied at the next update
  EXPECT_EQ(in.late(), 1u);
  EXPECT_EQ(in.ApplyDue(3.032, [&](int) { ++n; }), 2);
  EXPECT_EQ(n, 2);
}

}  // namespace
