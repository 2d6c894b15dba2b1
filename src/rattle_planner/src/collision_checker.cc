#include "rattle_planner/collision_checker.h"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rattle_planner/ellipsoid_shape.h"

namespace rattle_planner {
namespace {

// GJK stops when its distance is within a relative 1e-4 of the true one (btGjkEpa2's GJK_ACCURACY)
// from above; scaling by this factor turns its answer into a lower bound (measured errors are near 1e-8).
constexpr double kGjkLowerBoundFactor = 1.0 - 1e-4;
constexpr double kGjkAbsoluteSlack = 1e-7;  // [m]
// Conservative advancement gives up (reports a collision) when steps become shorter than this:
// the robot is grazing the margin and a conservative answer is the safe one.
constexpr double kMinAdvance = 1e-4;  // [s]
constexpr int kMaxChecksPerSegment = 4000;
// A bounding-box lower bound that lets the segment advance by at least this much is used as it is;
// the exact GJK distance is computed only when the robot is closer than that to an obstacle's box.
constexpr double kCheapAdvance = 0.01;  // [m]

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

CollisionChecker::CollisionChecker(const Eigen::Vector3d& robot_semi_axes, double margin)
    : robot_semi_axes_(robot_semi_axes),
      robot_radius_bound_(robot_semi_axes.maxCoeff()),
      margin_(margin),
      robot_shape_(std::make_unique<EllipsoidShape>(ToBt(robot_semi_axes))) {
  if (robot_semi_axes.maxCoeff() - robot_semi_axes.minCoeff() <= 1e-12 * robot_semi_axes.maxCoeff()) {
    robot_point_ = std::make_unique<btSphereShape>(robot_semi_axes.maxCoeff());
  }
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::SetObstacles(const std::vector<rattle::Ellipsoid>& obstacles) {
  obstacles_ = obstacles;
  escape_ = Escape();
  shapes_.clear();
  obstacle_radius_bound_.clear();
  for (const auto& o : obstacles_) {
    shapes_.push_back(std::make_unique<EllipsoidShape>(ToBt(o.semi_axes)));
    obstacle_radius_bound_.push_back(o.semi_axes.maxCoeff());
  }
}

double CollisionChecker::ExactDistance(std::size_t i, const Eigen::Vector3d& p) const {
  btTransform robot_tf;
  robot_tf.setIdentity();
  robot_tf.setOrigin(ToBt(p));
  btTransform obstacle_tf;
  obstacle_tf.setIdentity();
  obstacle_tf.setOrigin(ToBt(obstacles_[i].center));
  btGjkEpaSolver2::sResults results;
  const btVector3 guess = ToBt(obstacles_[i].center - p);
  if (robot_point_) {
    // Spherical robot: GJK between its centre (a sphere shape without margin is a point) and the
    // obstacle, then subtract the radius. Faster, and exact even when the sphere overlaps.
    if (btGjkEpaSolver2::Distance(robot_point_.get(), robot_tf, shapes_[i].get(), obstacle_tf, guess, results)) {
      return results.distance * kGjkLowerBoundFactor - kGjkAbsoluteSlack - robot_radius_bound_;
    }
    return -robot_radius_bound_;  // centre inside the obstacle: at least a radius deep
  }
  if (btGjkEpaSolver2::Distance(robot_shape_.get(), robot_tf, shapes_[i].get(), obstacle_tf, guess, results)) {
    return results.distance * kGjkLowerBoundFactor - kGjkAbsoluteSlack;
  }
  return -kGjkAbsoluteSlack;  // overlapping; the depth is not needed and not computed (EPA is costly)
}

void CollisionChecker::SetEscape(Escape escape) {
  escape_ = Escape();
  const auto& m = escape.start_margin;
  if (m.size() != obstacles_.size() || std::none_of(m.begin(), m.end(), [this](double x) { return x < margin_; })) {
    return;
  }
  escape.free_radius = std::max(escape.free_radius, 0.0);
  escape.growth = std::max(escape.growth, 0.0);
  escape_ = std::move(escape);
}

Escape CarryEscape(const Escape& escape, const std::vector<rattle::Ellipsoid>& before,
                   const std::vector<rattle::Ellipsoid>& now, double tolerance) {
  Escape out = escape;
  out.start_margin.clear();
  if (escape.start_margin.size() != before.size()) return out;
  bool any = false;
  std::vector<double> margins(now.size(), std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < now.size(); ++j) {
    const rattle::Ellipsoid& b = now[j];
    for (std::size_t i = 0; i < before.size(); ++i) {
      const rattle::Ellipsoid& a = before[i];
      if (a.name != b.name || a.perceived != b.perceived || a.semi_axes != b.semi_axes) continue;
      if ((a.center - b.center).norm() > (a.perceived ? tolerance : 0.0)) continue;
      margins[j] = escape.start_margin[i];
      any = any || std::isfinite(margins[j]);
      break;
    }
  }
  if (any) out.start_margin = std::move(margins);
  return out;
}

void CollisionChecker::SetPerceivedMargin(double margin) {
  perceived_credit_ = margin < 0.0 || !std::isfinite(margin) ? 0.0 : std::max(0.0, margin_ - margin);
}

double CollisionChecker::EscapeCredit(std::size_t i, const Eigen::Vector3d& p) const {
  // The margin needed is the smaller of the escape's and a perceived obstacle's.
  const double perceived = obstacles_[i].perceived ? perceived_credit_ : 0.0;
  if (escape_.start_margin.empty() || escape_.start_margin[i] >= margin_) return perceived;
  const double away = std::max((p - escape_.anchor).norm() - escape_.free_radius, 0.0);
  return std::max({margin_ - (escape_.start_margin[i] + escape_.growth * away), perceived, 0.0});
}

double CollisionChecker::Clearance(const Eigen::Vector3d& p, double cutoff, int* nearest) const {
  double best = std::numeric_limits<double>::infinity();
  int best_index = -1;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    // The ellipsoid lies inside its bounding box and the robot inside its bounding sphere, so the
    // box distance less the robot's largest semi-axis bounds the clearance from below.
    const Eigen::Vector3d outside = ((p - obstacles_[i].center).cwiseAbs() - obstacles_[i].semi_axes).cwiseMax(0.0);
    const double credit = EscapeCredit(i, p);
    const double bound = outside.norm() - robot_radius_bound_ + credit;
    if (bound >= best) continue;
    if (bound > cutoff) {
      best = bound;
      best_index = static_cast<int>(i);
      continue;
    }
    const double d = ExactDistance(i, p) + credit;
    if (d < best) {
      best = d;
      best_index = static_cast<int>(i);
    }
  }
  if (nearest) *nearest = best_index;
  return best;
}

bool CollisionChecker::PointFree(const Eigen::Vector3d& p, double extra) const {
  return Clearance(p, margin_ + extra) >= margin_ + extra;
}

bool CollisionChecker::SegmentFree(const Vector6d& x0, const Eigen::Vector3d& accel, double duration, int* checks,
                                   int* hit) const {
  if (hit) *hit = -1;
  int n = 0;
  const double v_max = SegmentMaxSpeed(x0, accel, duration);
  const double lipschitz = 1.0 + (escape_.start_margin.empty() ? 0.0 : escape_.growth);  // of the credited clearance
  double t = 0.0;
  bool free = false;
  while (n < kMaxChecksPerSegment) {
    const Eigen::Vector3d p = x0.head<3>() + x0.tail<3>() * t + 0.5 * accel * t * t;
    const double remaining = lipschitz * v_max * (duration - t);  // most the clearance can still fall [m]
    int index = -1;
    const double c = Clearance(p, margin_ + std::min(remaining, kCheapAdvance), &index) - margin_;
    ++n;
    if (c <= 0.0) {
      if (hit) *hit = index;
      break;
    }
    if (c >= remaining) {
      free = true;
      break;
    }
    const double dt = c / (lipschitz * v_max);
    if (dt < kMinAdvance) {
      if (hit) *hit = index;
      break;
    }
    t += dt;
  }
  if (checks) *checks += n;
  return free;
}

}  // namespace rattle_planner
