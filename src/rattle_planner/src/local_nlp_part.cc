#include "rattle_planner/local_nlp_part.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace rattle_planner {

LocalNlpPart::LocalNlpPart(LocalNlp* nlp, const Eigen::VectorXd& x0, NlpPart part, int hold)
    : nlp_(nlp),
      hold_(std::max(1, hold)),
      x0_(x0),
      x_full_(x0),
      lambda_full_(Eigen::VectorXd::Zero(nlp->num_constraints())) {
  nlp->SetActive(part != NlpPart::kTorques, part != NlpPart::kForces);
  hold = hold_;
  // Variable v = kU k + i (node k, axis i) is a force for i < 3. The part's variable of v: its block of
  // nodes k / hold, and its axis among the part's.
  const int width = part == NlpPart::kAll ? kU : 3;
  std::vector<int> var_pos(nlp->num_variables(), -1), row_pos(nlp->num_constraints(), -1);
  for (int v = 0; v < nlp->num_variables(); ++v) {
    const int k = v / kU, i = v % kU;
    if (part != NlpPart::kAll && (i < 3) != (part == NlpPart::kForces)) continue;
    var_pos[v] = (k / hold) * width + (part == NlpPart::kAll ? i : i % 3);
    if (var_pos[v] >= static_cast<int>(members_.size())) members_.resize(var_pos[v] + 1);
    members_[var_pos[v]].push_back(v);
  }
  for (int r = 0; r < nlp->num_constraints(); ++r) {
    if (part == NlpPart::kAll || nlp->torque_row(r) == (part == NlpPart::kTorques)) {
      row_pos[r] = static_cast<int>(rows_.size());
      rows_.push_back(r);
    }
  }
  // The part's entry of each (row, variable) pair, in the order first met (a dense table: a std::map of the
  // ~18k pairs took ~8 % of a plan's time).
  const std::size_t part_vars = members_.size();
  std::vector<int> entry(rows_.size() * part_vars, -1);
  jac_from_.reserve(nlp->num_jacobian_nonzeros());
  jac_to_.reserve(nlp->num_jacobian_nonzeros());
  for (int e = 0; e < nlp->num_jacobian_nonzeros(); ++e) {
    const int r = nlp->jacobian_rows()[e], v = nlp->jacobian_cols()[e];
    if (row_pos[r] < 0 || var_pos[v] < 0) continue;
    int& slot = entry[static_cast<std::size_t>(row_pos[r]) * part_vars + var_pos[v]];
    if (slot < 0) {
      slot = static_cast<int>(jac_row_.size());
      jac_row_.push_back(row_pos[r]);
      jac_col_.push_back(var_pos[v]);
    }
    jac_from_.push_back(e);
    jac_to_.push_back(slot);
  }
  // The Hessian comes from LocalNlp in the held variables (kU b + i for axis i of block b), so each of the
  // part's variables is one of them.
  const int blocks = (nlp->num_variables() / kU + hold - 1) / hold;
  std::vector<int> held_pos(kU * blocks, -1);
  for (int b = 0; b < blocks; ++b) {
    for (int i = 0; i < kU; ++i) {
      if (part != NlpPart::kAll && (i < 3) != (part == NlpPart::kForces)) continue;
      held_pos[kU * b + i] = b * width + (part == NlpPart::kAll ? i : i % 3);
    }
  }
  for (int v = 0; v < kU * blocks; ++v) {
    if (held_pos[v] < 0) continue;
    for (int w = 0; w <= v; ++w) {
      if (held_pos[w] < 0) continue;
      const int a = std::max(held_pos[v], held_pos[w]), b = std::min(held_pos[v], held_pos[w]);
      hess_.push_back({v * (v + 1) / 2 + w, a * (a + 1) / 2 + b});
    }
  }
}

void LocalNlpPart::Scatter(const double* x, Eigen::VectorXd* full) const {
  for (std::size_t p = 0; p < members_.size(); ++p) {
    for (const int v : members_[p]) (*full)(v) = x[p];
  }
}

const Eigen::VectorXd& LocalNlpPart::Set(const double* x) {
  Scatter(x, &x_full_);
  return x_full_;
}

Eigen::VectorXd LocalNlpPart::Full(const double* x) const {
  Eigen::VectorXd full = x0_;
  Scatter(x, &full);
  return full;
}

void LocalNlpPart::Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo,
                          Eigen::VectorXd* g_hi) const {
  Eigen::VectorXd lo, hi;
  nlp_->VariableBounds(&lo, &hi);
  x_lo->resize(num_variables());
  x_hi->resize(num_variables());
  for (int p = 0; p < num_variables(); ++p) {
    (*x_lo)(p) = -1e300;
    (*x_hi)(p) = 1e300;
    for (const int v : members_[p]) {
      (*x_lo)(p) = std::max((*x_lo)(p), lo(v));
      (*x_hi)(p) = std::min((*x_hi)(p), hi(v));
    }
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
  Eigen::VectorXd x = Eigen::VectorXd::Zero(num_variables());
  for (int p = 0; p < num_variables(); ++p) {
    for (const int v : members_[p]) x(p) += x0_(v);
    x(p) /= static_cast<double>(members_[p].size());
  }
  return x;
}

double LocalNlpPart::Objective(const double* x) { return nlp_->Objective(Set(x)); }

double LocalNlpPart::ObjectiveAndGradient(const double* x, double* gradient) {
  const double f = nlp_->ObjectiveAndGradient(Set(x), &scratch_);
  for (int p = 0; p < num_variables(); ++p) {
    gradient[p] = 0.0;
    for (const int v : members_[p]) gradient[p] += scratch_(v);
  }
  return f;
}

void LocalNlpPart::Constraints(const double* x, double* g) {
  nlp_->Constraints(Set(x), &scratch_);
  for (int i = 0; i < num_constraints(); ++i) g[i] = scratch_(rows_[i]);
}

void LocalNlpPart::JacobianValues(const double* x, double* values) {
  nlp_->JacobianValues(Set(x), &scratch_);
  for (int i = 0; i < num_jacobian_nonzeros(); ++i) values[i] = 0.0;
  for (std::size_t e = 0; e < jac_from_.size(); ++e) values[jac_to_[e]] += scratch_(jac_from_[e]);
}

void LocalNlpPart::HessianValues(const double* x, double obj_factor, const double* lambda, double* values) {
  for (int i = 0; i < num_constraints(); ++i) lambda_full_(rows_[i]) = lambda[i];
  nlp_->HessianValues(Set(x), obj_factor, lambda_full_, &scratch_, hold_);
  for (int i = 0; i < num_hessian_nonzeros(); ++i) values[i] = 0.0;
  for (const HessianTerm& t : hess_) values[t.to] += scratch_(t.from);
}

}  // namespace rattle_planner
