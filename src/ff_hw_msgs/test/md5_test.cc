// The generated C++ types carry the ROS 1 MD5 sums of FSW's definitions (nasa/astrobee
// communications/ff_hw_msgs, computed by genmsg from FSW's text), so hw/pmc/* bags interoperate.
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcGoal.h>
#include <ff_hw_msgs/PmcState.h>
#include <ff_hw_msgs/PmcStatus.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <gtest/gtest.h>

#include <string>

namespace {

template <typename Msg>
std::string Md5() {
  return ros::message_traits::MD5Sum<Msg>::value();
}

TEST(FfHwMsgsMd5, PmcGoal) { EXPECT_EQ(Md5<ff_hw_msgs::PmcGoal>(), "c19a1008fd79430a6129101bd3d34531"); }
TEST(FfHwMsgsMd5, PmcCommand) { EXPECT_EQ(Md5<ff_hw_msgs::PmcCommand>(), "8083cc589ac2164cf53110420a56afbd"); }
TEST(FfHwMsgsMd5, PmcState) { EXPECT_EQ(Md5<ff_hw_msgs::PmcState>(), "f6e596d014574e933163c9257109f89e"); }
TEST(FfHwMsgsMd5, PmcStatus) { EXPECT_EQ(Md5<ff_hw_msgs::PmcStatus>(), "30bf7219ef968b9f13e6f6b33f65c20e"); }
TEST(FfHwMsgsMd5, PmcTelemetry) { EXPECT_EQ(Md5<ff_hw_msgs::PmcTelemetry>(), "a2c2effcfbf47c9a5536cf2c22e8acb6"); }

TEST(FfHwMsgsLayout, GoalHoldsSixNozzles) {
  ff_hw_msgs::PmcGoal goal;
  EXPECT_EQ(goal.nozzle_positions.size(), 6u);
  EXPECT_EQ(ff_hw_msgs::PmcState::READY, 3);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
