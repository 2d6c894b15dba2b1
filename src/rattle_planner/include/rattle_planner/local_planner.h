#pragma once
// Information-aware local planner (paper section III-B, eq. 5): a receding-horizon NLP over the full
// 6-DOF model with the current theta_hat,
//   min  sum_k  |r_k - r_ref,k|^2_Qp + |v_k - v_ref,k|^2_Qv + Qa e_att(q_k) + |omega_k|^2_Qw   (x w_T at k = N)
//        + sum_k |F_k|^2_RF + |tau_k|^2_Rt + sum_i Gamma_i kappa_i [F_reg^-1]_ii
//   s.t. the discrete dynamics (single shooting), |F_i| <= F_max, |tau_i| <= tau_max,
//        |v_k| <= v_max (|v_N| <= v_terminal), |omega_k| <= omega_max, r_k in the (tightened) bounds on every
//        bounds_stride-th node, the exact distance from r_k to every obstacle ellipsoid at least
//        the robot radius plus a margin,
// where F is the Fisher information of theta accumulated over the horizon from the forward
// sensitivities psi = dx/dtheta of the measured velocity and rate with the estimator's measurement
// noise, F_reg = F + diag(sigma^-2) (the current estimate's information, which keeps F_reg
// invertible before anything is excited), and kappa_i = 1 / sigma_floor_i^2 makes each term
// dimensionless (remaining variance in units of the noise floor). Solved with Ipopt (exact
// gradients by an adjoint pass over automatically differentiated steps, limited-memory Hessian),
// warm-started from the previous plan. ROS-free.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/local_planner_settings.h"

namespace rattle_planner {

struct LocalProblem {
  rattle::State x0 = rattle::State::Zero();                    // current [r, v, q, omega]
  std::vector<Eigen::Vector3d> ref_position;                   // N + 1 reference positions, node 0 .. N [m]
  std::vector<Eigen::Vector3d> ref_velocity;                   // N + 1 reference velocities [m/s]
  Eigen::Vector4d ref_attitude = Eigen::Vector4d(0, 0, 0, 1);  // attitude target (x y z w)
  bool final_horizon = false;  // the horizon reaches the end of the global plan with the goal within reach
                               //   (set by MakeLocalProblem)
  rattle::Theta theta = rattle::Theta(9.58, 0.153, 0.143, 0.162);  // current estimate
  rattle::Theta sigma = rattle::Theta(1, 0.1, 0.1, 0.1);           // its standard deviations
  rattle::Theta gamma = rattle::Theta::Zero();                     // information weights
  std::vector<rattle::Ellipsoid> obstacles;
  rattle::Bounds bounds;
  // Warm start: up to N inputs [F world, tau body] (the previous plan's remainder), completed by a
  // rollout tracking the reference (empty: all of it).
  std::vector<rattle::Input> initial_inputs;
  // Previous plan's remainder from x0 on, for the fallback (empty: none): inputs held dt each.
  std::vector<rattle::Input> previous_inputs;
};

enum class LocalPlanStatus {
  kSolved,                  // the requested (informative or not) problem was solved
  kFallbackNonInformative,  // the informative solve failed; the Gamma = 0 problem was solved
  kFallbackPrevious,        // both failed; the previous plan's remainder (still collision-free)
  kFallbackBrake,           // nothing else usable, or the start is infeasible: brake to rest, hold attitude
  kInvalidInput,            // non-finite state, non-positive mass, ...: no plan at all
};

const char* LocalPlanStatusName(LocalPlanStatus status);

struct LocalPlanResult {
  LocalPlanStatus status = LocalPlanStatus::kInvalidInput;
  bool fallback = true;
  bool time_limited = false;                       // a fallback because a solve reached the time limit
  std::string reason;                              // why a fallback (or nothing) was produced
  std::vector<rattle::State> states;               // N + 1 states, node 0 = x0
  std::vector<rattle::Input> inputs;               // N inputs [F world, tau body]
  std::vector<rattle::Input> wrenches;             // N inputs [F body, tau body] (F rotated by the node's attitude)
  rattle::Theta fim_diag = rattle::Theta::Zero();  // diagonal of the horizon's Fisher information
  rattle::Theta gamma = rattle::Theta::Zero();     // Gamma actually used
  double cost = 0.0;                               // objective
  double info_cost = 0.0;                          // its information term
  double end_error = 0.0;                          // |r_N - r_ref,N| [m]
  double min_clearance = 1e300;                    // smallest node clearance (robot sphere vs obstacles) [m]
  double start_violation = 0.0;                    // how far the start lay inside the margin / bounds (LocalNlp) [m]
  int iterations = 0;
  std::string solver_status;  // the solver's return status of the accepted solve
  double solve_time_s = 0.0;
  bool ok() const { return status != LocalPlanStatus::kInvalidInput; }
};

class LocalNlpPart;

class LocalPlanner {
 public:
  explicit LocalPlanner(const LocalPlannerSettings& settings);  // throws SettingsError

  // Plans from problem.x0; see LocalPlanStatus for what comes back when things fail. Never throws
  // for a bad problem, never returns non-finite numbers.
  LocalPlanResult Plan(const LocalProblem& problem) const;

  const LocalPlannerSettings& settings() const { return settings_; }

 private:
  // time_limited: the solver stopped at the settings' time limit.
  bool SolveNlp(const LocalProblem& problem, LocalPlanResult* result, std::string* failure, bool* time_limited) const;
  // One part's NLP by the configured solver (settings.solver), from the part's start.
  struct PartSolve {
    bool converged = false;
    bool time_limited = false;
    int iterations = 0;
    std::string status;  // the solver and its status, e.g. "interior point: Solve_Succeeded"
    Eigen::VectorXd x;   // the part's variables
  };
  PartSolve SolveWithIpopt(LocalNlpPart* part, int max_iterations, double time_limit) const;
  PartSolve SolveWithInteriorPoint(LocalNlpPart* part, int max_iterations, double time_limit) const;
  LocalPlanResult Rollout(const LocalProblem& problem, const std::vector<rattle::Input>& inputs) const;
  std::vector<rattle::Input> WarmStart(const LocalProblem& problem) const;
  std::vector<rattle::Input> BrakeInputs(const LocalProblem& problem) const;
  bool RolloutSafe(const LocalProblem& problem, const LocalPlanResult& r) const;

  LocalPlannerSettings settings_;
};

}  // namespace rattle_planner
