#pragma once
// Nominal MPC of the tube (paper eqs. 6-7) for one world axis: the double integrator with the current
// mass at the MPC step (default 1 s, N = 5: a 5 s horizon), tracking a reference [p, v] per node,
// and its forces, subject to the tightened force, position and speed bounds. Condensed to a small dense QP over the
// nominal forces and solved by ADMM (operator splitting, as OSQP does) with a warm start from the
// previous solution. Buffers are sized once in Configure(); Solve() does not allocate.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace rattle_control {

struct NominalMpcSettings {
  int horizon = 5;               // N
  double step = 1.0;             // [s] between nodes
  double q_pos = 50.0;           // stage weight on position error
  double q_vel = 5.0;            // stage weight on velocity error
  double r = 0.1;                // weight on the nominal force
  double terminal_scale = 10.0;  // terminal weight = terminal_scale * stage weight
  double rho = 10.0;             // initial ADMM penalty (adapted to the residuals)
  double sigma = 1e-6;           // ADMM proximal term
  double relaxation = 1.6;       // ADMM over-relaxation
  int max_iterations = 4000;
  double eps_abs = 1e-7;  // residual tolerances
  double eps_rel = 1e-6;
};

struct AxisBounds {
  double force = 0.15;  // |v_k| <= force [N] (tightened by K Z)
  double p_min = -1e9;  // nominal position bounds [m] (tightened by Z)
  double p_max = 1e9;
  double speed = 1e9;  // |nominal velocity| <= speed [m/s] (tightened by Z)
};

enum class MpcStatus { kSolved, kMaxIterations, kInfeasible };

class AxisMpc {
 public:
  // Builds the condensed QP for `mass` and `bounds`; call again whenever either changes.
  void Configure(double mass, const AxisBounds& bounds, const NominalMpcSettings& settings);

  // Nominal forces from z0 = [p, v] tracking ref (horizon x 2, rows = nodes 1..N) and, when given, the
  // reference's own forces (N, one per step: the force is weighed as r (v_k - force_ref_k)^2, so a
  // nominal on the reference stays on it; without, as r v_k^2). Warm-started.
  MpcStatus Solve(const Eigen::Vector2d& z0, const Eigen::MatrixX2d& ref, Eigen::VectorXd* forces,
                  const Eigen::VectorXd* force_ref = nullptr);

  // Nominal state at node k (1..N) for the last solution.
  Eigen::Vector2d Predicted(int k) const;

  int iterations() const { return iterations_; }
  // The last Solve started outside the bounds and widened them to where z0 can stop.
  bool relaxed() const { return relaxed_; }
  double objective() const { return objective_; }
  const Eigen::MatrixXd& hessian() const { return h_; }
  const Eigen::MatrixXd& constraints() const { return c_; }
  const Eigen::VectorXd& lower() const { return l_; }
  const Eigen::VectorXd& upper() const { return u_; }
  const Eigen::VectorXd& linear() const { return f_; }

 private:
  NominalMpcSettings settings_;
  AxisBounds bounds_;
  double accel_ = 0.0;    // bounds_.force / mass
  bool relaxed_ = false;  // the last Solve widened the bounds for z0 (see Solve)
  int n_ = 0;             // horizon
  Eigen::Matrix2d a_;     // one MPC step
  Eigen::Vector2d b_;
  Eigen::MatrixXd phi_;        // 2N x 2: stacked A^k
  Eigen::MatrixXd gamma_;      // 2N x N: stacked input response
  Eigen::MatrixXd q_bar_;      // 2N x 2N block-diagonal weights
  Eigen::MatrixXd h_;          // N x N Hessian
  Eigen::MatrixXd c_;          // 3N x N constraint matrix
  Eigen::VectorXd l_, u_, f_;  // bounds (z0-dependent) and linear term
  void SetRho(double rho);
  bool Polish();

  Eigen::MatrixXd ctc_;         // C'C
  Eigen::MatrixXd kkt_matrix_;  // H + sigma I + rho C'C
  Eigen::LLT<Eigen::MatrixXd> kkt_;
  double rho_ = 1.0;
  Eigen::VectorXd x_, x_tilde_, z_, y_, rhs_, cx_, z_prev_, err_;
  Eigen::Vector2d z0_;
  int iterations_ = 0;
  double objective_ = 0.0;
  bool warm_ = false;
};

}  // namespace rattle_control
