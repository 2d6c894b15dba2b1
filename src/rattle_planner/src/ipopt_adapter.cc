#include "ipopt_adapter.h"

#include <cmath>

namespace rattle_planner {

bool IpoptAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = nlp_->num_variables();
  m = nlp_->num_constraints();
  nnz_jac_g = nlp_->num_jacobian_nonzeros();
  nnz_h_lag = nlp_->num_hessian_nonzeros();
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                   Ipopt::Number* g_l, Ipopt::Number* g_u) {
  Eigen::VectorXd xl, xu, gl, gu;
  nlp_->Bounds(&xl, &xu, &gl, &gu);
  Eigen::Map<Eigen::VectorXd>(x_l, n) = xl;
  Eigen::Map<Eigen::VectorXd>(x_u, n) = xu;
  Eigen::Map<Eigen::VectorXd>(g_l, m) = gl;
  Eigen::Map<Eigen::VectorXd>(g_u, m) = gu;
  return true;
}

bool IpoptAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool /*init_z*/,
                                      Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                      bool /*init_lambda*/, Ipopt::Number* /*lambda*/) {
  if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = nlp_->Start();
  return true;
}

bool IpoptAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = nlp_->Objective(x);
  return std::isfinite(obj_value);
}

bool IpoptAdapter::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  nlp_->ObjectiveAndGradient(x, grad_f);
  return Finite(grad_f, n);
}

bool IpoptAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  nlp_->Constraints(x, g);
  return Finite(g, m);
}

bool IpoptAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                              Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  if (values == nullptr) {
    for (Ipopt::Index i = 0; i < nele_jac; ++i) {
      i_row[i] = nlp_->jacobian_rows()[i];
      j_col[i] = nlp_->jacobian_cols()[i];
    }
    return true;
  }
  nlp_->JacobianValues(x, values);
  return Finite(values, nele_jac);
}

bool IpoptAdapter::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                          const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* i_row,
                          Ipopt::Index* j_col, Ipopt::Number* values) {
  if (values == nullptr) {
    Ipopt::Index idx = 0;
    for (Ipopt::Index row = 0; row < n; ++row) {
      for (Ipopt::Index col = 0; col <= row; ++col) {
        i_row[idx] = row;
        j_col[idx] = col;
        ++idx;
      }
    }
    return idx == nele_hess;
  }
  nlp_->HessianValues(x, obj_factor, lambda, values);
  return Finite(values, nele_hess);
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                                     const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                                     Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  x_ = Eigen::Map<const Eigen::VectorXd>(x, nlp_->num_variables());
}

}  // namespace rattle_planner
