#pragma once
// Cross-product matrix [v]x, so that Skew(a) * b == a.cross(b).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rattle {

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace rattle
