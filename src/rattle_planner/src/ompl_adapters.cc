#include "ompl_adapters.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rattle_planner {
namespace detail {

Vector6d ToVector(const ob::State* state) {
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Vector6d x;
  for (int i = 0; i < 6; ++i) x(i) = v[i];
  return x;
}

void FromVector(const Vector6d& x, ob::State* state) {
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < 6; ++i) v[i] = x(i);
}

namespace {

Eigen::Vector3d RandomInBall(ompl::RNG* rng, double radius) {
  for (;;) {
    const Eigen::Vector3d v(rng->uniformReal(-1, 1), rng->uniformReal(-1, 1), rng->uniformReal(-1, 1));
    if (v.squaredNorm() <= 1.0) return radius * v;
  }
}

bool WithinBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const rattle::Bounds& b) {
  return (lo.array() >= b.min.array()).all() && (hi.array() <= b.max.array()).all();
}

}  // namespace

PlannerStateSpace::PlannerStateSpace(const rattle::Bounds& bounds, double max_speed, double velocity_weight)
    : ob::RealVectorStateSpace(6), velocity_weight_(velocity_weight) {
  ob::RealVectorBounds b(6);
  for (int i = 0; i < 3; ++i) {
    b.setLow(i, bounds.min(i));
    b.setHigh(i, bounds.max(i));
    b.setLow(3 + i, -max_speed);
    b.setHigh(3 + i, max_speed);
  }
  setBounds(b);
}

double PlannerStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const double* x = a->as<StateType>()->values;
  const double* y = b->as<StateType>()->values;
  const double dp =
      std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
  const double dv =
      std::sqrt((x[3] - y[3]) * (x[3] - y[3]) + (x[4] - y[4]) * (x[4] - y[4]) + (x[5] - y[5]) * (x[5] - y[5]));
  return dp + velocity_weight_ * dv;
}

PositionProjection::PositionProjection(const ob::StateSpace* space, double cell)
    : ob::ProjectionEvaluator(space), cell_(cell) {}

void PositionProjection::defaultCellSizes() { cellSizes_.assign(3, cell_); }

void PositionProjection::project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const {
  projection = ToVector(state).head<3>();
}

SeededStateSampler::SeededStateSampler(const ob::StateSpace* space, const rattle::Bounds& bounds, double max_speed,
                                       unsigned int seed)
    : ob::StateSampler(space), bounds_(bounds), max_speed_(max_speed) {
  rng_.setLocalSeed(seed);
}

void SeededStateSampler::sampleUniform(ob::State* state) {
  Vector6d x;
  for (int i = 0; i < 3; ++i) x(i) = rng_.uniformReal(bounds_.min(i), bounds_.max(i));
  x.tail<3>() = RandomInBall(&rng_, max_speed_);
  FromVector(x, state);
}

void SeededStateSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  Vector6d x = ToVector(near);
  x.head<3>() += RandomInBall(&rng_, distance);
  x.head<3>() = x.head<3>().cwiseMax(bounds_.min).cwiseMin(bounds_.max);
  FromVector(x, state);
}

void SeededStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  Vector6d x = ToVector(mean);
  for (int i = 0; i < 3; ++i)
    x(i) = std::min(std::max(x(i) + rng_.gaussian(0, std_dev), bounds_.min(i)), bounds_.max(i));
  FromVector(x, state);
}

StepValidityChecker::StepValidityChecker(const ob::SpaceInformationPtr& si, const rattle::Bounds& bounds,
                                         double max_speed, double step_length, const CollisionChecker* checker)
    : ob::StateValidityChecker(si),
      bounds_(bounds),
      max_speed_(max_speed),
      half_step_(0.5 * step_length),
      checker_(checker) {}

bool StepValidityChecker::isValid(const ob::State* state) const {
  const Vector6d x = ToVector(state);
  if (!x.allFinite()) return false;
  // The position is quadratic between steps; its overshoot past a checked step is below
  // a dt^2 / 8 (micrometres here), which the shrunken box absorbs.
  constexpr double kBoxShrink = 1e-5;
  const Eigen::Vector3d p = x.head<3>();
  if ((p.array() < bounds_.min.array() + kBoxShrink).any() || (p.array() > bounds_.max.array() - kBoxShrink).any()) {
    return false;
  }
  if (x.tail<3>().norm() > max_speed_ * (1.0 + 1e-9)) return false;  // the tolerance of the start check
  return checker_->PointFree(p, half_step_);
}

PrimitivePropagator::PrimitivePropagator(const oc::SpaceInformationPtr& si, double mass)
    : oc::StatePropagator(si), inverse_mass_(1.0 / mass) {}

void PrimitivePropagator::propagate(const ob::State* start, const oc::Control* control, double duration,
                                    ob::State* result) const {
  const double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  const Eigen::Vector3d accel(u[0] * inverse_mass_, u[1] * inverse_mass_, u[2] * inverse_mass_);
  FromVector(PropagateConstantAccel(ToVector(start), accel, duration), result);
}

PrimitiveControlSampler::PrimitiveControlSampler(const oc::ControlSpace* space,
                                                 const std::vector<Eigen::Vector3d>* primitives, unsigned int seed)
    : oc::ControlSampler(space), primitives_(primitives) {
  rng_.setLocalSeed(seed);
}

void PrimitiveControlSampler::sample(oc::Control* control) {
  const auto& f = (*primitives_)[rng_.uniformInt(0, static_cast<int>(primitives_->size()) - 1)];
  double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
  for (int i = 0; i < 3; ++i) u[i] = f(i);
}

PrimitiveSteer::PrimitiveSteer(const oc::SpaceInformation* si, const GlobalPlannerSettings* settings,
                               const std::vector<Eigen::Vector3d>* primitives, const rattle::Bounds& bounds,
                               double mass, const CollisionChecker* checker, unsigned int seed)
    : oc::DirectedControlSampler(si),
      settings_(settings),
      primitives_(primitives),
      bounds_(bounds),
      inverse_mass_(1.0 / mass),
      checker_(checker),
      steps_(settings->StepsPerPrimitive()) {
  rng_.setLocalSeed(seed);
  candidates_.reserve(primitives->size());
}

bool PrimitiveSteer::SegmentValid(const Vector6d& x0, const Eigen::Vector3d& accel) const {
  const double duration = settings_->hold_time;
  if (SegmentMaxSpeed(x0, accel, duration) > settings_->max_speed) return false;
  Eigen::Vector3d lo, hi;
  SegmentPositionExtremes(x0, accel, duration, &lo, &hi);
  if (!WithinBox(lo, hi, bounds_)) return false;
  return checker_->SegmentFree(x0, accel, duration);
}

unsigned int PrimitiveSteer::sampleTo(oc::Control* control, const ob::State* source, ob::State* dest) {
  const Vector6d x0 = ToVector(source);
  const Vector6d target = ToVector(dest);
  const double w = settings_->velocity_weight;
  const std::size_t n = primitives_->size();
  // Candidates ordered by how near their end lands to the sample; the first valid one wins, so
  // segments farther than a valid one are never checked.
  candidates_.clear();
  if (settings_->steer_best_primitive) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vector6d end = PropagateConstantAccel(x0, (*primitives_)[i] * inverse_mass_, settings_->hold_time);
      candidates_.emplace_back(
          (end.head<3>() - target.head<3>()).norm() + w * (end.tail<3>() - target.tail<3>()).norm(), i);
    }
    std::sort(candidates_.begin(), candidates_.end());
  } else {
    candidates_.emplace_back(0.0, static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(n) - 1)));
  }
  // Only the nearest `steer_checked_candidates` are collision-checked (0: all): when the best one is
  // blocked the sample is given up, which measured 5x cheaper than checking down the list (make bench:
  // p50 13 against 66 ms, the same plan durations), the tree growing elsewhere instead.
  const int limit = settings_->steer_checked_candidates;
  int tried = 0;
  for (const auto& candidate : candidates_) {
    if (limit > 0 && tried++ >= limit) break;
    const Eigen::Vector3d& force = (*primitives_)[candidate.second];
    const Eigen::Vector3d accel = force * inverse_mass_;
    if (!SegmentValid(x0, accel)) continue;
    double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    for (int i = 0; i < 3; ++i) u[i] = force(i);
    FromVector(PropagateConstantAccel(x0, accel, settings_->hold_time), dest);
    return steps_;
  }
  return 0;
}

unsigned int PrimitiveSteer::sampleTo(oc::Control* control, const oc::Control* /*previous*/, const ob::State* source,
                                      ob::State* dest) {
  return sampleTo(control, source, dest);
}

PositionGoal::PositionGoal(const ob::SpaceInformationPtr& si, const Eigen::Vector3d& goal, double tolerance,
                           unsigned int seed)
    : ob::GoalSampleableRegion(si), goal_(goal), tolerance_(tolerance) {
  setThreshold(tolerance);
  rng_.setLocalSeed(seed);
}

double PositionGoal::distanceGoal(const ob::State* state) const { return (ToVector(state).head<3>() - goal_).norm(); }

bool PositionGoal::isSatisfied(const ob::State* state, double* distance) const {
  const bool satisfied = ob::GoalRegion::isSatisfied(state, distance);
  reached_ = reached_ || satisfied;
  return satisfied;
}

void PositionGoal::sampleGoal(ob::State* state) const {
  Vector6d x = Vector6d::Zero();
  x.head<3>() = goal_ + RandomInBall(&rng_, tolerance_);
  FromVector(x, state);
}

unsigned int PositionGoal::maxSampleCount() const { return std::numeric_limits<unsigned int>::max(); }

}  // namespace detail
}  // namespace rattle_planner
