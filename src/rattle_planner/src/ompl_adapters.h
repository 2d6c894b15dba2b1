#pragma once
// The pieces that put the global planning problem onto OMPL's control layer (private header).

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "rattle_core/scenario.h"
#include "rattle_planner/collision_checker.h"
#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {
namespace detail {

namespace ob = ompl::base;
namespace oc = ompl::control;

Vector6d ToVector(const ob::State* state);
void FromVector(const Vector6d& x, ob::State* state);

// [r, v] with the reference's tree distance |dr| + w |dv| (a metric, as GNAT requires).
class PlannerStateSpace final : public ob::RealVectorStateSpace {
 public:
  PlannerStateSpace(const rattle::Bounds& bounds, double max_speed, double velocity_weight);
  double distance(const ob::State* a, const ob::State* b) const override;

 private:
  double velocity_weight_;
};

// The position, on a grid of `cell` metres (KPIECE1's projection).
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, double cell);
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override;
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override;

 private:
  double cell_;
};

// Uniform samples: position in the bounds, velocity in the speed ball; seeded per plan.
class SeededStateSampler final : public ob::StateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, const rattle::Bounds& bounds, double max_speed, unsigned int seed);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;

 private:
  rattle::Bounds bounds_;
  double max_speed_;
};

// A state OMPL checks step by step (SST): in bounds, under the speed limit, and clear of obstacles
// by the margin plus half the step length, so nothing between two checked steps can touch either.
class StepValidityChecker final : public ob::StateValidityChecker {
 public:
  StepValidityChecker(const ob::SpaceInformationPtr& si, const rattle::Bounds& bounds, double max_speed,
                      double step_length, const CollisionChecker* checker);
  bool isValid(const ob::State* state) const override;

 private:
  rattle::Bounds bounds_;
  double max_speed_;
  double half_step_;
  const CollisionChecker* checker_;
};

// Constant world-frame force over the step, closed form, with the current mass estimate.
class PrimitivePropagator final : public oc::StatePropagator {
 public:
  PrimitivePropagator(const oc::SpaceInformationPtr& si, double mass);
  void propagate(const ob::State* start, const oc::Control* control, double duration, ob::State* result) const override;
  bool canPropagateBackward() const override { return false; }

 private:
  double inverse_mass_;
};

// Draws one of the primitives at random (OMPL planners that sample controls, e.g. SST).
class PrimitiveControlSampler final : public oc::ControlSampler {
 public:
  PrimitiveControlSampler(const oc::ControlSpace* space, const std::vector<Eigen::Vector3d>* primitives,
                          unsigned int seed);
  void sample(oc::Control* control) override;

 private:
  const std::vector<Eigen::Vector3d>* primitives_;
};

// The RRT's steer: tries the primitives from `source` (every one, or one at random), keeps the
// collision-free one ending nearest `dest` and writes its end state into `dest`. Bounds, speed and
// collisions are checked over the whole segment analytically / by conservative advancement.
class PrimitiveSteer final : public oc::DirectedControlSampler {
 public:
  PrimitiveSteer(const oc::SpaceInformation* si, const GlobalPlannerSettings* settings,
                 const std::vector<Eigen::Vector3d>* primitives, const rattle::Bounds& bounds, double mass,
                 const CollisionChecker* checker, unsigned int seed);
  unsigned int sampleTo(oc::Control* control, const ob::State* source, ob::State* dest) override;
  unsigned int sampleTo(oc::Control* control, const oc::Control* previous, const ob::State* source,
                        ob::State* dest) override;

  // True when holding `force` from x0 for the primitive's duration stays valid.
  bool SegmentValid(const Vector6d& x0, const Eigen::Vector3d& accel) const;

 private:
  const GlobalPlannerSettings* settings_;
  const std::vector<Eigen::Vector3d>* primitives_;
  rattle::Bounds bounds_;
  double inverse_mass_;
  const CollisionChecker* checker_;
  unsigned int steps_;
  ompl::RNG rng_;
  std::vector<std::pair<double, std::size_t>> candidates_;  // (distance to the sample, primitive), reused
};

// Goal region: position within the tolerance; samples (for the goal bias) are at rest in the ball.
class PositionGoal final : public ob::GoalSampleableRegion {
 public:
  PositionGoal(const ob::SpaceInformationPtr& si, const Eigen::Vector3d& goal, double tolerance, unsigned int seed);
  double distanceGoal(const ob::State* state) const override;
  // As GoalRegion's, and remembers that a tree state reached the region (SST reports its solution
  // only when it stops, so this is how a plan stops at its first solution).
  bool isSatisfied(const ob::State* state, double* distance) const override;
  void sampleGoal(ob::State* state) const override;
  unsigned int maxSampleCount() const override;
  bool reached() const { return reached_; }

 private:
  mutable bool reached_ = false;
  Eigen::Vector3d goal_;
  double tolerance_;
  mutable ompl::RNG rng_;
};

}  // namespace detail
}  // namespace rattle_planner
