// Integration test of the simulator nodelet over real topics and a real master (rostest).
// mode "full": force -> acceleration, NaN rejection, obstacle event timing, payload, saturation,
//              watchdog, gnc/ekf rate and "never NaN" on every output, at real_time_factor 1.
// mode "rtf":  sim time advances expected_rtf x wall time.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <ff_msgs/FamCommand.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/EllipsoidArray.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <Eigen/Core>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace {

constexpr double kAccelTol = 0.01;  // 1 %
constexpr double kRateTol = 0.02;   // 2 %
constexpr double kRtfTol = 0.10;    // 10 %
constexpr double kEkfRate = 62.5;   // [Hz]
constexpr double kSimStep = 1.0 / 250.0;

struct Sample {
  double t;     // stamp, sim time
  double wall;  // receipt, wall time
  Eigen::Vector3d v;
};

struct WrenchSample {
  double t;
  Eigen::Matrix<double, 6, 1> w;
};

class Recorder {
 public:
  explicit Recorder(ros::NodeHandle& nh) {
    subs_.push_back(nh.subscribe("gnc/ekf", 100, &Recorder::OnEkf, this));
    subs_.push_back(nh.subscribe("loc/truth/twist", 100, &Recorder::OnTwist, this));
    subs_.push_back(nh.subscribe("loc/truth/pose", 100, &Recorder::OnPose, this));
    subs_.push_back(nh.subscribe("hw/imu", 100, &Recorder::OnImu, this));
    subs_.push_back(nh.subscribe("sim/applied_wrench", 200, &Recorder::OnWrench, this));
    subs_.push_back(nh.subscribe("rattle/obstacles", 10, &Recorder::OnObstacles, this));
    subs_.push_back(nh.subscribe("diagnostics", 10, &Recorder::OnDiagnostics, this));
  }

  std::mutex mutex;
  std::vector<Sample> ekf, twist;
  std::vector<WrenchSample> wrench;
  std::vector<rattle_msgs::EllipsoidArray> obstacles;
  diagnostic_msgs::DiagnosticStatus last_diag;
  int non_finite = 0;

  // Value of a key in the latest diagnostics of the simulator (NaN when absent).
  double Diag(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& kv : last_diag.values) {
      if (kv.key == key) return std::stod(kv.value);
    }
    return NAN;
  }

 private:
  static bool Finite(std::initializer_list<double> values) {
    for (double v : values) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  }
  void OnEkf(const ff_msgs::EkfState& m) {
    std::lock_guard<std::mutex> lock(mutex);
    ekf.push_back({m.header.stamp.toSec(), ros::WallTime::now().toSec(), {m.velocity.x, m.velocity.y, m.velocity.z}});
    if (!Finite({m.pose.position.x, m.pose.position.y, m.pose.position.z, m.pose.orientation.x, m.pose.orientation.w,
                 m.velocity.x, m.velocity.y, m.velocity.z, m.omega.x, m.omega.y, m.omega.z, m.accel.x})) {
      ++non_finite;
    }
  }
  void OnTwist(const geometry_msgs::TwistStamped& m) {
    std::lock_guard<std::mutex> lock(mutex);
    twist.push_back({m.header.stamp.toSec(), 0.0, {m.twist.linear.x, m.twist.linear.y, m.twist.linear.z}});
    if (!Finite({m.twist.linear.x, m.twist.linear.y, m.twist.linear.z, m.twist.angular.x, m.twist.angular.y,
                 m.twist.angular.z})) {
      ++non_finite;
    }
  }
  void OnPose(const geometry_msgs::PoseStamped& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!Finite({m.pose.position.x, m.pose.position.y, m.pose.position.z, m.pose.orientation.x, m.pose.orientation.y,
                 m.pose.orientation.z, m.pose.orientation.w})) {
      ++non_finite;
    }
  }
  void OnImu(const sensor_msgs::Imu& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!Finite({m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z, m.linear_acceleration.x,
                 m.linear_acceleration.y, m.linear_acceleration.z})) {
      ++non_finite;
    }
  }
  void OnWrench(const geometry_msgs::WrenchStamped& m) {
    std::lock_guard<std::mutex> lock(mutex);
    WrenchSample s;
    s.t = m.header.stamp.toSec();
    s.w << m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
        m.wrench.torque.z;
    if (!s.w.allFinite()) ++non_finite;
    wrench.push_back(s);
  }
  void OnObstacles(const rattle_msgs::EllipsoidArray& m) {
    std::lock_guard<std::mutex> lock(mutex);
    obstacles.push_back(m);
  }
  void OnDiagnostics(const diagnostic_msgs::DiagnosticArray& m) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& s : m.status) {
      if (s.name == "astrobee_sim_lite") last_diag = s;
    }
  }
  std::vector<ros::Subscriber> subs_;
};

// Publishes the current command at 62.5 Hz of sim time while enabled.
class Commander {
 public:
  explicit Commander(ros::NodeHandle& nh) {
    pub_ = nh.advertise<ff_msgs::FamCommand>("gnc/ctl/command", 10);
    timer_ = nh.createTimer(ros::Duration(1.0 / kEkfRate), &Commander::Tick, this);
  }
  void Set(double fx, double fy, double fz, double tx = 0, double ty = 0, double tz = 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    msg_.wrench.force.x = fx;
    msg_.wrench.force.y = fy;
    msg_.wrench.force.z = fz;
    msg_.wrench.torque.x = tx;
    msg_.wrench.torque.y = ty;
    msg_.wrench.torque.z = tz;
    enabled_ = true;
  }
  void Disable() {
    std::lock_guard<std::mutex> lock(mutex_);
    enabled_ = false;
  }

 private:
  void Tick(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!enabled_) return;
    msg_.header.stamp = ros::Time::now();
    pub_.publish(msg_);
  }
  std::mutex mutex_;
  bool enabled_ = false;
  ff_msgs::FamCommand msg_;
  ros::Publisher pub_;
  ros::Timer timer_;
};

Recorder* recorder = nullptr;
Commander* commander = nullptr;
double truth_mass = 0.0;

// Waits (wall-clock bounded) until sim time reaches t.
void WaitUntil(double t) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0 + t);
  while (ros::ok() && ros::Time::now().toSec() < t && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.001).sleep();
  }
  ASSERT_GE(ros::Time::now().toSec(), t) << "sim time did not reach " << t;
}

// Truth twist sample nearest to time t.
Sample TwistNear(double t) {
  std::lock_guard<std::mutex> lock(recorder->mutex);
  const Sample* best = nullptr;
  for (const Sample& s : recorder->twist) {
    if (!best || std::abs(s.t - t) < std::abs(best->t - t)) best = &s;
  }
  EXPECT_TRUE(best && std::abs(best->t - t) < 0.01) << "no twist sample near " << t;
  return best ? *best : Sample{t, 0.0, Eigen::Vector3d::Constant(NAN)};
}

// Latest applied wrench stamped at or before t.
Eigen::Matrix<double, 6, 1> AppliedAt(double t) {
  std::lock_guard<std::mutex> lock(recorder->mutex);
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Constant(NAN);
  for (const WrenchSample& s : recorder->wrench) {
    if (s.t <= t) w = s.w;
  }
  return w;
}

// The acceleration over the longest stretch of [t0, t1] through which the simulator applied `force` at
// every published step, against force / mass. The stretch, not the whole window: this test's command timer
// can stall under load past the simulator's watchdog, which then (rightly) zeroes the wrench for a while.
void ExpectAcceleration(double t0, double t1, const Eigen::Vector3d& force, double mass) {
  constexpr double kPeriod = 1.0 / kEkfRate;  // sim/applied_wrench's spacing
  double best_begin = 0.0, best_end = -1.0;
  {
    std::lock_guard<std::mutex> lock(recorder->mutex);
    double begin = NAN, last = NAN;
    for (const WrenchSample& s : recorder->wrench) {
      if (s.t < t0 || s.t > t1) continue;
      const bool applied = (s.w.head<3>() - force).norm() < 1e-9 && s.w.tail<3>().norm() < 1e-9;
      const bool contiguous = std::isfinite(last) && s.t - last < 1.5 * kPeriod;
      if (!applied) {
        begin = NAN;
      } else if (!std::isfinite(begin) || !contiguous) {
        begin = s.t;
      }
      if (applied && s.t - begin > best_end - best_begin) best_begin = begin, best_end = s.t;
      last = s.t;
    }
  }
  // A sample stamped t is the wrench over the step [t, t + dt); twist stamps are step ends.
  const double span = best_end - best_begin;
  std::printf("force %.3f N applied through %.2f s of [%.1f, %.1f] s\n", force.norm(), span, t0, t1);
  ASSERT_GE(span, 0.5) << "the commanded force reached the simulator for only " << span << " s";
  const Sample s0 = TwistNear(best_begin + kSimStep), s1 = TwistNear(best_end + kSimStep);
  const Eigen::Vector3d a = (s1.v - s0.v) / (s1.t - s0.t), expected = force / mass;
  std::printf("acceleration over [%.3f, %.3f] s: relative error %.2e\n", s0.t, s1.t,
              (a - expected).norm() / expected.norm());
  EXPECT_LT((a - expected).norm(), kAccelTol * expected.norm())
      << "measured " << a.transpose() << " expected " << expected.transpose();
}

TEST(SimFull, ConstantForceGivesFOverM) {
  WaitUntil(0.5);
  commander->Set(0.2, 0.1, -0.1);
  WaitUntil(2.6);
  ExpectAcceleration(1.0, 2.5, Eigen::Vector3d(0.2, 0.1, -0.1), truth_mass);
}

TEST(SimFull, ObstacleEventAppearsWithinOneTick) {
  WaitUntil(3.1);
  std::lock_guard<std::mutex> lock(recorder->mutex);
  ASSERT_GE(recorder->obstacles.size(), 2u) << "initial and event obstacle sets expected";
  const auto& first = recorder->obstacles.front();
  EXPECT_EQ(first.revision, 0u);
  EXPECT_TRUE(first.ellipsoids.empty());
  const auto& after = recorder->obstacles.back();
  EXPECT_EQ(after.revision, 1u);
  ASSERT_EQ(after.ellipsoids.size(), 1u);
  EXPECT_EQ(after.ellipsoids[0].name, "astronaut");
  std::printf("add_obstacle at 3.0 s published with stamp %.4f s\n", after.header.stamp.toSec());
  EXPECT_GE(after.header.stamp.toSec(), 3.0 - 1e-9);
  EXPECT_LE(after.header.stamp.toSec(), 3.0 + kSimStep + 1e-9);
}

TEST(SimFull, NonFiniteCommandIsIgnoredAndCounted) {
  WaitUntil(3.2);
  commander->Set(NAN, 0.1, INFINITY);
  WaitUntil(3.7);
  const auto w = AppliedAt(3.65);
  EXPECT_TRUE(w.allFinite());
  EXPECT_LT(w.norm(), 1e-12) << w.transpose();
  WaitUntil(4.05);  // diagnostics every simulated second
  ros::WallDuration(0.1).sleep();
  EXPECT_GT(recorder->Diag("rejected_nonfinite"), 10.0);
}

TEST(SimFull, AttachPayloadChangesTrueDynamics) {
  WaitUntil(4.5);
  commander->Set(0.25, 0.0, 0.0);
  WaitUntil(6.6);
  ExpectAcceleration(5.0, 6.5, Eigen::Vector3d(0.25, 0, 0), truth_mass + 4.0);
  EXPECT_NEAR(recorder->Diag("true_mass"), truth_mass + 4.0, 1e-6);
}

TEST(SimFull, OverLimitCommandIsClampedAndReported) {
  WaitUntil(7.0);
  commander->Set(5.0, -5.0, 0.1, 1.0, 0.0, -1.0);
  WaitUntil(7.6);
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.849, -0.406, 0.1, 0.0849, 0.0, -0.0486;
  const auto w = AppliedAt(7.5);
  EXPECT_LT((w - expected).norm(), 1e-9) << w.transpose();
  WaitUntil(8.05);
  ros::WallDuration(0.1).sleep();
  EXPECT_GT(recorder->Diag("saturated"), 10.0);
}

TEST(SimFull, WatchdogZeroesWrenchWhenCommandsStop) {
  commander->Disable();
  const double stop = ros::Time::now().toSec();
  WaitUntil(stop + 0.8);
  const auto w = AppliedAt(stop + 0.75);
  EXPECT_LT(w.norm(), 1e-12) << w.transpose();
  WaitUntil(stop + 1.5);
  ros::WallDuration(0.1).sleep();
  EXPECT_GE(recorder->Diag("watchdog_trips"), 1.0);
}

TEST(SimFull, EkfRateAndNoNaN) {
  WaitUntil(9.5);
  std::lock_guard<std::mutex> lock(recorder->mutex);
  std::vector<Sample> window;
  for (const Sample& s : recorder->ekf) {
    if (s.t >= 1.0 && s.t <= 9.0) window.push_back(s);
  }
  ASSERT_GT(window.size(), 100u);
  const double sim_rate = (window.size() - 1) / (window.back().t - window.front().t);
  const double wall_rate = (window.size() - 1) / (window.back().wall - window.front().wall);
  std::printf("gnc/ekf rate: %.3f Hz sim time, %.3f Hz wall time\n", sim_rate, wall_rate);
  EXPECT_NEAR(sim_rate, kEkfRate, kRateTol * kEkfRate);
  EXPECT_NEAR(wall_rate, kEkfRate, kRateTol * kEkfRate);
  EXPECT_EQ(recorder->non_finite, 0);
}

TEST(SimRtf, SimTimeAdvancesAtTheRealTimeFactor) {
  ros::NodeHandle pnh("~");
  double expected = 0.0;
  ASSERT_TRUE(pnh.getParam("expected_rtf", expected));
  WaitUntil(1.0);
  const double sim0 = ros::Time::now().toSec();
  const double wall0 = ros::WallTime::now().toSec();
  ros::WallDuration(4.0).sleep();
  const double sim1 = ros::Time::now().toSec();
  const double wall1 = ros::WallTime::now().toSec();
  const double rtf = (sim1 - sim0) / (wall1 - wall0);
  std::printf("real-time factor: %.3f (expected %.1f)\n", rtf, expected);
  EXPECT_NEAR(rtf, expected, kRtfTol * expected);
  std::lock_guard<std::mutex> lock(recorder->mutex);
  int n = 0;
  for (const Sample& s : recorder->ekf) n += (s.t > sim0 && s.t <= sim1) ? 1 : 0;
  EXPECT_NEAR(n / (sim1 - sim0), kEkfRate, kRateTol * kEkfRate);
}

TEST(SimBadScenario, RefusesToRunAndNamesTheKey) {
  ros::NodeHandle nh, pnh("~");
  std::string key;
  ASSERT_TRUE(pnh.getParam("expected_key", key));
  std::mutex mutex;
  std::vector<diagnostic_msgs::DiagnosticStatus> errors;
  int ekf = 0;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& s : m->status) {
          if (s.level == diagnostic_msgs::DiagnosticStatus::ERROR) errors.push_back(s);
        }
      });
  ros::Subscriber sub = nh.subscribe<ff_msgs::EkfState>("gnc/ekf", 10, [&](const ff_msgs::EkfState::ConstPtr&) {
    std::lock_guard<std::mutex> lock(mutex);
    ++ekf;
  });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(15.0);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!errors.empty()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.0).sleep();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_FALSE(errors.empty()) << "no ERROR on diagnostics";
  EXPECT_EQ(errors.front().name, "astrobee_sim_lite");
  EXPECT_NE(errors.front().message.find(key), std::string::npos) << errors.front().message;
  EXPECT_EQ(ekf, 0) << "the simulator ran on a malformed scenario";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_rostest");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Recorder rec(nh);
  Commander cmd(nh);
  recorder = &rec;
  commander = &cmd;
  std::string mode = "full";
  pnh.param("mode", mode, mode);
  pnh.param("truth_mass", truth_mass, 9.583788668);
  testing::GTEST_FLAG(filter) = mode == "rtf" ? "SimRtf.*" : mode == "bad_scenario" ? "SimBadScenario.*" : "SimFull.*";
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
