// Asserts that the generated C++ types carry Astrobee's ROS 1 MD5 sums, so that bags and nodes
// interoperate with the real flight software.
#include <ff_msgs/ControlState.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/Fault.h>
#include <ff_msgs/FaultData.h>
#include <ff_msgs/FlightMode.h>
#include <ff_msgs/Heartbeat.h>
#include <ff_msgs/MotionState.h>
#include <ff_msgs/SetInertia.h>
#include <gtest/gtest.h>

#include <string>

namespace {

template <typename Msg>
std::string Md5() {
  return ros::message_traits::MD5Sum<Msg>::value();
}

TEST(FfMsgsMd5, FamCommandMatchesAstrobee) {
  EXPECT_EQ(Md5<ff_msgs::FamCommand>(), "baf174131dee1a8b03d9d5feac8aa809");
}

TEST(FfMsgsMd5, EkfStateMatchesAstrobee) { EXPECT_EQ(Md5<ff_msgs::EkfState>(), "543b97822b033d7199b506ad4005f134"); }

TEST(FfMsgsMd5, ControlStateMatchesAstrobee) {
  EXPECT_EQ(Md5<ff_msgs::ControlState>(), "dd5e748762051ecb9ebb52fd483eda70");
}

// MD5 sums of FSW's definitions (nasa/astrobee communications/ff_msgs), computed by genmsg from FSW's
// text; FlightMode's and Fault's also appear in FSW's generated code.
TEST(FfMsgsMd5, FlightModeMatchesAstrobee) {
  EXPECT_EQ(Md5<ff_msgs::FlightMode>(), "0bb389101a5f30087bd644e6596d8e8e");
}
TEST(FfMsgsMd5, FaultMatchesAstrobee) { EXPECT_EQ(Md5<ff_msgs::Fault>(), "67f951d3568a6651a818ff487dcc2650"); }
TEST(FfMsgsMd5, FaultDataMatchesAstrobee) { EXPECT_EQ(Md5<ff_msgs::FaultData>(), "632c6de83aa53364cbd36514ffa5c853"); }
TEST(FfMsgsMd5, HeartbeatMatchesAstrobee) { EXPECT_EQ(Md5<ff_msgs::Heartbeat>(), "00da4d5a529de9d778f78787c87e306c"); }
// FSW's MotionState.msg at nasa/astrobee 5b52aa3d (the version with fsm_event / fsm_state).
TEST(FfMsgsMd5, MotionStateMatchesAstrobee) {
  EXPECT_EQ(Md5<ff_msgs::MotionState>(), "621f6b00006846cfd8ab0d6df0cc610a");
}
TEST(FfMsgsMd5, SetInertiaMatchesAstrobee) {
  EXPECT_EQ(ros::service_traits::MD5Sum<ff_msgs::SetInertia>::value(), "bed413bb59ac0b22ecff0ffcb6e7dcc2");
}

TEST(FfMsgsConstants, FlightModeSpeeds) {
  EXPECT_EQ(ff_msgs::FlightMode::SPEED_OFF, 0);
  EXPECT_EQ(ff_msgs::FlightMode::SPEED_QUIET, 1);
  EXPECT_EQ(ff_msgs::FlightMode::SPEED_NOMINAL, 2);
  EXPECT_EQ(ff_msgs::FlightMode::SPEED_AGGRESSIVE, 3);
}

TEST(FfMsgsConstants, EkfStateConstants) {
  EXPECT_EQ(ff_msgs::EkfState::CONFIDENCE_GOOD, 0);
  EXPECT_EQ(ff_msgs::EkfState::CONFIDENCE_POOR, 1);
  EXPECT_EQ(ff_msgs::EkfState::CONFIDENCE_LOST, 2);
  EXPECT_EQ(ff_msgs::EkfState::STATUS_INVALID, 255);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
