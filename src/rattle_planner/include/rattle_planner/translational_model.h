#pragma once
// Translational dynamics used by the global planner (paper eq. 4 without rotation): a point mass
// m_hat under a world-frame force held constant, x = [r, v]. Exact closed forms, no integration error.

#include <Eigen/Core>

namespace rattle_planner {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// State after holding the constant acceleration `accel` [m/s^2] for `t` seconds from x = [r, v].
Vector6d PropagateConstantAccel(const Vector6d& x, const Eigen::Vector3d& accel, double t);

// Largest speed on the segment: |v(t)| is convex in t, so it is attained at an end.
double SegmentMaxSpeed(const Vector6d& x0, const Eigen::Vector3d& accel, double duration);

// Per-axis extremes of the position over the segment (quadratic in t; the vertex is included when
// it falls inside the segment).
void SegmentPositionExtremes(const Vector6d& x0, const Eigen::Vector3d& accel, double duration, Eigen::Vector3d* lo,
                             Eigen::Vector3d* hi);

}  // namespace rattle_planner
