#include "ipopt_adapter.h"

#include <cmath>

namespace rattle_planner {

IpoptAdapter::IpoptAdapter(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part)
    : nlp_(nlp), x0_(x0), x_(x0), x_full_(x0), lambda_full_(Eigen::VectorXd::Zero(nlp->num_constraints())) {
  nlp->SetActive(part != NlpPart::kTorques, part != NlpPart::kForces);
  // Variable v = kU k + i is a force for i < 3.
  const auto in_part = [part](int v) {
    return part == NlpPart::kAll || ((v % kU < 3) == (part == NlpPart::kForces));
  };
  std::vector<int> var_pos(nlp->num_variables(), -1), row_pos(nlp->num_constraints(), -1);
  for (int v = 0; v < nlp->num_variables(); ++v) {
    if (in_part(v)) {
      var_pos[v] = static_cast<int>(vars_.size());
      vars_.push_back(v);
    }
  }
  for (int r = 0; r < nlp->num_constraints(); ++r) {
    if (part == NlpPart::kAll || nlp->torque_row(r) == (part == NlpPart::kTorques)) {
      row_pos[r] = static_cast<int>(rows_.size());
      rows_.push_back(r);
    }
  }
  for (int e = 0; e < nlp->num_jacobian_nonzeros(); ++e) {
    const int r = nlp->jacobian_rows()[e], v = nlp->jacobian_cols()[e];
    if (row_pos[r] < 0 || var_pos[v] < 0) continue;
    jac_.push_back(e);
    jac_row_.push_back(row_pos[r]);
    jac_col_.push_back(var_pos[v]);
  }
  for (std::size_t a = 0; a < vars_.size(); ++a) {
    for (std::size_t b = 0; b <= a; ++b) hess_.push_back(vars_[a] * (vars_[a] + 1) / 2 + vars_[b]);
  }
}

const Eigen::VectorXd& IpoptAdapter::Full(const Ipopt::Number* x) {
  for (std::size_t i = 0; i < vars_.size(); ++i) x_full_(vars_[i]) = x[i];
  return x_full_;
}

bool IpoptAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(vars_.size());
  m = static_cast<Ipopt::Index>(rows_.size());
  nnz_jac_g = static_cast<Ipopt::Index>(jac_.size());
  nnz_h_lag = static_cast<Ipopt::Index>(hess_.size());
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                   Ipopt::Number* g_l, Ipopt::Number* g_u) {
  Eigen::VectorXd lo, hi;
  nlp_->VariableBounds(&lo, &hi);
  for (Ipopt::Index i = 0; i < n; ++i) {
    x_l[i] = lo(vars_[i]);
    x_u[i] = hi(vars_[i]);
  }
  nlp_->ConstraintBounds(&lo, &hi);
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = lo(rows_[i]);
    g_u[i] = hi(rows_[i]);
  }
  return true;
}

bool IpoptAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool /*init_z*/,
                                      Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                                      bool /*init_lambda*/, Ipopt::Number* /*lambda*/) {
  if (init_x) {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = x0_(vars_[i]);
  }
  return true;
}

bool IpoptAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = nlp_->Objective(Full(x));
  finite_ = finite_ && std::isfinite(obj_value);
  return std::isfinite(obj_value);
}

bool IpoptAdapter::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  nlp_->ObjectiveAndGradient(Full(x), &scratch_);
  for (Ipopt::Index i = 0; i < n; ++i) grad_f[i] = scratch_(vars_[i]);
  return scratch_.allFinite();
}

bool IpoptAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  nlp_->Constraints(Full(x), &scratch_);
  for (Ipopt::Index i = 0; i < m; ++i) g[i] = scratch_(rows_[i]);
  return scratch_.allFinite();
}

bool IpoptAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                              Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  if (values == nullptr) {
    for (Ipopt::Index i = 0; i < nele_jac; ++i) {
      i_row[i] = jac_row_[i];
      j_col[i] = jac_col_[i];
    }
    return true;
  }
  nlp_->JacobianValues(Full(x), &scratch_);
  for (Ipopt::Index i = 0; i < nele_jac; ++i) values[i] = scratch_(jac_[i]);
  return scratch_.allFinite();
}

bool IpoptAdapter::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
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
  for (Ipopt::Index i = 0; i < m; ++i) lambda_full_(rows_[i]) = lambda[i];
  nlp_->HessianValues(Full(x), obj_factor, lambda_full_, &scratch_);
  for (Ipopt::Index i = 0; i < nele_hess; ++i) values[i] = scratch_(hess_[i]);
  return scratch_.allFinite();
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                     const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                     const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  x_ = x0_;
  for (Ipopt::Index i = 0; i < n; ++i) x_(vars_[i]) = x[i];
}

}  // namespace rattle_planner
