#include "rattle_control/nominal_mpc.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "rattle_control/tube_model.h"

namespace rattle_control {

void AxisMpc::Configure(double mass, const AxisBounds& bounds, const NominalMpcSettings& settings) {
  settings_ = settings;
  bounds_ = bounds;
  accel_ = bounds.force / mass;
  n_ = settings.horizon;
  const AxisModel m = DiscreteDoubleIntegrator(mass, settings.step);
  a_ = m.A;
  b_ = m.B;
  phi_.setZero(2 * n_, 2);
  gamma_.setZero(2 * n_, n_);
  Eigen::Matrix2d power = Eigen::Matrix2d::Identity();
  for (int k = 0; k < n_; ++k) {
    power = a_ * power;  // A^(k+1)
    phi_.block<2, 2>(2 * k, 0) = power;
    for (int j = 0; j <= k; ++j) {
      Eigen::Matrix2d a_pow = Eigen::Matrix2d::Identity();
      for (int i = 0; i < k - j; ++i) a_pow = a_ * a_pow;
      gamma_.block<2, 1>(2 * k, j) = a_pow * b_;
    }
  }
  q_bar_.setZero(2 * n_, 2 * n_);
  for (int k = 0; k < n_; ++k) {
    const double scale = k == n_ - 1 ? settings.terminal_scale : 1.0;
    q_bar_(2 * k, 2 * k) = scale * settings.q_pos;
    q_bar_(2 * k + 1, 2 * k + 1) = scale * settings.q_vel;
  }
  h_ = gamma_.transpose() * q_bar_ * gamma_;
  h_.diagonal().array() += settings.r;
  // Constraints: forces, node positions, node velocities.
  c_.setZero(3 * n_, n_);
  c_.topRows(n_).setIdentity();
  for (int k = 0; k < n_; ++k) {
    c_.row(n_ + k) = gamma_.row(2 * k);
    c_.row(2 * n_ + k) = gamma_.row(2 * k + 1);
  }
  ctc_ = c_.transpose() * c_;
  kkt_matrix_.resize(n_, n_);
  SetRho(settings.rho);
  l_.setZero(3 * n_);
  u_.setZero(3 * n_);
  f_.setZero(n_);
  x_.setZero(n_);
  z_.setZero(3 * n_);
  y_.setZero(3 * n_);
  rhs_.setZero(n_);
  x_tilde_.setZero(n_);
  cx_.setZero(3 * n_);
  z_prev_.setZero(3 * n_);
  err_.setZero(2 * n_);
  warm_ = false;
}

MpcStatus AxisMpc::Solve(const Eigen::Vector2d& z0, const Eigen::MatrixX2d& ref, Eigen::VectorXd* forces,
                         const Eigen::VectorXd* force_ref) {
  z0_ = z0;
  // Linear term f = Gamma' Q (Phi z0 - r) - R u_ref and bounds shifted by the free response Phi z0.
  for (int k = 0; k < n_; ++k) err_.segment<2>(2 * k) = phi_.block<2, 2>(2 * k, 0) * z0 - ref.row(k).transpose();
  f_.noalias() = gamma_.transpose() * (q_bar_ * err_);
  if (force_ref != nullptr && force_ref->size() == n_) f_.noalias() -= settings_.r * *force_ref;
  // A nominal outside its bounds (they tightened when the tube grew, the robot was re-initialised out
  // there) may come back: the position bounds widen to where it can stop at full force (plus the
  // discretisation's half step), the speed bound to what it can slow to by each node. Before, the QP was
  // infeasible on every tick, the nominal coasted at its speed and the robot with it (1.8 m through a
  // module's floor in a passage draw).
  const double v0 = z0(1);
  const double slack = 0.5 * accel_ * settings_.step * settings_.step + 1e-6;
  const double p_lo = std::min(bounds_.p_min, z0(0) - (v0 < 0.0 ? v0 * v0 / (2.0 * accel_) : 0.0) - slack);
  const double p_hi = std::max(bounds_.p_max, z0(0) + (v0 > 0.0 ? v0 * v0 / (2.0 * accel_) : 0.0) + slack);
  relaxed_ = p_lo < bounds_.p_min || p_hi > bounds_.p_max || std::fabs(v0) > bounds_.speed;
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector2d free = phi_.block<2, 2>(2 * k, 0) * z0;
    const double speed = std::max(bounds_.speed, std::fabs(v0) - accel_ * settings_.step * (k + 1) + 1e-6);
    l_(k) = -bounds_.force;
    u_(k) = bounds_.force;
    l_(n_ + k) = p_lo - free(0);
    u_(n_ + k) = p_hi - free(0);
    l_(2 * n_ + k) = -speed - free(1);
    u_(2 * n_ + k) = speed - free(1);
  }
  if (!warm_) {
    x_.setZero();
    z_.setZero();
    y_.setZero();
  } else {
    // Shift the previous solution by one node.
    for (int k = 0; k + 1 < n_; ++k) x_(k) = x_(k + 1);
    cx_.noalias() = c_ * x_;
    z_ = cx_.cwiseMax(l_).cwiseMin(u_);
  }
  const double sigma = settings_.sigma, alpha = settings_.relaxation;
  if (!warm_) SetRho(settings_.rho);
  MpcStatus status = MpcStatus::kMaxIterations;
  double prim = 0.0, dual = 0.0;
  for (iterations_ = 1; iterations_ <= settings_.max_iterations; ++iterations_) {
    // OSQP's iteration: x~ from the linear system, relaxed x and z, projected z, dual ascent on y.
    rhs_.noalias() = sigma * x_ - f_;
    rhs_.noalias() += c_.transpose() * (rho_ * z_ - y_);
    x_tilde_ = kkt_.solve(rhs_);
    cx_.noalias() = c_ * x_tilde_;
    z_prev_ = z_;
    for (int i = 0; i < 3 * n_; ++i) {
      const double zr = alpha * cx_(i) + (1.0 - alpha) * z_prev_(i);
      z_(i) = std::min(u_(i), std::max(l_(i), zr + y_(i) / rho_));
      y_(i) += rho_ * (zr - z_(i));
    }
    x_ = alpha * x_tilde_ + (1.0 - alpha) * x_;
    if (iterations_ % 10 == 0 || iterations_ == settings_.max_iterations) {
      cx_.noalias() = c_ * x_;
      prim = (cx_ - z_).cwiseAbs().maxCoeff();
      dual = (h_ * x_ + f_ + c_.transpose() * y_).cwiseAbs().maxCoeff();
      const double scale_p = std::max(cx_.cwiseAbs().maxCoeff(), z_.cwiseAbs().maxCoeff());
      const double scale_d = std::max((h_ * x_).cwiseAbs().maxCoeff(), f_.cwiseAbs().maxCoeff());
      if (prim <= settings_.eps_abs + settings_.eps_rel * scale_p &&
          dual <= settings_.eps_abs + settings_.eps_rel * scale_d) {
        status = MpcStatus::kSolved;
        break;
      }
      // A certified polish ends the iterations early.
      if (iterations_ % 100 == 0 && Polish()) {
        status = MpcStatus::kSolved;
        break;
      }
      // Adapt rho to balance the scaled residuals (as OSQP does); refactoring an N x N system is cheap.
      if (iterations_ % 50 == 0) {
        const double ratio =
            std::sqrt((prim / std::max(scale_p, 1e-12)) / std::max(dual / std::max(scale_d, 1e-12), 1e-30));
        if (ratio > 5.0 || ratio < 0.2) SetRho(std::min(1e6, std::max(1e-6, rho_ * ratio)));
      }
    }
  }
  if (status == MpcStatus::kSolved) {
    Polish();
  } else if (Polish()) {
    status = MpcStatus::kSolved;  // the polished point carries a KKT certificate
  }
  // A persistent primal residual means the tightened constraints cannot all hold from z0.
  if (status != MpcStatus::kSolved && prim > 1e3 * (settings_.eps_abs + settings_.eps_rel)) {
    status = MpcStatus::kInfeasible;
  }
  // Report a force sequence that satisfies the force bounds whatever happened.
  *forces = x_.cwiseMax(-bounds_.force).cwiseMin(bounds_.force);
  objective_ = 0.5 * x_.dot(h_ * x_) + f_.dot(x_);
  warm_ = status == MpcStatus::kSolved;
  return status;
}

bool AxisMpc::Polish() {
  // Guess the active set from the multipliers and solve the equality-constrained KKT system exactly
  // (OSQP's polishing). The result is accepted only with a KKT certificate: primal feasible and
  // multipliers of the right sign, which makes it the exact optimum of the QP.
  const int m = 3 * n_;
  int active = 0;
  for (int i = 0; i < m; ++i) active += std::abs(y_(i)) > 1e-9 ? 1 : 0;
  if (active > n_) return false;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n_ + active, n_ + active);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_ + active);
  kkt.topLeftCorner(n_, n_) = h_;
  rhs.head(n_) = -f_;
  int row = 0;
  for (int i = 0; i < m; ++i) {
    if (std::abs(y_(i)) <= 1e-9) continue;
    kkt.block(n_ + row, 0, 1, n_) = c_.row(i);
    kkt.block(0, n_ + row, n_, 1) = c_.row(i).transpose();
    rhs(n_ + row) = y_(i) < 0.0 ? l_(i) : u_(i);
    ++row;
  }
  const Eigen::VectorXd sol = kkt.partialPivLu().solve(rhs);
  if (!sol.allFinite() || (kkt * sol - rhs).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + rhs.cwiseAbs().maxCoeff())) {
    return false;
  }
  const Eigen::VectorXd x = sol.head(n_);
  const Eigen::VectorXd cx = c_ * x;
  const double tol = 1e-9;
  if (((cx - l_).array() < -tol).any() || ((cx - u_).array() > tol).any()) return false;
  row = 0;
  for (int i = 0; i < m; ++i) {
    if (std::abs(y_(i)) <= 1e-9) continue;
    const double lambda = sol(n_ + row++);  // H x + f + C_a' lambda = 0: lambda >= 0 at an upper bound
    if ((y_(i) < 0.0 && lambda > 1e-9) || (y_(i) > 0.0 && lambda < -1e-9)) return false;
  }
  x_ = x;
  return true;
}

void AxisMpc::SetRho(double rho) {
  rho_ = rho;
  kkt_matrix_ = h_ + rho * ctc_;
  kkt_matrix_.diagonal().array() += settings_.sigma;
  kkt_.compute(kkt_matrix_);
}

Eigen::Vector2d AxisMpc::Predicted(int k) const {
  return phi_.block<2, 2>(2 * (k - 1), 0) * z0_ + gamma_.middleRows<2>(2 * (k - 1)) * x_;
}

}  // namespace rattle_control
