#include "rattle_planner/planner_conversions.h"

#include <cmath>

#include "rattle_core/topics.h"

namespace rattle_planner {
namespace {

geometry_msgs::Point ToPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

visualization_msgs::Marker MakeMarker(const std::string& ns, int type, const ros::Time& stamp, double width, float r,
                                      float g, float b, float a) {
  visualization_msgs::Marker m;
  m.header.frame_id = rattle::topics::kFrameWorld;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.scale.y = width;
  m.scale.z = width;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  return m;
}

}  // namespace

bool ObstacleInput::Accept(const rattle_msgs::EllipsoidArray& msg, std::vector<rattle::Ellipsoid>* out,
                           std::string* reason) {
  std::vector<rattle::Ellipsoid> obstacles;
  if (!EllipsoidsFromMsg(msg, &obstacles, reason)) {
    ++rejected_;
    return false;
  }
  if (received_ && msg.revision == revision_) return false;
  received_ = true;
  revision_ = msg.revision;
  *out = std::move(obstacles);
  return true;
}

bool EllipsoidsFromMsg(const rattle_msgs::EllipsoidArray& msg, std::vector<rattle::Ellipsoid>* out,
                       std::string* reason) {
  std::vector<rattle::Ellipsoid> result;
  for (const auto& e : msg.ellipsoids) {
    rattle::Ellipsoid o;
    o.name = e.name;
    o.center = Eigen::Vector3d(e.center.x, e.center.y, e.center.z);
    o.semi_axes = Eigen::Vector3d(e.semi_axes.x, e.semi_axes.y, e.semi_axes.z);
    o.perceived = e.perceived;
    if (!o.center.allFinite() || !o.semi_axes.allFinite() || (o.semi_axes.array() <= 0.0).any()) {
      *reason = "obstacle \"" + e.name + "\" has a non-finite centre or non-positive semi-axes";
      return false;
    }
    result.push_back(o);
  }
  *out = std::move(result);
  return true;
}

void GlobalPlanToMsg(const GlobalPlan& plan, const ros::Time& stamp, std::uint32_t plan_id, double solve_time,
                     rattle_msgs::Plan* msg) {
  msg->header.stamp = stamp;
  msg->header.frame_id = rattle::topics::kFrameWorld;
  msg->kind = rattle_msgs::Plan::GLOBAL;
  msg->plan_id = plan_id;
  msg->state_dim = 6;
  const std::size_t n = plan.waypoints.size();
  msg->times.resize(n);
  msg->states.resize(6 * n);
  msg->wrenches.assign(6 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const GlobalWaypoint& w = plan.waypoints[k];
    msg->times[k] = w.t;
    for (int i = 0; i < 6; ++i) msg->states[6 * k + i] = w.x(i);
    for (int i = 0; i < 3; ++i) msg->wrenches[6 * k + i] = w.force(i);
  }
  msg->fim_diag.clear();
  msg->gamma.clear();
  msg->cost = plan.Duration();
  msg->solve_time = solve_time;
  msg->fallback = false;
  msg->reason.clear();
}

bool GlobalPlanFromMsg(const rattle_msgs::Plan& msg, GlobalPlan* plan, std::string* reason) {
  const std::size_t n = msg.times.size();
  if (msg.state_dim != 6 || n == 0 || msg.states.size() != 6 * n) {
    *reason = "not a 6-D plan with times.size() x 6 states";
    return false;
  }
  GlobalPlan out;
  out.mass = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    GlobalWaypoint w;
    w.t = msg.times[k];
    for (int i = 0; i < 6; ++i) w.x(i) = msg.states[6 * k + i];
    if (!std::isfinite(w.t) || !w.x.allFinite() || (k > 0 && !(w.t > out.waypoints.back().t))) {
      *reason = "non-finite values or times not strictly increasing";
      return false;
    }
    out.waypoints.push_back(w);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    auto& w = out.waypoints[k];
    w.force = (out.waypoints[k + 1].x.tail<3>() - w.x.tail<3>()) / (out.waypoints[k + 1].t - w.t);
  }
  *plan = std::move(out);
  return true;
}

void LocalPlanToMsg(const LocalPlanResult& plan, double dt, const ros::Time& stamp, std::uint32_t plan_id,
                    rattle_msgs::Plan* msg) {
  msg->header.stamp = stamp;
  msg->header.frame_id = rattle::topics::kFrameWorld;
  msg->kind = rattle_msgs::Plan::LOCAL;
  msg->plan_id = plan_id;
  msg->state_dim = 13;
  const std::size_t n = plan.states.size();
  msg->times.resize(n);
  msg->states.resize(13 * n);
  msg->wrenches.assign(6 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    msg->times[k] = k * dt;
    for (int i = 0; i < 13; ++i) msg->states[13 * k + i] = plan.states[k](i);
    if (k < plan.wrenches.size()) {
      for (int i = 0; i < 6; ++i) msg->wrenches[6 * k + i] = plan.wrenches[k](i);
    }
  }
  msg->fim_diag.assign(plan.fim_diag.data(), plan.fim_diag.data() + 4);
  msg->gamma.assign(plan.gamma.data(), plan.gamma.data() + 4);
  msg->cost = plan.cost;
  msg->solve_time = plan.solve_time_s;
  msg->fallback = plan.fallback;
  msg->reason = plan.reason;
  msg->brake = plan.status == LocalPlanStatus::kFallbackBrake;
}

void InfoWeightsToMsg(const InfoWeights& weights, const CovarWeightSettings& settings, const rattle::Theta& sigma,
                      const ros::Time& stamp, rattle_msgs::InfoWeights* msg) {
  msg->header.stamp = stamp;
  for (int i = 0; i < 4; ++i) {
    msg->gamma[i] = weights.gamma(i);
    msg->gamma0[i] = settings.gamma0(i);
    msg->sigma[i] = sigma(i);
    msg->sigma_floor[i] = settings.sigma_floor(i);
    msg->active[i] = weights.active(i);
  }
  msg->alpha = settings.alpha;
  msg->beta = settings.beta;
}

void GlobalPlanMarkers(const GlobalPlan& plan, const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& tree,
                       std::size_t max_edges, const ros::Time& stamp, visualization_msgs::MarkerArray* out) {
  out->markers.clear();
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out->markers.push_back(clear);

  visualization_msgs::Marker edges =
      MakeMarker("rrt_tree", visualization_msgs::Marker::LINE_LIST, stamp, 0.002, 1.0f, 0.85f, 0.1f, 0.6f);
  const std::size_t stride = tree.size() > max_edges && max_edges > 0 ? (tree.size() + max_edges - 1) / max_edges : 1;
  for (std::size_t i = 0; i < tree.size() && max_edges > 0; i += stride) {
    edges.points.push_back(ToPoint(tree[i].first));
    edges.points.push_back(ToPoint(tree[i].second));
  }
  if (!edges.points.empty()) out->markers.push_back(edges);

  visualization_msgs::Marker path =
      MakeMarker("global_plan", visualization_msgs::Marker::LINE_STRIP, stamp, 0.01, 0.9f, 0.1f, 0.1f, 1.0f);
  for (double t = 0.0; t < plan.Duration(); t += 0.5) path.points.push_back(ToPoint(plan.StateAt(t).head<3>()));
  if (!plan.waypoints.empty()) path.points.push_back(ToPoint(plan.waypoints.back().x.head<3>()));
  if (path.points.size() >= 2) out->markers.push_back(path);

  visualization_msgs::Marker points =
      MakeMarker("global_waypoints", visualization_msgs::Marker::SPHERE_LIST, stamp, 0.03, 0.9f, 0.1f, 0.1f, 1.0f);
  for (const auto& w : plan.waypoints) points.points.push_back(ToPoint(w.x.head<3>()));
  if (!points.points.empty()) out->markers.push_back(points);
}

}  // namespace rattle_planner
