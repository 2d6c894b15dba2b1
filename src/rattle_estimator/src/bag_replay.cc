#include "rattle_estimator/bag_replay.h"

#include <ff_msgs/EkfState.h>
#include <geometry_msgs/WrenchStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <chrono>
#include <stdexcept>
#include <vector>

#include "rattle_core/topics.h"
#include "rattle_estimator/conversions.h"

namespace rattle_estimator {

ReplayResult ReplayBag(const std::string& path, const EstimatorSettings& settings, const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string prefix = options.ns.empty() || options.ns == "/" ? "/" : options.ns + "/";
  const std::string ekf_topic = prefix + rattle::topics::kGncEkf;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot read bag " + path + ": " + e.what());
  }
  // The applied wrench: the FSW bridge's rattle/applied_wrench when the bag has it, else the simulator's
  // ground truth (bags of simulated runs).
  std::string wrench_topic = prefix + rattle::topics::kAppliedWrench;
  if (rosbag::View(bag, rosbag::TopicQuery(wrench_topic)).size() == 0) {
    wrench_topic = prefix + rattle::topics::kSimAppliedWrench;
  }
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{ekf_topic, wrench_topic}));
  ParamEstimator est(settings);
  ReplayResult r;
  double first = std::numeric_limits<double>::infinity();
  for (const rosbag::MessageInstance& m : view) {
    ++r.messages;
    if (m.getTopic() == ekf_topic) {
      const ff_msgs::EkfState::ConstPtr msg = m.instantiate<ff_msgs::EkfState>();
      if (!msg || msg->header.stamp.toSec() > options.until) continue;
      if (msg->status == ff_msgs::EkfState::STATUS_INVALID || msg->confidence == ff_msgs::EkfState::CONFIDENCE_LOST) {
        continue;
      }
      first = std::min(first, msg->header.stamp.toSec());
      est.AddMeasurement(MeasurementFromMsg(*msg));
    } else {
      const geometry_msgs::WrenchStamped::ConstPtr msg = m.instantiate<geometry_msgs::WrenchStamped>();
      if (!msg) continue;
      est.AddWrench(WrenchFromMsg(*msg));
    }
    est.Process();
  }
  est.Process(true);
  bag.close();
  if (!est.initialized()) throw std::runtime_error("bag " + path + " holds no usable " + ekf_topic);
  r.theta = est.theta();
  r.covariance = est.theta_covariance();
  r.time = est.time();
  r.span = est.time() - first;
  r.counters = est.counters();
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace rattle_estimator
