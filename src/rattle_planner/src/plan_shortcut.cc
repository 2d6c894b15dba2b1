#include "rattle_planner/plan_shortcut.h"

#include <algorithm>
#include <cmath>

#include "rattle_planner/translational_model.h"

namespace rattle_planner {

bool JoiningForces(const Vector6d& from, const Vector6d& to, double mass, int pieces, double h,
                   std::vector<Eigen::Vector3d>* forces) {
  if (pieces < 2 || !(h > 0.0) || !(mass > 0.0)) return false;
  // With piece k (1..n) holding a_k: v_n = v_0 + h sum a_k and r_n = r_0 + v_0 n h + h^2 sum c_k a_k,
  // c_k = n - k + 1/2. The least sum |a_k|^2 meeting both is a_k = l1 + l2 c_k, with
  // [n, S1; S1, S2] [l1; l2] = [A; B], S1 = sum c_k = n^2 / 2, S2 = sum c_k^2 = n^3 / 3 - n / 12.
  const double n = pieces;
  const Eigen::Vector3d A = (to.tail<3>() - from.tail<3>()) / h;
  const Eigen::Vector3d B = (to.head<3>() - from.head<3>() - from.tail<3>() * (n * h)) / (h * h);
  const double s1 = 0.5 * n * n, s2 = n * n * n / 3.0 - n / 12.0;
  const double det = n * s2 - s1 * s1;  // n^2 (n^2 - 1) / 12 > 0 for n >= 2
  const Eigen::Vector3d l1 = (s2 * A - s1 * B) / det;
  const Eigen::Vector3d l2 = (n * B - s1 * A) / det;
  forces->resize(static_cast<std::size_t>(pieces));
  for (int k = 1; k <= pieces; ++k) (*forces)[k - 1] = mass * (l1 + l2 * (n - k + 0.5));
  return true;
}

namespace {

bool InBounds(const rattle::Bounds& bounds, const Vector6d& x, const Eigen::Vector3d& accel, double h) {
  Eigen::Vector3d lo, hi;
  SegmentPositionExtremes(x, accel, h, &lo, &hi);
  return (lo.array() >= bounds.min.array()).all() && (hi.array() <= bounds.max.array()).all();
}

// The waypoints joining `from` to `to` in `pieces` pieces (from included, to excluded) when every piece is
// within the limits and free; empty otherwise.
std::vector<GlobalWaypoint> Join(const CollisionChecker& checker, const rattle::Bounds& bounds,
                                 const ShortcutLimits& limits, double mass, const GlobalWaypoint& from,
                                 const Vector6d& to, int pieces, std::vector<Eigen::Vector3d>* forces) {
  std::vector<GlobalWaypoint> out;
  if (!JoiningForces(from.x, to, mass, pieces, limits.hold_time, forces)) return out;
  for (const Eigen::Vector3d& f : *forces) {
    if (!f.allFinite() || f.norm() > limits.max_force * (1.0 + 1e-9)) return out;
  }
  // Cheap checks first (speed, bounds), the clearance last.
  const double speed_cap = limits.max_speed * (1.0 + 1e-9);
  Vector6d x = from.x;
  std::vector<GlobalWaypoint> pieces_out;
  pieces_out.reserve(forces->size());
  for (std::size_t k = 0; k < forces->size(); ++k) {
    const Eigen::Vector3d accel = (*forces)[k] / mass;
    if (SegmentMaxSpeed(x, accel, limits.hold_time) > speed_cap || !InBounds(bounds, x, accel, limits.hold_time)) {
      return out;
    }
    GlobalWaypoint w;
    w.t = from.t + static_cast<double>(k) * limits.hold_time;
    w.x = x;
    w.force = (*forces)[k];
    pieces_out.push_back(w);
    x = PropagateConstantAccel(x, accel, limits.hold_time);
  }
  const int samples = std::max(1, static_cast<int>(std::ceil(limits.hold_time / limits.sample_time)));
  for (const GlobalWaypoint& w : pieces_out) {
    const Eigen::Vector3d accel = w.force / mass;
    for (int s = 0; s <= samples; ++s) {
      const Vector6d x = PropagateConstantAccel(w.x, accel, limits.hold_time * s / samples);
      if (!checker.PointFree(x.head<3>(), limits.extra_clearance)) return out;
    }
    if (!checker.SegmentFree(w.x, accel, limits.hold_time)) return out;
  }
  pieces_out.front().x = from.x;
  return pieces_out;
}

}  // namespace

ShortcutResult ShortcutPlan(const CollisionChecker& checker, const rattle::Bounds& bounds, const ShortcutLimits& limits,
                            GlobalPlan* plan) {
  ShortcutResult r;
  auto& w = plan->waypoints;
  r.duration_before = r.duration_after = plan->Duration();
  if (w.size() < 3 || !(plan->mass > 0.0) || !(limits.hold_time > 0.0) || !(limits.max_speed > 0.0)) return r;
  std::vector<Eigen::Vector3d> forces;
  for (std::size_t i = 0; i + 2 < w.size() && r.candidates < limits.max_candidates; ++i) {
    // The farthest state first; a join must be shorter than the stretch it replaces.
    for (std::size_t j = w.size() - 1; j >= i + 2 && r.candidates < limits.max_candidates; --j) {
      const double span = w[j].t - w[i].t;
      const int most = static_cast<int>(std::ceil(span / limits.hold_time - 1e-9)) - 1;
      const double distance = (w[j].x.head<3>() - w[i].x.head<3>()).norm();
      const int least = std::max(2, static_cast<int>(std::ceil(distance / (limits.max_speed * limits.hold_time))));
      std::vector<GlobalWaypoint> join;
      for (int n = least; n <= most && join.empty() && r.candidates < limits.max_candidates; ++n) {
        ++r.candidates;
        join = Join(checker, bounds, limits, plan->mass, w[i], w[j].x, n, &forces);
      }
      if (join.empty()) continue;
      // Splice: w[i] .. w[j-1] become the join's pieces; w[j] onwards shift to follow them.
      const double shift = w[i].t + static_cast<double>(join.size()) * limits.hold_time - w[j].t;
      std::vector<GlobalWaypoint> next(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(i));
      next.insert(next.end(), join.begin(), join.end());
      for (std::size_t k = j; k < w.size(); ++k) {
        next.push_back(w[k]);
        next.back().t += shift;
      }
      w.swap(next);
      ++r.shortcuts;
      break;
    }
  }
  r.duration_after = plan->Duration();
  return r;
}

}  // namespace rattle_planner
