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

namespace rattle_planner {

struct LocalPlannerSettings {
  int horizon_nodes = 40;       // N
  double dt = 0.3;              // node spacing [s]; N dt = 12 s = the replan period T_l
  double force_max = 0.15;      // per world axis [N]
  double torque_max = 0.015;    // per body axis [N m]
  double max_speed = 0.05;      // [m/s]
  double terminal_speed = 0.01;  // |v_N| limit [m/s]: a plan ends nearly at rest, so the robot can always
                                 //   stop safely once it has flown it (0.005 m at 0.15 N on 15 kg)
  double max_rate = 0.1745;     // |omega| limit (Astrobee nominal) [rad/s]
  double q_pos = 10.0;          // state weights
  double q_vel = 5.0;
  double q_att = 1.0;           // on 4 (1 - (q . q_ref)^2) ~ angle^2
  double q_rate = 1.0;
  double terminal_weight = 10.0;  // multiplies the state weights at node N (terminal position weight 100)
  double r_force = 1.0;         // input weights
  double r_torque = 1.0;
  double robot_radius = 0.25;   // [m]
  double obstacle_margin = 0.015;  // beyond the robot radius at every node [m]; below the global
                                   //   planner's 0.02 so its plans are feasible here, and more than
                                   //   the 7.5 mm the robot can cut a corner between nodes
  double sigma_velocity = 0.0005;  // measurement noise of the velocity the estimator uses [m/s]
  double sigma_rate = 0.0005;      // ... and of the rate [rad/s]
  double measurement_rate = 62.5;  // measurements per second (each node stands for dt x this many)
  rattle::Theta info_normalization = rattle::Theta(1.0 / (0.03 * 0.03), 1e8, 1e8, 1e8);  // kappa_i = 1/sigma_floor_i^2
  int max_iterations = 200;     // Ipopt
  double time_limit = 1.0;      // Ipopt max_cpu_time [s]
  double tolerance = 1e-4;      // Ipopt tol (objective within ~1e-5 relative of the 1e-6 answer, 30 % fewer iterations)
  std::string mu_strategy = "monotone";  // Ipopt barrier update: "monotone" (measured faster here) or "adaptive"
  // Early stop: a feasible point whose objective changed by less than this (relative) over
  // `acceptable_iterations` iterations is accepted. The informative objective is flat near its
  // optimum (the excitation pattern keeps improving by fractions of a percent for tens of
  // iterations), so this is where the time goes.
  double acceptable_objective_change = 3e-3;
  int acceptable_iterations = 3;
  int solver_print_level = 0;   // Ipopt print_level (0 silent, 5 per-iteration log on stdout)
  int bounds_stride = 2;        // position bounds on every this-many-th node (and the last), tightened
                                //   by max_speed * dt * floor(stride / 2) so the nodes between stay inside
  double waypoint_tolerance = 0.1;  // reported: does the plan end within this of its reference [m]

  void Validate() const;  // throws SettingsError naming the field
};

// Settings from the scenario: robot radius, measurement noise, noise floors, torque limits.
LocalPlannerSettings LocalSettingsFromScenario(const rattle::Scenario& scenario);

struct LocalProblem {
  rattle::State x0 = rattle::State::Zero();  // current [r, v, q, omega]
  std::vector<Eigen::Vector3d> ref_position;  // N + 1 reference positions, node 0 .. N [m]
  std::vector<Eigen::Vector3d> ref_velocity;  // N + 1 reference velocities [m/s]
  Eigen::Vector4d ref_attitude = Eigen::Vector4d(0, 0, 0, 1);  // attitude target (x y z w)
  bool final_horizon = false;  // the horizon reaches the end of the global plan (set by MakeLocalProblem)
  rattle::Theta theta = rattle::Theta(9.58, 0.153, 0.143, 0.162);  // current estimate
  rattle::Theta sigma = rattle::Theta(1, 0.1, 0.1, 0.1);            // its standard deviations
  rattle::Theta gamma = rattle::Theta::Zero();                       // information weights
  std::vector<rattle::Ellipsoid> obstacles;
  rattle::Bounds bounds;
  // Warm start: N x 6 inputs [F world, tau body] (empty: a feed-forward guess from the reference).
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
  std::string reason;                     // why a fallback (or nothing) was produced
  std::vector<rattle::State> states;      // N + 1 states, node 0 = x0
  std::vector<rattle::Input> inputs;      // N inputs [F world, tau body]
  std::vector<rattle::Input> wrenches;    // N inputs [F body, tau body] (F rotated by the node's attitude)
  rattle::Theta fim_diag = rattle::Theta::Zero();  // diagonal of the horizon's Fisher information
  rattle::Theta gamma = rattle::Theta::Zero();     // Gamma actually used
  double cost = 0.0;                      // objective
  double info_cost = 0.0;                 // its information term
  double end_error = 0.0;                 // |r_N - r_ref,N| [m]
  double min_clearance = 1e300;           // smallest node clearance (robot sphere vs obstacles) [m]
  int iterations = 0;
  std::string solver_status;              // Ipopt's return status of the accepted solve
  double solve_time_s = 0.0;
  bool ok() const { return status != LocalPlanStatus::kInvalidInput; }
};

class LocalPlanner {
 public:
  explicit LocalPlanner(const LocalPlannerSettings& settings);  // throws SettingsError

  // Plans from problem.x0; see LocalPlanStatus for what comes back when things fail. Never throws
  // for a bad problem, never returns non-finite numbers.
  LocalPlanResult Plan(const LocalProblem& problem) const;

  const LocalPlannerSettings& settings() const { return settings_; }

 private:
  bool SolveNlp(const LocalProblem& problem, LocalPlanResult* result, std::string* failure) const;
  LocalPlanResult Rollout(const LocalProblem& problem, const std::vector<rattle::Input>& inputs) const;
  std::vector<rattle::Input> BrakeInputs(const LocalProblem& problem) const;
  bool RolloutSafe(const LocalProblem& problem, const LocalPlanResult& r) const;

  LocalPlannerSettings settings_;
};

}  // namespace rattle_planner
