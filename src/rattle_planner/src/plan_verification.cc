#include "rattle_planner/plan_verification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rattle_core/integrator.h"

namespace rattle_planner {
namespace {

constexpr double kContinuityTolerance = 1e-6;  // [m], [m/s]
constexpr double kSpeedTolerance = 1e-9;       // [m/s]

}  // namespace

PlanVerification VerifyGlobalPlan(const GlobalPlan& plan, const std::vector<rattle::Ellipsoid>& obstacles,
                                  double robot_radius, const rattle::Bounds& bounds, double max_speed, double dt) {
  PlanVerification v;
  char buf[256];
  auto fail = [&](const std::string& why) {
    if (v.reason.empty()) v.reason = why;
  };
  if (plan.waypoints.empty() || !(plan.mass > 0.0)) {
    v.reason = "empty plan or non-positive mass";
    return v;
  }
  auto check_state = [&](const Vector6d& x, double t) {
    ++v.samples;
    const Eigen::Vector3d p = x.head<3>();
    for (const auto& o : obstacles) {
      const double c = o.SphereDistance(p, robot_radius);
      v.min_clearance = std::min(v.min_clearance, c);
      if (c <= 0.0) {
        std::snprintf(buf, sizeof(buf), "collision with %s at t = %.2f s (clearance %.4f m)", o.name.c_str(), t, c);
        fail(buf);
      }
    }
    const double excursion =
        std::max((bounds.min - p).cwiseMax(0.0).maxCoeff(), (p - bounds.max).cwiseMax(0.0).maxCoeff());
    v.max_bound_violation = std::max(v.max_bound_violation, excursion);
    if (excursion > 0.0) {
      std::snprintf(buf, sizeof(buf), "outside the bounds by %.4f m at t = %.2f s", excursion, t);
      fail(buf);
    }
    const double speed = x.tail<3>().norm();
    v.max_speed = std::max(v.max_speed, speed);
    if (speed > max_speed + kSpeedTolerance) {
      std::snprintf(buf, sizeof(buf), "speed %.5f m/s above the limit at t = %.2f s", speed, t);
      fail(buf);
    }
  };

  check_state(plan.waypoints.front().x, 0.0);
  for (std::size_t k = 0; k + 1 < plan.waypoints.size(); ++k) {
    const GlobalWaypoint& w = plan.waypoints[k];
    const double duration = plan.waypoints[k + 1].t - w.t;
    if (!(duration > 0.0)) {
      fail("waypoint times are not strictly increasing");
      break;
    }
    const Eigen::Vector3d accel = w.force / plan.mass;
    const auto f = [&accel](const Vector6d& x) {
      Vector6d d;
      d.head<3>() = x.tail<3>();
      d.tail<3>() = accel;
      return d;
    };
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt - 1e-9)));
    const double h = duration / steps;
    Vector6d x = w.x;
    for (int i = 1; i <= steps; ++i) {
      x = rattle::Rk4(x, h, f);
      check_state(x, w.t + i * h);
    }
    const double gap = (x - plan.waypoints[k + 1].x).cwiseAbs().maxCoeff();
    v.max_continuity_error = std::max(v.max_continuity_error, gap);
    if (gap > kContinuityTolerance) {
      std::snprintf(buf, sizeof(buf), "segment %zu ends %.3g away from the next waypoint", k, gap);
      fail(buf);
    }
  }
  v.ok = v.reason.empty();
  return v;
}

}  // namespace rattle_planner
