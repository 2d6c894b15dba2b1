#pragma once
// The translational tube MPC with the attitude PD, as one ROS-free controller stepped at the
// ancillary rate: u = v + K (x - z_bar) per world axis (paper eqs. 6-7), the nominal v from the
// nominal MPC every `mpc_period`, the nominal state z_bar propagated with the same discrete model,
// the tube redesigned when the mass estimate or its sigma change. Fallbacks never produce NaN.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "rattle_control/attitude_pd.h"
#include "rattle_control/nominal_mpc.h"
#include "rattle_control/tube.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"

namespace rattle_control {

struct ControllerSettings {
  TubeSettings tube;       // ancillary rate, LQR weights, noise, force limit
  NominalMpcSettings mpc;  // nominal horizon and weights
  AttitudePdSettings attitude;
  double mpc_period = 0.2;  // [s] between nominal MPC solves
  // The nominal MPC weighs its force against the plan's (m_hat times the reference's mean acceleration
  // over each MPC step) rather than against zero: with the tube's weights (r 0.1 against q_pos 1) a
  // nominal weighed against zero lagged the plan by 7 mm beside an obstacle, and the planner's margin,
  // which covers x - z_bar only, did not cover that.
  bool force_reference = true;
  double plan_timeout = 1.0;  // [s] a plan that ends more than this ago is stale
  // [s] a state older than this is stale (zero wrench): gnc/ekf's 16 ms plus up to ~0.2 s of link
  // latency and jitter (rattle faults' 100 +- 30 ms relay met 0.2 s with Python's scheduling on top);
  // the bridge's command timeout is 0.3 s too.
  double state_timeout = 0.3;
  rattle::Bounds bounds;               // robot centre bounds [m] (the scenario's)
  double speed_limit = 0.05;           // [m/s] per axis
  double redesign_mass_change = 0.01;  // relative change of m that triggers a tube redesign
  double redesign_sigma_change = 0.1;  // relative change of sigma_m that triggers a redesign
  // A measured tube error outside Z_meas is an excursion (counted); the nominal is re-initialised at the
  // state when the error is outside reinit_factor x Z_meas, or outside Z_meas this many ticks in a row.
  double reinit_factor = 2.0;
  int reinit_ticks = 10;
};

// A reference trajectory: times (absolute [s]) with positions, velocities and attitudes.
struct Reference {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p, v;
  std::vector<Eigen::Vector4d> q;  // world <- body
  // The local planner's braking fallback: the controller brakes to rest (the Stop law, not this reference's
  // deceleration, which the planner's tube-tightened force bound and an unlearnt grasp can make far too
  // weak: a 10 kg grasp drifted 0.3 m out of the bounds on such plans) until a reference that is not one.
  bool brake = false;
  bool empty() const { return t.empty(); }
  // Linear interpolation at time s, held at the ends.
  void Sample(double s, Eigen::Vector3d* p_out, Eigen::Vector3d* v_out, Eigen::Vector4d* q_out) const;
};

enum class ControlMode {
  kTracking,
  kHoldNoPlan,
  kHoldStalePlan,
  kHoldInfeasible,
  kBadState,
  kNoTube,
  kStopping,
  kBraking
};

const char* ModeName(ControlMode mode);

// FSW's GNC ICD codes for a control mode (nasa/astrobee gnc/ctl: ctl_status from UpdateCtlStatus, the
// commanded mode ff_msgs/ControlCommand MODE_*): FamCommand.status (0 idle, 1 stopping, 2 nominal,
// 3 stopped) and FamCommand.control_mode. Tracking is nominal; holding a point is FSW's stop mode; no
// usable state or tube is idle (zero wrench).
void IcdCodes(ControlMode mode, std::uint8_t* status, std::uint8_t* control_mode);

struct ControlOutput {
  rattle::Input wrench = rattle::Input::Zero();  // body frame [F; tau], saturated
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // reference - estimate, world
  Eigen::Vector3d attitude_error = Eigen::Vector3d::Zero();
  Eigen::Vector3d tube_error = Eigen::Vector3d::Zero();  // x - z_bar (position part), world
  Eigen::Vector3d tube_error_velocity = Eigen::Vector3d::Zero();
  // The reference tracked at this tick (FSW's gnc/ctl/traj): position and velocity (world), attitude
  // (x y z w, world <- body), and the nominal acceleration (world) the tube MPC plans.
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d reference_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector4d reference_attitude = Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d nominal_accel = Eigen::Vector3d::Zero();
  bool inside_tube = true;     // the measured error x_hat - z_bar inside Z_meas (after this tick's check)
  bool reinitialised = false;  // the nominal was re-initialised at the state this tick (an excursion)
  ControlMode mode = ControlMode::kNoTube;
};

class TubeController {
 public:
  explicit TubeController(const ControllerSettings& settings);

  // New mass estimate; redesigns the tube (and the MPC) when it changed enough. Returns true if redesigned.
  // SetMass = WantsRedesign + DesignTube + InstallTube, the last two split for callers that design the
  // tube (the mRPI, up to hundreds of ms) off the control loop.
  bool SetMass(double mass, double sigma);
  // Whether (mass, sigma) moved enough from the installed tube's to redesign (always for the first).
  bool WantsRedesign(double mass, double sigma) const;
  // Installs a tube designed for (mass, sigma) with this controller's tube settings (and the MPC for it).
  void InstallTube(double mass, double sigma, Tube tube);
  const TubeSettings& tube_settings() const { return settings_.tube; }

  // New reference. A reference starting after the last step waits until its start; one arriving after its start
  // that continues an ended reference (the robot held that end, where this one starts) is shifted
  // to start now.
  void SetReference(const Reference& reference);

  // Brake to rest and hold there, for good (the coordinator's STOPPING: a FAULT follows): plans are
  // ignored from now on. The nominal brakes along its velocity at the force the box leaves beside the
  // feedback (the tube's u_tightened, not its nominal bound: after a grasp the mass term shrinks that
  // to nothing), as a robot of the mass interval's heaviest end (mass + 3 sigma) would: a lighter robot
  // would stop sooner, and the feedback holds it to the nominal's braking line. Not inside the tube's
  // mass-term guarantee; a robot heavier than that end (a grasp not yet detected) stops later.
  void Stop();
  bool stopping() const { return stopping_; }

  // One ancillary tick at time t with the estimated state. Never returns non-finite values.
  ControlOutput Step(double t, double state_time, const rattle::State& x, const Eigen::Vector3d& inertia);

  const Tube& tube() const { return tube_; }
  int redesigns() const { return redesigns_; }
  int mpc_failures() const { return mpc_failures_; }
  std::uint64_t excursion_ticks() const { return excursion_ticks_; }      // ticks with the error outside Z_meas
  std::uint64_t excursions() const { return excursions_; }                // exits from Z_meas
  std::uint64_t reinitialisations() const { return reinitialisations_; }  // nominal re-initialised at the state
  // The nominal state of an axis (position, velocity), as it stands for the next tick.
  const Eigen::Vector2d& nominal(int axis) const { return z_bar_[axis]; }

 private:
  void ResetNominal(const Eigen::Vector3d& p, const Eigen::Vector3d& v);

  ControllerSettings settings_;
  Tube tube_;
  AxisModel step_model_;  // ancillary-rate model for the nominal propagation
  AxisMpc mpc_[3];
  double mass_ = 0.0, sigma_ = 0.0;
  void Activate(Reference reference);  // shifts a late plan that continues an ended one, then Install
  void Install(Reference reference);   // the reference in force from now; re-solves the nominal MPC
  Reference reference_;
  Reference pending_;       // a plan that starts later than the last step: flown from its start
  double last_t_ = -1e300;  // time of the last Step
  bool have_nominal_ = false;
  Eigen::Vector2d z_bar_[3];
  Eigen::Vector3d nominal_force_ = Eigen::Vector3d::Zero();
  double next_mpc_ = -1e300;
  double last_step_time_ = -1e300;
  Eigen::Vector3d hold_p_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d hold_q_ = Eigen::Vector4d(0, 0, 0, 1);
  bool holding_ = false;
  bool stopping_ = false;
  int redesigns_ = 0;
  int mpc_failures_ = 0;
  std::uint64_t excursion_ticks_ = 0, excursions_ = 0, reinitialisations_ = 0;
  int outside_run_ = 0;
  Eigen::MatrixX2d ref_buffer_;
  Eigen::VectorXd force_buffer_;
  Eigen::VectorXd force_ref_buffer_;
};

}  // namespace rattle_control
