#pragma once
// One clearance model for both planners. The local planner keeps the robot's bounding sphere plus its
// obstacle_margin plus the tube's margin along an obstacle's normal (sqrt(3) z_box + z_round, from
// rattle/tube) from every obstacle, and its positions Z's position bound inside the scenario's bounds.
// The global planner plans with the same clearance and a slack beyond it, so that every passage it
// routes through is one the local planner can fly at the current estimate (before, it planned with a
// fixed 0.06 m and routed through passages the tube then closed). ROS-free.
//
// A perceived obstacle (Ellipsoid::perceived: crew, cargo, seen by the robot's sensors and reported in
// its navigation frame) needs less: between the robot and what it sees the slow navigation bias cancels,
// so the tube's part is its navigation-frame error (sqrt(3) z_box + z_round_perceived), plus how far the
// perception's report may lag the bias (perception_staleness). The module's own obstacles and the bounds,
// known in the map, keep the true error's whole Z.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/scenario.h"

namespace rattle_planner {

// What the tube asks of a plan (rattle_msgs/Tube).
struct TubeClearance {
  double margin = 0.0;      // along any obstacle normal: sqrt(3) z_box + z_round [m]
  double position = 0.0;    // Z's position bound: the bounds shrink by it [m]
  double floor = 0.0;       // the margin once the mass is known (Z's parts but the mass term) [m]
  double perceived = -1.0;  // along a perceived obstacle's normal: sqrt(3) z_box + z_round_perceived [m]; < 0: margin
};

// The tube's margin along any obstacle normal from rattle/tube's parts: sqrt(3) z_box + z_round.
inline double TubeMargin(double z_box, double z_round) { return std::sqrt(3.0) * z_box + z_round; }
// ... from a perceived obstacle (z_round_perceived); -1 (no relief) when the tube does not give that part.
inline double PerceivedTubeMargin(double z_box, double z_round_perceived) {
  return z_round_perceived > 0.0 && std::isfinite(z_round_perceived) ? TubeMargin(z_box, z_round_perceived) : -1.0;
}

struct ClearanceModel {
  double local_margin = 0.02;  // the local planner's obstacle_margin [m]
  double slack = 0.005;        // the global plan's distance from the local planner's limit [m]
  // How far a perceived obstacle's reported centre may be from where the robot would see it now: the
  // simulator re-detects when the navigation bias has moved 5 mm (astrobee_sim_lite Simulator::
  // kRedetectShift), plus one navigation step's bias increment at 3.9 sigma (2.5 mm at the 2 cm default).
  double perception_staleness = 0.0075;  // [m]
  // How far a perceived obstacle's report may move from the one the local plan in force was made with
  // before the local planner plans again (MovedPerceivedNear): the robot flies the plan in its navigation
  // frame, so it moved as much against the obstacle.
  double replan_shift = 0.01;  // [m]

  // Clearance beyond contact the global planner demands with this tube.
  double GlobalMargin(const TubeClearance& tube) const { return local_margin + tube.margin + slack; }
  // ... and once the mass is known.
  double FloorMargin(const TubeClearance& tube) const { return local_margin + tube.floor + slack; }
  // How much less of the tube a perceived obstacle needs than the others (>= 0).
  double PerceivedRelief(const TubeClearance& tube) const {
    return tube.perceived < 0.0 ? 0.0
                                : std::max(0.0, tube.margin - (tube.perceived + perception_staleness + replan_shift));
  }
  // The global planner's clearance from a perceived obstacle with this tube.
  double PerceivedMargin(const TubeClearance& tube) const { return GlobalMargin(tube) - PerceivedRelief(tube); }
  // The local planner's clearance from a perceived obstacle (the global plan's less the slack).
  double LocalPerceivedMargin(const TubeClearance& tube) const { return PerceivedMargin(tube) - slack; }
  // What the plan in force must keep from a perceived obstacle that has only moved since the plan was made
  // (each report carries the navigation bias of its detection, so the reports wander with it against the
  // plan): half the local planner's clearance. The local planner keeps the whole from the current report,
  // so it flies at most the other half beside such a plan's reference, which stays clear of contact by as
  // much. Map obstacles, new obstacles and a tube that grew are checked with the full clearance.
  double KeptPlanPerceivedMargin(const TubeClearance& tube) const { return 0.5 * LocalPerceivedMargin(tube); }
  // The bounds shrunk by Z's position bound, but never past `start` or `goal` on any side (the robot is
  // there already; a goal that near a bound is the scenario's choice), nor to nothing.
  rattle::Bounds GlobalBounds(const rattle::Bounds& bounds, const TubeClearance& tube, const Eigen::Vector3d& start,
                              const Eigen::Vector3d& goal) const;
};

// A perceived obstacle's relief holds while the plan in force was made with its current report: the robot
// flies its plan in the navigation frame, so a report that moved since (the bias at its detection moved)
// moved the robot against the obstacle by as much. The index in `now` of the first perceived obstacle
// that moved more than `shift` since `planned` (matched by name; a new one counts) and whose box is within
// `reach` of a robot of radius `robot_radius` at `p`; -1 when none.
int MovedPerceivedNear(const std::vector<rattle::Ellipsoid>& planned, const std::vector<rattle::Ellipsoid>& now,
                       const Eigen::Vector3d& p, double robot_radius, double reach, double shift);

// The first obstacle of `now` that is not in `planned` at all (by name; a crew member who just appeared) and
// whose box lies within `reach` of the robot sphere at p, or -1.
int AppearedNear(const std::vector<rattle::Ellipsoid>& planned, const std::vector<rattle::Ellipsoid>& now,
                 const Eigen::Vector3d& p, double robot_radius, double reach);

// Why no route is flyable: a route was found with `found` of clearance beyond contact but none with
// `not_found` (the next margin tried), and the current tube needs `needed`.
std::string DescribeNarrowPassage(double found, double not_found, double needed, const ClearanceModel& model,
                                  const TubeClearance& tube);

}  // namespace rattle_planner
