// Bad input over real topics: a simulated run (astrobee_sim_lite's core, in this process) is
// published on gnc/ekf and rattle/applied_wrench with NaN, duplicated, reordered, delayed and stale
// samples and one infeasibility-causing spike mixed in. The estimator must never publish NaN, must
// count each kind, flag the reset, and still converge; a misconfigured instance must say why.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ff_msgs/EkfState.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/ParamEstimate.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "rattle_estimator_fixtures/sim_feed.h"

namespace {

constexpr double kMassTol = 0.02;

std::mutex mutex;
std::vector<rattle_msgs::ParamEstimate> estimates;
std::string misconfigured_error;
ros::Subscriber estimate_sub;
double projections = 0.0;  // the estimator's diagnostics: estimates projected back into range

ff_msgs::EkfState ToMsg(const rattle_estimator::Measurement& m) {
  ff_msgs::EkfState msg;
  msg.header.stamp = ros::Time(m.t);
  msg.velocity.x = m.velocity.x();
  msg.velocity.y = m.velocity.y();
  msg.velocity.z = m.velocity.z();
  msg.omega.x = m.omega.x();
  msg.omega.y = m.omega.y();
  msg.omega.z = m.omega.z();
  msg.pose.orientation.x = m.orientation(0);
  msg.pose.orientation.y = m.orientation(1);
  msg.pose.orientation.z = m.orientation(2);
  msg.pose.orientation.w = m.orientation(3);
  for (int i = 0; i < 3; ++i) msg.cov_diag[6 + i] = static_cast<float>(m.variance(i));
  return msg;
}

geometry_msgs::WrenchStamped ToMsg(const rattle_estimator::WrenchSample& w) {
  geometry_msgs::WrenchStamped msg;
  msg.header.stamp = ros::Time(std::max(w.t, 1e-6));
  msg.wrench.force.x = w.wrench(0);
  msg.wrench.force.y = w.wrench(1);
  msg.wrench.force.z = w.wrench(2);
  msg.wrench.torque.x = w.wrench(3);
  msg.wrench.torque.y = w.wrench(4);
  msg.wrench.torque.z = w.wrench(5);
  return msg;
}

TEST(EstimatorBadInput, CountsRejectsResetsAndRecoversWithoutNaN) {
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path, profile_path;
  ASSERT_TRUE(pnh.getParam("scenario", scenario_path));
  ASSERT_TRUE(pnh.getParam("profile", profile_path));
  const rattle::Scenario scenario = rattle::LoadScenarioFile(scenario_path);
  ros::Publisher ekf = nh.advertise<ff_msgs::EkfState>("gnc/ekf", 5000);
  ros::Publisher wrench = nh.advertise<geometry_msgs::WrenchStamped>("rattle/applied_wrench", 5000);
  const boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)> on_diag =
      [](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
        for (const auto& s : msg->status) {
          if (s.name != "rattle_estimator") continue;
          for (const auto& kv : s.values) {
            if (kv.key == "projections") {
              std::lock_guard<std::mutex> lock(mutex);
              projections = std::stod(kv.value);
            }
          }
        }
      };
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>("diagnostics", 20, on_diag);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  // Both directions connected before any data flows, or early estimates (the reset) could be missed.
  while ((ekf.getNumSubscribers() < 1 || wrench.getNumSubscribers() < 1 || estimate_sub.getNumPublishers() < 1) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GE(ekf.getNumSubscribers(), 1u);
  ASSERT_GE(estimate_sub.getNumPublishers(), 1u);

  astrobee_sim_lite::Simulator sim(scenario);
  std::vector<rattle_estimator::Measurement> sent;
  int n = 0, nan = 0, dup = 0, ooo = 0, stale = 0;
  bool spiked = false;
  rattle_estimator::SimFeedSink sink;
  sink.on_measurement = [&](const rattle_estimator::Measurement& m) {
    ++n;
    rattle_estimator::Measurement good = m;
    if (!spiked && m.t > 2.3) {  // drives the estimate out of range: a reset or a projection expected
      good.velocity.x() -= 0.5;  // against the push: far "heavier", 1/m through zero
      spiked = true;
    }
    if (n % 97 == 13) {
      rattle_estimator::Measurement bad = m;
      bad.omega.y() = NAN;
      ekf.publish(ToMsg(bad));
      ++nan;
    }
    ekf.publish(ToMsg(good));
    if (n % 89 == 7) {
      ekf.publish(ToMsg(good));  // duplicated
      ++dup;
    }
    if (n % 83 == 5 && sent.size() > 10) {
      ekf.publish(ToMsg(sent[sent.size() - 10]));  // a real sample delivered again, 10 samples late
      ++ooo;
    }
    if (n % 101 == 50 && sent.size() > 300) {
      rattle_estimator::Measurement old = sent[sent.size() - 250];  // stale: older than max_age
      old.t += 0.002;
      ekf.publish(ToMsg(old));
      ++stale;
    }
    sent.push_back(m);
    if (n % 5 == 0) ros::WallDuration(0.002).sleep();  // let the subscriber keep up (its queue holds 1000)
  };
  sink.on_wrench = [&](const rattle_estimator::WrenchSample& w) {
    wrench.publish(ToMsg(w));
    if (n % 97 == 14) {
      rattle_estimator::WrenchSample bad = w;
      bad.wrench(0) = INFINITY;
      bad.t += 0.001;
      wrench.publish(ToMsg(bad));
      ++nan;
    }
  };
  RunSimFeed(&sim, astrobee_sim_lite::LoadWrenchProfileFile(profile_path), 40.0, sink);

  const double last = sent.back().t;
  ASSERT_TRUE([&] {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!estimates.empty() && estimates.back().header.stamp.toSec() >= last - 0.1) return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }()) << "the estimator did not reach the end of the data";

  // The diagnostics come at 1 Hz wall: wait for one that has seen the spike (or give up after 3 s).
  for (const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(3.0); ros::WallTime::now() < until;) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (projections > 0.0 || std::any_of(estimates.begin(), estimates.end(), [](const auto& e) { return e.reset; })) {
        break;
      }
    }
    ros::WallDuration(0.1).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  int non_finite = 0;
  bool reset_flagged = false;
  for (const auto& e : estimates) {
    for (int i = 0; i < 4; ++i) non_finite += std::isfinite(e.theta[i]) && std::isfinite(e.sigma[i]) ? 0 : 1;
    for (double c : e.covariance) non_finite += std::isfinite(c) ? 0 : 1;
    reset_flagged |= e.reset;
  }
  const auto& final_est = estimates.back();
  std::printf(
      "sent bad: nan/inf %d, duplicate %d, delayed %d, stale %d; counted: nonfinite %u, duplicate %u, "
      "out_of_order %u, stale %u; resets %u; final mass %.4f (truth %.4f)\n",
      nan, dup, ooo, stale, final_est.rejected_nonfinite, final_est.rejected_duplicate, final_est.rejected_out_of_order,
      final_est.rejected_stale, final_est.reset_count, final_est.theta[0], scenario.robot.truth.mass);
  EXPECT_EQ(non_finite, 0);
  EXPECT_EQ(final_est.rejected_nonfinite, static_cast<unsigned>(nan));
  // A late copy is out of order once its stamp is past, a duplicate while the original is still pending.
  EXPECT_EQ(final_est.rejected_duplicate + final_est.rejected_out_of_order, static_cast<unsigned>(dup + ooo));
  EXPECT_GT(final_est.rejected_out_of_order, 0u);
  EXPECT_EQ(final_est.rejected_stale, static_cast<unsigned>(stale));
  EXPECT_GT(stale, 0);
  // Lighter than min_mass resets to the prior; through phi = 0 (heavier than 20 x the prior) projects back.
  EXPECT_TRUE(reset_flagged || projections > 0.0)
      << "resets " << final_est.reset_count << ", projections " << projections;
  EXPECT_EQ(reset_flagged, final_est.reset_count >= 1u);
  EXPECT_LT(std::abs(final_est.theta[0] - scenario.robot.truth.mass) / scenario.robot.truth.mass, kMassTol);
}

TEST(EstimatorBadInput, MisconfiguredInstanceReportsTheParameter) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < until) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!misconfigured_error.empty()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_NE(misconfigured_error.find("prior_theta"), std::string::npos) << misconfigured_error;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "estimator_bad_input_rostest");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const boost::function<void(const rattle_msgs::ParamEstimate::ConstPtr&)> on_estimate =
      [](const rattle_msgs::ParamEstimate::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        estimates.push_back(*m);
      };
  estimate_sub = nh.subscribe<rattle_msgs::ParamEstimate>("rattle/param_est", 5000, on_estimate);
  const boost::function<void(const diagnostic_msgs::DiagnosticArray::ConstPtr&)> on_diag =
      [](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& s : m->status) {
          // Both instances report on the global /diagnostics (as FSW's nodes): the misconfigured one's error.
          if (s.name == "rattle_estimator" && s.level == diagnostic_msgs::DiagnosticStatus::ERROR &&
              s.message.find("configuration error") != std::string::npos) {
            misconfigured_error = s.message;
          }
        }
      };
  ros::Subscriber b = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100, on_diag);
  const int result = RUN_ALL_TESTS();
  estimate_sub.shutdown();
  spinner.stop();
  return result;
}
