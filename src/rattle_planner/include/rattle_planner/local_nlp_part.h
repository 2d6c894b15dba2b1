#pragma once
// One part of LocalNlp's variables as an NLP of its own. The forces and the torques are separable: the
// translation depends on the world-frame forces only, the attitude on the torques only, the mass
// information on the forces, the inertias' on the torques, and no constraint has both. So each part is
// an NLP of half the size (its variables, its constraint rows), the other part held at its value in x0;
// solved one after the other they give the optimum of the whole. kAll: the whole NLP.
//
// Inputs may also be held over `hold` nodes (move blocking): one variable per axis for nodes
// hold j .. hold (j + 1) - 1, so the derivatives are summed over each block (B^T g, B^T J, B^T H B for
// the 0/1 map B from the part's variables to LocalNlp's; LocalNlp computes B^T H B itself). Solver-free.

#include <Eigen/Core>
#include <vector>

#include "rattle_planner/dense_ip.h"
#include "rattle_planner/local_nlp.h"

namespace rattle_planner {

enum class NlpPart { kAll, kForces, kTorques };

class LocalNlpPart final : public SmallNlp {
 public:
  // x0: all of LocalNlp's variables (the part's start and the rest's fixed values).
  LocalNlpPart(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part, int hold = 1);

  int num_variables() const override { return static_cast<int>(members_.size()); }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  int num_jacobian_nonzeros() const override { return static_cast<int>(jac_row_.size()); }
  int num_hessian_nonzeros() const { return num_variables() * (num_variables() + 1) / 2; }  // dense lower triangle
  const std::vector<int>& jacobian_rows() const override { return jac_row_; }
  const std::vector<int>& jacobian_cols() const override { return jac_col_; }

  void Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo,
              Eigen::VectorXd* g_hi) const override;
  Eigen::VectorXd Start() const;  // the part's variables in x0 (each block's mean)

  // x: the part's variables (num_variables()).
  double Objective(const double* x) override;
  double ObjectiveAndGradient(const double* x, double* gradient) override;
  void Constraints(const double* x, double* g) override;
  void JacobianValues(const double* x, double* values) override;  // at jacobian_rows() / jacobian_cols()
  // Lower triangle, row by row (row >= col), of the Hessian of obj_factor f + lambda^T g.
  void HessianValues(const double* x, double obj_factor, const double* lambda, double* values) override;

  Eigen::VectorXd Full(const double* x) const;  // all of LocalNlp's variables, the part's from x

 private:
  void Scatter(const double* x, Eigen::VectorXd* full) const;  // the part's variables into LocalNlp's
  const Eigen::VectorXd& Set(const double* x);

  LocalNlp* nlp_;
  int hold_;
  Eigen::VectorXd x0_, x_full_, scratch_, lambda_full_;
  std::vector<std::vector<int>> members_;  // LocalNlp's variables of each of the part's
  std::vector<int> rows_;                  // the part's constraint rows (LocalNlp's indices)
  std::vector<int> jac_row_, jac_col_;     // the part's Jacobian pattern
  std::vector<int> jac_from_, jac_to_;     // LocalNlp's Jacobian entry -> the part's entry (summed)
  struct HessianTerm {
    int from, to;  // LocalNlp's lower-triangle index (held variables) -> the part's
  };
  std::vector<HessianTerm> hess_;
};

}  // namespace rattle_planner
