// ComponentInputs: on arrival in paced runs, at the stamp plus the lag in deterministic mode, channels in
// the order they were added, late inputs counted over every channel.
#include "rattle_core/component_inputs.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rattle {
namespace {

TEST(ComponentInputs, PacedAppliesOnArrival) {
  ComponentInputs inputs(false);
  std::vector<int> got;
  double at = -1.0;
  auto* ch = inputs.Add<int>([&](const int& v, double t) {
    got.push_back(v);
    at = t;
  });
  ch->Receive(5.0, 1);
  EXPECT_EQ(got, std::vector<int>{1});
  EXPECT_DOUBLE_EQ(at, 5.0);  // its own stamp
  inputs.OnUpdate(10.0);      // nothing queued
  EXPECT_EQ(got, std::vector<int>{1});
  EXPECT_EQ(ch->pending(), 0u);
}

TEST(ComponentInputs, DeterministicAppliesAtTheStampPlusTheLagInChannelOrder) {
  ComponentInputs inputs(true);
  std::vector<std::string> got;
  double at = -1.0;
  auto* a = inputs.Add<int>([&](const int& v, double) { got.push_back("a" + std::to_string(v)); });
  auto* b = inputs.Add<int>(
      [&](const int& v, double t) {
        got.push_back("b" + std::to_string(v));
        at = t;
      },
      kNextUpdate);
  b->Receive(1.0, 1);  // received first, applied after a's: channel order
  a->Receive(1.0, 1);
  a->Receive(1.05, 2);
  EXPECT_TRUE(got.empty());
  inputs.OnUpdate(1.0);  // b's is stamped with this update: due at the next one
  EXPECT_TRUE(got.empty());
  inputs.OnUpdate(1.016);
  EXPECT_EQ(got, std::vector<std::string>{"b1"});
  EXPECT_DOUBLE_EQ(at, 1.016);  // the update's
  inputs.OnUpdate(1.1);         // a1 due (1.0 + 0.1), a2 not yet
  EXPECT_EQ(got, (std::vector<std::string>{"b1", "a1"}));
  inputs.OnUpdate(1.16);
  EXPECT_EQ(got, (std::vector<std::string>{"b1", "a1", "a2"}));
  EXPECT_EQ(inputs.late(), 0u);
  // An input due at an update already handled is late (counted) and applied at the next.
  a->Receive(1.0, 3);
  EXPECT_EQ(inputs.late(), 1u);
  inputs.OnUpdate(1.176);
  EXPECT_EQ(got.back(), "a3");
}

}  // namespace
}  // namespace rattle
