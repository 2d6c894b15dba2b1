#include "rattle_estimator/param_ekf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"
#include "rattle_core/skew.h"

namespace rattle_estimator {

using rattle::kOmega;
using rattle::kQuat;
using rattle::kVel;

namespace {

rattle::State FullState(const VecS& s, const Eigen::Vector4d& q) {
  rattle::State x = rattle::State::Zero();
  x.segment<3>(kVel) = s.head<3>();
  x.segment<4>(kQuat) = q;
  x.segment<3>(kOmega) = s.segment<3>(3);
  return x;
}

// theta from phi, with a non-positive phi mapped to a huge theta (the estimator resets such a state).
rattle::Theta ThetaOf(const VecS& s) {
  rattle::Theta theta;
  for (int i = 0; i < 4; ++i) theta(i) = s(6 + i) > 1e-12 ? 1.0 / s(6 + i) : 1e12;
  return theta;
}

}  // namespace

rattle::Input ParamEkf::CorrectedInput(const VecS& s, const rattle::Input& u) {
  // The measured attitude is q exp(delta): the body force in the measured body frame is F + F x delta.
  rattle::Input corrected = u;
  corrected.head<3>() += u.head<3>().cross(s.segment<3>(kDelta));
  return corrected;
}

ParamEkf::ParamEkf(const Eigen::Vector3d& com_offset) : com_offset_(com_offset) {}

void ParamEkf::Initialize(const Eigen::Vector3d& v, const Eigen::Vector3d& omega, const Vec6& meas_variance,
                          const rattle::Theta& theta, const rattle::Theta& theta_variance, const Eigen::Vector4d& q) {
  q_ = q;
  s_.setZero();
  s_.segment<4>(kPhi) = theta.cwiseInverse();
  p_.setZero();
  p_.block<4, 4>(kPhi, kPhi) = theta_variance.cwiseQuotient(theta.array().pow(4).matrix()).asDiagonal();
  p_.block<3, 3>(kDelta, kDelta).diagonal().setConstant(attitude_bias_sigma_ * attitude_bias_sigma_);
  p_.block<3, 3>(kCom, kCom).diagonal().setConstant(com_error_sigma_ * com_error_sigma_);
  Vec6 z;
  z << v, omega;
  RestartKinematics(z, meas_variance);
}

Eigen::Matrix4d ParamEkf::theta_covariance() const {
  const rattle::Theta d = -ThetaOf(s_).cwiseAbs2();  // d theta / d phi
  return d.asDiagonal() * p_.block<4, 4>(kPhi, kPhi) * d.asDiagonal();
}

VecS ParamEkf::Derivative(const VecS& s, const rattle::Input& u, const Eigen::Vector4d& q) const {
  rattle::InertialParams p;
  p.com_offset = com_offset_ + s.segment<3>(kCom);
  p = p.WithTheta(ThetaOf(s));
  // The world force through the corrected attitude; the body rates see the body force as it is.
  const rattle::State x = FullState(s, q);
  // v is the centre of mass's velocity: its rate is the force over the mass, wherever the centre is (the body
  // origin's c x alpha - w x (w x c) is kinematics, in the measurement: MeasuredVelocity).
  rattle::InertialParams p_com = p;
  p_com.com_offset.setZero();
  const rattle::State xdot_corrected = rattle::StateDerivative(x, CorrectedInput(s, u), p_com);
  const rattle::State xdot = rattle::StateDerivative(x, u, p);
  VecS d;
  d << xdot_corrected.segment<3>(kVel), xdot.segment<3>(kOmega), Eigen::Vector4d::Zero(),
      -s.segment<3>(kDelta) / attitude_bias_time_, Eigen::Vector3d::Zero();
  // Air drag on the body's velocity (world frame), through 1/m.
  const Eigen::Vector3d v = s.head<3>();
  d.head<3>() -= drag_ * v.norm() * v * s(6);
  return d;
}

MatS ParamEkf::Jacobian(const VecS& s, const rattle::Input& u, const Eigen::Vector4d& q) const {
  rattle::InertialParams p;
  p.com_offset = com_offset_ + s.segment<3>(kCom);
  const rattle::Theta theta = ThetaOf(s);
  p = p.WithTheta(theta);
  rattle::ModelJacobians jac, jac_v;  // jac_v: the velocity rows, at the corrected force, of the centre of mass
  rattle::LinearizeDynamics(FullState(s, q), u, p, &jac);
  rattle::InertialParams p_com = p;
  p_com.com_offset.setZero();
  rattle::LinearizeDynamics(FullState(s, q), CorrectedInput(s, u), p_com, &jac_v);
  // Chain rule to phi: d f / d phi_i = d f / d theta_i * (-theta_i^2).
  const Eigen::Matrix4d d_theta = (-theta.cwiseAbs2()).asDiagonal();
  MatS f = MatS::Zero();
  f.block<3, 3>(0, 0) = jac_v.A.block<3, 3>(kVel, kVel);
  f.block<3, 3>(0, 3) = jac_v.A.block<3, 3>(kVel, kOmega);
  f.block<3, 4>(0, 6) = jac_v.G.block<3, 4>(kVel, 0) * d_theta;
  f.block<3, 3>(3, 0) = jac.A.block<3, 3>(kOmega, kVel);
  f.block<3, 3>(3, 3) = jac.A.block<3, 3>(kOmega, kOmega);
  f.block<3, 4>(3, 6) = jac.G.block<3, 4>(kOmega, 0) * d_theta;
  // delta: the corrected body force F + F x delta = F + [F]x delta reaches v through df/du.
  f.block<3, 3>(0, kDelta) = jac_v.B.block<3, 3>(kVel, 0) * rattle::Skew(u.head<3>());
  f.block<3, 3>(kDelta, kDelta) = -Eigen::Matrix3d::Identity() / attitude_bias_time_;
  // dc: the torque it adds, - dc x F, and the origin's acceleration through c x alpha and omega x (omega x c).
  Eigen::Matrix3d da_dc, dalpha_dc;
  const Eigen::Vector3d omega = s.segment<3>(3);
  rattle::LinearizeInComOffset(omega, u, p, &da_dc, &dalpha_dc);
  f.block<3, 3>(3, kCom) = dalpha_dc;  // (the centre of mass's velocity does not depend on where it is)
  const Eigen::Vector3d v = s.head<3>();
  const double speed = v.norm();
  if (drag_ > 0.0 && speed > 0.0) {
    f.block<3, 3>(0, 0) -= drag_ * s(6) * (speed * Eigen::Matrix3d::Identity() + v * v.transpose() / speed);
    f.block<3, 1>(0, 6) -= drag_ * speed * v;
  }
  return f;
}

void ParamEkf::Predict(const rattle::Input& u, const Eigen::Vector4d& q, double dt, const ProcessNoise& noise) {
  if (!(dt > 0.0)) return;
  const MatS f = Jacobian(s_, u, q);
  const VecS s0 = s_;
  s_ = rattle::Rk4(s_, dt, [this, &u, &q](const VecS& s) { return Derivative(s, u, q); });
  // Second-order transition and first-order discrete noise.
  // Phi = I + F dt + (F dt)^2 / 2 has the structure of F: only the kinematic rows (v, omega) are dense, delta's
  // rows are its diagonal and the parameters' (phi, dc) are the identity. P <- Phi P Phi' by those rows and
  // columns alone (a third of the dense products' work).
  const MatS fdt = f * dt;
  Eigen::Matrix<double, 6, kDim> e_top = fdt.topRows<6>();
  e_top.noalias() += 0.5 * fdt.topRows<6>() * fdt;
  Eigen::Vector3d delta_scale;
  for (int i = 0; i < 3; ++i) {
    const double d = fdt(kDelta + i, kDelta + i);
    delta_scale(i) = 1.0 + d + 0.5 * d * d;
  }
  const Eigen::Matrix<double, 6, kDim> rows_top = p_.topRows<6>() + e_top * p_;  // (Phi P)'s kinematic rows
  p_.topRows<6>() = rows_top;
  p_.middleRows<3>(kDelta) = delta_scale.asDiagonal() * p_.middleRows<3>(kDelta);
  const Eigen::Matrix<double, kDim, 6> cols_top = p_.leftCols<6>() + p_ * e_top.transpose();  // (.. Phi')'s
  p_.leftCols<6>() = cols_top;
  p_.middleCols<3>(kDelta) = p_.middleCols<3>(kDelta) * delta_scale.asDiagonal();
  // The noise at the estimate the step started from (floored so an estimate heading for a reset
  // cannot blow it up). The random walk is given in theta's units: in phi, var * phi^4.
  const rattle::Theta theta = ThetaOf(s0).cwiseMin(1e6);
  const double m = std::max(theta(0), 1e-3);
  const Eigen::Vector3d inertia = theta.tail<3>().cwiseMax(1e-5);
  const Eigen::Vector3d force_world = rattle::QuatRotate(q, u.head<3>());
  const double drag_error = noise.drag_uncertainty * drag_ * s0.head<3>().squaredNorm();  // [N]
  const double drag_psd = drag_error * drag_error * noise.drag_correlation;
  p_.block<3, 3>(0, 0) +=
      dt * ((noise.accel_psd + (noise.force_psd + drag_psd) / (m * m)) * Eigen::Matrix3d::Identity() +
            noise.attitude_psd / (m * m) *
                (force_world.squaredNorm() * Eigen::Matrix3d::Identity() - force_world * force_world.transpose()));
  for (int i = 0; i < 3; ++i) p_(3 + i, 3 + i) += dt * (noise.alpha_psd + noise.torque_psd / (inertia(i) * inertia(i)));
  for (int i = 0; i < 4; ++i) p_(6 + i, 6 + i) += noise.theta_random_walk * dt / std::pow(theta(i), 4);
  // delta's Gauss-Markov drive, keeping its stationary spread.
  const double delta_psd = 2.0 * attitude_bias_sigma_ * attitude_bias_sigma_ / attitude_bias_time_;
  for (int i = 0; i < 3; ++i) p_(kDelta + i, kDelta + i) += delta_psd * dt;
  if (com_error_sigma_ > 0.0) {
    for (int i = 0; i < 3; ++i) p_(kCom + i, kCom + i) += noise.com_random_walk * dt;
    // The linearisation drops dc's product with the inertias, (phi - phi_hat) (F x dc) in the body's
    // angular acceleration; while both are uncertain that product is a bias the filter would read as
    // information (its second-order term, as noise correlated over com_product_correlation). It vanishes as
    // either is learnt. (The centre of mass's velocity has no dc term: the origin's is in the measurement.)
    const double var_dc = p_.block<3, 3>(kCom, kCom).trace() / 3.0;
    if (var_dc > 0.0 && noise.com_product_correlation > 0.0) {
      const Eigen::Vector3d var_phi = p_.block<3, 3>(kPhi + 1, kPhi + 1).diagonal().cwiseMax(0.0);
      const double f2 = u.head<3>().squaredNorm();
      const double product_psd = noise.com_product_correlation * var_dc;
      for (int i = 0; i < 3; ++i) p_(3 + i, 3 + i) += dt * product_psd * f2 * var_phi(i);
    }
  }
  p_ = (0.5 * (p_ + p_.transpose())).eval();  // eval: the transpose aliases p_
}

Eigen::Vector3d ParamEkf::MeasuredVelocity(const VecS& s) const {
  // The body origin's velocity (what gnc/ekf reports) from the centre of mass's: v_o = v - R (omega x c).
  return s.head<3>() - rattle::QuatRotate(q_, s.segment<3>(3).cross(com_offset_ + s.segment<3>(kCom)));
}

Eigen::Matrix<double, kMeasDim, kDim> ParamEkf::MeasurementJacobian(const VecS& s) const {
  Eigen::Matrix<double, kMeasDim, kDim> h = Eigen::Matrix<double, kMeasDim, kDim>::Zero();
  const Eigen::Matrix3d rot = rattle::QuatToRotation(q_);
  h.block<3, 3>(0, 0).setIdentity();
  h.block<3, 3>(0, 3) = rot * rattle::Skew(com_offset_ + s.segment<3>(kCom));
  h.block<3, 3>(0, kCom) = -rot * rattle::Skew(s.segment<3>(3));
  h.block<3, 3>(3, 3).setIdentity();
  return h;
}

UpdateResult ParamEkf::Update(const Vec6& z, const Vec6& meas_variance, const Eigen::Vector4d& q, ComLearning com) {
  q_ = q;
  UpdateResult r;
  r.innovation.head<3>() = z.head<3>() - MeasuredVelocity(s_);
  r.innovation.tail<3>() = z.tail<3>() - s_.segment<3>(3);
  const Eigen::Matrix<double, kMeasDim, kDim> h = MeasurementJacobian(s_);
  const Eigen::Matrix<double, kDim, kMeasDim> pht = p_ * h.transpose();
  Mat6 s_mat = h * pht;
  s_mat.diagonal() += meas_variance;
  const Eigen::LDLT<Mat6> ldlt(s_mat);
  Eigen::Matrix<double, kDim, kMeasDim> gain = ldlt.solve(pht.transpose()).transpose();
  // The Joseph form below holds for any gain.
  if (com == ComLearning::kConsider) {
    gain.middleRows<3>(kCom).setZero();
  } else if (com == ComLearning::kKinematic) {
    const Eigen::Matrix3d s_vel = s_mat.topLeftCorner<3, 3>();
    gain.middleRows<3>(kCom).leftCols<3>() =
        s_vel.ldlt().solve(pht.middleRows<3>(kCom).leftCols<3>().transpose()).transpose();
    gain.middleRows<3>(kCom).rightCols<3>().setZero();
  }
  s_ += gain * r.innovation;
  // Joseph form: P = (I - K H) P (I - K H)' + K R K'.
  MatS ikh = MatS::Identity();
  ikh.noalias() -= gain * h;
  p_ = ikh * p_ * ikh.transpose() + gain * meas_variance.asDiagonal() * gain.transpose();
  p_ = (0.5 * (p_ + p_.transpose())).eval();  // eval: the transpose aliases p_
  r.nis = r.innovation.dot(ldlt.solve(r.innovation));
  r.innovation_sigma = s_mat.diagonal().cwiseSqrt();
  return r;
}

void ParamEkf::ResetTheta(const rattle::Theta& theta, const rattle::Theta& theta_variance) {
  s_.segment<4>(kPhi) = theta.cwiseInverse();
  p_.middleRows<4>(kPhi).setZero();
  p_.middleCols<4>(kPhi).setZero();
  p_.block<4, 4>(kPhi, kPhi) = theta_variance.cwiseQuotient(theta.array().pow(4).matrix()).asDiagonal();
}

void ParamEkf::RestartKinematics(const Vec6& z, const Vec6& meas_variance) {
  // v = z_v + R (z_w x c): the centre of mass's velocity from the origin's measured one, with c's spread in it
  // (a restart after a grasp, c uncertain by centimetres, that took only the measurement's noise made the mass
  // relearnt after it overconfident: 5 sigma off in an ideal world, a second detection).
  const Eigen::Vector3d c = com_offset_ + s_.segment<3>(kCom);
  const Eigen::Matrix3d rot = rattle::QuatToRotation(q_);
  const Eigen::Matrix3d dv_dc = rot * rattle::Skew(z.tail<3>());  // d (R (w x c)) / dc
  const Eigen::Matrix3d dv_dw = -rot * rattle::Skew(c);           // d (R (w x c)) / dw
  s_.head<3>() = z.head<3>() + rot * z.tail<3>().cross(c);
  s_.segment<3>(3) = z.tail<3>();
  const Eigen::Matrix<double, 3, kDim> rest = dv_dc * p_.middleRows<3>(kCom);  // v's covariance with the others, via c
  p_.topRows<6>().setZero();
  p_.leftCols<6>().setZero();
  const Eigen::Matrix3d r_v = meas_variance.head<3>().asDiagonal(), r_w = meas_variance.tail<3>().asDiagonal();
  p_.block<3, kDim - 6>(0, 6) = rest.rightCols<kDim - 6>();
  p_.block<kDim - 6, 3>(6, 0) = rest.rightCols<kDim - 6>().transpose();
  p_.block<3, 3>(0, 0) = r_v + dv_dc * p_.block<3, 3>(kCom, kCom) * dv_dc.transpose() + dv_dw * r_w * dv_dw.transpose();
  p_.block<3, 3>(0, 3) = dv_dw * r_w;
  p_.block<3, 3>(3, 0) = p_.block<3, 3>(0, 3).transpose();
  p_.block<3, 3>(3, 3) = r_w;
}

bool ParamEkf::ProjectTheta(const rattle::Theta& theta_max) {
  bool moved = false;
  for (int i = 0; i < 4; ++i) {
    const double floor = 1.0 / theta_max(i);
    if (s_(6 + i) < floor) {
      s_(6 + i) = floor;
      moved = true;
    }
  }
  return moved;
}

void ParamEkf::InflateComError(double sigma) {
  VecS full = VecS::Ones();
  for (int i = 0; i < 3; ++i) {
    const double current = p_(kCom + i, kCom + i);
    const double target = sigma * sigma;
    if (current < target) full(kCom + i) = current > 0.0 ? std::sqrt(target / current) : 1.0;
    if (!(current > 0.0)) p_(kCom + i, kCom + i) = target;  // no cross terms to scale
  }
  p_ = full.asDiagonal() * p_ * full.asDiagonal();
}

void ParamEkf::MoveCom(const Eigen::Vector3d& com_offset, double sigma) {
  // v_o = v - R (omega x c) is what is measured: held while c moves. Linear in (v, omega, dc) about the
  // estimate, its rows are the measurement's (H's velocity rows).
  const Eigen::Matrix3d rot = rattle::QuatToRotation(q_);
  const Eigen::Vector3d omega = s_.segment<3>(3);
  MatS to_origin = MatS::Identity();
  to_origin.topRows<3>() = MeasurementJacobian(s_).topRows<3>();
  p_ = (to_origin * p_ * to_origin.transpose()).eval();
  s_.head<3>() = MeasuredVelocity(s_);
  com_offset_ = com_offset;
  ResetComError(sigma);
  // v = v_o + R (omega x c), c = c_b + dc with dc's fresh spread.
  MatS to_com = MatS::Identity();
  to_com.block<3, 3>(0, 3) = -rot * rattle::Skew(com_offset_);
  to_com.block<3, 3>(0, kCom) = rot * rattle::Skew(omega);
  p_ = (to_com * p_ * to_com.transpose()).eval();
  p_ = (0.5 * (p_ + p_.transpose())).eval();
  s_.head<3>() += rot * omega.cross(com_offset_);
}

void ParamEkf::ResetComError(double sigma) {
  s_.segment<3>(kCom).setZero();
  p_.middleRows<3>(kCom).setZero();
  p_.middleCols<3>(kCom).setZero();
  p_.block<3, 3>(kCom, kCom).diagonal().setConstant(sigma * sigma);
}

void ParamEkf::InflateTheta(const rattle::Theta& theta_variance) {
  // In phi at the current estimate: var_phi >= var_theta / theta^4.
  const rattle::Theta theta = ThetaOf(s_);
  Eigen::Vector4d scale;
  for (int i = 0; i < 4; ++i) {
    const double current = p_(6 + i, 6 + i);
    const double target = theta_variance(i) / std::pow(theta(i), 4);
    scale(i) = current < target && current > 0.0 ? std::sqrt(target / current) : 1.0;
  }
  VecS full = VecS::Ones();
  full.segment<4>(kPhi) = scale;
  p_ = full.asDiagonal() * p_ * full.asDiagonal();
}

}  // namespace rattle_estimator
