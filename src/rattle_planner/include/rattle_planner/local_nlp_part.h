#pragma once
// One part of LocalNlp's variables as an NLP of its own. The forces and the torques are separable: the
// translation depends on the world-frame forces only, the attitude on the torques only, the mass
// information on the forces, the inertias' on the torques, and no constraint has both. So each part is
// an NLP of half the size (its variables, its constraint rows), the other part held at its value in x0;
// solved one after the other they give the optimum of the whole. kAll: the whole NLP. Solver-free.

#include <Eigen/Core>
#include <vector>

#include "rattle_planner/local_nlp.h"

namespace rattle_planner {

enum class NlpPart { kAll, kForces, kTorques };

class LocalNlpPart {
 public:
  // x0: all of LocalNlp's variables (the part's start and the rest's fixed values).
  LocalNlpPart(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part);

  int num_variables() const { return static_cast<int>(vars_.size()); }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  int num_jacobian_nonzeros() const { return static_cast<int>(jac_.size()); }
  int num_hessian_nonzeros() const { return static_cast<int>(hess_.size()); }  // the dense lower triangle
  const std::vector<int>& jacobian_rows() const { return jac_row_; }
  const std::vector<int>& jacobian_cols() const { return jac_col_; }

  void Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo, Eigen::VectorXd* g_hi) const;
  Eigen::VectorXd Start() const;  // the part's variables in x0

  // x: the part's variables (num_variables()).
  double Objective(const double* x);
  double ObjectiveAndGradient(const double* x, double* gradient);
  void Constraints(const double* x, double* g);
  void JacobianValues(const double* x, double* values);  // at jacobian_rows() / jacobian_cols()
  // Lower triangle, row by row (row >= col), of the Hessian of obj_factor f + lambda^T g.
  void HessianValues(const double* x, double obj_factor, const double* lambda, double* values);

  Eigen::VectorXd Full(const double* x) const;  // all of LocalNlp's variables, the part's from x

 private:
  const Eigen::VectorXd& Set(const double* x);

  LocalNlp* nlp_;
  Eigen::VectorXd x0_, x_full_, scratch_, lambda_full_;
  std::vector<int> vars_, rows_;              // the part's variables and constraint rows (LocalNlp's indices)
  std::vector<int> jac_, jac_row_, jac_col_;  // the part's Jacobian entries: index in LocalNlp's, row, column
  std::vector<int> hess_;                     // the part's Hessian entries: index in LocalNlp's lower triangle
};

}  // namespace rattle_planner
