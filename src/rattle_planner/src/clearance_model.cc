#include "rattle_planner/clearance_model.h"

#include <algorithm>
#include <cstdio>

namespace rattle_planner {

rattle::Bounds ClearanceModel::GlobalBounds(const rattle::Bounds& bounds, const TubeClearance& tube,
                                            const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const {
  rattle::Bounds out = bounds;
  const double shrink = std::max(0.0, tube.position);
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min({bounds.min(i) + shrink, start(i), goal(i)});
    const double hi = std::max({bounds.max(i) - shrink, start(i), goal(i)});
    if (lo < hi) {
      out.min(i) = std::max(bounds.min(i), lo);
      out.max(i) = std::min(bounds.max(i), hi);
    }
  }
  return out;
}

std::string DescribeNarrowPassage(double found, double not_found, double needed, const ClearanceModel& model,
                                  const TubeClearance& tube) {
  char buf[400];
  std::snprintf(buf, sizeof(buf),
                "no route flyable with the current tube: the narrowest passage leaves %.3f-%.3f m beside the robot "
                "(a route with %.3f m, none with %.3f m), flying needs %.3f m (local margin %.3f + tube %.3f + "
                "slack %.3f; %.3f m once the mass is known)",
                found, not_found, found, not_found, needed, model.local_margin, tube.margin, model.slack,
                model.FloorMargin(tube));
  return buf;
}

int MovedPerceivedNear(const std::vector<rattle::Ellipsoid>& planned, const std::vector<rattle::Ellipsoid>& now,
                       const Eigen::Vector3d& p, double robot_radius, double reach, double shift) {
  for (std::size_t i = 0; i < now.size(); ++i) {
    const rattle::Ellipsoid& o = now[i];
    if (!o.perceived) continue;
    const auto was = std::find_if(planned.begin(), planned.end(),
                                  [&](const rattle::Ellipsoid& e) { return e.name == o.name && e.perceived; });
    if (was != planned.end() && (was->center - o.center).norm() <= shift && was->semi_axes == o.semi_axes) continue;
    // The box distance bounds the ellipsoid's from below.
    const double clearance = ((p - o.center).cwiseAbs() - o.semi_axes).cwiseMax(0.0).norm() - robot_radius;
    if (clearance < reach) return static_cast<int>(i);
  }
  return -1;
}

int AppearedNear(const std::vector<rattle::Ellipsoid>& planned, const std::vector<rattle::Ellipsoid>& now,
                 const Eigen::Vector3d& p, double robot_radius, double reach) {
  for (std::size_t i = 0; i < now.size(); ++i) {
    const rattle::Ellipsoid& o = now[i];
    if (std::any_of(planned.begin(), planned.end(), [&](const rattle::Ellipsoid& e) { return e.name == o.name; })) {
      continue;
    }
    const double clearance = ((p - o.center).cwiseAbs() - o.semi_axes).cwiseMax(0.0).norm() - robot_radius;
    if (clearance < reach) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace rattle_planner
