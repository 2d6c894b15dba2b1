#include "rattle_planner/translational_model.h"

#include <algorithm>

namespace rattle_planner {

Vector6d PropagateConstantAccel(const Vector6d& x, const Eigen::Vector3d& accel, double t) {
  Vector6d out;
  out.head<3>() = x.head<3>() + x.tail<3>() * t + 0.5 * accel * t * t;
  out.tail<3>() = x.tail<3>() + accel * t;
  return out;
}

double SegmentMaxSpeed(const Vector6d& x0, const Eigen::Vector3d& accel, double duration) {
  return std::max(x0.tail<3>().norm(), (x0.tail<3>() + accel * duration).norm());
}

void SegmentPositionExtremes(const Vector6d& x0, const Eigen::Vector3d& accel, double duration, Eigen::Vector3d* lo,
                             Eigen::Vector3d* hi) {
  const Vector6d x1 = PropagateConstantAccel(x0, accel, duration);
  for (int i = 0; i < 3; ++i) {
    double a = std::min(x0(i), x1(i));
    double b = std::max(x0(i), x1(i));
    if (accel(i) != 0.0) {
      const double t_vertex = -x0(3 + i) / accel(i);
      if (t_vertex > 0.0 && t_vertex < duration) {
        const double p = x0(i) + x0(3 + i) * t_vertex + 0.5 * accel(i) * t_vertex * t_vertex;
        a = std::min(a, p);
        b = std::max(b, p);
      }
    }
    (*lo)(i) = a;
    (*hi)(i) = b;
  }
}

}  // namespace rattle_planner
