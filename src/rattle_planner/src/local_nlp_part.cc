#include "rattle_planner/local_nlp_part.h"

namespace rattle_planner {

LocalNlpPart::LocalNlpPart(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part)
    : nlp_(nlp), x0_(x0), x_full_(x0), lambda_full_(Eigen::VectorXd::Zero(nlp->num_constraints())) {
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

const Eigen::VectorXd& LocalNlpPart::Set(const double* x) {
  for (std::size_t i = 0; i < vars_.size(); ++i) x_full_(vars_[i]) = x[i];
  return x_full_;
}

Eigen::VectorXd LocalNlpPart::Full(const double* x) const {
  Eigen::VectorXd full = x0_;
  for (std::size_t i = 0; i < vars_.size(); ++i) full(vars_[i]) = x[i];
  return full;
}

void LocalNlpPart::Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo,
                          Eigen::VectorXd* g_hi) const {
  Eigen::VectorXd lo, hi;
  nlp_->VariableBounds(&lo, &hi);
  x_lo->resize(num_variables());
  x_hi->resize(num_variables());
  for (int i = 0; i < num_variables(); ++i) {
    (*x_lo)(i) = lo(vars_[i]);
    (*x_hi)(i) = hi(vars_[i]);
  }
  nlp_->ConstraintBounds(&lo, &hi);
  g_lo->resize(num_constraints());
  g_hi->resize(num_constraints());
  for (int i = 0; i < num_constraints(); ++i) {
    (*g_lo)(i) = lo(rows_[i]);
    (*g_hi)(i) = hi(rows_[i]);
  }
}

Eigen::VectorXd LocalNlpPart::Start() const {
  Eigen::VectorXd x(num_variables());
  for (int i = 0; i < num_variables(); ++i) x(i) = x0_(vars_[i]);
  return x;
}

double LocalNlpPart::Objective(const double* x) { return nlp_->Objective(Set(x)); }

double LocalNlpPart::ObjectiveAndGradient(const double* x, double* gradient) {
  const double f = nlp_->ObjectiveAndGradient(Set(x), &scratch_);
  for (int i = 0; i < num_variables(); ++i) gradient[i] = scratch_(vars_[i]);
  return f;
}

void LocalNlpPart::Constraints(const double* x, double* g) {
  nlp_->Constraints(Set(x), &scratch_);
  for (int i = 0; i < num_constraints(); ++i) g[i] = scratch_(rows_[i]);
}

void LocalNlpPart::JacobianValues(const double* x, double* values) {
  nlp_->JacobianValues(Set(x), &scratch_);
  for (int i = 0; i < num_jacobian_nonzeros(); ++i) values[i] = scratch_(jac_[i]);
}

void LocalNlpPart::HessianValues(const double* x, double obj_factor, const double* lambda, double* values) {
  for (int i = 0; i < num_constraints(); ++i) lambda_full_(rows_[i]) = lambda[i];
  nlp_->HessianValues(Set(x), obj_factor, lambda_full_, &scratch_);
  for (int i = 0; i < num_hessian_nonzeros(); ++i) values[i] = scratch_(hess_[i]);
}

}  // namespace rattle_planner
