// The FSW layers below RATTLE over real topics and services (rostest, real master, real nodelets):
//  - FSW's controller (Ctl), ON by default, holds the robot against a disturbance;
//  - after gnc/ctl/enable false, only an external gnc/ctl/command moves the robot;
//  - a new mob/flight_mode re-enables Ctl;
//  - in flight mode "off" no command moves the robot;
//  - commands stopping for longer than the PMC timeout stop the impellers.
#include <ff_hw_msgs/PmcCommand.h>
#include <ff_hw_msgs/PmcState.h>
#include <ff_hw_msgs/PmcTelemetry.h>
#include <ff_msgs/FamCommand.h>
#include <ff_msgs/FlightMode.h>
#include <geometry_msgs/InertiaStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/SetFlightMode.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>

namespace {

class World {
 public:
  explicit World(ros::NodeHandle& nh) {
    subs_.push_back(nh.subscribe("loc/truth/pose", 10, &World::OnPose, this));
    subs_.push_back(nh.subscribe("loc/truth/twist", 10, &World::OnTwist, this));
    subs_.push_back(nh.subscribe("hw/pmc/telemetry", 10, &World::OnTelemetry, this));
    subs_.push_back(nh.subscribe("hw/pmc/command", 10, &World::OnPmc, this));
    subs_.push_back(nh.subscribe("mob/flight_mode", 10, &World::OnMode, this));
    subs_.push_back(nh.subscribe("mob/inertia", 10, &World::OnInertia, this));
    subs_.push_back(nh.subscribe("gnc/ctl/command", 50, &World::OnCommand, this));
  }
  Eigen::Vector3d position() {
    std::lock_guard<std::mutex> lock(mutex_);
    return position_;
  }
  Eigen::Vector3d velocity() {
    std::lock_guard<std::mutex> lock(mutex_);
    return velocity_;
  }
  int motor_speed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return motor_speed_;
  }
  std::string mode() {
    std::lock_guard<std::mutex> lock(mutex_);
    return mode_;
  }
  double com_norm() {
    std::lock_guard<std::mutex> lock(mutex_);
    return com_norm_;
  }
  std::atomic<int> ctl_commands{0}, pmc_commands{0};
  std::atomic<bool> have_pose{false};

 private:
  void OnPose(const geometry_msgs::PoseStamped& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    position_ << m.pose.position.x, m.pose.position.y, m.pose.position.z;
    have_pose = true;
  }
  void OnTwist(const geometry_msgs::TwistStamped& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    velocity_ << m.twist.linear.x, m.twist.linear.y, m.twist.linear.z;
  }
  void OnTelemetry(const ff_hw_msgs::PmcTelemetry& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!m.statuses.empty()) motor_speed_ = m.statuses[0].motor_speed;
  }
  void OnPmc(const ff_hw_msgs::PmcCommand&) { ++pmc_commands; }
  void OnMode(const ff_msgs::FlightMode& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    mode_ = m.name;
  }
  void OnInertia(const geometry_msgs::InertiaStamped& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    com_norm_ = std::sqrt(m.inertia.com.x * m.inertia.com.x + m.inertia.com.y * m.inertia.com.y +
                          m.inertia.com.z * m.inertia.com.z);
  }
  // Commands from FSW's controller carry control_mode 1 (stopping); the test's own carry 2.
  void OnCommand(const ff_msgs::FamCommand& m) {
    if (m.control_mode == 1) ++ctl_commands;
  }

  std::mutex mutex_;
  std::vector<ros::Subscriber> subs_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero(), velocity_ = Eigen::Vector3d::Zero();
  int motor_speed_ = -1;
  std::string mode_;
  double com_norm_ = -1.0;
};

// Waits `seconds` of sim time.
void SimSleep(double seconds) {
  const ros::Time end = ros::Time::now() + ros::Duration(seconds);
  while (ros::ok() && ros::Time::now() < end) ros::WallDuration(0.005).sleep();
}

// Waits (sim time) until the impellers report speed 0; returns `elapsed` + the time waited.
double WaitForImpellersToStop(World* world, double elapsed, double limit) {
  while (ros::ok() && world->motor_speed() > 0 && elapsed < limit) {
    SimSleep(0.1);
    elapsed += 0.1;
  }
  return elapsed;
}

bool SetEnabled(bool on) {
  std_srvs::SetBool srv;
  srv.request.data = on;
  return ros::service::call("gnc/ctl/enable", srv) && srv.response.success;
}

bool SetMode(const std::string& name) {
  rattle_msgs::SetFlightMode srv;
  srv.request.name = name;
  return ros::service::call("mob/set_flight_mode", srv) && srv.response.success;
}

// Publishes a body force along x at 62.5 Hz of sim time for `seconds`.
void Push(ros::Publisher& pub, double fx, double seconds) {
  ff_msgs::FamCommand cmd;
  cmd.header.frame_id = "body";
  cmd.control_mode = 2;
  cmd.wrench.force.x = fx;
  const ros::Time end = ros::Time::now() + ros::Duration(seconds);
  while (ros::ok() && ros::Time::now() < end) {
    cmd.header.stamp = ros::Time::now();
    pub.publish(cmd);
    SimSleep(0.016);
  }
}

TEST(FswLayers, ControllerHandoverFlightModesAndPmcTimeout) {
  ros::NodeHandle nh;
  World world(nh);
  ros::Publisher pub = nh.advertise<ff_msgs::FamCommand>("gnc/ctl/command", 10);
  ASSERT_TRUE(ros::service::waitForService("gnc/ctl/enable", ros::Duration(30)));
  ASSERT_TRUE(ros::service::waitForService("mob/set_flight_mode", ros::Duration(30)));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30);
  // mob/inertia and mob/flight_mode are latched but may arrive after the first pose: wait for them too (under the
  // suite's load the flight mode was still unheard once, at fe322aa's clean clone).
  while (ros::ok() && (!world.have_pose || world.motor_speed() < 0 || world.com_norm() < 0 || world.mode().empty()) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_TRUE(world.have_pose);
  EXPECT_EQ(world.mode(), "nominal");
  EXPECT_GT(world.com_norm(), 1e-3);  // the choreographer hands on a non-zero centre of mass

  // 1. FSW's controller is on by default: it holds the pose against the disturbance.
  SimSleep(3.0);  // impellers up (2 s)
  const Eigen::Vector3d held = world.position();
  SimSleep(10.0);
  EXPECT_GT(world.ctl_commands, 100);
  EXPECT_GT(world.pmc_commands, 100);
  EXPECT_LT((world.position() - held).norm(), 0.01) << "Ctl did not hold the pose";
  EXPECT_GT(world.motor_speed(), 150);

  // 2. Disabled: Ctl goes quiet; an external command moves the robot.
  ASSERT_TRUE(SetEnabled(false));
  EXPECT_FALSE(SetEnabled(false)) << "asking for the current state is not a success (as FSW)";
  SimSleep(0.5);
  const int ctl_before = world.ctl_commands;
  const Eigen::Vector3d before_push = world.position();
  Push(pub, 0.1, 3.0);
  EXPECT_LE(world.ctl_commands - ctl_before, 1) << "Ctl kept commanding while disabled";
  // 0.1 N on ~9.6 kg for 3 s: ~4.7 cm, less the disturbance and servo lag.
  EXPECT_GT(world.position().x() - before_push.x(), 0.03);
  EXPECT_GT(world.velocity().x(), 0.02);

  // 3. A new flight mode: FSW's older controller (ctl.cc) re-enables itself; its current one (ctl_ros.cc,
  // separate enable and flight flags) stays disabled until gnc/ctl/enable true. Either way it then holds
  // again (after braking).
  std::string version = "new";
  ros::NodeHandle("~").getParam("ctl_version", version);
  ASSERT_TRUE(SetMode("nominal"));
  if (version == "new") {
    SimSleep(2.0);
    EXPECT_LE(world.ctl_commands - ctl_before, 1) << "FSW's current controller re-enabled by a flight mode";
    EXPECT_GT(world.velocity().x(), 0.01) << "nobody should be braking the robot";
    ASSERT_TRUE(SetEnabled(true));
  }
  SimSleep(8.0);
  EXPECT_GT(world.ctl_commands - ctl_before, 100);
  EXPECT_LT(world.velocity().norm(), 0.005);

  // 4. Flight mode "off": impellers off, Ctl inactive, and no command moves the robot.
  ASSERT_TRUE(SetMode("off"));
  // Ctl falls silent, so the FAM sends nothing: the PMCs keep the last command until their timeout
  // (2 s), then ramp down (2 s).
  const double off_after = WaitForImpellersToStop(&world, 0.0, 6.0);
  EXPECT_EQ(world.motor_speed(), 0) << "impellers still turning " << off_after << " s into flight mode off";
  const int ctl_off = world.ctl_commands;
  const Eigen::Vector3d v_off = world.velocity();
  Push(pub, 0.2, 3.0);
  EXPECT_LE(world.ctl_commands - ctl_off, 1);
  EXPECT_LT((world.velocity() - v_off).norm(), 0.004) << "a command moved the robot with the impellers off";

  // 5. Impellers on, Ctl disabled, nobody commands: after the PMC timeout (2 s) the impellers stop.
  ASSERT_TRUE(SetMode("nominal"));
  ASSERT_TRUE(SetEnabled(false));
  Push(pub, 0.0, 3.0);  // spin up with zero-force commands
  EXPECT_GT(world.motor_speed(), 150);
  SimSleep(1.5);
  EXPECT_GT(world.motor_speed(), 150) << "stopped before the PMC timeout";
  const int pmc_silent = world.pmc_commands;
  // Timeout at 2 s after the last command, then 2 s of ramp-down: stopped within 6 s of silence.
  const double stopped_after = WaitForImpellersToStop(&world, 1.5, 6.0);
  EXPECT_EQ(world.motor_speed(), 0) << "impellers still turning " << stopped_after << " s after commands stopped";
  EXPECT_GT(stopped_after, 3.0) << "the impellers stopped before timeout + ramp-down";
  EXPECT_EQ(world.pmc_commands, pmc_silent) << "hw/pmc/command kept coming";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fsw_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
