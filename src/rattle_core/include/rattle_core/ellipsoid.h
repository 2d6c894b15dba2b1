#pragma once
// Axis-aligned ellipsoids (paper section II-B: obstacles as {c_x, c_y, c_z, r_x, r_y, r_z}) and exact
// Euclidean distances from points and spheres to them.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rattle {

struct Ellipsoid {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();     // world frame [m]
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();  // along world x, y, z [m], all > 0
  // Seen by the robot's own sensors rather than known in the map: its position is reported in the robot's
  // navigation frame (the true one plus gnc/ekf's slow position bias, which then cancels between robot and
  // obstacle), so the clearance to it needs the tube's navigation-frame error, not the true error's bias.
  bool perceived = false;

  // True when p is inside or on the surface.
  bool Contains(const Eigen::Vector3d& p) const;

  // Signed Euclidean distance from p to the surface: > 0 outside, < 0 inside [m]. When `closest`
  // is given it receives the nearest surface point.
  double SignedDistance(const Eigen::Vector3d& p, Eigen::Vector3d* closest = nullptr) const;

  // Signed clearance between a sphere (centre p, radius r) and the ellipsoid; < 0 means overlap.
  double SphereDistance(const Eigen::Vector3d& p, double radius) const;
};

// Smallest SphereDistance over a set (+infinity for an empty set).
double MinSphereDistance(const std::vector<Ellipsoid>& obstacles, const Eigen::Vector3d& p, double radius);

}  // namespace rattle
