// Semantic checks of a parsed scenario: ranges, physical feasibility, bounds and collisions.
#include <cmath>
#include <set>

#include "rattle_core/scenario.h"
#include "rattle_core/yaml_read.h"

namespace rattle {
namespace {

[[noreturn]] void Fail(const std::string& key, const std::string& problem) { throw ScenarioError(key, problem); }

using yaml::Index;

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

template <typename Vec>
void RequirePositive(const Vec& v, const std::string& key) {
  for (int i = 0; i < v.size(); ++i) {
    if (!(v(i) > 0.0)) Fail(Index(key, i), "must be > 0, got " + Fmt(v(i)));
  }
}

template <typename Vec>
void RequireNonNegative(const Vec& v, const std::string& key) {
  for (int i = 0; i < v.size(); ++i) {
    if (!(v(i) >= 0.0)) Fail(Index(key, i), "must be >= 0, got " + Fmt(v(i)));
  }
}

void RequirePositive(double v, const std::string& key) {
  if (!(v > 0.0)) Fail(key, "must be > 0, got " + Fmt(v));
}

// Physical plausibility for a free-flyer in an ISS module: beyond `most` the value is not a scenario
// but a typo, and would drive the simulation to infinities (a 1e19 N disturbance on 10 kg).
template <typename Vec>
void RequireAtMost(const Vec& v, const Vec& most, const std::string& key, const std::string& unit) {
  for (int i = 0; i < v.size(); ++i) {
    if (!(v(i) <= most(i))) Fail(Index(key, i), "must be <= " + Fmt(most(i)) + " " + unit + ", got " + Fmt(v(i)));
  }
}

void RequireWithin(double v, double least, double most, const std::string& key, const std::string& unit) {
  if (!(v >= least && v <= most)) {
    Fail(key, "must be in [" + Fmt(least) + ", " + Fmt(most) + "] " + unit + ", got " + Fmt(v));
  }
}

template <typename Vec>
void RequireWithin(const Vec& v, double least, double most, const std::string& key, const std::string& unit) {
  for (int i = 0; i < v.size(); ++i) RequireWithin(v(i), least, most, Index(key, i), unit);
}

void RequireTriangleInequality(const Eigen::Vector3d& inertia, const std::string& key) {
  if (!InertiaFeasible(inertia)) {
    Fail(key, "violates the triangle inequality (each principal inertia must be at most the sum of the other two)");
  }
}

void RequireInertia(const Eigen::Vector3d& inertia, const std::string& key) {
  RequirePositive(inertia, key);
  RequireTriangleInequality(inertia, key);
}

void RequireUnitQuaternion(const Eigen::Vector4d& q, const std::string& key) {
  if (std::abs(q.norm() - 1.0) > 1e-3) Fail(key, "must be a unit quaternion [x, y, z, w], norm is " + Fmt(q.norm()));
}

void RequireFreePosition(const Scenario& s, const Eigen::Vector3d& p, const std::string& key) {
  if (!s.bounds.Contains(p))
    Fail(key, "is outside bounds (min " + Fmt(s.bounds.min.x()) + " " + Fmt(s.bounds.min.y()) + " " +
                  Fmt(s.bounds.min.z()) + ", max " + Fmt(s.bounds.max.x()) + " " + Fmt(s.bounds.max.y()) + " " +
                  Fmt(s.bounds.max.z()) + ")");
  for (const Ellipsoid& e : s.obstacles) {
    const double d = e.SphereDistance(p, s.robot.radius);
    if (d < 0.0) Fail(key, "is in collision with obstacle '" + e.name + "' (clearance " + Fmt(d) + " m)");
  }
}

}  // namespace

bool Bounds::Contains(const Eigen::Vector3d& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

bool InertiaFeasible(const Eigen::Vector3d& inertia) {
  return (inertia.array() > 0.0).all() && inertia.x() <= inertia.y() + inertia.z() &&
         inertia.y() <= inertia.x() + inertia.z() && inertia.z() <= inertia.x() + inertia.y();
}

void ValidateScenario(const Scenario& s) {
  if (s.name.empty()) Fail("name", "must be a non-empty string");
  RequirePositive(s.duration_limit, "duration_limit");
  RequirePositive(s.real_time_factor, "real_time_factor");
  for (int i = 0; i < 3; ++i) {
    if (!(s.bounds.min(i) < s.bounds.max(i)))
      Fail(Index("bounds.max", i), "must be greater than bounds.min[" + std::to_string(i) + "]");
  }

  RequireWithin(s.robot.radius, 0.01, 2.0, "robot.radius", "m");
  RequireWithin(s.robot.max_payload, 0.0, 1000.0, "robot.max_payload", "kg");
  RequireWithin(s.robot.truth.mass, 0.1, 1000.0, "robot.truth.mass", "kg");
  RequireWithin(s.robot.truth.inertia, 1e-5, 100.0, "robot.truth.inertia", "kg m^2");
  RequireTriangleInequality(s.robot.truth.inertia, "robot.truth.inertia");
  if (!(s.robot.truth.com_offset.norm() < s.robot.radius))
    Fail("robot.truth.com_offset", "must lie inside robot.radius");
  RequirePositive(s.robot.estimate(0), "robot.estimate.mass");
  RequireInertia(s.robot.estimate.tail<3>(), "robot.estimate.inertia");
  RequirePositive(s.robot.sigma, "robot.estimate.sigma");
  RequirePositive(s.robot.force_limit, "robot.force_limit");
  RequirePositive(s.robot.torque_limit, "robot.torque_limit");

  std::set<std::string> names;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Ellipsoid& e = s.obstacles[i];
    RequirePositive(e.semi_axes, Index("obstacles", i) + ".semi_axes");
    if (!names.insert(e.name).second) Fail(Index("obstacles", i) + ".name", "duplicate obstacle name '" + e.name + "'");
  }

  RequireUnitQuaternion(s.start.orientation, "start.orientation");
  RequireUnitQuaternion(s.goal.orientation, "goal.orientation");
  RequirePositive(s.goal.tolerance, "goal.tolerance");
  RequirePositive(s.goal.attitude_tolerance, "goal.attitude_tolerance");
  RequireFreePosition(s, s.start.position, "start.position");
  RequireFreePosition(s, s.goal.position, "goal.position");

  InertialParams body = s.robot.truth;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const ScenarioEvent& ev = s.events[i];
    const std::string key = Index("events", i);
    if (!(ev.t >= 0.0)) Fail(key + ".t", "must be >= 0, got " + Fmt(ev.t));
    if (!(ev.t < s.duration_limit)) Fail(key + ".t", "must be before duration_limit (" + Fmt(s.duration_limit) + " s)");
    std::visit(Overloaded{[&](const AddObstacleEvent& e) {
                            RequirePositive(e.obstacle.semi_axes, key + ".obstacle.semi_axes");
                            if (!names.insert(e.obstacle.name).second) {
                              Fail(key + ".obstacle.name",
                                   "an obstacle named '" + e.obstacle.name + "' already exists at that time");
                            }
                          },
                          [&](const RemoveObstacleEvent& e) {
                            if (names.erase(e.name) == 0) {
                              Fail(key + ".name", "no obstacle named '" + e.name + "' exists at that time");
                            }
                          },
                          [&](const AttachPayloadEvent& e) {
                            RequirePositive(e.mass, key + ".mass");
                            RequireNonNegative(e.inertia, key + ".inertia");
                            body.mass += e.mass;
                            body.inertia += e.inertia;
                            if (e.com_offset) body.com_offset = *e.com_offset;
                            if (!InertiaFeasible(body.inertia)) {
                              Fail(key + ".inertia", "the inertia after the grasp violates the triangle inequality");
                            }
                            if (!(body.com_offset.norm() < s.robot.radius))
                              Fail(key + ".com_offset", "must lie inside robot.radius");
                          }},
               ev.action);
  }

  RequireNonNegative(s.noise.process, "noise.process");
  RequireNonNegative(s.noise.measurement, "noise.measurement");
  RequireNonNegative(s.noise.imu, "noise.imu");
  RequireAtMost(s.noise.process, (Vector6d() << 10, 10, 10, 1, 1, 1).finished(), "noise.process", "(N, N m)");
  RequireAtMost(s.noise.measurement, Eigen::Vector4d(1.0, 1.0, 1.0, 1.0), "noise.measurement", "(m, m/s, rad, rad/s)");
  RequireAtMost(s.noise.imu, Eigen::Vector2d(10.0, 1.0), "noise.imu", "(m/s^2, rad/s)");

  RequireWithin(s.sim.rate, 250.0, 100000.0, "sim.rate", "Hz");
  RequirePositive(s.sim.publish_rate, "sim.publish_rate");
  const double ratio = s.sim.rate / s.sim.publish_rate;
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
    Fail("sim.publish_rate", "sim.rate must be a whole multiple of it");
  }
  RequireWithin(s.sim.drag_coefficient, 0.0, 100.0, "sim.drag_coefficient", "N s^2/m^2");
  RequirePositive(s.sim.watchdog_timeout, "sim.watchdog_timeout");

  RequirePositive(s.fsw.inertia.mass, "fsw.inertia.mass");
  RequireInertia(s.fsw.inertia.inertia, "fsw.inertia.inertia");
  if (!(s.fsw.inertia.com_offset.norm() < s.robot.radius))
    Fail("fsw.inertia.com_offset", "must lie inside robot.radius");
}

}  // namespace rattle
