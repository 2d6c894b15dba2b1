#include "rattle_planner/local_planner.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ipopt_adapter.h"
#include "rattle_core/quaternion.h"
#include "rattle_planner/dense_ip.h"
#include "rattle_planner/global_planner_settings.h"
#include "rattle_planner/local_nlp.h"
#include "rattle_planner/local_nlp_part.h"

namespace rattle_planner {
namespace {

// Asked of Ipopt, in the rows' units: metres for the obstacles and bounds, (m/s)^2 for the speed rows, where
// 1e-8 is 1e-7 m/s at 0.05 m/s.
constexpr double kFeasibilityTolerance = 1e-8;
constexpr double kAcceptViolation = 1e-5;  // accepted from it (rounding at the tolerance)

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Ipopt_Error";
  }
}

std::string CheckProblem(const LocalProblem& p, int n) {
  if (!p.x0.allFinite()) return "state is not finite";
  if (std::abs(p.x0.segment<4>(rattle::kQuat).norm() - 1.0) > 0.1) return "state quaternion is not unit norm";
  if (!p.theta.allFinite() || (p.theta.array() <= 0.0).any()) return "parameter estimate is not positive";
  if (!p.sigma.allFinite() || (p.sigma.array() <= 0.0).any()) return "parameter sigma is not positive";
  if (!p.gamma.allFinite() || (p.gamma.array() < 0.0).any()) return "information weights are negative or not finite";
  if (static_cast<int>(p.ref_position.size()) != n + 1 || static_cast<int>(p.ref_velocity.size()) != n + 1) {
    return "reference must have N + 1 positions and velocities";
  }
  for (int k = 0; k <= n; ++k) {
    if (!p.ref_position[k].allFinite() || !p.ref_velocity[k].allFinite()) return "reference is not finite";
  }
  if (!p.ref_attitude.allFinite() || p.ref_attitude.norm() < 0.5) return "reference attitude is not a quaternion";
  for (const auto& o : p.obstacles) {
    if (!o.center.allFinite() || !o.semi_axes.allFinite() || (o.semi_axes.array() <= 0.0).any()) {
      return "obstacle " + o.name + " is malformed";
    }
  }
  return "";
}

}  // namespace

const char* LocalPlanStatusName(LocalPlanStatus status) {
  switch (status) {
    case LocalPlanStatus::kSolved:
      return "solved";
    case LocalPlanStatus::kFallbackNonInformative:
      return "fallback: non-informative plan";
    case LocalPlanStatus::kFallbackPrevious:
      return "fallback: previous plan";
    case LocalPlanStatus::kFallbackBrake:
      return "fallback: brake";
    case LocalPlanStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

LocalPlanner::LocalPlanner(const LocalPlannerSettings& settings) : settings_(settings) { settings_.Validate(); }

LocalPlanResult LocalPlanner::Rollout(const LocalProblem& problem, const std::vector<rattle::Input>& inputs) const {
  LocalNlp nlp(settings_, problem);
  const Eigen::VectorXd x = nlp.Scale(inputs);
  LocalPlanResult r;
  r.cost = nlp.Objective(x);
  r.info_cost = nlp.info_cost();
  r.fim_diag = nlp.fim_diag();
  r.gamma = problem.gamma;
  r.inputs = nlp.Unscale(x);
  const int n = settings_.horizon_nodes;
  r.states.resize(n + 1);
  r.wrenches.resize(n);
  for (int k = 0; k <= n; ++k) {
    const ZVec<double>& z = nlp.states()[k];
    rattle::State& s = r.states[k];
    s.segment<3>(rattle::kPos) = z.segment<3>(kZr);
    s.segment<3>(rattle::kVel) = z.segment<3>(kZv);
    s.segment<4>(rattle::kQuat) = z.segment<4>(kZq);
    s.segment<3>(rattle::kOmega) = z.segment<3>(kZw);
    r.min_clearance = std::min(r.min_clearance,
                               rattle::MinSphereDistance(problem.obstacles, z.segment<3>(kZr), settings_.robot_radius));
  }
  for (int k = 0; k < n; ++k) {
    r.wrenches[k].head<3>() =
        rattle::QuatToRotation(r.states[k].segment<4>(rattle::kQuat)).transpose() * r.inputs[k].head<3>();
    r.wrenches[k].tail<3>() = r.inputs[k].tail<3>();
  }
  r.end_error = (r.states[n].segment<3>(rattle::kPos) - problem.ref_position[n]).norm();
  return r;
}

bool LocalPlanner::RolloutSafe(const LocalProblem& problem, const LocalPlanResult& r) const {
  for (const auto& s : r.states) {
    if (!s.allFinite()) return false;
    if (!problem.bounds.Contains(s.segment<3>(rattle::kPos))) return false;
    if (s.segment<3>(rattle::kVel).norm() > settings_.max_speed * (1.0 + 1e-6)) return false;
  }
  return r.min_clearance > 0.0;
}

std::vector<rattle::Input> LocalPlanner::BrakeInputs(const LocalProblem& problem) const {
  const int n = settings_.horizon_nodes;
  const double m = problem.theta(0);
  const Eigen::Vector3d inertia = problem.theta.tail<3>();
  std::vector<rattle::Input> inputs(n);
  ZVec<double> z = ZVec<double>::Zero();
  z.segment<3>(kZr) = problem.x0.segment<3>(rattle::kPos);
  z.segment<3>(kZv) = problem.x0.segment<3>(rattle::kVel);
  z.segment<4>(kZq) = problem.x0.segment<4>(rattle::kQuat).normalized();
  z.segment<3>(kZw) = problem.x0.segment<3>(rattle::kOmega);
  for (int k = 0; k < n; ++k) {
    // Cancel the velocity and the rate as fast as the limits allow, then hold.
    const Eigen::Vector3d f =
        (-m * z.segment<3>(kZv) / settings_.dt).cwiseMax(-settings_.force_max).cwiseMin(settings_.force_max);
    const Eigen::Vector3d t = (-inertia.cwiseProduct(z.segment<3>(kZw)) / settings_.dt)
                                  .cwiseMax(-settings_.torque_max)
                                  .cwiseMin(settings_.torque_max);
    inputs[k] << f, t;
    z = AugmentedStep<double>(z, inputs[k], m, inertia, settings_.dt);
  }
  return inputs;
}

std::vector<rattle::Input> LocalPlanner::WarmStart(const LocalProblem& problem) const {
  // The inputs given (the previous plan's remainder), then a closed-loop rollout that tracks the
  // reference: its feed-forward plus a PD pull onto it (time constant kTrack), within the input
  // limits. The reference is collision-free, so the guess starts the solver near a feasible point;
  // padding with zero inputs instead coasted the robot into obstacles (100+ Ipopt iterations).
  constexpr double kTrack = 2.0;  // [s]
  constexpr double kp = 1.0 / (kTrack * kTrack), kd = 2.0 / kTrack;
  const int n = settings_.horizon_nodes;
  const double m = problem.theta(0), dt = settings_.dt;
  const Eigen::Vector3d inertia = problem.theta.tail<3>();
  std::vector<rattle::Input> guess(n, rattle::Input::Zero());
  ZVec<double> z = ZVec<double>::Zero();
  z.segment<3>(kZr) = problem.x0.segment<3>(rattle::kPos);
  z.segment<3>(kZv) = problem.x0.segment<3>(rattle::kVel);
  z.segment<4>(kZq) = problem.x0.segment<4>(rattle::kQuat).normalized();
  z.segment<3>(kZw) = problem.x0.segment<3>(rattle::kOmega);
  const int given = std::min<int>(n, static_cast<int>(problem.initial_inputs.size()));
  // Without rotation the inertias' information has a zero gradient (it is quadratic in the torque),
  // so the tracking part carries a small excitation on every weighted axis.
  constexpr double kPeriods[3] = {12.0, 8.0, 6.0};  // [s], distinct per axis
  for (int k = 0; k < n; ++k) {
    if (k < given) {
      guess[k] = problem.initial_inputs[k];
    } else {
      const Eigen::Vector3d accel = (problem.ref_velocity[k + 1] - problem.ref_velocity[k]) / dt +
                                    kp * (problem.ref_position[k] - z.segment<3>(kZr)) +
                                    kd * (problem.ref_velocity[k] - z.segment<3>(kZv));
      guess[k].head<3>() = m * accel;
      const rattle::Quat q_err = rattle::QuatMultiply(rattle::QuatConjugate(problem.ref_attitude.normalized()),
                                                      Eigen::Vector4d(z.segment<4>(kZq)));
      const Eigen::Vector3d e = 2.0 * (q_err(3) < 0.0 ? -1.0 : 1.0) * q_err.head<3>();
      guess[k].tail<3>() = inertia.cwiseProduct(-kp * e - kd * z.segment<3>(kZw));
      for (int i = 0; i < 3; ++i) {
        if (problem.gamma(1 + i) > 0.0) {
          guess[k](3 + i) += 0.5 * settings_.torque_max * std::sin(2.0 * M_PI * k * dt / kPeriods[i]);
        }
      }
    }
    guess[k].head<3>() = guess[k].head<3>().cwiseMax(-settings_.force_max).cwiseMin(settings_.force_max);
    guess[k].tail<3>() = guess[k].tail<3>().cwiseMax(-settings_.torque_max).cwiseMin(settings_.torque_max);
    z = AugmentedStep<double>(z, guess[k], m, inertia, dt);
  }
  return guess;
}

LocalPlanner::PartSolve LocalPlanner::SolveWithIpopt(LocalNlpPart* part, int max_iterations, double time_limit) const {
  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(part);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", settings_.solver_print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("mu_strategy", settings_.mu_strategy);
  app->Options()->SetNumericValue("tol", settings_.tolerance);
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", time_limit);
  app->Options()->SetNumericValue("acceptable_tol", 1e6);  // decided by the objective change and feasibility
  app->Options()->SetIntegerValue("acceptable_iter", settings_.acceptable_iterations);
  app->Options()->SetNumericValue("acceptable_obj_change_tol", settings_.acceptable_objective_change);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", kFeasibilityTolerance);
  app->Options()->SetNumericValue("constr_viol_tol", kFeasibilityTolerance);
  // The warm start is primal only (the previous plan's inputs, shifted by the nodes flown): the
  // constraint rows change from plan to plan with the obstacles and bounds in reach, so there are no
  // previous multipliers to hand over, and Ipopt initialises them itself (warm_start_init_point "no").
  app->Options()->SetStringValue("warm_start_init_point", "no");
  PartSolve out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "Ipopt could not be initialised";
    return out;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  out.status = std::string("Ipopt: ") + IpoptStatusName(status);
  out.converged = (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
                  adapter->solution().size() == part->num_variables();
  out.time_limited = status == Ipopt::Maximum_CpuTime_Exceeded;
  out.x = adapter->solution();
  return out;
}

LocalPlanner::PartSolve LocalPlanner::SolveWithInteriorPoint(LocalNlpPart* part, int max_iterations,
                                                             double time_limit) const {
  DenseIpOptions options;
  options.max_iterations = max_iterations;
  options.time_limit = time_limit;
  options.tolerance = settings_.tolerance;
  options.feasibility_tolerance = kFeasibilityTolerance;
  options.acceptable_objective_change = settings_.acceptable_objective_change;
  options.acceptable_iterations = settings_.acceptable_iterations;
  options.print = settings_.solver_print_level > 0;
  DenseIpSolver solver(options);
  const DenseIpResult r = solver.Solve(part, part->Start());
  PartSolve out;
  out.status = std::string("interior point: ") + DenseIpStatusName(r.status);
  if (!r.converged() && r.violation > kFeasibilityTolerance) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), " at a constraint violation of %.2g", r.violation);
    out.status += buf;  // e.g. no feasible plan from this start
  }
  out.converged = r.converged();
  out.time_limited = r.status == DenseIpStatus::kTimeLimit;
  out.iterations = r.iterations;
  out.x = r.x;
  return out;
}

bool LocalPlanner::SolveNlp(const LocalProblem& problem, LocalPlanResult* result, std::string* failure,
                            bool* time_limited) const {
  const auto t_begin = std::chrono::steady_clock::now();
  LocalNlp nlp(settings_, problem);
  Eigen::VectorXd x = nlp.Scale(WarmStart(problem));
  nlp.RaiseFloorsTo(x);
  x = nlp.WithinStoppingRows(x);
  // The torques' NLP, then the forces' (separable, see local_nlp_part.h), or all at once; the time
  // limit and the iteration limit are the whole solve's.
  const std::vector<NlpPart> parts = settings_.decoupled ? std::vector<NlpPart>{NlpPart::kTorques, NlpPart::kForces}
                                                         : std::vector<NlpPart>{NlpPart::kAll};
  int iterations = 0;
  PartSolve solve;
  for (const NlpPart part : parts) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
    LocalNlpPart part_nlp(&nlp, x, part, settings_.input_hold);
    const int max_iterations = std::max(1, settings_.max_iterations - iterations);
    const double time_limit = std::max(1e-3, settings_.time_limit - elapsed);
    solve = settings_.solver == "ipopt" ? SolveWithIpopt(&part_nlp, max_iterations, time_limit)
                                        : SolveWithInteriorPoint(&part_nlp, max_iterations, time_limit);
    iterations += solve.iterations;
    if (!solve.converged || !solve.x.allFinite()) {
      *failure = solve.status;
      if (time_limited) *time_limited = solve.time_limited;
      if (part != NlpPart::kAll) *failure += part == NlpPart::kForces ? " (forces)" : " (torques)";
      return false;
    }
    x = part_nlp.Full(solve.x.data());
  }
  // Accept only a solution that meets every constraint.
  Eigen::VectorXd g, lo, hi;
  nlp.Constraints(x, &g);
  nlp.ConstraintBounds(&lo, &hi);
  const double violation = std::max((lo - g).maxCoeff(), (g - hi).maxCoeff());
  if (!(violation <= kAcceptViolation)) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%s but constraints violated by %.2g", solve.status.c_str(), violation);
    *failure = buf;
    return false;
  }
  *result = Rollout(problem, nlp.Unscale(x));
  result->start_violation = nlp.start_violation();
  result->iterations = iterations;
  result->solver_status = solve.status;
  return true;
}

LocalPlanResult LocalPlanner::Plan(const LocalProblem& problem) const {
  const auto t_begin = std::chrono::steady_clock::now();
  auto finish = [&](LocalPlanResult r) {
    r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
    return r;
  };
  LocalPlanResult result;
  const std::string invalid = CheckProblem(problem, settings_.horizon_nodes);
  if (!invalid.empty()) {
    result.status = LocalPlanStatus::kInvalidInput;
    result.reason = invalid;
    return finish(result);
  }
  const Eigen::Vector3d r0 = problem.x0.segment<3>(rattle::kPos);
  std::string failure;
  for (const auto& o : problem.obstacles) {
    const double c = o.SphereDistance(r0, settings_.robot_radius);
    if (c < 0.0) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "infeasible start: inside obstacle %s (clearance %.3f m)", o.name.c_str(), c);
      failure = buf;
    }
  }
  bool time_limited = false;
  // Every fallback after a solve the time limit ended is flagged as such (summary.json counts them).
  auto fallback = [&](LocalPlanResult r) {
    r.time_limited = time_limited;
    return finish(r);
  };
  if (failure.empty()) {
    if (SolveNlp(problem, &result, &failure, &time_limited)) {
      result.status = LocalPlanStatus::kSolved;
      result.fallback = false;
      return finish(result);
    }
    if ((problem.gamma.array() > 0.0).any()) {
      LocalProblem plain = problem;
      plain.gamma.setZero();
      std::string second;
      bool second_time_limited = false;
      const bool solved = SolveNlp(plain, &result, &second, &second_time_limited);
      time_limited = time_limited || second_time_limited;
      if (solved) {
        result.status = LocalPlanStatus::kFallbackNonInformative;
        result.reason = "informative solve failed (" + failure + "); non-informative plan";
        return fallback(result);
      }
      failure += "; non-informative: " + second;
    }
    if (!problem.previous_inputs.empty()) {
      std::vector<rattle::Input> previous = problem.previous_inputs;
      previous.resize(settings_.horizon_nodes, rattle::Input::Zero());
      result = Rollout(problem, previous);
      if (RolloutSafe(problem, result)) {
        result.status = LocalPlanStatus::kFallbackPrevious;
        result.reason = "solver failed (" + failure + "); previous plan's remainder";
        return fallback(result);
      }
    }
  }
  result = Rollout(problem, BrakeInputs(problem));
  result.status = LocalPlanStatus::kFallbackBrake;
  result.reason = failure + (RolloutSafe(problem, result) ? "; braking to rest"
                                                          : "; braking to rest (NOT clear: leaves the bounds or "
                                                            "touches an obstacle)");
  return fallback(result);
}

}  // namespace rattle_planner
