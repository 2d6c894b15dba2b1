#pragma once
// A primal-dual interior-point solver for small, dense NLPs (tens of variables, a few hundred
// inequality rows): min f(x) s.t. x_lo <= x <= x_hi, g_lo <= g(x) <= g_hi. Every finite bound becomes
// an inequality c_i(x) >= 0 with a slack s_i > 0 (c(x) - s = 0, so the start need not be feasible);
// the Newton system of the perturbed KKT conditions is condensed onto the variables,
// (H + sum_i (y_i / s_i) a_i a_i^T) dx = rhs, and factorised by a dense Cholesky: the cost per
// iteration is one n x n factorisation, where a sparse KKT solver (Ipopt with MUMPS) factorises the
// (n + m)-dimensional system and pays its analysis and pivoting on every solve. The barrier parameter
// follows Mehrotra's predictor-corrector rule; a backtracking line search on an l1 merit function
// globalises. The Hessian must be positive definite on the variables (a Gauss-Newton Hessian, as the
// local planner's is); a small diagonal shift is added if the factorisation fails.
//
// Stops as Ipopt is configured for the local planner: optimal (dual infeasibility and complementarity
// below `tolerance`, feasible to `feasibility_tolerance`), or acceptable (feasible, and the objective's
// relative change below `acceptable_objective_change` for `acceptable_iterations` iterations in a
// row). ROS-free, no allocation after the first iteration of a problem of a given size.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace rattle_planner {

// The NLP as the solver sees it (the local planner's LocalNlpPart implements it). Pointers are to
// num_variables() / num_constraints() / num_jacobian_nonzeros() / num_hessian_nonzeros() doubles.
class SmallNlp {
 public:
  virtual ~SmallNlp() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual int num_jacobian_nonzeros() const = 0;
  // Jacobian entries' rows and columns (a repeated entry is summed).
  virtual const std::vector<int>& jacobian_rows() const = 0;
  virtual const std::vector<int>& jacobian_cols() const = 0;
  // Bounds; +-1e19 or beyond: none.
  virtual void Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo,
                      Eigen::VectorXd* g_hi) const = 0;
  virtual double Objective(const double* x) = 0;
  virtual double ObjectiveAndGradient(const double* x, double* gradient) = 0;
  virtual void Constraints(const double* x, double* g) = 0;
  virtual void JacobianValues(const double* x, double* values) = 0;
  // The dense lower triangle, row by row (row >= col), of the Hessian of obj_factor f + lambda^T g.
  virtual void HessianValues(const double* x, double obj_factor, const double* lambda, double* values) = 0;
};

struct DenseIpOptions {
  int max_iterations = 200;
  double time_limit = 1.0;                    // CPU time of the calling thread [s]
  double tolerance = 1e-4;                    // dual infeasibility (scaled as Ipopt's) and complementarity
  double feasibility_tolerance = 1e-8;        // largest bound violation of a solution, in the rows' units
  double acceptable_objective_change = 3e-3;  // relative, |f_k - f_k-1| / max(1, |f_k|)
  int acceptable_iterations = 3;
  double acceptable_complementarity = 1e-2;  // an acceptable point's largest s_i y_i
  bool print = false;                        // a line per iteration on stdout
};

enum class DenseIpStatus {
  kSolved,
  kAcceptable,
  kMaxIterations,
  kTimeLimit,
  kLineSearchFailed,  // no step decreased the merit function (reported after repeated failures)
  kNumericalFailure,  // a non-finite value, or a system that could not be factorised
  kInvalidProblem,    // inconsistent sizes or bounds (lower above upper)
};

const char* DenseIpStatusName(DenseIpStatus status);

struct DenseIpResult {
  DenseIpStatus status = DenseIpStatus::kNumericalFailure;
  int iterations = 0;
  double objective = 0.0;
  double violation = 0.0;  // largest bound violation at x (rows' units)
  Eigen::VectorXd x;       // the last iterate
  bool converged() const { return status == DenseIpStatus::kSolved || status == DenseIpStatus::kAcceptable; }
};

class DenseIpSolver {
 public:
  explicit DenseIpSolver(const DenseIpOptions& options) : o_(options) {}

  // From x0 (moved inside its bounds); the solver's scratch is kept between calls.
  DenseIpResult Solve(SmallNlp* nlp, const Eigen::VectorXd& x0);

 private:
  // One inequality c_i(x) = sign_i (value(index_i) - bound_i) >= 0: of row index_i of g, or of
  // variable index_i for a box bound.
  struct Inequality {
    int index;
    double sign;
    double bound;
  };
  void Setup(SmallNlp* nlp);
  bool Evaluate(SmallNlp* nlp, bool derivatives);  // at x_: c_, and with derivatives grad_, slot_value_
  double Barrier(double f, const Eigen::VectorXd& s, double mu) const;  // f - mu sum log s
  // The condensed system's step for the residuals rc_ (complementarity), into dx_, ds_, dy_.
  void Direction();
  double MaxStep(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) const;  // fraction to the boundary
  double Violation(const Eigen::VectorXd& c) const;

  DenseIpOptions o_;
  double obj_scale_ = 1.0;
  double theta_max_ = 0.0, theta_min_ = 0.0;  // the line search's bounds on the infeasibility
  int n_ = 0, m_ = 0, p_ = 0, p_rows_ = 0;    // variables, rows of g, inequalities (the first p_rows_ of g)
  std::vector<Inequality> ineq_;
  Eigen::VectorXd x_lo_, x_hi_, g_lo_, g_hi_;
  Eigen::VectorXd x_, s_, y_, c_, g_, grad_, jac_values_, hess_values_, lambda_;
  Eigen::VectorXd rp_, rc_, rd_, w_, rhs_, dx_, ds_, dy_, trial_x_, trial_s_, row_scratch_;
  Eigen::MatrixXd h_, k_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  // The Jacobian by rows, each row's structural columns once and ascending (a row of the local planner
  // touches the inputs before its node only, a bound row one axis of them: J^T W J by rows costs the sum
  // of the rows' nonzeros squared, a third or less of the dense product's, and J v their count).
  void BuildRows(const std::vector<int>& rows, const std::vector<int>& cols);
  std::vector<int> row_start_;           // row r's slots: [row_start_[r], row_start_[r + 1])
  std::vector<int> slot_col_;            // column of each slot
  std::vector<int> entry_slot_;          // slot of each structural entry (duplicates add up)
  std::vector<int> entry_order_, fill_;  // scratch for BuildRows
  Eigen::VectorXd slot_value_;
};

}  // namespace rattle_planner
