#include "rattle_planner/dense_ip.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rattle_planner {
namespace {

constexpr double kNoBound = 1e19;  // a bound at or beyond this is none (Ipopt's convention)
constexpr double kFractionToBoundary = 0.995;
constexpr double kBoundPush = 1e-2;   // a start on a variable bound is moved this far inside (relative)
constexpr double kSlackFloor = 1e-4;  // least start slack of a row, in the row's units
constexpr double kMuInit = 0.1;       // start complementarity s_i y_i
constexpr double kMuMin = 1e-11;
constexpr double kGradientScale = 100.0;
constexpr double kMuDualShare = 0.05;
constexpr double kSigmas[] = {1e-4, 1e-3, 1e-2, 0.03, 0.1, 0.3, 0.6, 1.0};
constexpr double kArmijo = 1e-4;
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-5;  // the filter's margins (Ipopt's defaults)
constexpr double kSwitchDelta = 1.0, kSwitchPhi = 2.3, kSwitchTheta = 1.1;
constexpr int kBacktracks = 30;
constexpr int kLineSearchFailures = 3;  // in a row, before giving up

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

const char* DenseIpStatusName(DenseIpStatus status) {
  switch (status) {
    case DenseIpStatus::kSolved:
      return "Solve_Succeeded";
    case DenseIpStatus::kAcceptable:
      return "Solved_To_Acceptable_Level";
    case DenseIpStatus::kMaxIterations:
      return "Maximum_Iterations_Exceeded";
    case DenseIpStatus::kTimeLimit:
      return "Maximum_CpuTime_Exceeded";
    case DenseIpStatus::kLineSearchFailed:
      return "Line_Search_Failed";
    case DenseIpStatus::kNumericalFailure:
      return "Numerical_Failure";
    case DenseIpStatus::kInvalidProblem:
      return "Invalid_Problem_Definition";
  }
  return "unknown";
}

void DenseIpSolver::Setup(SmallNlp* nlp) {
  n_ = nlp->num_variables();
  m_ = nlp->num_constraints();
  nlp->Bounds(&x_lo_, &x_hi_, &g_lo_, &g_hi_);
  ineq_.clear();
  for (int r = 0; r < m_; ++r) {
    if (g_lo_(r) > -kNoBound) ineq_.push_back({r, 1.0, g_lo_(r)});
    if (g_hi_(r) < kNoBound) ineq_.push_back({r, -1.0, g_hi_(r)});
  }
  p_rows_ = static_cast<int>(ineq_.size());
  for (int j = 0; j < n_; ++j) {
    if (x_lo_(j) > -kNoBound) ineq_.push_back({j, 1.0, x_lo_(j)});
    if (x_hi_(j) < kNoBound) ineq_.push_back({j, -1.0, x_hi_(j)});
  }
  p_ = static_cast<int>(ineq_.size());
  for (Eigen::VectorXd* v : {&s_, &y_, &c_, &trial_s_, &rp_, &rc_, &ds_, &dy_}) v->resize(p_);
  for (Eigen::VectorXd* v : {&x_, &grad_, &rd_, &rhs_, &dx_, &trial_x_}) v->resize(n_);
  g_.resize(m_);
  row_scratch_.resize(m_);
  lambda_.resize(m_);
  w_.resize(m_);
  jac_values_.resize(nlp->num_jacobian_nonzeros());
  hess_values_.resize(n_ * (n_ + 1) / 2);
  h_.resize(n_, n_);
  k_.resize(n_, n_);
  BuildRows(nlp->jacobian_rows(), nlp->jacobian_cols());
}

void DenseIpSolver::BuildRows(const std::vector<int>& rows, const std::vector<int>& cols) {
  const int nnz = static_cast<int>(rows.size());
  // The entries bucketed by row (counting sort), then each row's by column (insertion sort: the rows come
  // nearly in order), equal columns sharing a slot.
  fill_.assign(m_ + 1, 0);
  for (int e = 0; e < nnz; ++e) ++fill_[rows[e] + 1];
  for (int r = 0; r < m_; ++r) fill_[r + 1] += fill_[r];
  entry_order_.resize(nnz);
  row_start_.assign(fill_.begin(), fill_.end());  // the buckets' starts, for now
  for (int e = 0; e < nnz; ++e) entry_order_[fill_[rows[e]]++] = e;
  entry_slot_.resize(nnz);
  slot_col_.clear();
  for (int r = 0; r < m_; ++r) {
    const int begin = row_start_[r], end = row_start_[r + 1];
    for (int a = begin + 1; a < end; ++a) {
      const int e = entry_order_[a];
      int b = a;
      for (; b > begin && cols[entry_order_[b - 1]] > cols[e]; --b) entry_order_[b] = entry_order_[b - 1];
      entry_order_[b] = e;
    }
    row_start_[r] = static_cast<int>(slot_col_.size());
    for (int a = begin; a < end; ++a) {
      const int e = entry_order_[a];
      if (static_cast<int>(slot_col_.size()) == row_start_[r] || slot_col_.back() != cols[e]) {
        slot_col_.push_back(cols[e]);
      }
      entry_slot_[e] = static_cast<int>(slot_col_.size()) - 1;
    }
  }
  row_start_[m_] = static_cast<int>(slot_col_.size());
  slot_value_.resize(static_cast<Eigen::Index>(slot_col_.size()));
}

double DenseIpSolver::Violation(const Eigen::VectorXd& c) const {
  double v = 0.0;
  for (int i = 0; i < p_; ++i) v = std::max(v, -c(i));
  return v;
}

bool DenseIpSolver::Evaluate(SmallNlp* nlp, bool derivatives) {
  if (derivatives) {
    nlp->ObjectiveAndGradient(x_.data(), grad_.data());
    grad_ *= obj_scale_;
    nlp->JacobianValues(x_.data(), jac_values_.data());
    slot_value_.setZero();
    for (int e = 0; e < jac_values_.size(); ++e) slot_value_(entry_slot_[e]) += jac_values_(e);
    if (!grad_.allFinite() || !slot_value_.allFinite()) return false;
  }
  nlp->Constraints(x_.data(), g_.data());
  for (int i = 0; i < p_; ++i) {
    const Inequality& q = ineq_[i];
    c_(i) = q.sign * ((i < p_rows_ ? g_(q.index) : x_(q.index)) - q.bound);
  }
  return g_.allFinite();
}

double DenseIpSolver::Barrier(double f, const Eigen::VectorXd& s, double mu) const {
  double barrier = 0.0;
  for (int i = 0; i < p_; ++i) barrier -= std::log(s(i));
  return f + mu * barrier;
}

void DenseIpSolver::Direction() {
  // rhs = -r_d - sum_i a_i (rc_i + y_i rp_i) / s_i, a_i = sign_i (row index_i of J, or e_index_i).
  Eigen::VectorXd& t = row_scratch_;  // per row of g, the sum of sign_i t_i
  t.setZero();
  rhs_ = -rd_;
  for (int i = 0; i < p_; ++i) {
    const Inequality& q = ineq_[i];
    const double ti = (rc_(i) + y_(i) * rp_(i)) / s_(i);
    if (i < p_rows_) {
      t(q.index) += q.sign * ti;
    } else {
      rhs_(q.index) -= q.sign * ti;
    }
  }
  for (int r = 0; r < m_; ++r) {  // rhs -= J^T t
    const double tr = t(r);
    if (tr == 0.0) continue;
    for (int a = row_start_[r]; a < row_start_[r + 1]; ++a) rhs_(slot_col_[a]) -= slot_value_(a) * tr;
  }
  dx_ = llt_.solve(rhs_);
  for (int r = 0; r < m_; ++r) {  // J dx
    double v = 0.0;
    for (int a = row_start_[r]; a < row_start_[r + 1]; ++a) v += slot_value_(a) * dx_(slot_col_[a]);
    row_scratch_(r) = v;
  }
  for (int i = 0; i < p_; ++i) {
    const Inequality& q = ineq_[i];
    const double a_dx = q.sign * (i < p_rows_ ? row_scratch_(q.index) : dx_(q.index));
    ds_(i) = a_dx + rp_(i);
    dy_(i) = -(rc_(i) + y_(i) * ds_(i)) / s_(i);
  }
}

double DenseIpSolver::MaxStep(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) const {
  double alpha = 1.0;
  for (int i = 0; i < p_; ++i) {
    if (dv(i) < 0.0) alpha = std::min(alpha, -kFractionToBoundary * v(i) / dv(i));
  }
  return alpha;
}

DenseIpResult DenseIpSolver::Solve(SmallNlp* nlp, const Eigen::VectorXd& x0) {
  const double t_begin = ThreadCpuSeconds();
  DenseIpResult result;
  // Every return: the status, and with `print` the solve's last line.
  const auto finish = [&](DenseIpStatus status) {
    result.status = status;
    if (o_.print) std::printf("ip end: %s after %d iterations\n", DenseIpStatusName(status), result.iterations);
    return result;
  };
  Setup(nlp);
  if (x0.size() != n_ || (x_lo_.array() > x_hi_.array()).any() || (g_lo_.array() > g_hi_.array()).any()) {
    result.x = x0;
    return finish(DenseIpStatus::kInvalidProblem);
  }
  for (int j = 0; j < n_; ++j) {
    const double lo = x_lo_(j), hi = x_hi_(j);
    double push_lo = lo > -kNoBound ? kBoundPush * std::max(1.0, std::abs(lo)) : 0.0;
    double push_hi = hi < kNoBound ? kBoundPush * std::max(1.0, std::abs(hi)) : 0.0;
    if (lo > -kNoBound && hi < kNoBound) {
      push_lo = std::min(push_lo, 0.5 * (hi - lo));
      push_hi = std::min(push_hi, 0.5 * (hi - lo));
    }
    x_(j) = std::min(std::max(x0(j), lo + push_lo), hi - push_hi);
  }
  // Scaled as Ipopt's gradient-based scaling does: the objective's largest start gradient at most
  // kGradientScale (the planner's objective is ~1e6 with inputs scaled to [-1, 1]).
  obj_scale_ = 1.0;
  double f = nlp->Objective(x_.data());
  if (!std::isfinite(f) || !Evaluate(nlp, true)) {
    result.x = x_;
    return finish(DenseIpStatus::kNumericalFailure);
  }
  const double max_gradient = grad_.lpNorm<Eigen::Infinity>();
  if (max_gradient > kGradientScale) {
    obj_scale_ = kGradientScale / max_gradient;
    grad_ *= obj_scale_;
  }
  f *= obj_scale_;
  // Box rows keep s = c exactly (x stays strictly inside its bounds); a row's slack starts at its value,
  // at least kSlackFloor, so an infeasible start is allowed.
  for (int i = 0; i < p_; ++i) s_(i) = i < p_rows_ ? std::max(c_(i), kSlackFloor) : c_(i);
  for (int i = 0; i < p_; ++i) y_(i) = kMuInit / s_(i);
  double previous_f = f;
  int acceptable_count = 0, line_search_failures = 0;
  double dual_floor = std::numeric_limits<double>::infinity();
  for (int iter = 0;; ++iter) {
    result.iterations = iter;
    // Residuals at the current point.
    for (int r = 0; r < m_; ++r) lambda_(r) = 0.0;
    rd_ = grad_;
    for (int i = 0; i < p_; ++i) {
      const Inequality& q = ineq_[i];
      if (i < p_rows_) {
        lambda_(q.index) -= q.sign * y_(i);
      } else {
        rd_(q.index) -= q.sign * y_(i);
      }
      rp_(i) = i < p_rows_ ? c_(i) - s_(i) : 0.0;
    }
    for (int r = 0; r < m_; ++r) {  // - sum_rows sign y J_r = + J^T lambda
      const double l = lambda_(r);
      if (l == 0.0) continue;
      for (int a = row_start_[r]; a < row_start_[r + 1]; ++a) rd_(slot_col_[a]) += slot_value_(a) * l;
    }
    const double violation = Violation(c_);
    const double compl_max = (s_.array() * y_.array()).maxCoeff();
    const double scale_d = std::max(100.0, y_.lpNorm<1>() / std::max(1, p_ + n_)) / 100.0;
    const double dual = rd_.lpNorm<Eigen::Infinity>() / scale_d;
    const bool feasible = violation <= o_.feasibility_tolerance;
    if (iter > 0) {
      const bool small_change =
          std::abs(f - previous_f) / std::max(obj_scale_, std::abs(f)) <= o_.acceptable_objective_change;
      acceptable_count =
          (feasible && small_change && compl_max <= o_.acceptable_complementarity) ? acceptable_count + 1 : 0;
    }
    if (o_.print && iter == 0) std::printf("ip start: %d variables, %d rows, %d inequalities\n", n_, m_, p_);
    if (o_.print) {
      std::printf("ip %3d f %.6e viol %.2e dual %.2e compl %.2e\n", iter, f, violation, dual, compl_max);
    }
    result.objective = f / obj_scale_;
    result.violation = violation;
    result.x = x_;
    if (feasible && dual <= o_.tolerance && compl_max <= o_.tolerance) {
      return finish(DenseIpStatus::kSolved);
    }
    if (acceptable_count >= o_.acceptable_iterations) {
      return finish(DenseIpStatus::kAcceptable);
    }
    if (iter >= o_.max_iterations) {
      return finish(DenseIpStatus::kMaxIterations);
    }
    if (ThreadCpuSeconds() - t_begin > o_.time_limit) {
      return finish(DenseIpStatus::kTimeLimit);
    }
    // The condensed matrix H + J^T diag(w) J + box terms, factorised once for both directions.
    nlp->HessianValues(x_.data(), obj_scale_, lambda_.data(), hess_values_.data());
    int idx = 0;
    for (int r = 0; r < n_; ++r) {
      for (int col = 0; col <= r; ++col) h_(r, col) = hess_values_(idx++);
    }
    if (!hess_values_.allFinite()) {
      return finish(DenseIpStatus::kNumericalFailure);
    }
    w_.setZero();
    k_.triangularView<Eigen::Lower>() = h_.triangularView<Eigen::Lower>();
    for (int i = 0; i < p_; ++i) {
      const double d = y_(i) / s_(i);
      if (i < p_rows_) {
        w_(ineq_[i].index) += d;
      } else {
        k_(ineq_[i].index, ineq_[i].index) += d;
      }
    }
    for (int r = 0; r < m_; ++r) {  // += J^T diag(w) J, row by row over its slots (the lower triangle)
      const double wr = w_(r);
      if (wr == 0.0) continue;
      const int begin = row_start_[r], end = row_start_[r + 1];
      for (int b = begin; b < end; ++b) {
        const double vb = wr * slot_value_(b);
        double* column = k_.col(slot_col_[b]).data();
        for (int a = b; a < end; ++a) column[slot_col_[a]] += slot_value_(a) * vb;
      }
    }
    double shift = 0.0;
    for (int attempt = 0;; ++attempt) {
      llt_.compute(k_);  // reads the lower triangle
      if (llt_.info() == Eigen::Success) break;
      if (attempt == 20) {
        return finish(DenseIpStatus::kNumericalFailure);
      }
      const double next = shift == 0.0 ? 1e-8 * std::max(1.0, k_.diagonal().cwiseAbs().maxCoeff()) : 10.0 * shift;
      k_.diagonal().array() += next - shift;
      shift = next;
    }
    // The barrier parameter as Ipopt's adaptive rule picks it, by a quality function: of the targets
    // sigma mu_avg tried (each a back-solve with the same factor), the one whose step, cut at the fraction
    // to the boundary, leaves the least linearised KKT error (1 - a_d)^2 |r_d|^2 / n + (1 - a_p)^2 |r_p|^2
    // / p + |(s + a_p ds) (y + a_d dy)|^2 / p. A rule from centrality alone (Mehrotra's, LOQO's) let mu fall
    // to 1e-11 while the dual residual was still 100: the iterates then crept along the boundary.
    const double mu = (s_.array() * y_.array()).sum() / std::max(1, p_);
    const double rd2 = rd_.squaredNorm() / std::max(1, n_), rp2 = rp_.squaredNorm() / std::max(1, p_);
    double best_q = std::numeric_limits<double>::infinity(), mu_target = mu;
    for (const double sigma : kSigmas) {
      const double target = std::max(sigma * mu, kMuMin);
      rc_ = s_.cwiseProduct(y_);
      rc_.array() -= target;
      Direction();
      const double a_p = MaxStep(s_, ds_), a_d = MaxStep(y_, dy_);
      const double q = (1.0 - a_d) * (1.0 - a_d) * rd2 + (1.0 - a_p) * (1.0 - a_p) * rp2 +
                       ((s_ + a_p * ds_).array() * (y_ + a_d * dy_).array()).matrix().squaredNorm() / std::max(1, p_);
      if (q < best_q) {
        best_q = q;
        mu_target = target;
      }
    }
    // And mu no smaller than a share of the dual infeasibility: the complementarity otherwise ran ahead
    // of stationarity (mu 1e-6 at a dual infeasibility of 1), the iterates hugged the input bounds, and
    // the fraction to the boundary cut every step to a few percent (twice Ipopt's iterations). The share
    // (0.05) measured on the benchmark's problems: 0.03 to 0.1 all gave 47-52 iterations a plan; 0.01
    // gave 61, and 0 failed a fifth of the plans. The least dual infeasibility so far, so the floor only
    // falls: following the current one, mu rose and fell with it and the iterates cycled.
    dual_floor = std::min(dual_floor, dual);
    mu_target = std::max(mu_target, kMuDualShare * dual_floor);
    const double sigma = mu_target / mu;
    rc_ = s_.cwiseProduct(y_);
    rc_.array() -= mu_target;
    Direction();
    if (!dx_.allFinite() || !ds_.allFinite() || !dy_.allFinite()) {
      return finish(DenseIpStatus::kNumericalFailure);
    }
    // Backtracking from the fraction to the boundary, accepting as Ipopt's filter line search does against
    // the current point (theta = |c - s|_1 of the rows, phi = f - mu sum log s): while the point is nearly
    // feasible and the step descends, an Armijo decrease of phi; otherwise enough decrease of theta or of
    // phi. (An l1 merit function instead needed a penalty weight of 1e6 on starts inside an obstacle
    // margin, and then rejected all but 1/128 of every step: the constraints' curvature.)
    double alpha = MaxStep(s_, ds_);
    const double alpha_d = MaxStep(y_, dy_);
    const double theta0 = rp_.head(p_rows_).lpNorm<1>();
    if (iter == 0) {
      theta_max_ = 1e4 * std::max(1.0, theta0);
      theta_min_ = 1e-4 * std::max(1.0, theta0);
    }
    const double phi0 = Barrier(f, s_, mu_target);
    double slope = grad_.dot(dx_);
    for (int i = 0; i < p_; ++i) slope -= mu_target * ds_(i) / s_(i);
    trial_x_ = x_;
    double f_trial = f;
    bool accepted = false;
    for (int b = 0; b < kBacktracks; ++b, alpha *= 0.5) {
      x_ = trial_x_ + alpha * dx_;
      trial_s_ = s_ + alpha * ds_;
      f_trial = obj_scale_ * nlp->Objective(x_.data());
      if (!std::isfinite(f_trial) || !Evaluate(nlp, false)) continue;
      for (int i = p_rows_; i < p_; ++i) trial_s_(i) = std::max(c_(i), 1e-300);  // box rows: s = c
      const double theta = (c_.head(p_rows_) - trial_s_.head(p_rows_)).lpNorm<1>();
      const double phi = Barrier(f_trial, trial_s_, mu_target);
      if (!std::isfinite(phi) || theta > theta_max_) continue;
      const bool switching = slope < 0.0 && theta0 <= theta_min_ &&
                             alpha * std::pow(-slope, kSwitchPhi) > kSwitchDelta * std::pow(theta0, kSwitchTheta);
      if (switching ? phi <= phi0 + kArmijo * alpha * slope
                    : (theta <= (1.0 - kGammaTheta) * theta0 || phi <= phi0 - kGammaPhi * theta0)) {
        accepted = true;
        break;
      }
    }
    if (o_.print) {
      std::printf("   mu %.2e sigma %.2e alpha %.3e alpha_d %.3e accepted %d\n", mu_target, sigma, alpha, alpha_d,
                  accepted);
    }
    if (!accepted) {
      if (++line_search_failures >= kLineSearchFailures || !std::isfinite(f_trial)) {
        x_ = trial_x_;
        return finish(DenseIpStatus::kLineSearchFailed);
      }
    } else {
      line_search_failures = 0;
    }
    s_ = trial_s_;
    y_ += alpha_d * dy_;
    previous_f = f;
    f = f_trial;
    if (!Evaluate(nlp, true)) {
      return finish(DenseIpStatus::kNumericalFailure);
    }
    for (int i = p_rows_; i < p_; ++i) s_(i) = std::max(c_(i), 1e-300);
  }
}

}  // namespace rattle_planner
