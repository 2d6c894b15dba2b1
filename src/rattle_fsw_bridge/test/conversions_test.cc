// Message conversions of the bridge (no master).
#include "rattle_fsw_bridge/conversions.h"

#include <ff_msgs/MotionState.h>
#include <gtest/gtest.h>

#include <vector>

namespace rattle_fsw_bridge {
namespace {

TEST(Conversions, PmcCommandNeedsTwoGoals) {
  ff_hw_msgs::PmcCommand msg;
  NozzleCommand c;
  std::string reason;
  EXPECT_FALSE(NozzleCommandFromMsg(msg, &c, &reason));
  EXPECT_NE(reason.find("2 goals"), std::string::npos);
  msg.goals.resize(2);
  msg.goals[0].motor_speed = 200;
  msg.goals[1].nozzle_positions[5] = 77;
  ASSERT_TRUE(NozzleCommandFromMsg(msg, &c, &reason));
  EXPECT_EQ(c.motor_speed[0], 200);
  EXPECT_EQ(c.nozzle_positions(11), 77.0);
}

// mob/state read as bytes: the state after the header, whatever FSW's version of the message.
TEST(Conversions, MotionStateFromBytesReadsTheState) {
  ff_msgs::MotionState msg;
  msg.header.frame_id = "body";
  msg.state = ff_msgs::MotionState::STOPPING;
  msg.fsm_event = "GOAL_STOP";
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(msg));
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, msg);
  int state = -1;
  ASSERT_TRUE(MotionStateFromBytes(bytes.data(), bytes.size(), &state));
  EXPECT_EQ(state, ff_msgs::MotionState::STOPPING);
  EXPECT_FALSE(MotionStateFromBytes(bytes.data(), 17, &state));  // cut inside the frame id
}

TEST(Conversions, MergeKeepsFswCentreOfMass) {
  geometry_msgs::InertiaStamped est, fsw, merged;
  est.inertia.m = 12.0;
  est.inertia.ixx = 0.2;
  est.inertia.iyy = 0.18;
  est.inertia.izz = 0.21;
  est.inertia.com.x = 0.0;  // the estimator does not learn it
  fsw.inertia.m = 9.58;
  fsw.inertia.com.x = 0.0037;
  fsw.inertia.com.z = -0.0025;
  fsw.header.frame_id = "body";
  std::string reason;
  ASSERT_TRUE(MergeInertia(est, fsw, &merged, &reason)) << reason;
  EXPECT_EQ(merged.inertia.m, 12.0);
  EXPECT_EQ(merged.inertia.iyy, 0.18);
  EXPECT_EQ(merged.inertia.com.x, 0.0037);
  EXPECT_EQ(merged.inertia.com.z, -0.0025);
  EXPECT_EQ(merged.header.frame_id, "body");
  est.inertia.izz = 1.0;  // violates Izz <= Ixx + Iyy
  EXPECT_FALSE(MergeInertia(est, fsw, &merged, &reason));
  EXPECT_NE(reason.find("physical"), std::string::npos);
  est.inertia.m = NAN;
  EXPECT_FALSE(MergeInertia(est, fsw, &merged, &reason));
}

}  // namespace
}  // namespace rattle_fsw_bridge
