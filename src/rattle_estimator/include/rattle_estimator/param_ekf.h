#pragma once
// Augmented-state EKF for the inertial parameters (paper section III-D).
//
// State s = [v (3), omega (3), phi (4), delta (3), dc (3)]: world-frame velocity of the body origin, body
// rates, the inverse parameters phi = [1/m, 1/Ixx, 1/Iyy, 1/Izz], the measured attitude's slow error delta
// (body frame: q_measured = q exp(delta), first-order Gauss-Markov) and the error dc of the centre of mass
// FSW believes (mob/inertia's c_b; the true one is c_b + dc, a random constant). Propagated through the eq. 4 model
// (rattle_core) with the applied, post-saturation body wrench held constant over each sub-step and the
// measured attitude corrected by delta; updated with measurements of v and omega (Astrobee's gnc/ekf).
// Fixed-size Eigen: no heap.
//
// Why delta is a state: gnc/ekf's attitude error is mostly a bias (0.5 deg, correlated over ~30 s), and it
// turns the body force into a world force error F x delta. As white process noise of the same low-frequency
// density (2 sigma_b^2 T) it made the velocity's process noise 200x the disturbance's, the velocity
// estimate followed each noisy measurement, and with the controller's feedback on that same noise the
// force correlated with the velocity error: every closed-loop run's mass ended 2 sigma low (-0.37 %).
//
// Why dc is a state: FSW's FAM allocates the torque about c_b, so the true torque about the true centre of
// mass is tau - dc x F on every command. Unmodelled, a 4.5 mm error put Izz outside 3 sigma on 41 % of a
// run's estimates (an unmodelled torque read as inertia). With forces applied, dc is observable (the
// torque it adds is linear in F); its prior is the range of errors the user may meet (5 mm).
//
// Why the inverse: v_dot = F / m and omega_dot = I^-1 (tau - ...) are linear in 1/m and 1/I, so the
// sensitivity of the measurements to phi does not depend on phi. In theta it does (d v_dot / d m =
// -F / m^2): linearised at a wrong prior (15 kg for 9.6) the filter credits each measurement with
// (15 / 9.6)^4 = 6 times the information it holds about m, and its covariance collapses faster than
// its error (time-averaged NEES ~100 over 20 held-out seeds, where 4 is consistent). The interface
// stays in theta: theta = 1/phi, its covariance D P_phi D with D = diag(-theta^2) (first order).

#include <Eigen/Core>

#include "rattle_core/rigid_body_model.h"

namespace rattle_estimator {

constexpr int kDim = 16;
constexpr int kPhi = 6;     // phi's first index in s
constexpr int kDelta = 10;  // delta's first index in s
constexpr int kCom = 13;    // dc's first index in s
constexpr int kMeasDim = 6;
using VecS = Eigen::Matrix<double, kDim, 1>;  // the state s
using MatS = Eigen::Matrix<double, kDim, kDim>;
using Vec6 = Eigen::Matrix<double, kMeasDim, 1>;
using Mat6 = Eigen::Matrix<double, kMeasDim, kMeasDim>;

// Continuous process noise densities. The force and torque terms are divided by the current estimate
// (m_hat^2, I_hat_i^2) at every step; the attitude term is the world force error F x delta of an
// isotropic attitude error delta: (attitude_psd / m_hat^2) (|F|^2 I - F F^T), across the force only.
struct ProcessNoise {
  double force_psd = 0.0;                 // disturbance force [N^2 s]
  double torque_psd = 0.0;                // disturbance torque [(N m)^2 s]
  double attitude_psd = 0.0;              // measured attitude error [rad^2 s]
  double accel_psd = 2e-10;               // floor on v_dot [(m/s^2)^2 s]
  double alpha_psd = 5e-9;                // floor on omega_dot [(rad/s^2)^2 s]
  double theta_random_walk = 1e-8;        // theta [units^2 / s]
  double com_random_walk = 0.0;           // dc [m^2 / s]
  double com_product_correlation = 20.0;  // [s] of dc's second-order products (ParamEkf::Predict)
  // The drag model's error: a force of drag_uncertainty x the modelled drag, correlated over
  // drag_correlation (so white with density (drag_uncertainty k |v|^2)^2 drag_correlation).
  double drag_uncertainty = 0.3;
  double drag_correlation = 1.0;  // [s]
};

// Result of one measurement update.
struct UpdateResult {
  Vec6 innovation = Vec6::Zero();        // z - H s
  Vec6 innovation_sigma = Vec6::Ones();  // sqrt(diag S)
  double nis = 0.0;                      // innovation' S^-1 innovation
};

class ParamEkf {
 public:
  // com_offset: the centre of mass FSW believes (c_b, the point the wrench's torque is about before the
  // node moves it to the origin); the state's dc is the error of that belief.
  explicit ParamEkf(const Eigen::Vector3d& com_offset = Eigen::Vector3d::Zero());
  void SetComOffset(const Eigen::Vector3d& com_offset) { com_offset_ = com_offset; }
  // A new belief c_b with dc started again (0, spread `sigma` per axis) on an initialised filter: v, the centre
  // of mass's velocity, moves with the centre so that the body origin's velocity (what is measured) stays
  // as predicted, and takes the new dc's spread through R [omega]x.
  void MoveCom(const Eigen::Vector3d& com_offset, double sigma);
  // The prior spread of dc per axis [m] (0: dc stays 0, the belief taken as exact). Call before Initialize.
  void SetComErrorSigma(double sigma) { com_error_sigma_ = sigma; }
  // Air drag F = -k |v| v (v: the centre of mass's velocity, world frame) [N s^2 / m^2]; 0: none.
  void SetDrag(double k) { drag_ = k; }
  const Eigen::Vector3d& com_offset() const { return com_offset_; }

  // The measured attitude's slow error delta: stationary sigma per axis [rad] and correlation time [s]
  // (its dynamics and initial spread; sigma 0: no such error, delta stays 0). Call before Initialize.
  void SetAttitudeBias(double sigma, double time_constant) {
    attitude_bias_sigma_ = sigma;
    attitude_bias_time_ = time_constant;
  }

  // Starts from the measured origin's velocity v and rate omega at attitude q (as RestartKinematics), delta
  // and dc = 0 with their prior spreads, and the prior on theta (converted to phi to first order:
  // var_phi = var_theta / theta^4).
  void Initialize(const Eigen::Vector3d& v, const Eigen::Vector3d& omega, const Vec6& meas_variance,
                  const rattle::Theta& theta, const rattle::Theta& theta_variance,
                  const Eigen::Vector4d& q = Eigen::Vector4d(0.0, 0.0, 0.0, 1.0));

  // Propagates over dt with body wrench u and attitude q (world <- body, x y z w) held constant.
  void Predict(const rattle::Input& u, const Eigen::Vector4d& q, double dt, const ProcessNoise& noise);

  // How dc learns from an update. kConsider: a consider state (Schmidt): its uncertainty weighs the update,
  // but its gain rows are zero, so neither dc nor its covariance learns. kKinematic: from the velocity
  // innovations alone (the origin's v - R (omega x c): kinematics, no unknown but c), its gain the optimal
  // one for that block; the rates' innovations, where dc enters as - I^-1 (dc x F) with I still unknown,
  // do not move it. kFull: from every innovation.
  enum class ComLearning { kConsider, kKinematic, kFull };

  // Updates with z = [the body origin's v (world), omega (body)] of variances `meas_variance`, measured at
  // attitude q (world <- body).
  UpdateResult Update(const Vec6& z, const Vec6& meas_variance, const Eigen::Vector4d& q,
                      ComLearning com = ComLearning::kFull);

  // Replaces theta and its covariance block (cross-covariances cleared), e.g. on reset.
  void ResetTheta(const rattle::Theta& theta, const rattle::Theta& theta_variance);

  // Projects phi onto [1 / theta_max, inf) component-wise (a constrained-EKF estimate projection, the
  // covariance kept); true if it moved. With the prior as wide as the paper's (inertia 0.1 +- 0.07, i.e.
  // phi 10 +- 7) one update can carry phi through zero: that means "much larger than thought", not
  // "non-physical".
  bool ProjectTheta(const rattle::Theta& theta_max);

  // Restarts v and omega from a measurement z = [the origin's v, omega] of variances `meas_variance` (at the
  // attitude of the last Update or Initialize): omega = z's, v = z's + R (omega x c); their covariance the
  // measurement's with c's spread through R [omega]x, their cross-covariances with the parameters only
  // through dc (phi, delta and dc kept).
  void RestartKinematics(const Vec6& z, const Vec6& meas_variance);

  // Raises the theta covariance block to at least `theta_variance` (cross terms scaled to match).
  void InflateTheta(const rattle::Theta& theta_variance);
  // Moves theta's mean to `theta` (positive), the covariance as it is: after a detected change, the estimate
  // from before the change began, which the time until the detection had not yet corrupted.
  void SetThetaMean(const rattle::Theta& theta) { s_.segment<4>(kPhi) = theta.cwiseInverse(); }
  // Raises dc's variance per axis to at least sigma^2 (cross terms scaled to match).
  void InflateComError(double sigma);

  const VecS& state() const { return s_; }       // [v, omega, phi, delta, dc]
  const MatS& covariance() const { return p_; }  // of [v, omega, phi, delta, dc]
  Eigen::Vector3d attitude_error() const { return s_.segment<3>(kDelta); }
  Eigen::Vector3d com_error() const { return s_.segment<3>(kCom); }                   // dc [m]
  Eigen::Vector3d com_estimate() const { return com_offset_ + s_.segment<3>(kCom); }  // c_b + dc [m]
  Eigen::Matrix3d com_covariance() const { return p_.block<3, 3>(kCom, kCom); }
  // 1 / phi; a component with phi <= 0 comes out as -1 (infeasible: the estimator resets).
  rattle::Theta theta() const {
    return (s_.segment<4>(kPhi).array() > 0.0).select(s_.segment<4>(kPhi).cwiseInverse(), -1.0);
  }
  Eigen::Matrix4d theta_covariance() const;

  // Continuous-time derivative of s = [v, omega, phi, delta, dc] and its Jacobian (exposed for tests). Predict
  // relies on the Jacobian's structure: rows of phi and dc zero, delta's rows only its diagonal.
  VecS Derivative(const VecS& s, const rattle::Input& u, const Eigen::Vector4d& q) const;
  MatS Jacobian(const VecS& s, const rattle::Input& u, const Eigen::Vector4d& q) const;
  // The body wrench as the measured attitude's frame sees it (force rotated by delta, first order).
  static rattle::Input CorrectedInput(const VecS& s, const rattle::Input& u);
  // The body origin's velocity (world) that state s gives at the last attitude predicted to: v - R (omega x c).
  Eigen::Vector3d MeasuredVelocity(const VecS& s) const;
  // The measurement's Jacobian H at s (same attitude): [I, R [c]x, 0, 0, -R [omega]x] for the velocity,
  // [0, I, 0 ...] for the rates.
  Eigen::Matrix<double, kMeasDim, kDim> MeasurementJacobian(const VecS& s) const;

 private:
  // dc back to 0 with variance sigma^2 per axis, cross-covariances cleared; v as it was (MoveCom keeps the
  // measured velocity around it).
  void ResetComError(double sigma);
  Eigen::Vector3d com_offset_;
  double drag_ = 0.0;
  double attitude_bias_sigma_ = 0.0;
  double attitude_bias_time_ = 30.0;
  double com_error_sigma_ = 0.0;
  Eigen::Vector4d q_ = Eigen::Vector4d(0.0, 0.0, 0.0, 1.0);  // the last measurement's attitude (Update, Initialize)
  VecS s_ = VecS::Zero();
  MatS p_ = MatS::Identity();
};

}  // namespace rattle_estimator
