// Asserts that the generated C++ types carry Astrobee's ROS 1 MD5 sums, so that bags and nodes
// interoperate with the real flight software.
#include <gtest/gtest.h>

#include <ff_msgs/ControlState.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>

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
