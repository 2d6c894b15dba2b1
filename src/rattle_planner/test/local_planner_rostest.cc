// The local planner nodelet in the full chain (sim, estimator, tube MPC, global planner): local
// plans arrive after the global plan and every replan period, are 13-D, finite, carry the FIM
// diagonal and the Gamma that COVARWEIGHT gives for the published sigma, and the controller flies
// them.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rattle_msgs/InfoWeights.h>
#include <rattle_msgs/Plan.h>
#include <ros/ros.h>

#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_planner/covar_weight.h"
#include "rattle_planner/node_settings.h"
#include "rostest_helpers.h"

namespace rattle_planner {
namespace {

std::mutex mutex;
std::vector<rattle_msgs::Plan> global_plans, local_plans;
std::vector<rattle_msgs::InfoWeights> weights;
std::deque<geometry_msgs::PoseStamped> truth;

void OnGlobal(const rattle_msgs::Plan::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  global_plans.push_back(*m);
}

void OnLocal(const rattle_msgs::Plan::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  local_plans.push_back(*m);
}

void OnWeights(const rattle_msgs::InfoWeights::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  weights.push_back(*m);
}

void OnTruth(const geometry_msgs::PoseStamped::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex);
  truth.push_back(*m);
  if (truth.size() > 20000) truth.pop_front();
}

bool WaitFor(const std::function<bool()>& done, double wall_seconds) {
  return test::WaitFor(mutex, done, wall_seconds);
}

Eigen::Vector3d TruthAt(const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex);
  return test::NearestPosition(truth, stamp);
}

TEST(LocalPlannerRos, PlansEveryPeriodWithTheWeightsOfTheCurrentSigmaAndIsFlown) {
  ros::NodeHandle nh, pnh("~");
  std::string scenario_path;
  ASSERT_TRUE(pnh.getParam("scenario", scenario_path));
  const rattle::Scenario s = rattle::LoadScenarioFile(scenario_path);
  ros::Subscriber a = nh.subscribe("rattle/global_plan", 5, OnGlobal);
  ros::Subscriber b = nh.subscribe("rattle/local_plan", 20, OnLocal);
  ros::Subscriber c = nh.subscribe("rattle/info_weights", 20, OnWeights);
  ros::Subscriber d = nh.subscribe("loc/truth/pose", 500, OnTruth);
  ASSERT_TRUE(WaitFor([] { return !global_plans.empty(); }, 60.0)) << "no global plan";
  ASSERT_TRUE(WaitFor([] { return !local_plans.empty(); }, 30.0)) << "no local plan after the global plan";
  // Two replan periods later there are more plans (the third is due at t_first + 2 T_l + plan_lead, published
  // up to plan_lead before that; waited for rather than expected at a fixed time, the gaps below check the period).
  const LocalPlannerNodeSettings defaults;
  const double period = defaults.replan_period;
  const double t_first = local_plans.front().header.stamp.toSec();
  const bool three =
      WaitFor([&] { return local_plans.size() >= 3 && ros::Time::now().toSec() > t_first + 2.0 * period + 2.0; }, 90.0);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_TRUE(three) << "not replanned every period: " << local_plans.size()
                     << " plans by t = " << ros::Time::now().toSec() << " (first at " << t_first << ")";
  for (std::size_t i = 0; i < local_plans.size(); ++i) {
    const auto& p = local_plans[i];
    EXPECT_EQ(p.kind, rattle_msgs::Plan::LOCAL);
    EXPECT_EQ(p.plan_id, i + 1);
    EXPECT_EQ(p.state_dim, 13);
    ASSERT_EQ(p.times.size(), 41u);
    EXPECT_NEAR(p.times.back(), 12.0, 1e-9);
    ASSERT_EQ(p.states.size(), 41u * 13u);
    ASSERT_EQ(p.fim_diag.size(), 4u);
    ASSERT_EQ(p.gamma.size(), 4u);
    for (double v : p.states) ASSERT_TRUE(std::isfinite(v));
    for (double v : p.wrenches) ASSERT_TRUE(std::isfinite(v));
    for (double v : p.fim_diag) ASSERT_TRUE(std::isfinite(v));
    std::printf(
        "local plan %u at t = %.1f: %s, solve %.0f ms, FIM %.3g %.3g %.3g %.3g, gamma %.3g %.3g %.3g %.3g%s%s\n",
        p.plan_id, p.header.stamp.toSec(), p.fallback ? "fallback" : "solved", 1e3 * p.solve_time, p.fim_diag[0],
        p.fim_diag[1], p.fim_diag[2], p.fim_diag[3], p.gamma[0], p.gamma[1], p.gamma[2], p.gamma[3],
        p.fallback ? ": " : "", p.reason.c_str());
    if (i + 1 < local_plans.size()) {
      // Plans are stamped with their start, plan_lead (3 s) ahead on the plan being flown, at one of
      // its nodes; the first (from the state, now) starts at once, the second plan_lead after the timer,
      // and from there each starts T_l after the one before, at a node of it.
      const double gap = (local_plans[i + 1].header.stamp - p.header.stamp).toSec();
      if (i == 0) {
        EXPECT_LE(gap, period + defaults.plan_lead + 0.5) << "replan period";
      } else {
        EXPECT_NEAR(gap, period, 1e-6) << "the next plan starts T_l after this one";
      }
    }
  }
  // Gamma is COVARWEIGHT of the sigma published with it.
  ASSERT_FALSE(weights.empty());
  const CovarWeightSettings cw = s.rattle;  // the node loads the scenario's weights (no override in the test)
  for (const auto& w : weights) {
    rattle::Theta sigma(w.sigma[0], w.sigma[1], w.sigma[2], w.sigma[3]);
    const InfoWeights expected = CovarWeight(sigma, cw);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(w.gamma[i], expected.gamma(i), 1e-12);
      EXPECT_EQ(static_cast<bool>(w.active[i]), expected.active(i));
    }
  }
  // The controller flies the first plan: the truth 10 s into it is near the plan's state then.
  const auto& p0 = local_plans.front();
  const int k = 33;  // 9.9 s
  const Eigen::Vector3d planned(p0.states[13 * k], p0.states[13 * k + 1], p0.states[13 * k + 2]);
  mutex.unlock();
  const Eigen::Vector3d flown = TruthAt(p0.header.stamp + ros::Duration(p0.times[k]));
  mutex.lock();
  std::printf("plan 1 at +%.1f s: truth %.4f m from the plan\n", p0.times[k], (flown - planned).norm());
  EXPECT_LT((flown - planned).norm(), 0.05);
}

}  // namespace
}  // namespace rattle_planner

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "local_planner_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  return rc;
}
