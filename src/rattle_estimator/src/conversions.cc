#include "rattle_estimator/conversions.h"

#include <cmath>

namespace rattle_estimator {

Measurement MeasurementFromMsg(const ff_msgs::EkfState& msg) {
  Measurement m;
  m.t = msg.header.stamp.toSec();
  m.velocity << msg.velocity.x, msg.velocity.y, msg.velocity.z;
  m.omega << msg.omega.x, msg.omega.y, msg.omega.z;
  m.orientation << msg.pose.orientation.x, msg.pose.orientation.y, msg.pose.orientation.z, msg.pose.orientation.w;
  m.variance << msg.cov_diag[6], msg.cov_diag[7], msg.cov_diag[8], 0.0, 0.0, 0.0;
  return m;
}

WrenchSample WrenchFromMsg(const geometry_msgs::WrenchStamped& msg) {
  WrenchSample w;
  w.t = msg.header.stamp.toSec();
  w.wrench << msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z, msg.wrench.torque.x, msg.wrench.torque.y,
      msg.wrench.torque.z;
  return w;
}

namespace {

// theta, its covariance (row-major) and sigma into a message's theta / covariance / sigma arrays.
template <typename Msg>
void ThetaToMsg(const rattle::Theta& theta, const Eigen::Matrix4d& cov, Msg* msg) {
  for (int i = 0; i < 4; ++i) {
    msg->theta[i] = theta(i);
    msg->sigma[i] = std::sqrt(std::max(0.0, cov(i, i)));
    for (int j = 0; j < 4; ++j) msg->covariance[4 * i + j] = cov(i, j);
  }
}

}  // namespace

void EstimateToMsg(const ParamEstimator& est, bool reset, bool model_change, rattle_msgs::ParamEstimate* msg) {
  msg->header.stamp = ros::Time(std::max(0.0, est.time()));
  msg->header.frame_id = "body";
  ThetaToMsg(est.theta(), est.theta_covariance(), msg);
  const EstimatorCounters& c = est.counters();
  msg->reset = reset;
  msg->reset_count = c.resets;
  msg->model_change = model_change;
  msg->model_change_count = c.model_changes;
  msg->measurements_used = c.measurements_used;
  msg->wrenches_used = c.wrenches_used;
  msg->rejected_count = c.rejected();
  msg->rejected_nonfinite = c.rejected_nonfinite;
  msg->rejected_duplicate = c.rejected_duplicate;
  msg->rejected_out_of_order = c.rejected_out_of_order;
  msg->rejected_stale = c.rejected_stale;
}

void EstimateToComMsg(const ParamEstimator& est, rattle_msgs::ComEstimate* msg) {
  msg->header.stamp = ros::Time(std::max(0.0, est.time()));
  msg->header.frame_id = "body";
  const Eigen::Vector3d com = est.com_estimate();
  const Eigen::Matrix3d cov = est.com_covariance();
  for (int i = 0; i < 3; ++i) {
    msg->com[i] = com(i);
    msg->com_believed[i] = est.com_offset()(i);
    msg->sigma[i] = std::sqrt(std::max(0.0, cov(i, i)));
    for (int j = 0; j < 3; ++j) msg->covariance[3 * i + j] = cov(i, j);
  }
}

void EstimateToCalibrationMsg(const ParamEstimator& est, rattle_msgs::ThrustCalibration* msg) {
  msg->header.stamp = ros::Time(std::max(0.0, est.time()));
  msg->header.frame_id = "body";
  const ThrustCalibration& c = est.calibration();
  msg->phase = static_cast<std::uint8_t>(c.phase());
  msg->known_mass = c.known_mass();
  msg->thrust_scale = c.scale();
  msg->thrust_scale_sigma = c.scale_sigma();
  ThetaToMsg(c.theta(), c.covariance(), msg);
}

void EstimateToInertiaMsg(const ParamEstimator& est, geometry_msgs::InertiaStamped* msg) {
  msg->header.stamp = ros::Time(std::max(0.0, est.time()));
  msg->header.frame_id = "body";
  const rattle::Theta theta = est.theta();
  msg->inertia.m = theta(0);
  const Eigen::Vector3d com = est.com_estimate();
  msg->inertia.com.x = com.x();
  msg->inertia.com.y = com.y();
  msg->inertia.com.z = com.z();
  msg->inertia.ixx = theta(1);
  msg->inertia.iyy = theta(2);
  msg->inertia.izz = theta(3);
  msg->inertia.ixy = msg->inertia.ixz = msg->inertia.iyz = 0.0;
}

}  // namespace rattle_estimator
