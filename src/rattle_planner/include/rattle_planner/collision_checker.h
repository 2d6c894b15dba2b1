#pragma once
// Robot-ellipsoid vs obstacle-ellipsoid collision checking with Bullet's GJK/EPA (paper section
// III-A: "ellipsoidal-on-ellipsoidal representation"), for points and for whole constant-force
// segments.
//
// Segments are checked by conservative advancement: at time t the GJK clearance c (a certified lower
// bound) means the robot, moving at most v_max along the segment, cannot touch any obstacle before
// t + c / v_max, so the next check is placed there. No obstacle can be skipped, however thin, and
// checks are sparse far from obstacles and dense only where the robot passes close.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_planner/translational_model.h"

class btSphereShape;

namespace rattle_planner {

class EllipsoidShape;

// See CollisionChecker::SetEscape.
struct Escape {
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  double free_radius = 0.0;
  double growth = 0.0;
  std::vector<double> start_margin;  // per obstacle; empty: no escape
};

// `escape`, made for the obstacle set `before`, for the set `now`: an obstacle of `now` that is one of
// `before` (same name, kind and size; a map obstacle where it was, a perceived one moved by at most
// `tolerance`) keeps its start margin, any other (new, or moved further) none. The checker is rebuilt when
// the tube's clearance changes and re-given the obstacles at each re-detection: an escape plan is checked
// with its own margins through both (without them it was blocked near its start at once, and the escapes
// planned again and again from ever deeper in the margin: 7 replans in 3 s, then a minute-long final
// attempt, fresh passage draw 412).
Escape CarryEscape(const Escape& escape, const std::vector<rattle::Ellipsoid>& before,
                   const std::vector<rattle::Ellipsoid>& now, double tolerance);

class CollisionChecker {
 public:
  // `robot_semi_axes`: the robot's bounding ellipsoid (world-aligned; a sphere when the attitude is
  // not planned). `margin`: extra clearance every check demands [m].
  CollisionChecker(const Eigen::Vector3d& robot_semi_axes, double margin);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // Replaces the obstacle set.
  void SetObstacles(const std::vector<rattle::Ellipsoid>& obstacles);
  const std::vector<rattle::Ellipsoid>& obstacles() const { return obstacles_; }
  double margin() const { return margin_; }
  // The clearance a perceived obstacle (Ellipsoid::perceived) needs instead of margin (clamped to it;
  // < 0: margin). Clearance() credits the difference, so every check above is unchanged.
  void SetPerceivedMargin(double margin);
  // The margin obstacle i needs (margin(), or the perceived one's).
  double MarginFor(std::size_t i) const {
    return margin_ - (i < obstacles_.size() && obstacles_[i].perceived ? perceived_credit_ : 0.0);
  }

  // Certified lower bound on the distance between the robot at `p` and the nearest obstacle (< 0:
  // overlap; for a spherical robot the exact signed value while its centre is outside). Obstacles whose bounding sphere
  // is farther than `cutoff` are not evaluated exactly, so the result is exact only up to `cutoff`. +inf with no
  // obstacles. `nearest` receives the index of the obstacle giving the result (-1 when none is closer than cutoff).
  double Clearance(const Eigen::Vector3d& p, double cutoff = 1e300, int* nearest = nullptr) const;

  // True when the robot keeps at least `margin` clearance at every instant of the segment that holds
  // `accel` for `duration` from x0. `checks` (optional) counts the clearance evaluations; `hit`
  // receives the offending obstacle index (-1 when free).
  bool SegmentFree(const Vector6d& x0, const Eigen::Vector3d& accel, double duration, int* checks = nullptr,
                   int* hit = nullptr) const;

  // True when the robot at p keeps `margin` + `extra` clearance.
  bool PointFree(const Eigen::Vector3d& p, double extra = 0.0) const;

  // An escape from a start inside the margin of some obstacles (one appeared beside the robot, or it
  // drifted there): obstacle j's margin is `start_margin[j]` (< margin) within `free_radius` of `anchor`
  // (the robot's stopping distance), and grows back to the full margin at `growth` per metre beyond it.
  // A plan must so first get away from such an obstacle, then go on; the others keep the full margin.
  // Clearance() credits the difference, so every check above is unchanged. An empty `start_margin` (or
  // entries >= margin) clears the escape. The credited clearance is (1 + growth)-Lipschitz.
  void SetEscape(Escape escape);
  const Escape& escape() const { return escape_; }

 private:
  double ExactDistance(std::size_t i, const Eigen::Vector3d& p) const;
  double EscapeCredit(std::size_t i, const Eigen::Vector3d& p) const;

  Eigen::Vector3d robot_semi_axes_;
  double robot_radius_bound_;  // largest robot semi-axis
  double margin_;
  double perceived_credit_ = 0.0;  // margin_ less a perceived obstacle's margin
  std::unique_ptr<EllipsoidShape> robot_shape_;
  std::unique_ptr<btSphereShape> robot_point_;  // set for a spherical robot: its centre for GJK
  std::vector<rattle::Ellipsoid> obstacles_;
  std::vector<std::unique_ptr<EllipsoidShape>> shapes_;
  std::vector<double> obstacle_radius_bound_;  // largest semi-axis of each obstacle
  Escape escape_;
};

}  // namespace rattle_planner
