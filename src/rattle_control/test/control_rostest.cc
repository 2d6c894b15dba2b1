// The tube MPC nodelet with the simulator over real topics: holds with no plan, tracks a local plan to
// its end, publishes gnc/ctl/command at 62.5 Hz without NaN and rattle/tube, reports its mode.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/FamCommand.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/Event.h>
#include <rattle_msgs/Plan.h>
#include <rattle_msgs/Tube.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace {

std::mutex mutex;
std::vector<double> command_stamps;
int non_finite_commands = 0;
geometry_msgs::PoseStamped truth;
std::vector<std::string> event_reasons;
rattle_msgs::Tube tube;
bool have_tube = false;
double inside_fraction = -1.0, ticks = 0.0;
constexpr double kSlewAt = 150.0;  // [s] into the plan
double slew_start = 1e300, max_yaw = -1e300, last_yaw = 0.0;

void WaitUntil(double t) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(120.0);
  while (ros::ok() && ros::Time::now().toSec() < t && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.005).sleep();
  }
}

Eigen::Vector3d TruthPosition() {
  std::lock_guard<std::mutex> lock(mutex);
  return Eigen::Vector3d(truth.pose.position.x, truth.pose.position.y, truth.pose.position.z);
}

TEST(ControlRos, HoldsWithoutAPlanThenTracksOne) {
  ros::NodeHandle nh;
  ros::Publisher plan_pub = nh.advertise<rattle_msgs::Plan>("rattle/local_plan", 1, true);
  WaitUntil(1.0);
  const Eigen::Vector3d start = TruthPosition();
  WaitUntil(4.0);
  const Eigen::Vector3d held = TruthPosition();
  std::printf("no plan: drift %.4f m over 3 s\n", (held - start).norm());
  EXPECT_LT((held - start).norm(), 0.01);

  // A 13-D plan of 5 minutes: +0.3 m in y over the first 100 s (smooth), a slow x wiggle
  // throughout, attitude identity until t = 150 s and then 90 degrees about z (a step: the PD slews).
  rattle_msgs::Plan plan;
  plan.header.stamp = ros::Time::now();
  plan.kind = rattle_msgs::Plan::LOCAL;
  plan.state_dim = 13;
  const double duration = 300.0, climb = 100.0, wiggle = 0.03, period = 60.0;
  for (double t = 0.0; t <= duration + 1e-9; t += 0.3) {
    const double s = std::min(t, climb) / climb;
    plan.times.push_back(t);
    const double y = held.y() + 0.15 * (1 - std::cos(M_PI * s));
    const double vy = t < climb ? 0.15 * M_PI / climb * std::sin(M_PI * s) : 0.0;
    const double x = held.x() + wiggle * std::sin(2 * M_PI * t / period);
    const double vx = wiggle * 2 * M_PI / period * std::cos(2 * M_PI * t / period);
    const double qz = t < kSlewAt ? 0.0 : std::sin(M_PI / 4), qw = t < kSlewAt ? 1.0 : std::cos(M_PI / 4);
    const double st[13] = {x, y, held.z(), vx, vy, 0, 0, 0, qz, qw, 0, 0, 0};
    plan.states.insert(plan.states.end(), st, st + 13);
    plan.wrenches.insert(plan.wrenches.end(), 6, 0.0);
  }
  plan_pub.publish(plan);
  const double t_end = plan.header.stamp.toSec() + duration;
  {
    std::lock_guard<std::mutex> lock(mutex);
    slew_start = plan.header.stamp.toSec() + kSlewAt;
  }
  WaitUntil(t_end + 5.0);
  const Eigen::Vector3d final_pos = TruthPosition();
  const Eigen::Vector3d goal(held.x() + wiggle * std::sin(2 * M_PI * duration / period), held.y() + 0.3, held.z());
  std::printf("plan end: position error %.4f m\n", (final_pos - goal).norm());
  EXPECT_LT((final_pos - goal).norm(), 0.02);

  std::lock_guard<std::mutex> lock(mutex);
  std::vector<double> window;
  for (double s : command_stamps) {
    if (s > 2.0 && s <= t_end) window.push_back(s);
  }
  ASSERT_GT(window.size(), 100u);
  const double rate = (window.size() - 1) / (window.back() - window.front());
  std::printf("inside Z on %.3f%% of %.0f ticks (controller diagnostics)\n", 100 * inside_fraction, ticks);
  const double overshoot = (max_yaw - M_PI / 2) / (M_PI / 2);
  std::printf("90 deg slew: peak yaw %.2f deg (overshoot %.2f%%), final yaw %.3f deg\n", max_yaw * 180 / M_PI,
              100 * overshoot, last_yaw * 180 / M_PI);
  EXPECT_LT(overshoot, 0.10);
  EXPECT_NEAR(last_yaw, M_PI / 2, 0.02);
  EXPECT_GE(inside_fraction, 0.999);
  EXPECT_GE(ticks, 62.5 * duration);
  std::printf("gnc/ctl/command: %.2f Hz (sim time), %d non-finite; events:", rate, non_finite_commands);
  for (const auto& s : event_reasons) std::printf(" [%s]", s.c_str());
  std::printf("\n");
  EXPECT_NEAR(rate, 62.5, 0.02 * 62.5);
  EXPECT_EQ(non_finite_commands, 0);
  ASSERT_TRUE(have_tube);
  EXPECT_GT(tube.z_max[0], 0.0);
  EXPECT_GT(tube.u_tightened[0], 0.0);
  bool held_seen = false, tracking_seen = false;
  for (const auto& s : event_reasons) {
    held_seen |= s.find("no plan") != std::string::npos;
    tracking_seen |= s == "tracking";
  }
  EXPECT_TRUE(held_seen);
  EXPECT_TRUE(tracking_seen);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "control_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const boost::function<void(const ff_msgs::FamCommand::ConstPtr&)> on_cmd =
      [](const ff_msgs::FamCommand::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        command_stamps.push_back(m->header.stamp.toSec());
        const double v[] = {m->wrench.force.x,  m->wrench.force.y,  m->wrench.force.z,
                            m->wrench.torque.x, m->wrench.torque.y, m->wrench.torque.z};
        for (double x : v) non_finite_commands += std::isfinite(x) ? 0 : 1;
      };
  const boost::function<void(const geometry_msgs::PoseStamped::ConstPtr&)> on_pose =
      [](const geometry_msgs::PoseStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        truth = *m;
        const auto& q = m->pose.orientation;
        const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
        if (m->header.stamp.toSec() >= slew_start) {
          max_yaw = std::max(max_yaw, yaw);
          last_yaw = yaw;
        }
      };
  const boost::function<void(const rattle_msgs::Event::ConstPtr&)> on_event =
      [](const rattle_msgs::Event::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        event_reasons.push_back(m->reason);
      };
  const boost::function<void(const rattle_msgs::Tube::ConstPtr&)> on_tube = [](const rattle_msgs::Tube::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    tube = *m;
    have_tube = true;
  };
  ros::Subscriber a = nh.subscribe<ff_msgs::FamCommand>("gnc/ctl/command", 100, on_cmd);
  ros::Subscriber b = nh.subscribe<geometry_msgs::PoseStamped>("loc/truth/pose", 10, on_pose);
  ros::Subscriber c = nh.subscribe<rattle_msgs::Event>("rattle/events", 10, on_event);
  ros::Subscriber d = nh.subscribe<rattle_msgs::Tube>("rattle/tube", 1, on_tube);
  const boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)> on_diag =
      [](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& st : m->status) {
          if (st.name != "rattle_control") continue;
          for (const auto& kv : st.values) {
            if (kv.key == "inside_tube_fraction") inside_fraction = std::stod(kv.value);
            if (kv.key == "ticks") ticks = std::stod(kv.value);
          }
        }
      };
  ros::Subscriber e = nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 10, on_diag);
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
