#include "rattle_planner/global_plan.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace rattle_planner {

Vector6d GlobalPlan::StateAt(double t) const {
  if (waypoints.empty()) return Vector6d::Zero();
  if (t <= waypoints.front().t) return waypoints.front().x;
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    if (t < waypoints[k + 1].t) {
      return PropagateConstantAccel(waypoints[k].x, waypoints[k].force / mass, t - waypoints[k].t);
    }
  }
  return waypoints.back().x;
}

double GlobalPlan::PathLength() const {
  constexpr int kPiecesPerSegment = 20;
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const double dt = (waypoints[k + 1].t - waypoints[k].t) / kPiecesPerSegment;
    Eigen::Vector3d prev = waypoints[k].x.head<3>();
    for (int i = 1; i <= kPiecesPerSegment; ++i) {
      const Eigen::Vector3d p = PropagateConstantAccel(waypoints[k].x, waypoints[k].force / mass, i * dt).head<3>();
      length += (p - prev).norm();
      prev = p;
    }
  }
  return length;
}

bool PlanFree(const GlobalPlan& plan, double from_t, const CollisionChecker& checker, std::string* hit) {
  for (std::size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
    const GlobalWaypoint& w = plan.waypoints[k];
    const double t_end = plan.waypoints[k + 1].t;
    if (t_end <= from_t) continue;
    const double t0 = std::max(from_t, w.t);
    const Eigen::Vector3d accel = w.force / plan.mass;
    const Vector6d x0 = PropagateConstantAccel(w.x, accel, t0 - w.t);
    int index = -1;
    if (!checker.SegmentFree(x0, accel, t_end - t0, nullptr, &index)) {
      if (hit) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), " within t = [%.1f, %.1f] s", t0, t_end);
        *hit = (index >= 0 ? "obstacle " + checker.obstacles()[index].name : std::string("an obstacle")) + buf;
      }
      return false;
    }
  }
  if (plan.waypoints.size() == 1 && !checker.PointFree(plan.waypoints[0].x.head<3>())) {
    if (hit) *hit = "the plan's only state";
    return false;
  }
  return true;
}

double PlanTimeFrom(const GlobalPlan& plan, double elapsed, const Eigen::Vector3d& p, double step) {
  if (plan.waypoints.empty() || !(step > 0.0) || !p.allFinite()) return 0.0;  // the whole plan
  double best_t = 0.0, best = std::numeric_limits<double>::infinity();
  const double end = plan.Duration();
  for (double t = 0.0;; t += step) {
    const double tt = std::min(t, end);
    const double d = (plan.StateAt(tt).head<3>() - p).squaredNorm();
    if (d < best) {
      best = d;
      best_t = tt;
    }
    if (tt >= end) break;
  }
  return std::max(0.0, std::min(elapsed, best_t));
}

}  // namespace rattle_planner
