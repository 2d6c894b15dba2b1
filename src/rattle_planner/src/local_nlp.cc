#include "rattle_planner/local_nlp.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rattle_planner {
namespace {

constexpr double kInf = 1e20;                  // Ipopt's infinity
constexpr double kPaperRegularisation = 1e-6;  // info_form "paper": share of the estimate's information kept

// The signed distance from r to the ellipsoid, and its gradient: the unit vector from the nearest surface
// point (outward also inside); on the surface itself, the surface normal.
double DistanceAndGradient(const rattle::Ellipsoid& o, const Eigen::Vector3d& r, Eigen::Vector3d* gradient) {
  Eigen::Vector3d closest;
  const double d = o.SignedDistance(r, &closest);
  const Eigen::Vector3d delta = r - closest;
  if (delta.norm() > 1e-12) {
    *gradient = (d >= 0.0 ? 1.0 : -1.0) * delta.normalized();
  } else {
    *gradient = (r - o.center).cwiseQuotient(o.semi_axes.cwiseProduct(o.semi_axes)).normalized();
  }
  return d;
}

// s <- A_rot s for the rotational block of a step Jacobian and a sensitivity d[q; omega; psi_w] / d tau_j,
// by the block's structure: q' depends on q and omega, omega' on omega, psi' on omega and psi (the other
// blocks are zero). Coefficient-wise products: Eigen's blocked GEMM, which it picks for 16 x 16 times
// 16 x 3, spent most of the Hessian's time packing.
void AdvanceRotationalSensitivity(const Eigen::Matrix<double, kZ, kZ>& a, Eigen::Matrix<double, kZrot, 3>* s) {
  constexpr int q = kZq, w = kZw, p = kZpw;  // rows / columns of the blocks in a
  const Eigen::Matrix<double, 4, 3> sq = s->topRows<4>();
  const Eigen::Matrix3d sw = s->middleRows<3>(4);
  const Eigen::Matrix<double, 9, 3> sp = s->bottomRows<9>();
  s->topRows<4>().noalias() = a.block<4, 4>(q, q).lazyProduct(sq) + a.block<4, 3>(q, w).lazyProduct(sw);
  s->middleRows<3>(4).noalias() = a.block<3, 3>(w, w).lazyProduct(sw);
  s->bottomRows<9>().noalias() = a.block<9, 3>(p, w).lazyProduct(sw) + a.block<9, 9>(p, p).lazyProduct(sp);
}

}  // namespace

LocalNlp::LocalNlp(const LocalPlannerSettings& settings, const LocalProblem& problem)
    : s_(settings),
      p_(problem),
      n_(settings.horizon_nodes),
      n_obs_(static_cast<int>(problem.obstacles.size())),
      mass_(problem.theta(0)),
      inertia_(problem.theta.tail<3>()),
      samples_(settings.dt * settings.measurement_rate),
      forget_(settings.sensitivity_memory > 0.0 ? std::exp(-settings.dt / settings.sensitivity_memory) : 1.0) {
  z_.resize(n_ + 1);
  a_.resize(n_);
  b_.resize(n_);
  rate_sens_.resize(n_);
  // Rows per node: the obstacles, speed, rate, and the position bounds on every
  // `bounds_stride`-th node and the last (tightened by the distance the robot can cover to the
  // nearest checked node, so the unchecked nodes stay inside too). An obstacle or a bound that the
  // robot cannot reach by node k — farther from x0 than max(|v0|, v_max) t_k, |v| being at most
  // that between nodes as it is linear there — cannot be violated and gets no row: a smaller KKT.
  bound_margin_ = s_.max_speed * s_.dt * (s_.bounds_stride / 2);
  node_row_.assign(n_ + 2, 0);
  node_obstacles_.assign(n_ + 1, {});
  node_axes_.assign(n_ + 1, {});
  node_rest_obstacles_.assign(n_ + 1, {});
  node_rest_axes_.assign(n_ + 1, {});
  heavy_accel_ = std::max(s_.brake_force, 1e-9) / (mass_ + s_.payload_max);
  const Eigen::Vector3d p0 = p_.x0.segment<3>(rattle::kPos);
  const double speed = std::max(p_.x0.segment<3>(rattle::kVel).norm(), s_.max_speed);
  // How far beyond a node its rest point can lie.
  const double rest_extent = stopping_rows() ? speed * (speed / (2.0 * heavy_accel_) + s_.brake_reaction) : -1.0;
  for (int k = 1; k <= n_; ++k) {
    const double reach = speed * k * s_.dt + 1e-9;
    for (int j = 0; j < n_obs_; ++j) {
      const auto& o = p_.obstacles[j];
      const Eigen::Vector3d half = o.semi_axes + Eigen::Vector3d::Constant(Rho(j));
      const double gap = ((p0 - o.center).cwiseAbs() - half).cwiseMax(0.0).norm();
      if (gap <= reach) node_obstacles_[k].push_back(j);
      if (stopping_rows() && gap <= reach + rest_extent) node_rest_obstacles_[k].push_back(j);
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (HasBounds(k) && (p0(axis) - (p_.bounds.min(axis) + bound_margin_) <= reach ||
                           (p_.bounds.max(axis) - bound_margin_) - p0(axis) <= reach)) {
        node_axes_[k].push_back(axis);
      }
      if (stopping_rows() && (p0(axis) - p_.bounds.min(axis) <= reach + rest_extent ||
                              p_.bounds.max(axis) - p0(axis) <= reach + rest_extent)) {
        node_rest_axes_[k].push_back(axis);
      }
    }
    node_row_[k + 1] = node_row_[k] + static_cast<int>(node_obstacles_[k].size() + 2 + node_axes_[k].size() +
                                                       node_rest_obstacles_[k].size() + node_rest_axes_[k].size());
  }
  row_rollout_.assign(node_row_[n_ + 1], 0);
  row_distance_.assign(node_row_[n_ + 1], 0.0);
  row_gradient_.assign(node_row_[n_ + 1], Eigen::Vector3d::Zero());
  RelaxForStart();
  row_torque_.assign(node_row_[n_ + 1], 0);
  for (int k = 1; k <= n_; ++k) row_torque_[node_row_[k] + node_obstacles_[k].size() + 1] = 1;
  // Sparsity: a constraint at node k depends on the inputs of nodes 0 .. k-1 only; translational
  // constraints on their forces, the rate constraint on their torques.
  std::size_t nonzeros = 0;
  for (int k = 1; k <= n_; ++k) {
    nonzeros += static_cast<std::size_t>(k) * (3 * (node_obstacles_[k].size() + 2 + node_rest_obstacles_[k].size()) +
                                               node_axes_[k].size() + node_rest_axes_[k].size());
  }
  jac_rows_.reserve(nonzeros);
  jac_cols_.reserve(nonzeros);
  for (int k = 1; k <= n_; ++k) {
    const int row0 = node_row_[k];
    const int n_obs = static_cast<int>(node_obstacles_[k].size());
    for (int c = 0; c < n_obs + 1; ++c) {  // obstacles, speed
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < 3; ++i) {
          jac_rows_.push_back(row0 + c);
          jac_cols_.push_back(kU * j + i);
        }
      }
    }
    for (int j = 0; j < k; ++j) {  // rate
      for (int i = 0; i < 3; ++i) {
        jac_rows_.push_back(row0 + n_obs + 1);
        jac_cols_.push_back(kU * j + 3 + i);
      }
    }
    for (std::size_t a = 0; a < node_axes_[k].size(); ++a) {  // position bounds
      for (int j = 0; j < k; ++j) {
        jac_rows_.push_back(row0 + n_obs + 2 + static_cast<int>(a));
        jac_cols_.push_back(kU * j + node_axes_[k][a]);
      }
    }
    const int rest0 = RestRow(k);
    for (std::size_t c = 0; c < node_rest_obstacles_[k].size(); ++c) {  // stopping rows: obstacles
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < 3; ++i) {
          jac_rows_.push_back(rest0 + static_cast<int>(c));
          jac_cols_.push_back(kU * j + i);
        }
      }
    }
    const int rest_axes0 = rest0 + static_cast<int>(node_rest_obstacles_[k].size());
    for (std::size_t a = 0; a < node_rest_axes_[k].size(); ++a) {  // ... and bounds
      for (int j = 0; j < k; ++j) {
        jac_rows_.push_back(rest_axes0 + static_cast<int>(a));
        jac_cols_.push_back(kU * j + node_rest_axes_[k][a]);
      }
    }
  }
}

void LocalNlp::RelaxForStart() {
  const Eigen::Vector3d p0 = p_.x0.segment<3>(rattle::kPos);
  const Eigen::Vector3d v0 = p_.x0.segment<3>(rattle::kVel);
  const double accel = s_.force_max / mass_;
  const auto brake = [accel](double closing) { return closing > 0.0 ? closing * closing / (2.0 * accel) : 0.0; };
  constexpr double kSlack = 2e-3;  // [m]
  // An obstacle: its rows start from a witness, a way to be held that is flown and checked node by node:
  // braking each axis at force_max (the force box's own braking, the fastest there is along any axis; the
  // straight stopping line at the box's inscribed sphere was slower by up to sqrt(3) and relaxed starts
  // that could keep the margin: a passage draw flew to the wall it allowed). Node k's row then keeps what
  // the witness keeps at node k, never below half the margin (FloorsFrom). (A single floor for the whole
  // horizon, the witness's deepest, let a plan close in on a crew member who appeared 0.125 m ahead.)
  row_floor_.assign(node_row_[n_ + 1], 0.0);
  obstacle_violation_.assign(n_obs_, 0.0);
  // The stopping rows keep the margin and the bounds, unless the witness's rollout does not (RelaxRestRows).
  rest_lo_.assign(node_row_[n_ + 1], 0.0);
  rest_hi_.assign(node_row_[n_ + 1], kInf);
  for (int k = 1; k <= n_; ++k) {
    const int rest_axes0 = RestRow(k) + static_cast<int>(node_rest_obstacles_[k].size());
    for (std::size_t a = 0; a < node_rest_axes_[k].size(); ++a) {
      rest_lo_[rest_axes0 + a] = p_.bounds.min(node_rest_axes_[k][a]);
      rest_hi_[rest_axes0 + a] = p_.bounds.max(node_rest_axes_[k][a]);
    }
  }
  if (n_obs_ > 0 || stopping_rows()) {
    std::vector<rattle::Input> braking(n_, rattle::Input::Zero());
    Eigen::Vector3d v = v0;
    for (int k = 0; k < n_; ++k) {
      for (int i = 0; i < 3; ++i) {
        const double f = std::min(s_.force_max, std::fabs(v(i)) * mass_ / s_.dt);
        braking[k](i) = v(i) > 0.0 ? -f : f;
        v(i) += braking[k](i) / mass_ * s_.dt;
      }
    }
    braking_x_ = Scale(braking);
    FloorsFrom(braking_x_, false);
    if (stopping_rows() && s_.input_hold > 1) {  // the solver flies braking held over input_hold nodes
      Eigen::VectorXd g;
      Constraints(Held(braking_x_), &g);
      if (g.allFinite()) RelaxRestRows(g);
    }
  }
  // A bound: braking its axis at force_max.
  for (int axis = 0; axis < 3; ++axis) {
    bound_lo_(axis) = p_.bounds.min(axis) + bound_margin_;
    bound_hi_(axis) = p_.bounds.max(axis) - bound_margin_;
    const double low = p0(axis) - brake(-v0(axis));
    const double high = p0(axis) + brake(v0(axis));
    // Likewise never beyond the bounds themselves (the module's wall, less the radius), or beyond where
    // the start already is: at a force bound collapsed by a grasp the stopping line ran 2.8 m and a
    // "recovering" plan flew 0.27 m out of the bounds. Such a start is infeasible: the fallback brakes.
    if (low < bound_lo_(axis)) {
      bounds_violation_ = std::max(bounds_violation_, bound_lo_(axis) - low);
      bound_lo_(axis) = std::min(std::max(low, p_.bounds.min(axis)), p0(axis)) - kSlack;
    }
    if (high > bound_hi_(axis)) {
      bounds_violation_ = std::max(bounds_violation_, high - bound_hi_(axis));
      bound_hi_(axis) = std::max(std::min(high, p_.bounds.max(axis)), p0(axis)) + kSlack;
    }
  }
  start_violation_ = std::max(start_violation_, bounds_violation_);
}

Eigen::Matrix<double, kU, 1> LocalNlp::InputScale() const {
  Eigen::Matrix<double, kU, 1> scale;
  scale << s_.force_max, s_.force_max, s_.force_max, s_.torque_max, s_.torque_max, s_.torque_max;
  return scale;
}

Eigen::VectorXd LocalNlp::Scale(const std::vector<rattle::Input>& inputs) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(num_variables());
  const auto scale = InputScale();
  for (int k = 0; k < n_ && k < static_cast<int>(inputs.size()); ++k) {
    x.segment<kU>(kU * k) = inputs[k].cwiseQuotient(scale).cwiseMax(-1.0).cwiseMin(1.0);
  }
  return x;
}

std::vector<rattle::Input> LocalNlp::Unscale(const Eigen::VectorXd& x) const {
  std::vector<rattle::Input> out(n_);
  const auto scale = InputScale();
  for (int k = 0; k < n_; ++k) out[k] = x.segment<kU>(kU * k).cwiseProduct(scale);
  return out;
}

void LocalNlp::VariableBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const {
  *lo = Eigen::VectorXd::Constant(num_variables(), -1.0);
  *hi = Eigen::VectorXd::Constant(num_variables(), 1.0);
}

void LocalNlp::ConstraintBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const {
  lo->resize(num_constraints());
  hi->resize(num_constraints());
  for (int k = 1; k <= n_; ++k) {
    const int row0 = node_row_[k];
    const int n_obs = static_cast<int>(node_obstacles_[k].size());
    // The last node keeps, beyond the margin, the distance the robot needs to stop from the terminal speed
    // at force_max (the distance function is 1-Lipschitz, so every stopping line from there clears the
    // margin): the next plan starts there, and a plan that ended on the margin still closing on the
    // obstacle left its successor starting "inside" it (6-7 mm at the tube's 0.03 N).
    const double stop = k == n_ ? s_.terminal_speed * s_.terminal_speed / (2.0 * s_.force_max / mass_) : 0.0;
    for (int c = 0; c < n_obs; ++c) {
      const double floor = row_floor_[row0 + c];
      (*lo)(row0 + c) = floor < 0.0 ? floor : floor + stop;
      (*hi)(row0 + c) = kInf;
    }
    // A start faster than the limits may slow down at full input first (the rows are g = |v|^2 - limit^2).
    const double t = k * s_.dt;
    const double v_left = p_.x0.segment<3>(rattle::kVel).norm() - s_.force_max / mass_ * t;
    const double w_left = p_.x0.segment<3>(rattle::kOmega).norm() - s_.torque_max / inertia_.maxCoeff() * t;
    const double v_cap = std::max(k == n_ ? s_.terminal_speed : s_.max_speed, v_left);
    (*lo)(row0 + n_obs) = -kInf;
    // The last node ends nearly at rest (recursive feasibility: the next plan can always stop).
    (*hi)(row0 + n_obs) = v_cap * v_cap - s_.max_speed * s_.max_speed;
    (*lo)(row0 + n_obs + 1) = -kInf;
    (*hi)(row0 + n_obs + 1) = w_left > s_.max_rate ? w_left * w_left - s_.max_rate * s_.max_rate : 0.0;
    for (std::size_t a = 0; a < node_axes_[k].size(); ++a) {
      const int axis = node_axes_[k][a];
      const bool relaxed = bound_lo_(axis) < p_.bounds.min(axis) + bound_margin_ ||
                           bound_hi_(axis) > p_.bounds.max(axis) - bound_margin_;
      const double bound_stop = relaxed ? 0.0 : std::min(stop, 0.25 * (bound_hi_(axis) - bound_lo_(axis)));
      (*lo)(row0 + n_obs + 2 + static_cast<int>(a)) = bound_lo_(axis) + bound_stop;
      (*hi)(row0 + n_obs + 2 + static_cast<int>(a)) = bound_hi_(axis) - bound_stop;
    }
    const int rest0 = RestRow(k);
    const int rest1 = rest0 + static_cast<int>(node_rest_obstacles_[k].size() + node_rest_axes_[k].size());
    for (int r = rest0; r < rest1; ++r) {
      (*lo)(r) = rest_lo_[r];
      (*hi)(r) = rest_hi_[r];
    }
  }
}

void LocalNlp::Forward(const Eigen::VectorXd& x, bool jacobians) {
  // Ipopt asks for the objective, its gradient, the constraints and their Jacobian at the same
  // point in turn: the rollout is computed once per point.
  if (have_rollout_ && (have_jacobians_ || !jacobians) && x.size() == last_x_.size() && x == last_x_) return;
  last_x_ = x;
  have_rollout_ = true;
  have_jacobians_ = jacobians;
  ++rollout_;  // the rows' cached distances were another point's
  const auto scale = InputScale();
  ZVec<double>& z0 = z_[0];
  z0.setZero();
  z0.segment<3>(kZr) = p_.x0.segment<3>(rattle::kPos);
  z0.segment<3>(kZv) = p_.x0.segment<3>(rattle::kVel);
  z0.segment<4>(kZq) = p_.x0.segment<4>(rattle::kQuat).normalized();
  z0.segment<3>(kZw) = p_.x0.segment<3>(rattle::kOmega);
  for (int k = 0; k < n_; ++k) {
    const UVec<double> u = x.segment<kU>(kU * k).cwiseProduct(scale);
    if (jacobians && !torques_active_) {
      // Only the forces change: the translational blocks are constant, the rotational ones unused.
      z_[k + 1] = AugmentedStep<double>(z_[k], u, mass_, inertia_, s_.dt, forget_);
      TranslationalStepJacobians(mass_, s_.dt, &a_[k], &b_[k]);
    } else if (jacobians) {
      AugmentedStepJacobians(z_[k], u, mass_, inertia_, s_.dt, &z_[k + 1], &a_[k], &b_[k], forget_);
    } else {
      z_[k + 1] = AugmentedStep<double>(z_[k], u, mass_, inertia_, s_.dt, forget_);
    }
  }
  f_mm_ = 0.0;
  f_ii_.setZero();
  for (int k = 1; k <= n_; ++k) {
    f_mm_ += z_[k].segment<3>(kZpv).squaredNorm();
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> psi(z_[k].data() + kZpw);
    f_ii_ += psi.transpose() * psi;
  }
  f_mm_ *= samples_ / (s_.sigma_velocity * s_.sigma_velocity);
  f_ii_ *= samples_ / (s_.sigma_rate * s_.sigma_rate);
}

rattle::Theta LocalNlp::fim_diag() const { return rattle::Theta(f_mm_, f_ii_(0, 0), f_ii_(1, 1), f_ii_(2, 2)); }

double LocalNlp::InfoCost(Eigen::Matrix4d* d_info_d_fim) const {
  const rattle::Theta w = p_.gamma.cwiseProduct(s_.info_normalization);
  const double prior_share = s_.info_form == "paper" ? kPaperRegularisation : 1.0;
  const rattle::Theta prior = prior_share * p_.sigma.cwiseProduct(p_.sigma).cwiseInverse();
  const double reg_m = f_mm_ + prior(0);
  Eigen::Matrix3d reg_i = f_ii_;
  reg_i.diagonal() += prior.tail<3>();
  const Eigen::Matrix3d inv_i = reg_i.inverse();
  double cost = w(0) / reg_m;
  for (int i = 0; i < 3; ++i) cost += w(1 + i) * inv_i(i, i);
  if (d_info_d_fim) {
    // d [M^-1]_ii / dM = -M^-1 e_i e_i^T M^-1, so dJ/dM = -M^-1 W M^-1.
    d_info_d_fim->setZero();
    (*d_info_d_fim)(0, 0) = -w(0) / (reg_m * reg_m);
    d_info_d_fim->bottomRightCorner<3, 3>() = -inv_i * w.tail<3>().asDiagonal() * inv_i;
  }
  return cost;
}

double LocalNlp::StageCost(int k, const ZVec<double>& z, ZVec<double>* grad) const {
  const double weight = k == n_ ? s_.terminal_weight : 1.0;
  const Eigen::Vector3d dr = z.segment<3>(kZr) - p_.ref_position[k];
  const Eigen::Vector3d dv = z.segment<3>(kZv) - p_.ref_velocity[k];
  const Eigen::Vector4d q = z.segment<4>(kZq);
  const double dot = q.dot(p_.ref_attitude);
  const Eigen::Vector3d w = z.segment<3>(kZw);
  const double cost = weight * (s_.q_pos * dr.squaredNorm() + s_.q_vel * dv.squaredNorm() +
                                s_.q_att * 4.0 * (1.0 - dot * dot) + s_.q_rate * w.squaredNorm());
  if (grad) {
    grad->setZero();
    grad->segment<3>(kZr) = weight * 2.0 * s_.q_pos * dr;
    grad->segment<3>(kZv) = weight * 2.0 * s_.q_vel * dv;
    grad->segment<4>(kZq) = weight * s_.q_att * (-8.0 * dot) * p_.ref_attitude;
    grad->segment<3>(kZw) = weight * 2.0 * s_.q_rate * w;
  }
  return cost;
}

double LocalNlp::Objective(const Eigen::VectorXd& x) {
  Forward(x, false);
  const auto scale = InputScale();
  double cost = 0.0;
  for (int k = 1; k <= n_; ++k) cost += StageCost(k, z_[k], nullptr);
  for (int k = 0; k < n_; ++k) {
    const UVec<double> u = x.segment<kU>(kU * k).cwiseProduct(scale);
    cost += s_.r_force * u.head<3>().squaredNorm() + s_.r_torque * u.tail<3>().squaredNorm();
  }
  info_cost_ = InfoCost(nullptr);
  return cost + info_cost_;
}

double LocalNlp::ObjectiveAndGradient(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) {
  Forward(x, true);
  const auto scale = InputScale();
  Eigen::Matrix4d d_info;
  info_cost_ = InfoCost(&d_info);
  const double gm = 2.0 * samples_ / (s_.sigma_velocity * s_.sigma_velocity) * d_info(0, 0);
  const Eigen::Matrix3d gi = 2.0 * samples_ / (s_.sigma_rate * s_.sigma_rate) * d_info.bottomRightCorner<3, 3>();
  double cost = info_cost_;
  gradient->resize(num_variables());
  ZVec<double> lambda = ZVec<double>::Zero();  // adjoint of z_{k+1}
  ZVec<double> stage;
  for (int k = n_; k >= 1; --k) {
    cost += StageCost(k, z_[k], &stage);
    // The information term depends on z_k through psi_v and psi_w.
    stage.segment<3>(kZpv) += gm * z_[k].segment<3>(kZpv);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> psi(z_[k].data() + kZpw);
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> d_psi = psi * gi;
    for (int i = 0; i < 9; ++i) stage(kZpw + i) += d_psi.data()[i];
    lambda = stage + (k < n_ ? ZVec<double>(a_[k].transpose() * lambda) : ZVec<double>::Zero());
    // Gradient for u_{k-1}: its input cost plus B^T lambda_k.
    const UVec<double> u = x.segment<kU>(kU * (k - 1)).cwiseProduct(scale);
    cost += s_.r_force * u.head<3>().squaredNorm() + s_.r_torque * u.tail<3>().squaredNorm();
    UVec<double> g = b_[k - 1].transpose() * lambda;
    g.head<3>() += 2.0 * s_.r_force * u.head<3>();
    g.tail<3>() += 2.0 * s_.r_torque * u.tail<3>();
    gradient->segment<kU>(kU * (k - 1)) = g.cwiseProduct(scale);
  }
  return cost;
}

void LocalNlp::RaiseFloorsTo(const Eigen::VectorXd& x) { FloorsFrom(x, true); }

bool LocalNlp::FloorsFrom(const Eigen::VectorXd& x, bool only_if_better) {
  constexpr double kSlack = 2e-3;                               // [m]
  if (only_if_better && !(witness_worst_ < 0.0)) return false;  // nothing relaxed
  Eigen::VectorXd g;
  Constraints(x, &g);
  if (!g.allFinite()) return false;
  // At the last node a row at 0 also needs the stopping distance from the terminal speed (ConstraintBounds).
  const double stop = s_.terminal_speed * s_.terminal_speed / (2.0 * s_.force_max / mass_);
  const auto kept = [&](int k, std::size_t c) {
    return g(node_row_[k] + static_cast<int>(c)) - (k == n_ ? stop : 0.0);
  };
  double worst = kInf;
  for (int k = 1; k <= n_; ++k) {
    for (std::size_t c = 0; c < node_obstacles_[k].size(); ++c) worst = std::min(worst, kept(k, c));
  }
  if (only_if_better && !(worst > witness_worst_)) return false;
  witness_worst_ = worst;
  if (!only_if_better) RelaxRestRows(g);  // braking's; a warm start that keeps the margin may still fly too fast
  const Eigen::Vector3d p0 = p_.x0.segment<3>(rattle::kPos);
  std::fill(obstacle_violation_.begin(), obstacle_violation_.end(), 0.0);
  for (int k = 1; k <= n_; ++k) {
    for (std::size_t c = 0; c < node_obstacles_[k].size(); ++c) {
      const int j = node_obstacles_[k][c];
      const double value = kept(k, c);
      double& floor = row_floor_[node_row_[k] + static_cast<int>(c)];
      if (value >= 0.0) {
        floor = 0.0;
        continue;
      }
      // Never deeper than half the margin (or than the start, if deeper): the margin holds the tube, and a plan
      // at contact put the true robot 6 mm into a crew member who appeared 0.125 m ahead of it (fresh passage
      // draw 433). A start whose witness goes deeper is infeasible unless the plan swerves: then the fallback
      // brakes at the controller's authority.
      const double deepest = 0.5 * (s_.robot_radius - Rho(j));  // the row's value half way to contact
      const double now = p_.obstacles[j].SignedDistance(p0) - Rho(j);
      floor = std::max(value, std::min(now, deepest)) - kSlack;
      // how deep the start must go into the margin (the row itself, without the last node's stopping distance)
      obstacle_violation_[j] = std::max(obstacle_violation_[j], -g(node_row_[k] + static_cast<int>(c)));
    }
  }
  start_violation_ = bounds_violation_;
  for (double v : obstacle_violation_) start_violation_ = std::max(start_violation_, v);
  return true;
}

void LocalNlp::RelaxRestRows(const Eigen::VectorXd& g) {
  // A start too fast for the heavy robot to stop in time (a grasp just detected, a plan made at a lighter
  // estimate): the rows allow what the witness keeps, less a slack, so the witness stays feasible.
  constexpr double kSlack = 2e-3;  // [m]
  for (int k = 1; k <= n_; ++k) {
    const int rest0 = RestRow(k);
    const int rows = static_cast<int>(node_rest_obstacles_[k].size() + node_rest_axes_[k].size());
    for (int r = rest0; r < rest0 + rows; ++r) {
      if (g(r) < rest_lo_[r]) rest_lo_[r] = g(r) - kSlack;
      if (g(r) > rest_hi_[r]) rest_hi_[r] = g(r) + kSlack;
    }
  }
}

double LocalNlp::RestViolation(const Eigen::VectorXd& g) const {
  double worst = 0.0;
  for (int k = 1; k <= n_; ++k) {
    const int rest0 = RestRow(k);
    const int rows = static_cast<int>(node_rest_obstacles_[k].size() + node_rest_axes_[k].size());
    for (int r = rest0; r < rest0 + rows; ++r) worst = std::max({worst, rest_lo_[r] - g(r), g(r) - rest_hi_[r]});
  }
  return worst;
}

Eigen::VectorXd LocalNlp::Held(const Eigen::VectorXd& x) const {
  const int hold = std::max(1, s_.input_hold);
  Eigen::VectorXd out = x;
  for (int first = 0; first < n_; first += hold) {
    const int count = std::min(hold, n_ - first);
    Eigen::Matrix<double, kU, 1> mean = Eigen::Matrix<double, kU, 1>::Zero();
    for (int j = 0; j < count; ++j) mean += x.segment<kU>(kU * (first + j));
    mean /= static_cast<double>(count);
    for (int j = 0; j < count; ++j) out.segment<kU>(kU * (first + j)) = mean;
  }
  return out;
}

Eigen::VectorXd LocalNlp::WithinStoppingRows(const Eigen::VectorXd& x) {
  if (!stopping_rows() || braking_x_.size() != x.size()) return x;
  // What the solver starts from: the inputs held over input_hold nodes (LocalNlpPart::Start).
  const Eigen::VectorXd target = Held(x), anchor = Held(braking_x_);
  Eigen::VectorXd g, lo, hi;
  ConstraintBounds(&lo, &hi);
  // The worst violation of the stopping rows, and of the others.
  const auto violations = [&](const Eigen::VectorXd& y, double* rest, double* other) {
    Constraints(y, &g);
    *rest = RestViolation(g);
    *other = 0.0;
    for (int k = 1; k <= n_; ++k) {
      for (int r = node_row_[k]; r < RestRow(k); ++r) *other = std::max({*other, lo(r) - g(r), g(r) - hi(r)});
    }
    if (!g.allFinite()) *rest = *other = kInf;
  };
  double rest = 0.0, other_target = 0.0, other = 0.0;
  violations(target, &rest, &other_target);
  if (!(rest > 0.0)) return x;
  // Only the forces move (the rows depend on nothing else), and no further from the other rows than x.
  const auto blend = [&](double t) {
    Eigen::VectorXd y = target;
    for (int k = 0; k < n_; ++k)
      y.segment<3>(kU * k) = anchor.segment<3>(kU * k) + t * (target.segment<3>(kU * k) - anchor.segment<3>(kU * k));
    return y;
  };
  const auto keeps = [&](double t) {
    violations(blend(t), &rest, &other);
    return !(rest > 0.0) && !(other > other_target + 1e-9);
  };
  if (!keeps(0.0)) return x;     // braking itself breaks a row x keeps: leave the start to the solver
  double low = 0.0, high = 1.0;  // keeps(low), !keeps(high)
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (low + high);
    (keeps(mid) ? low : high) = mid;
  }
  return blend(low);
}

double LocalNlp::RowDistance(int row, int j, const Eigen::Vector3d& p) {
  if (row_rollout_[row] != rollout_) {
    row_distance_[row] = DistanceAndGradient(p_.obstacles[j], p, &row_gradient_[row]);
    row_rollout_[row] = rollout_;
  }
  return row_distance_[row];
}

void LocalNlp::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g) {
  Forward(x, false);
  g->resize(num_constraints());
  for (int k = 1; k <= n_; ++k) {
    const int row0 = node_row_[k];
    const int n_obs = static_cast<int>(node_obstacles_[k].size());
    const Eigen::Vector3d r = z_[k].segment<3>(kZr);
    for (int c = 0; c < n_obs; ++c) {
      const int j = node_obstacles_[k][c];
      (*g)(row0 + c) = RowDistance(row0 + c, j, r) - Rho(j);
    }
    (*g)(row0 + n_obs) = z_[k].segment<3>(kZv).squaredNorm() - s_.max_speed * s_.max_speed;
    (*g)(row0 + n_obs + 1) = z_[k].segment<3>(kZw).squaredNorm() - s_.max_rate * s_.max_rate;
    for (std::size_t a = 0; a < node_axes_[k].size(); ++a)
      (*g)(row0 + n_obs + 2 + static_cast<int>(a)) = r(node_axes_[k][a]);
    if (node_rest_obstacles_[k].empty() && node_rest_axes_[k].empty()) continue;
    const Eigen::Vector3d rest = RestPoint(r, z_[k].segment<3>(kZv));
    int row = RestRow(k);
    for (int j : node_rest_obstacles_[k]) {
      (*g)(row) = RowDistance(row, j, rest) - Rho(j);
      ++row;
    }
    for (int axis : node_rest_axes_[k]) (*g)(row++) = rest(axis);
  }
}

void LocalNlp::JacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd* values) {
  Forward(x, true);
  values->resize(num_jacobian_nonzeros());
  const double dt = s_.dt, fs = s_.force_max, ts = s_.torque_max;
  int idx = 0;
  for (int k = 1; k <= n_; ++k) {
    const Eigen::Vector3d r = z_[k].segment<3>(kZr);
    // Exact for the constant-force step: dr_k/dF_j = (k - j - 1/2) dt^2 / m, dv_k/dF_j = dt / m.
    for (std::size_t c = 0; c < node_obstacles_[k].size(); ++c) {
      const Eigen::Vector3d& dg_dr = RowGradient(node_row_[k] + static_cast<int>(c), node_obstacles_[k][c], r);
      for (int jj = 0; jj < k; ++jj) {
        const double c = (k - jj - 0.5) * dt * dt / mass_ * fs;
        for (int i = 0; i < 3; ++i) (*values)(idx++) = dg_dr(i) * c;
      }
    }
    const Eigen::Vector3d v = z_[k].segment<3>(kZv);
    for (int jj = 0; jj < k; ++jj) {
      for (int i = 0; i < 3; ++i) (*values)(idx++) = 2.0 * v(i) * dt / mass_ * fs;
    }
    // Rate: omega_k depends on the torques only, through the rate block of the step Jacobians.
    // rate_sens_[j] holds d omega_k / d tau_j, advanced one node per k.
    rate_sens_[k - 1] = b_[k - 1].block<3, 3>(kZw, 3);
    for (int jj = 0; jj < k - 1; ++jj) rate_sens_[jj] = a_[k - 1].block<3, 3>(kZw, kZw) * rate_sens_[jj];
    const Eigen::Vector3d w = z_[k].segment<3>(kZw);
    for (int jj = 0; jj < k; ++jj) {
      const Eigen::RowVector3d d = 2.0 * w.transpose() * rate_sens_[jj] * ts;
      for (int i = 0; i < 3; ++i) (*values)(idx++) = d(i);
    }
    for (std::size_t a = 0; a < node_axes_[k].size(); ++a) {
      for (int jj = 0; jj < k; ++jj) (*values)(idx++) = (k - jj - 0.5) * dt * dt / mass_ * fs;
    }
    if (node_rest_obstacles_[k].empty() && node_rest_axes_[k].empty()) continue;
    // Stopping rows: d rest_i / dF_j,i = dr_k,i/dF_j + slope_i dv_k,i/dF_j.
    const Eigen::Vector3d rest = RestPoint(r, v);
    const Eigen::Vector3d slope = RestPointSlope(v);
    int row = RestRow(k);
    for (int j : node_rest_obstacles_[k]) {
      const Eigen::Vector3d& dg_dr = RowGradient(row++, j, rest);
      for (int jj = 0; jj < k; ++jj) {
        const double c = (k - jj - 0.5) * dt * dt / mass_ * fs;
        for (int i = 0; i < 3; ++i) (*values)(idx++) = dg_dr(i) * (c + slope(i) * dt / mass_ * fs);
      }
    }
    for (int axis : node_rest_axes_[k]) {
      for (int jj = 0; jj < k; ++jj) (*values)(idx++) = ((k - jj - 0.5) * dt * dt + slope(axis) * dt) / mass_ * fs;
    }
  }
}

void LocalNlp::HessianValues(const Eigen::VectorXd& x, double obj_factor, const Eigen::VectorXd& lambda,
                             Eigen::VectorXd* values, int hold) {
  Forward(x, true);
  hold = std::max(1, hold);
  const int nb = (n_ + hold - 1) / hold;  // input blocks
  const int nv = kU * nb;
  hessian_.setZero(nv, nv);
  h_trans_.setZero(nb, nb);
  for (auto& h : h_rest_) {
    if (stopping_rows()) h.setZero(nb, nb);
  }
  h_rot_.setZero(3 * nb, 3 * nb);
  jac_rot_.setZero(3 * nb, 6);
  coeff_.setZero(nb);
  ones_.setZero(nb);
  rot_sens_.assign(nb, Eigen::Matrix<double, kZrot, 3>::Zero());
  d_fim_i_.assign(3 * nb, Eigen::Matrix3d::Zero());
  d_fim_m_.setZero(3 * nb);
  const double cm = samples_ / (s_.sigma_velocity * s_.sigma_velocity);
  const double ci = samples_ / (s_.sigma_rate * s_.sigma_rate);
  const double dt = s_.dt, fs = s_.force_max, ts = s_.torque_max;
  const double dv = dt / mass_;
  // q -> 2 vec(q_ref^* (x) q), linear in q (x y z w); its squared norm is 4 (1 - (q . q_ref)^2).
  const Eigen::Vector4d r = p_.ref_attitude;
  Eigen::Matrix<double, 3, 4> att;
  att << r(3), r(2), -r(1), -r(0),  //
      -r(2), r(3), r(0), -r(1),     //
      r(1), -r(0), r(3), -r(2);
  att *= 2.0;
  for (int k = 1; k <= n_; ++k) {
    const int row0 = node_row_[k];
    const double w = k == n_ ? s_.terminal_weight : 1.0;
    const int blocks = (k - 1) / hold + 1;  // the blocks with an input before node k
    // Translational: the same nb x nb block for each axis, sum of rank-one terms over the nodes:
    // position weight through dr_k/dF_b = sum_{j in b, j < k} c_kj, velocity weight and the speed
    // constraint's exact curvature through dv_k/dF_b = (inputs of b before k) dt/m. (The obstacle
    // distance's own curvature is left out: with its non-positive multiplier it could only make the
    // matrix less positive.)
    const int n_obs = static_cast<int>(node_obstacles_[k].size());
    if (forces_active_) {
      coeff_.head(blocks).setZero();
      ones_.head(blocks).setZero();
      for (int j = 0; j < k; ++j) {
        coeff_(j / hold) += (k - j - 0.5) * dt * dt / mass_;
        ones_(j / hold) += 1.0;
      }
      h_trans_.topLeftCorner(blocks, blocks)
          .selfadjointView<Eigen::Lower>()
          .rankUpdate(coeff_.head(blocks), obj_factor * 2.0 * w * s_.q_pos);
      const double diag_coeff = obj_factor * 2.0 * w * s_.q_vel + lambda(row0 + n_obs) * 2.0;
      h_trans_.topLeftCorner(blocks, blocks)
          .selfadjointView<Eigen::Lower>()
          .rankUpdate(ones_.head(blocks), diag_coeff * dv * dv);
      for (int b = 0; b < blocks; ++b) {
        for (int i = 0; i < 3; ++i) {
          d_fim_m_(3 * b + i) += cm * 2.0 * z_[k](kZpv + i) * (-dt / (mass_ * mass_)) * fs * ones_(b);
        }
      }
      // Stopping rows: the rest point's curvature in v, d2 rest_i / dv_i^2 = sign(v_i) / a, weighted by the
      // rows' multipliers along axis i (kept where it is positive: the rows the robot closes on).
      if (!node_rest_obstacles_[k].empty() || !node_rest_axes_[k].empty()) {
        const Eigen::Vector3d v = z_[k].segment<3>(kZv);
        const Eigen::Vector3d rest = RestPoint(z_[k].segment<3>(kZr), v);
        Eigen::Vector3d weight = Eigen::Vector3d::Zero();
        int row = RestRow(k);
        for (int j : node_rest_obstacles_[k]) {
          weight += lambda(row) * RowGradient(row, j, rest);
          ++row;
        }
        for (int axis : node_rest_axes_[k]) weight(axis) += lambda(row++);
        for (int i = 0; i < 3; ++i) {
          const double curvature = weight(i) * ((v(i) > 0.0) - (v(i) < 0.0)) / heavy_accel_;
          if (curvature <= 0.0) continue;
          h_rest_[i]
              .topLeftCorner(blocks, blocks)
              .selfadjointView<Eigen::Lower>()
              .rankUpdate(ones_.head(blocks), curvature * dv * dv);
        }
      }
    }
    if (!torques_active_) continue;
    // Rotational: d[q; omega; psi_w]_k / d tau_b, advanced by the step Jacobians' rotational blocks, and
    // the input k - 1 added to its block.
    for (int b = 0; b < blocks && b * hold < k - 1; ++b) AdvanceRotationalSensitivity(a_[k - 1], &rot_sens_[b]);
    rot_sens_[(k - 1) / hold] += b_[k - 1].block<kZrot, 3>(kZq, 3);
    // Derivatives of the Fisher information: F_mm = c_m sum |psi_v|^2 with d psi_v,k / dF_j = -dt/m^2
    // (j < k); F_II = c_I sum Psi^T Psi with dPsi_k / d tau_b from the chain above.
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> psi(z_[k].data() + kZpw);
    for (int b = 0; b < blocks; ++b) {
      for (int l = 0; l < 3; ++l) {
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> d_psi;
        for (int e = 0; e < 9; ++e) d_psi.data()[e] = rot_sens_[b](7 + e, l);
        const Eigen::Matrix3d product = psi.transpose().lazyProduct(d_psi);
        d_fim_i_[3 * b + l] += (ci * ts) * (product + product.transpose());
      }
    }
    // Rotational Gauss-Newton: J_k = [sqrt(wa) att dq_k/dtau; sqrt(ww) domega_k/dtau], H += J_k^T J_k.
    const double wa = obj_factor * 2.0 * w * s_.q_att;
    const double ww = std::max(obj_factor * 2.0 * w * s_.q_rate + lambda(row0 + n_obs + 1) * 2.0, 0.0);
    for (int b = 0; b < blocks; ++b) {
      jac_rot_.block<3, 3>(3 * b, 0) = (std::sqrt(wa) * ts) * att.lazyProduct(rot_sens_[b].topRows<4>()).transpose();
      jac_rot_.block<3, 3>(3 * b, 3) = (std::sqrt(ww) * ts) * rot_sens_[b].middleRows<3>(4).transpose();
    }
    h_rot_.topLeftCorner(3 * blocks, 3 * blocks)
        .selfadjointView<Eigen::Lower>()
        .rankUpdate(jac_rot_.topRows(3 * blocks), 1.0);
  }
  for (int j = 0; j < nb; ++j) {
    for (int jj = 0; jj <= j; ++jj) {
      for (int i = 0; i < 3; ++i) {
        hessian_(kU * j + i, kU * jj + i) += (h_trans_(j, jj) + (stopping_rows() ? h_rest_[i](j, jj) : 0.0)) * fs * fs;
      }
      for (int l = 0; l < 3; ++l) {
        for (int ll = 0; ll < 3; ++ll) {
          if (3 * j + l >= 3 * jj + ll) hessian_(kU * j + 3 + l, kU * jj + 3 + ll) += h_rot_(3 * j + l, 3 * jj + ll);
        }
      }
    }
  }
  // Information term: J = w_m / M_m + tr(W M_I^-1), convex in M = F + P. Mass: J'' = 2 w_m / M_m^3;
  // inertias: J''[X, Y] = <A X B + B X A, Y> with A = M^-1, B = A W A.
  {
    const rattle::Theta w = p_.gamma.cwiseProduct(s_.info_normalization);
    const rattle::Theta prior = p_.sigma.cwiseProduct(p_.sigma).cwiseInverse();
    const double mm = f_mm_ + prior(0);
    const double curv_m = obj_factor * 2.0 * w(0) / (mm * mm * mm);
    for (int a = 0; a < 3 * nb && forces_active_; ++a) {
      for (int b = 0; b <= a; ++b) {
        if (a % 3 != b % 3 && (d_fim_m_(a) == 0.0 || d_fim_m_(b) == 0.0)) continue;
        hessian_(kU * (a / 3) + a % 3, kU * (b / 3) + b % 3) += curv_m * d_fim_m_(a) * d_fim_m_(b);
      }
    }
    Eigen::Matrix3d mi = f_ii_;
    mi.diagonal() += prior.tail<3>();
    const Eigen::Matrix3d inv = mi.inverse();
    const Eigen::Matrix3d bw = inv * w.tail<3>().asDiagonal() * inv;
    u_.resize(3 * nb);
    for (int a = 0; a < 3 * nb && torques_active_; ++a) {
      u_[a] =
          obj_factor * (inv.lazyProduct(d_fim_i_[a]).lazyProduct(bw) + bw.lazyProduct(d_fim_i_[a]).lazyProduct(inv));
    }
    for (int a = 0; a < 3 * nb && torques_active_; ++a) {
      for (int b = 0; b <= a; ++b) {
        hessian_(kU * (a / 3) + 3 + a % 3, kU * (b / 3) + 3 + b % 3) += u_[a].cwiseProduct(d_fim_i_[b]).sum();
      }
    }
  }
  // Input weights: a held input counts once per node it is held over.
  for (int b = 0; b < nb; ++b) {
    const double count = std::min(hold, n_ - b * hold);
    for (int i = 0; i < 3; ++i) {
      hessian_(kU * b + i, kU * b + i) += count * obj_factor * 2.0 * s_.r_force * fs * fs;
      hessian_(kU * b + 3 + i, kU * b + 3 + i) += count * obj_factor * 2.0 * s_.r_torque * ts * ts;
    }
  }
  values->resize(nv * (nv + 1) / 2);
  int idx = 0;
  for (int row = 0; row < nv; ++row) {
    for (int col = 0; col <= row; ++col) {
      // Accumulated in the lower triangle (later block >= earlier block); diagonal 3 x 3 torque
      // blocks are symmetric and stored whole.
      (*values)(idx++) = hessian_(row, col);
    }
  }
}

}  // namespace rattle_planner
