#pragma once
// The local planner's NLP (see local_planner.h) as plain functions of the scaled decision vector
// x = u / u_max in [-1, 1]^(6N): objective with its exact gradient (adjoint pass over
// automatically differentiated steps), constraints and their exact sparse Jacobian. Solver-free, so
// the derivatives can be tested against finite differences on their own.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rattle_planner/local_model.h"
#include "rattle_planner/local_planner.h"

namespace rattle_planner {

class LocalNlp {
 public:
  LocalNlp(const LocalPlannerSettings& settings, const LocalProblem& problem);

  int num_variables() const { return kU * n_; }
  int num_constraints() const { return node_row_[n_ + 1]; }
  int num_jacobian_nonzeros() const { return static_cast<int>(jac_rows_.size()); }

  void VariableBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const;
  void ConstraintBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const;
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  // Does the row constrain the torques (the rate rows) rather than the forces (all others)?
  bool torque_row(int row) const { return row_torque_[row] != 0; }

  double Objective(const Eigen::VectorXd& x);
  double ObjectiveAndGradient(const Eigen::VectorXd& x, Eigen::VectorXd* gradient);
  void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g);
  void JacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd* values);

  // Hessian of the Lagrangian obj_factor f + lambda^T g as a dense lower triangle (row >= col,
  // row-major): the Gauss-Newton matrix of the tracking and input terms (every state term is a
  // squared residual, the attitude one 2 vec(q_ref^* q)), the exact curvature of the obstacle and
  // speed constraints (quadratic in the positions and velocities, which are linear in the forces),
  // Gauss-Newton for the rate constraint, and for the information term its convex part
  // J''(F)[dF, dF] (J is convex in F; the curvature of F in psi is left out, as Gauss-Newton does).
  //
  // With inputs held over `hold` nodes (see local_nlp_part.h) it is the Hessian in the held variables,
  // B^T H B (variable kU b + i: axis i of block b), computed as such: the sensitivities per block, so the
  // chains and rank updates are over N / hold blocks rather than N nodes (the Hessian of the torques
  // was 80 % of a solver iteration's time). hold 1: the variables above.
  int num_hessian_nonzeros(int hold = 1) const {
    const int nv = kU * ((n_ + hold - 1) / hold);
    return nv * (nv + 1) / 2;
  }
  void HessianValues(const Eigen::VectorXd& x, double obj_factor, const Eigen::VectorXd& lambda,
                     Eigen::VectorXd* values, int hold = 1);
  // Which variables a solver changes (see local_nlp_part.h): the Hessian's blocks of the other part are
  // left zero (the parts do not couple), and the step Jacobians of the torques are not computed when
  // only the forces change, which saves their cost.
  void SetActive(bool forces, bool torques) {
    forces_active_ = forces;
    torques_active_ = torques;
    have_rollout_ = false;  // the cached Jacobians may be the other part's
  }

  // Conversions between physical inputs [F world, tau body] and x.
  Eigen::VectorXd Scale(const std::vector<rattle::Input>& inputs) const;
  std::vector<rattle::Input> Unscale(const Eigen::VectorXd& x) const;

  // After any evaluation at x: the augmented states z_0 .. z_N, the horizon's Fisher information
  // diagonal and the information term.
  const std::vector<ZVec<double>>& states() const { return z_; }
  rattle::Theta fim_diag() const;
  double info_cost() const { return info_cost_; }

  // How far the start lies inside the obstacle margin or the tightened position bounds, counting the
  // braking distance of its approach [m]; 0 normally. A start there (tracking error, a plan that
  // braked to rest at the margin) cannot satisfy the constraints at the first nodes, so those rows
  // start from where the robot can be held instead: an obstacle row's lower bound becomes the
  // clearance after braking (less 2 mm), a bound row likewise, and the speed and rate rows allow what
  // braking at full input leaves at node k. The cost then pulls the robot back out.
  double start_violation() const { return start_violation_; }
  // Braking is one way to be held; the inputs the planner starts from (the previous plan's remainder, a
  // swerve) may be a better one: when their rollout's lowest obstacle row is higher than braking's, the
  // rows' floors are theirs, node by node (0 where they keep the whole margin).
  void RaiseFloorsTo(const Eigen::VectorXd& x);
  // x, or, where its rollout (inputs held as the solver holds them) breaks a stopping row, the furthest
  // forces toward it from braking (which keeps them) that do not, and no further from the other rows than
  // x: a tracking warm start that flies toward a wall faster than the heavy robot could stop left the
  // interior point solver nowhere to go (Line_Search_Failed). x when braking itself breaks another row.
  Eigen::VectorXd WithinStoppingRows(const Eigen::VectorXd& x);

 private:
  void RelaxForStart();  // row_floor_, bound_lo_/hi_, start_violation_
  // The obstacle rows' floors from the rollout of x (see RelaxForStart); with only_if_better, only when its
  // lowest row is higher than the witness in force. Whether they were taken.
  bool FloorsFrom(const Eigen::VectorXd& x, bool only_if_better);
  void RelaxRestRows(const Eigen::VectorXd& g);  // g: the constraints at a witness
  // Stopping rows (settings payload_max, brake_force, brake_reaction): where a robot payload_max heavier
  // than the plan's would come to rest from (r, v), braking each axis at brake_force after brake_reaction:
  // r + v (|v| / (2 a) + t_r), and its derivative along each axis, |v| / a + t_r.
  bool stopping_rows() const { return s_.brake_force > 0.0; }
  Eigen::Vector3d RestPoint(const Eigen::Vector3d& r, const Eigen::Vector3d& v) const {
    return r + v.cwiseProduct(v.cwiseAbs() / (2.0 * heavy_accel_) + Eigen::Vector3d::Constant(s_.brake_reaction));
  }
  Eigen::Vector3d RestPointSlope(const Eigen::Vector3d& v) const {
    return v.cwiseAbs() / heavy_accel_ + Eigen::Vector3d::Constant(s_.brake_reaction);
  }
  // The radius plus the margin obstacle j's row keeps (less for a perceived one).
  double Rho(int j) const {
    return s_.robot_radius + s_.obstacle_margin - (p_.obstacles[j].perceived ? s_.perceived_relief : 0.0);
  }
  void Forward(const Eigen::VectorXd& x, bool jacobians);
  double StageCost(int k, const ZVec<double>& z, ZVec<double>* grad) const;
  double InfoCost(Eigen::Matrix4d* d_info_d_fim) const;
  Eigen::Matrix<double, kU, 1> InputScale() const;

  LocalPlannerSettings s_;
  LocalProblem p_;
  int n_;
  bool HasBounds(int k) const { return k % s_.bounds_stride == 0 || k == n_; }
  int n_obs_;
  std::vector<int> node_row_;                     // first constraint row of node k (k = 1 .. N; [N + 1] = total)
  std::vector<std::vector<int>> node_obstacles_;  // obstacles with a row at node k (reachable by then)
  std::vector<std::vector<int>> node_axes_;       // bound axes with a row at node k
  // Stopping rows, after the bound rows of node k: obstacles whose margin the rest point can reach, then
  // the axes whose bounds it can, on every node.
  std::vector<std::vector<int>> node_rest_obstacles_, node_rest_axes_;
  std::vector<double> rest_lo_, rest_hi_;  // the stopping rows' bounds (relaxed to the witnesses' rollouts), by row
  double heavy_accel_ = 1.0;               // brake_force / (plan's mass + payload_max) [m/s^2]
  Eigen::VectorXd braking_x_;              // braking at force_max on each axis (RelaxForStart), scaled
  double RestViolation(const Eigen::VectorXd& g) const;  // the stopping rows' worst violation at g
  Eigen::VectorXd Held(const Eigen::VectorXd& x) const;  // each input averaged over its input_hold block
  int RestRow(int k) const {                             // the first stopping row of node k
    return node_row_[k] + static_cast<int>(node_obstacles_[k].size()) + 2 + static_cast<int>(node_axes_[k].size());
  }
  double bound_margin_ = 0.0;            // tightening of the position bounds [m]
  std::vector<double> row_floor_;        // lower bound of each obstacle row (0, or < 0 from a start inside), by row
  double witness_worst_ = 0.0;           // the floors' witness's lowest obstacle row (>= 0: nothing relaxed)
  Eigen::Vector3d bound_lo_, bound_hi_;  // position bounds of the rows (tightened; widened to a start outside)
  double start_violation_ = 0.0;
  double bounds_violation_ = 0.0;           // the bounds' share of start_violation_
  std::vector<double> obstacle_violation_;  // each obstacle's share (how deep its stopping line goes) [m]
  double mass_;
  Eigen::Vector3d inertia_;
  double samples_;  // measurements per node
  double forget_;   // the sensitivities' fading per node (settings.sensitivity_memory)
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<char> row_torque_;
  std::vector<ZVec<double>> z_;
  std::vector<Eigen::Matrix<double, kZ, kZ>> a_;
  std::vector<Eigen::Matrix<double, kZ, kU>> b_;
  std::vector<Eigen::Matrix3d> rate_sens_;                 // scratch for the rate constraint's chain
  std::vector<Eigen::Matrix<double, kZrot, 3>> rot_sens_;  // scratch: d[q; omega; psi_w]_k / d tau_b
  std::vector<Eigen::Matrix3d> d_fim_i_;                   // scratch: dF_II / d tau (per held torque variable)
  Eigen::VectorXd d_fim_m_;                                // scratch: dF_mm / dF (per held force variable)
  Eigen::MatrixXd hessian_;                                // scratch: dense Hessian
  Eigen::MatrixXd h_trans_, h_rot_, jac_rot_;              // scratch: per-axis force block, torque block, J_k^T
  Eigen::MatrixXd h_rest_[3];       // scratch: the stopping rows' curvature, one force block per axis
  Eigen::VectorXd coeff_, ones_;    // scratch
  std::vector<Eigen::Matrix3d> u_;  // scratch: the inertias' information curvature
  bool forces_active_ = true, torques_active_ = true;
  double f_mm_ = 0.0;                               // Fisher information of the mass
  Eigen::Matrix3d f_ii_ = Eigen::Matrix3d::Zero();  // ... and of the inertias
  double info_cost_ = 0.0;
  Eigen::VectorXd last_x_;  // point of the cached rollout
  bool have_rollout_ = false, have_jacobians_ = false;
  // Each obstacle row's signed distance (before Rho) and its gradient, computed once per rollout: the
  // constraints, their Jacobian and the Hessian's stopping-row curvature are asked for at the same point in
  // turn, and the ellipsoid distance is the rows' main cost. Valid where row_rollout_[row] == rollout_.
  double RowDistance(int row, int j, const Eigen::Vector3d& p);
  const Eigen::Vector3d& RowGradient(int row, int j, const Eigen::Vector3d& p) {
    RowDistance(row, j, p);
    return row_gradient_[row];
  }
  std::uint64_t rollout_ = 0;
  std::vector<std::uint64_t> row_rollout_;
  std::vector<double> row_distance_;
  std::vector<Eigen::Vector3d> row_gradient_;
};

}  // namespace rattle_planner
