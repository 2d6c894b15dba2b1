#pragma once
// The robust tube for the current mass estimate (paper eqs. 6-8), with the navigation error in it.
// Per world axis, with the controller's state the navigation estimate x_hat = x + b + eta (b a slow
// bias, eta white noise) and u = v + K (x_hat - z_bar):
//
//   e_f = x + b - z_bar   (the error the controller regulates, in the navigation frame)
//   e_f+ = A_K e_f + B K eta + B d + (B(m) - B(m_hat)) v + [db, 0],    A_K = A + B(m_hat) K
//
// d the unmodelled force (the uniform disturbance, stochastic, and a bounded part: drag, actuator
// error), v the nominal force, db the bias's increment. Two parts:
//   * deterministic, bounded (Rakovic mRPI of a box W): the bounded force error, and the mass term
//     (B(m) - B(m_hat)) v over the 95 % interval of m for |v| <= v_max, v_max being the nominal force
//     bound this tube allows (below). As in the paper, the mass mismatch of the feedback part K e is
//     left out (A + B(m) K is checked stable at both ends of the interval);
//   * stochastic: d, eta and the bias b (Gauss-Markov) through the loop. The error and the bias are one
//     linear system ([e; b], tube.cc), whose stationary covariance gives the true error's S_e and the
//     navigation-frame error's S_f (e_f = e + [b; 0]); each bounded by its ellipse e' S^-1 e <= c^2
//     (c = `confidence` standard deviations per dimension), carried as a zonotope that contains it.
//     The bias's samples are ~tau apart, not a tick: a per-tick c is not its risk. It is held at c_b, the
//     level it leaves once per `bias_exceedance_hours` of flight (BiasConfidence), by scaling its
//     variance by (c_b / c)^2 in S_e and S_f (which are therefore not the plain stationary covariances).
// Z_f = Z_det (+) E(S_f, c). The true error e = x - z_bar lies in Z = Z_det (+) E(S_e, c) (+) B_lat, B_lat
// the box of the latency (v_max L on position, a_max L on velocity); the measured one
// e_hat = x_hat - z_bar = e_f + eta in Z_meas = Z_f (+) c [sigma_p, sigma_v].
// The applied force v + K e_hat stays within force_max when
//   |v| <= v_max = (force_max - h_Zdet0(K) - c sigma_Ke) / (1 + h_Z1(K))
// (Z_det = Z_0 (+) v_max Z_1 is linear in v_max; sigma_Ke the standard deviation of K e_hat), which
// fixes v_max; the nominal MPC and the local planner plan within it, the tube is feasible when it is
// positive. Z's support functions tighten the position bounds, the speed limit and (in the local
// planner) the obstacle margin. Details: docs/guarantees.md, "Tube".

#include <array>

#include "rattle_control/mrpi.h"
#include "rattle_control/tube_model.h"

namespace rattle_control {

// gnc/ekf's error beyond the controller's model (the scenario's noise.measurement and nav: blocks).
struct NavErrorSpec {
  double sigma_position = 0.0;       // white position noise [m]
  double sigma_velocity = 0.0;       // white velocity noise [m/s]
  double position_bias = 0.0;        // stationary sigma of the slow position bias [m]
  double bias_time_constant = 30.0;  // its correlation time [s]
  double latency = 0.0;              // state age [s]
};

struct TubeSettings {
  double q_pos = 1.0;          // LQR state weight on position error
  double q_vel = 1.0;          // LQR state weight on velocity error
  double r = 0.1;              // LQR input weight: the stiffest ancillary gain tried
  double r_max = 1.0;          // ... the softest (r = 1 at 10 kg: natural frequency ~0.32 rad/s)
  int gain_candidates = 3;     // log-spaced in [r, r_max] (at most 16; 1: r alone)
  double z_tolerance = 0.005;  // [m]: gains whose Z's position bound is this near the smallest compete on force
  double sample_time = 0.016;  // ancillary control period [s] (62.5 Hz)
  double force_noise = 0.002;  // uniform force disturbance bound per world axis [N] (stochastic part)
  double force_error = 2e-4;   // bounded force error per axis (drag at 0.05 m/s, actuator) [N]
  double force_max = 0.15;     // force the controller may apply per axis [N]
  double speed_limit = 0.05;   // [m/s], for the latency term
  double confidence = 3.9;     // c: standard deviations per dimension of the stochastic part, per tick
  // Mean flight time between the navigation bias leaving Z's bound on some axis [h] (sets c_b >= c).
  double bias_exceedance_hours = 5.0;
  double nominal_margin = 0.05;  // v_max is this fraction below the feasibility limit
  NavErrorSpec nav;
  MrpiSettings mrpi;
};

struct Tube {
  bool ok = false;  // designed and feasible (u_nominal > 0)
  double mass = 0.0;
  double mass_sigma = 0.0;
  double r = 0.0;                                     // the LQR input weight of the chosen gain
  Eigen::RowVector2d k = Eigen::RowVector2d::Zero();  // same gain on every axis: u = v + k [p_err, v_err]
  Vec2 w_max = Vec2::Zero();                          // deterministic W half-widths per axis at v_max (paper eq. 8)
  MrpiResult mrpi;                      // Z_det's approximation (terms, alpha of the mass part; its set = Z_det)
  Mat2 covariance = Mat2::Zero();       // S_f: stationary covariance of the stochastic part of e_f (bias scaled)
  Mat2 true_covariance = Mat2::Zero();  // S_e: ... of the true error's (the bias in it, scaled)
  double bias_confidence = 0.0;         // c_b: the bias's standard deviations in Z
  double control_sigma = 0.0;           // standard deviation of K e_hat [N]
  Zonotope2 z_f;                        // Z_f: the error in the navigation frame, x + b - z_bar
  Zonotope2 z;                          // Z: the true error x - z_bar
  Zonotope2 z_measured;                 // Z_meas: the measured error x_hat - z_bar (what the controller checks)
  Vec2 z_max = Vec2::Zero();            // Z half-widths: position, velocity
  Vec2 z_measured_max = Vec2::Zero();
  // Position half-width of Z's per-axis (box-like) deterministic part, and of its isotropic part (the
  // Gaussian terms and the bias box, the same on every axis): an obstacle margin along a unit normal n
  // needs |n|_1 z_box + z_round <= sqrt(3) z_box + z_round.
  double z_box_position = 0.0;
  double z_round_position = 0.0;
  // ... and the isotropic part relative to what the robot perceives (an obstacle its sensors report in
  // its navigation frame, where the slow bias cancels): Z_f's Gaussian part (the bias's increments only)
  // and the latency. Below z_round_position by about the bias at c sigma.
  double z_round_perceived = 0.0;
  // What Z's position bound is made of, each part alone [m] (the sets add; the Gaussian parts, white and
  // bias, add as variances): the bounded force error's mRPI, the mass term's at v_max, the white terms
  // (force disturbance and navigation noise through the loop) and the bias at c sigma, the latency.
  struct Parts {
    double force_error = 0.0, mass = 0.0, white = 0.0, bias = 0.0, latency = 0.0;
  } parts;
  double u_nominal = 0.0;        // v_max: nominal force bound per axis [N]
  double u_tightened = 0.0;      // force_max - max |K e_hat| (>= u_nominal when ok)
  bool robustly_stable = false;  // A + B(m) K stable at both ends of the mass interval
};

// The rate [1/s] at which a three-axis Gauss-Markov bias (correlation time `time_constant` [s], each axis
// independent) leaves +-u of its stationary sigma on some axis: 6 u^2 Psi(u) / tau, Pickands' asymptotic
// for a stationary Gaussian process with correlation exp(-|t| / tau) (both signs, three axes; Psi the
// standard normal's upper tail). Sampled at the 62.5 Hz of the controller the rate is slightly lower.
double BiasExceedanceRate(double u, double time_constant);

// The u at which BiasExceedanceRate is 1 / interval [s], at least `floor`.
double BiasConfidence(double time_constant, double interval, double floor);

// Designs the tube for mass estimate `mass` with standard deviation `sigma`, choosing the ancillary gain
// (settings.gain_candidates LQR input weights in [r, r_max]): of those whose tube is feasible and robustly
// stable and whose Z position bound is within z_tolerance of the smallest, the one with the largest
// nominal force. None feasible: the tube of the stiffest gain (not ok).
Tube DesignTube(double mass, double sigma, const TubeSettings& settings);

// The tube for one LQR input weight r.
Tube DesignTubeWithGain(double mass, double sigma, const TubeSettings& settings, double r);

}  // namespace rattle_control
