#include "rattle_planner/global_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "ompl_adapters.h"
#include "rattle_planner/plan_shortcut.h"

namespace rattle_planner {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
using detail::FromVector;
using detail::ToVector;

// OMPL's RRT and SST with their random generator seeded per plan (it is a protected member).
class SeededRrt final : public oc::RRT {
 public:
  SeededRrt(const oc::SpaceInformationPtr& si, unsigned int seed) : oc::RRT(si) { rng_.setLocalSeed(seed); }
};
class SeededSst final : public oc::SST {
 public:
  SeededSst(const oc::SpaceInformationPtr& si, unsigned int seed) : oc::SST(si) { rng_.setLocalSeed(seed); }
};
class SeededKpiece final : public oc::KPIECE1 {
 public:
  SeededKpiece(const oc::SpaceInformationPtr& si, unsigned int seed) : oc::KPIECE1(si) { rng_.setLocalSeed(seed); }
};

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) { return Format("[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z()); }

// Silences OMPL's per-plan informational output once per process (it would log on every replan).
void QuietOmpl() {
  static const bool done = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)done;
}

}  // namespace

const char* GlobalPlanStatusName(GlobalPlanStatus status) {
  switch (status) {
    case GlobalPlanStatus::kSuccess:
      return "success";
    case GlobalPlanStatus::kInvalidInput:
      return "invalid input";
    case GlobalPlanStatus::kStartOutOfBounds:
      return "start outside bounds";
    case GlobalPlanStatus::kStartInCollision:
      return "start in collision";
    case GlobalPlanStatus::kGoalOutOfBounds:
      return "goal outside bounds";
    case GlobalPlanStatus::kGoalInCollision:
      return "goal in collision";
    case GlobalPlanStatus::kTimeout:
      return "no plan within the limit";
  }
  return "unknown";
}

GlobalPlanner::GlobalPlanner(const GlobalPlannerSettings& settings) : settings_(settings) {
  settings_.Validate();
  QuietOmpl();
}

GlobalPlanStatus GlobalPlanner::CheckProblem(const GlobalProblem& problem, const CollisionChecker& checker,
                                             std::string* reason) const {
  if (!problem.start.allFinite() || !problem.goal.allFinite()) {
    *reason = "start or goal is not finite";
    return GlobalPlanStatus::kInvalidInput;
  }
  if (!std::isfinite(problem.mass) || problem.mass <= 0.0) {
    *reason = Format("mass estimate %.6g kg is not positive", problem.mass);
    return GlobalPlanStatus::kInvalidInput;
  }
  if (!std::isfinite(problem.budget_scale) || problem.budget_scale <= 0.0 || problem.budget_scale > 1e3) {
    *reason = Format("budget scale %.6g is not in (0, 1000]", problem.budget_scale);
    return GlobalPlanStatus::kInvalidInput;
  }
  if (!problem.bounds.min.allFinite() || !problem.bounds.max.allFinite() ||
      (problem.bounds.min.array() >= problem.bounds.max.array()).any()) {
    *reason = "bounds are empty or not finite";
    return GlobalPlanStatus::kInvalidInput;
  }
  for (const auto& o : problem.obstacles) {
    if (!o.center.allFinite() || !o.semi_axes.allFinite() || (o.semi_axes.array() <= 0.0).any()) {
      *reason = "obstacle " + o.name + " has a non-finite centre or non-positive semi-axes";
      return GlobalPlanStatus::kInvalidInput;
    }
  }
  const double speed = problem.start.tail<3>().norm();
  if (speed > settings_.max_speed * (1.0 + 1e-9)) {
    *reason = Format("start speed %.4f m/s is above the limit %.4f m/s", speed, settings_.max_speed);
    return GlobalPlanStatus::kInvalidInput;
  }
  if (!problem.bounds.Contains(problem.start.head<3>())) {
    *reason = "start " + Vec(problem.start.head<3>()) + " is outside the bounds " + Vec(problem.bounds.min) + " - " +
              Vec(problem.bounds.max);
    return GlobalPlanStatus::kStartOutOfBounds;
  }
  int index = -1;
  double c = checker.Clearance(problem.start.head<3>(), 1e300, &index);
  if (c < checker.margin()) {
    *reason = "start " + Vec(problem.start.head<3>()) + " is in collision with obstacle " +
              checker.obstacles()[index].name + Format(" (clearance %.3f m, margin %.3f m)", c, checker.margin());
    return GlobalPlanStatus::kStartInCollision;
  }
  if (!problem.bounds.Contains(problem.goal)) {
    *reason = "goal " + Vec(problem.goal) + " is outside the bounds " + Vec(problem.bounds.min) + " - " +
              Vec(problem.bounds.max);
    return GlobalPlanStatus::kGoalOutOfBounds;
  }
  c = checker.Clearance(problem.goal, 1e300, &index);
  if (c < checker.margin()) {
    *reason = "goal " + Vec(problem.goal) + " is in collision with obstacle " + checker.obstacles()[index].name +
              Format(" (clearance %.3f m, margin %.3f m)", c, checker.margin());
    return GlobalPlanStatus::kGoalInCollision;
  }
  return GlobalPlanStatus::kSuccess;
}

std::vector<std::string> GlobalPlanner::SetEscape(const GlobalProblem& problem, CollisionChecker* checker) const {
  std::vector<std::string> names;
  double force = 0.0;
  for (const auto& f : settings_.PrimitiveForces()) force = std::max(force, f.cwiseAbs().maxCoeff());
  const double speed = problem.start.tail<3>().norm();
  // Braking on each axis at the primitives' force keeps the robot within this distance of the start.
  const double stop = force > 0.0 ? speed * speed * problem.mass / (2.0 * force) : 0.0;
  CollisionChecker probe(settings_.robot_semi_axes, 0.0);
  Escape escape;
  escape.anchor = problem.start.head<3>();
  escape.free_radius = stop;
  escape.growth = kEscapeGrowth;
  escape.start_margin.assign(problem.obstacles.size(), checker->margin());
  // The path of braking on each axis at the primitives' force (each velocity component to zero).
  const Eigen::Vector3d p0 = problem.start.head<3>(), v0 = problem.start.tail<3>();
  const double accel = force > 0.0 && problem.mass > 0.0 ? force / problem.mass : 0.0;
  const double t_stop = accel > 0.0 ? v0.cwiseAbs().maxCoeff() / accel : 0.0;
  auto braking = [&](double t) {
    Eigen::Vector3d p = p0;
    for (int a = 0; a < 3; ++a) {
      const double ta = std::min(t, std::fabs(v0(a)) / accel);
      p(a) += v0(a) * ta - 0.5 * std::copysign(accel, v0(a)) * ta * ta;
    }
    return p;
  };
  constexpr int kBrakingSamples = 12;
  for (std::size_t j = 0; j < problem.obstacles.size(); ++j) {
    probe.SetObstacles({problem.obstacles[j]});
    const double c = probe.Clearance(p0);
    const double need = checker->MarginFor(j);
    if (c > 0.0 && c < need) {
      escape.start_margin[j] = 0.5 * std::max(c - stop, 0.0);
      names.push_back(problem.obstacles[j].name);
      continue;
    }
    if (c <= 0.0 || t_stop <= 0.0) continue;  // in contact (refused), or at rest
    // Outside the margin but unable to brake before it (every primitive from the start entered it: fresh
    // corridor draw 327, a crew member appearing ahead of a robot at speed, was refused as a narrow
    // passage): the margin near the start is half the clearance kept while braking.
    double kept = c;
    for (int k = 1; k <= kBrakingSamples; ++k)
      kept = std::min(kept, probe.Clearance(braking(t_stop * k / kBrakingSamples)));
    if (kept < need) {
      escape.start_margin[j] = 0.5 * std::max(kept, 0.0);
      names.push_back(problem.obstacles[j].name);
    }
  }
  checker->SetEscape(std::move(escape));
  return names;
}

GlobalPlanResult GlobalPlanner::Plan(const GlobalProblem& problem, bool keep_tree) const {
  const auto t_begin = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count(); };
  GlobalPlanResult result;
  // A start inside the margin of some obstacles but clear of them (one appeared beside the robot, or it
  // tracked its plan a little close) is not refused: those obstacles' margin starts at half the clearance
  // the robot keeps while it stops, and grows back to the full margin at kEscapeGrowth per metre beyond its
  // stopping distance, so the plan first gets away from them, then goes on with the full margin (before,
  // the whole plan took half the start's clearance as its margin, and routed through passages the local
  // planner could not fly). Only a start in contact is in collision.
  const double margin = problem.margin >= 0.0 ? problem.margin : settings_.collision_margin;
  result.collision_margin = margin;
  CollisionChecker checker(settings_.robot_semi_axes, margin);
  checker.SetObstacles(problem.obstacles);
  checker.SetPerceivedMargin(problem.perceived_margin);
  if (problem.start.allFinite() && std::isfinite(problem.mass) && problem.mass > 0.0) {
    result.escaping = SetEscape(problem, &checker);
    result.escape = checker.escape();
  }
  result.status = CheckProblem(problem, checker, &result.reason);
  if (!result.ok()) {
    result.solve_time_s = elapsed();
    return result;
  }

  const std::vector<Eigen::Vector3d> primitives = settings_.PrimitiveForces();
  const unsigned int seed = problem.seed;
  auto space =
      std::make_shared<detail::PlannerStateSpace>(problem.bounds, settings_.max_speed, settings_.velocity_weight);
  const rattle::Bounds bounds = problem.bounds;
  const double max_speed = settings_.max_speed;
  space->setStateSamplerAllocator([bounds, max_speed, seed](const ob::StateSpace* s) {
    return std::make_shared<detail::SeededStateSampler>(s, bounds, max_speed, seed * 7919u + 1u);
  });
  double force_bound = 0.0;
  for (const auto& f : primitives) force_bound = std::max(force_bound, f.cwiseAbs().maxCoeff());
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 3);
  controls->setBounds(ob::RealVectorBounds(3));
  ob::RealVectorBounds control_bounds(3);
  control_bounds.setLow(-force_bound - 1e-12);
  control_bounds.setHigh(force_bound + 1e-12);
  controls->setBounds(control_bounds);
  controls->setControlSamplerAllocator([&primitives, seed](const oc::ControlSpace* cs) {
    return std::make_shared<detail::PrimitiveControlSampler>(cs, &primitives, seed * 104729u + 3u);
  });

  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setPropagationStepSize(settings_.integration_step);
  si->setMinMaxControlDuration(settings_.StepsPerPrimitive(), settings_.StepsPerPrimitive());
  si->setStatePropagator(std::make_shared<detail::PrimitivePropagator>(si, problem.mass));
  si->setStateValidityChecker(std::make_shared<detail::StepValidityChecker>(
      si, problem.bounds, settings_.max_speed, settings_.max_speed * settings_.integration_step, &checker));
  const GlobalPlannerSettings* settings = &settings_;
  const double mass = problem.mass;
  if (settings_.algorithm == GlobalAlgorithm::kRrt) {
    si->setDirectedControlSamplerAllocator(
        [settings, &primitives, bounds, mass, &checker, seed](const oc::SpaceInformation* s) {
          return std::make_shared<detail::PrimitiveSteer>(s, settings, &primitives, bounds, mass, &checker,
                                                          seed * 15485863u + 5u);
        });
  }
  if (settings_.algorithm == GlobalAlgorithm::kKpiece) {
    space->registerDefaultProjection(
        std::make_shared<detail::PositionProjection>(space.get(), settings_.kpiece_cell_size));
  }
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  FromVector(problem.start, start.get());
  pdef->addStartState(start);
  auto goal =
      std::make_shared<detail::PositionGoal>(si, problem.goal, settings_.goal_tolerance, seed * 2654435761u + 7u);
  pdef->setGoal(goal);

  ob::PlannerPtr planner;
  // RATTLE's RRT and the plain control RRT differ only in the steer (set above).
  if (settings_.algorithm == GlobalAlgorithm::kRrt || settings_.algorithm == GlobalAlgorithm::kControlRrt) {
    auto rrt = std::make_shared<SeededRrt>(si, seed);
    rrt->setGoalBias(settings_.goal_bias);
    rrt->setIntermediateStates(false);
    planner = rrt;
  } else if (settings_.algorithm == GlobalAlgorithm::kKpiece) {
    auto kpiece = std::make_shared<SeededKpiece>(si, seed);
    kpiece->setGoalBias(settings_.goal_bias);
    planner = kpiece;
  } else {
    auto sst = std::make_shared<SeededSst>(si, seed);
    sst->setGoalBias(settings_.goal_bias);
    sst->setSelectionRadius(settings_.sst_selection_radius);
    sst->setPruningRadius(settings_.sst_pruning_radius);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    planner = sst;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  int iterations = 0;
  const int max_iterations = static_cast<int>(std::lround(problem.budget_scale * settings_.max_iterations));
  const double time_limit = problem.budget_scale * settings_.time_limit;
  // Evaluated once per planner iteration: stops when a tree state first reaches the goal region,
  // at the iteration cap or at the wall-clock limit (SST would otherwise keep improving its
  // solution until the limit).
  ob::PlannerTerminationCondition ptc(
      [&] { return ++iterations > max_iterations || goal->reached() || elapsed() > time_limit; });
  planner->solve(ptc);
  result.iterations = std::min(iterations, max_iterations);

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.tree_size = static_cast<int>(data.numVertices());
  if (keep_tree) {
    std::vector<unsigned int> out;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      data.getEdges(i, out);
      const Eigen::Vector3d from = ToVector(data.getVertex(i).getState()).head<3>();
      for (unsigned int j : out) result.tree_edges.emplace_back(from, ToVector(data.getVertex(j).getState()).head<3>());
    }
  }

  if (!pdef->hasExactSolution()) {
    result.status = GlobalPlanStatus::kTimeout;
    result.reason =
        Format("no plan within %.2f s / %.0f iterations", time_limit, max_iterations) +
        Format(" (%.0f iterations, tree of %.0f states, %.3f s)", result.iterations, result.tree_size, elapsed());
    result.solve_time_s = elapsed();
    return result;
  }
  const auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
  result.plan.mass = problem.mass;
  double t = 0.0;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) {
    GlobalWaypoint w;
    w.t = t;
    w.x = ToVector(path->getState(k));
    if (k < path->getControlCount()) {
      const double* u = path->getControl(k)->as<oc::RealVectorControlSpace::ControlType>()->values;
      w.force = Eigen::Vector3d(u[0], u[1], u[2]);
      t += path->getControlDuration(k);
    }
    result.plan.waypoints.push_back(w);
  }
  result.found_duration = result.plan.Duration();
  if (settings_.shortcut) {
    ShortcutLimits limits;
    limits.hold_time = settings_.hold_time;
    limits.max_speed = settings_.max_speed;
    limits.max_force = 0.0;
    for (const auto& f : primitives) limits.max_force = std::max(limits.max_force, f.norm());
    limits.max_candidates = settings_.shortcut_candidates;
    result.shortcuts = ShortcutPlan(checker, problem.bounds, limits, &result.plan).shortcuts;
  }
  result.status = GlobalPlanStatus::kSuccess;
  result.solve_time_s = elapsed();
  return result;
}

GlobalPlanResult PlanWithRetries(const GlobalPlanner& planner, GlobalProblem problem, const GlobalRetrySettings& retry,
                                 bool keep_tree, const GlobalRetryCallback& on_retry, int* attempts,
                                 double* total_time_s) {
  const unsigned int first_seed = problem.seed;
  const double first_scale = problem.budget_scale;
  double total = 0.0;
  int made = 0;
  GlobalPlanResult result;
  while (true) {
    result = planner.Plan(problem, keep_tree);
    ++made;
    total += result.solve_time_s;
    if (result.ok() || result.status != GlobalPlanStatus::kTimeout || made > retry.retries) break;
    if (on_retry) on_retry(made, result);
    // Seeds far from the node's sequence (+1 per plan), so a retry never repeats another plan's draw.
    problem.seed = first_seed + 1000003u * static_cast<unsigned int>(made);
    problem.budget_scale = first_scale * std::pow(retry.budget_growth, made);
  }
  if (attempts) *attempts = made;
  if (total_time_s) *total_time_s = total;
  return result;
}

}  // namespace rattle_planner
