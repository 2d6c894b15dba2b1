// Live estimator over real topics (rostest): accuracy after the 120 s excitation, publication rate,
// never NaN, mob/inertia; then the recorded bag replayed offline and played into a second
// estimator instance both reproduce the live estimate.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/InertiaStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/ParamEstimate.h>
#include <ros/ros.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kMassTol = 0.02;
constexpr double kInertiaTol = 0.05;
constexpr double kReplayTol = 1e-6;
constexpr double kTruth[4] = {9.583788668, 0.153427995, 0.14271405, 0.162302759};

struct Estimates {
  std::mutex mutex;
  std::vector<rattle_msgs::ParamEstimate> msgs;
  int non_finite = 0;
  void On(const rattle_msgs::ParamEstimate& m) {
    std::lock_guard<std::mutex> lock(mutex);
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(m.theta[i]) || !std::isfinite(m.sigma[i])) ++non_finite;
    }
    msgs.push_back(m);
  }
  // The message stamped t (or the default-constructed one when absent).
  rattle_msgs::ParamEstimate At(double t) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& m : msgs) {
      if (std::abs(m.header.stamp.toSec() - t) < 1e-6) return m;
    }
    return rattle_msgs::ParamEstimate();
  }
};

Estimates live, replayed;
geometry_msgs::InertiaStamped last_inertia;
std::string last_estimator_diag;
std::mutex inertia_mutex;

bool WaitFor(const std::function<bool()>& done, double wall_timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    if (done()) return true;
    ros::WallDuration(0.05).sleep();
  }
  return done();
}

int Shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double RelDiff(const rattle_msgs::ParamEstimate& a, const double* b) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(a.theta[i] - b[i]) / std::abs(b[i]));
  return worst;
}

rattle_msgs::ParamEstimate final_live;

TEST(EstimatorLive, ConvergesPublishesAtRateAndNeverNaN) {
  ASSERT_TRUE(WaitFor([] { return ros::Time::now().toSec() >= 121.0; }, 140.0)) << "the run did not finish";
  ros::WallDuration(1.0).sleep();
  std::lock_guard<std::mutex> lock(live.mutex);
  ASSERT_GT(live.msgs.size(), 100u);
  final_live = live.msgs.back();
  const double span = final_live.header.stamp.toSec() - live.msgs.front().header.stamp.toSec();
  const double rate = (live.msgs.size() - 1) / span;
  double err[4];
  for (int i = 0; i < 4; ++i) err[i] = std::abs(final_live.theta[i] - kTruth[i]) / kTruth[i];
  std::printf("live: %zu estimates at %.1f Hz (stamp time); final errors m %.3f%% Ixx %.3f%% Iyy %.3f%% Izz %.3f%%\n",
              live.msgs.size(), rate, 100 * err[0], 100 * err[1], 100 * err[2], 100 * err[3]);
  EXPECT_GE(rate, 10.0);
  EXPECT_LT(err[0], kMassTol);
  for (int i = 1; i < 4; ++i) EXPECT_LT(err[i], kInertiaTol) << "inertia " << i;
  EXPECT_EQ(live.non_finite, 0);
  EXPECT_EQ(final_live.rejected_count, 0u)
      << "nonfinite " << final_live.rejected_nonfinite << " duplicate " << final_live.rejected_duplicate
      << " out_of_order " << final_live.rejected_out_of_order << " stale " << final_live.rejected_stale;
  std::lock_guard<std::mutex> il(inertia_mutex);
  EXPECT_NEAR(last_inertia.inertia.m, final_live.theta[0], 0.05);
  EXPECT_NEAR(last_inertia.inertia.izz, final_live.theta[3], 1e-3);
}

TEST(EstimatorLive, OfflineReplayReproducesTheLiveEstimate) {
  ros::NodeHandle pnh("~");
  std::string bag, scenario;
  ASSERT_TRUE(pnh.getParam("bag", bag));
  ASSERT_TRUE(pnh.getParam("scenario", scenario));
  ASSERT_EQ(Shell("rosnode kill /record > /dev/null 2>&1"), 0);
  struct stat st;
  const std::string active = bag + ".active";
  ASSERT_TRUE(WaitFor([&] { return stat(bag.c_str(), &st) == 0 && stat(active.c_str(), &st) != 0; }, 20.0))
      << bag << " was not closed";
  const std::string json = bag + ".replay.json";
  char until[64];
  std::snprintf(until, sizeof(until), "%.9f", final_live.header.stamp.toSec());
  ASSERT_EQ(Shell(std::string(RATTLE_REPLAY_BIN) + " " + bag + " --scenario " + scenario + " --until " + until +
                  " --json " + json),
            0);
  std::ifstream in(json);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  double theta[4] = {0, 0, 0, 0}, speedup = 0;
  ASSERT_EQ(std::sscanf(text.c_str() + text.find("\"theta\""), "\"theta\": [%lf, %lf, %lf, %lf]", &theta[0], &theta[1],
                        &theta[2], &theta[3]),
            4)
      << text;
  std::sscanf(text.c_str() + text.find("\"speedup\""), "\"speedup\": %lf", &speedup);
  unsigned used = 0;
  std::sscanf(text.c_str() + text.find("\"measurements_used\""), "\"measurements_used\": %u", &used);
  std::printf("offline replay used %u measurements, live %u (live diagnostics: %s)\n", used,
              final_live.measurements_used, last_estimator_diag.c_str());
  EXPECT_EQ(used, final_live.measurements_used);
  const double diff = RelDiff(final_live, theta);
  std::printf("offline replay: max relative difference to live %.2e, %.0fx real time\n", diff, speedup);
  EXPECT_LT(diff, kReplayTol);
  EXPECT_GE(speedup, 100.0);
}

TEST(EstimatorLive, BagPlayedIntoTheNodeletReproducesTheLiveEstimate) {
  ros::NodeHandle pnh("~");
  std::string bag;
  ASSERT_TRUE(pnh.getParam("bag", bag));
  ASSERT_EQ(Shell("rosbag play -q -d 2 -r 10 " + bag +
                  " --topics /gnc/ekf /sim/applied_wrench /gnc/ekf:=/replay/gnc/ekf"
                  " /sim/applied_wrench:=/replay/sim/applied_wrench"),  // the /replay estimator remaps it as well
            0);
  const double t = final_live.header.stamp.toSec();
  ASSERT_TRUE(WaitFor([&] { return replayed.At(t).header.stamp.toSec() > 0.0; }, 20.0))
      << "no replayed estimate stamped " << t;
  const rattle_msgs::ParamEstimate r = replayed.At(t);
  double theta[4];
  for (int i = 0; i < 4; ++i) theta[i] = r.theta[i];
  const double diff = RelDiff(final_live, theta);
  std::printf("rosbag play into the nodelet: max relative difference to live %.2e\n", diff);
  EXPECT_LT(diff, kReplayTol);
  EXPECT_EQ(replayed.non_finite, 0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "estimator_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::Subscriber a = nh.subscribe("/rattle/param_est", 1000, &Estimates::On, &live);
  ros::Subscriber b = nh.subscribe("/replay/rattle/param_est", 1000, &Estimates::On, &replayed);
  const boost::function<void(const geometry_msgs::InertiaStamped::ConstPtr&)> on_inertia =
      [](const geometry_msgs::InertiaStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(inertia_mutex);
        last_inertia = *m;
      };
  ros::Subscriber c = nh.subscribe<geometry_msgs::InertiaStamped>("/mob/inertia_est", 10, on_inertia);
  const boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)> on_diag =
      [](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(inertia_mutex);
        for (const auto& st : m->status) {
          if (st.name != "rattle_estimator") continue;
          last_estimator_diag.clear();
          for (const auto& kv : st.values) last_estimator_diag += kv.key + "=" + kv.value + " ";
        }
      };
  ros::Subscriber d = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10, on_diag);
  // A bag left by an earlier run must not be mistaken for this run's (the recorder writes BAG.active).
  std::string bag;
  if (ros::NodeHandle("~").getParam("bag", bag)) std::remove(bag.c_str());
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
