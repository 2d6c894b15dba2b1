#pragma once
// An ISS test scenario (docs/scenarios-and-settings.md, "Scenario files"): one YAML file; every field has a
// documented default except `name`, `start` and `goal`. Units SI, frame = ISS world.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "rattle_core/ellipsoid.h"
#include "rattle_core/info_weight_settings.h"
#include "rattle_core/nozzle_trims.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/settings_error.h"

namespace rattle {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// A malformed or infeasible scenario. `key()` is the offending key path, e.g. "robot.truth.mass".
class ScenarioError : public SettingsError {
 public:
  using SettingsError::SettingsError;
};

// Axis-aligned box on the robot's centre.
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d(10.3, -9.8, 4.2);  // [m]
  Eigen::Vector3d max = Eigen::Vector3d(11.2, -7.5, 5.3);  // [m]
  bool Contains(const Eigen::Vector3d& p) const;
};

struct PoseSpec {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         // [m], world
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);  // quaternion x y z w (world <- body), unit norm
};

struct GoalSpec : PoseSpec {
  double tolerance = 0.1;              // position tolerance [m]
  double attitude_tolerance = 0.1745;  // attitude tolerance [rad]
};

struct RobotSpec {
  double radius = 0.25;  // bounding sphere for collision checks and clearance [m]
  // True parameters the simulator integrates. By default the robot FSW is configured with (iss.config,
  // the same as fsw.inertia): a scenario's truth differs from FSW's belief only where it says so.
  InertialParams truth{9.583788668, Eigen::Vector3d(0.153427995, 0.14271405, 0.162302759),
                       Eigen::Vector3d(0.003713818, -0.000326347, -0.002532192)};
  Theta estimate = Theta(15.0, 0.1, 0.1, 0.1);                             // prior theta_0 for the estimator
  Theta sigma = Theta(3.87, 0.0707, 0.0707, 0.0707);                       // prior standard deviations
  Eigen::Vector3d force_limit = Eigen::Vector3d(0.849, 0.406, 0.486);      // FAM per-axis |F| limit [N]
  Eigen::Vector3d torque_limit = Eigen::Vector3d(0.0849, 0.0406, 0.0486);  // FAM per-axis |tau| limit [N m]
  // The heaviest payload the mission may grasp [kg]: near obstacles the local planner flies only as fast as
  // the robot this much heavier could still stop (LocalPlannerSettings::payload_max). 10 kg: the fault
  // matrix's grasp, about the robot's own mass (Astrobee's 9.58 kg, iss.config).
  double max_payload = 10.0;
};

struct NoiseSpec {
  // Bounds of the uniform random disturbance wrench, body frame: [Fx Fy Fz (N), tx ty tz (N m)].
  Vector6d process = (Vector6d() << 0.002, 0.002, 0.002, 0.0002, 0.0002, 0.0002).finished();
  // Standard deviations of the gnc/ekf noise: [position (m), velocity (m/s), attitude (rad), rate (rad/s)].
  Eigen::Vector4d measurement = Eigen::Vector4d(0.002, 0.0005, 0.002, 0.0005);
  // Standard deviations of the hw/imu noise: [accel (m/s^2), gyro (rad/s)].
  Eigen::Vector2d imu = Eigen::Vector2d(0.002, 0.0005);
};

struct SimSpec {
  double rate = 250.0;         // internal RK4 rate [Hz], >= 250
  double publish_rate = 62.5;  // gnc/ekf, hw/imu, truth rate [Hz]; rate must be a multiple of it
  // Quadratic air drag F = -k |v| v, world frame [N s^2/m^2]: k = rho Cd A / 2 with ISS air rho = 1.2 kg/m^3
  // (pmc/shared.h), Cd = 1.05 (a cube face-on) and A = 0.32 x 0.32 m^2 (Astrobee's 32 cm cube).
  double drag_coefficient = 0.0645;
  double watchdog_timeout = 0.5;  // zero the wrench when commands stop for longer [s]
};

// What turns a commanded wrench into force on the body.
enum class Actuator {
  kFam,     // Astrobee's: gnc/ctl/command -> FAM -> hw/pmc/command -> PMC nozzles blowing exactly what FSW's
            // FAM model predicts (algorithm tests)
  kFswSim,  // the same path, the nozzles blowing as FSW's own simulator's blower (pmc_sim.cc: servo and
            // impeller dynamics, per-PMC leak areas, x 1.25 thrust): FSW's FAM's model is then not exact (the
            // default: the world FSW's Gazebo flies)
  kIdeal,   // gnc/ctl/command applied directly, clamped per axis to robot.force_limit / torque_limit
};

// The `fsw:` block: Astrobee FSW below RATTLE, as the simulator's stand-ins play it.
struct FswSpec {
  std::string initial_flight_mode = "off";      // at start (iss.config world_initial_flight_mode)
  std::string default_flight_mode = "nominal";  // RATTLE flies in it (iss.config world_default_flight_mode)
  // PMC watchdog: without a command for this long the PMCs shut down (null speed, nozzles at 128) [s].
  // FSW's 20 / control_rate_hz = 0.32 s at 62.5 Hz (hardware/pmc_actuator/src/pmc_actuator_nodelet/
  // pmc_actuator_nodelet.cc; pmc_actuator.config's max_timeout, 2 s, only bounds hw/pmc/set_timeout).
  double pmc_timeout = 0.32;
  double impeller_spinup = 12.5;  // rest -> nominal impeller speed [s] (pmc_sim.cc ramps 200 rpm/s to 2500 rpm)
  double servo_rate =
      62.0;  // nozzle flap slew limit [rad/s] (servo no-load speed, 6 V / k, 1:100 and 2:1 gears, pmc/shared.h)
  double pmc_arrive_tolerance = 10.0;  // PMC READY within this of the commanded speed [rad/s] (pmc_actuator.config)
  double torque_share = 0.25;  // share of the FAM's corner budget RATTLE's box gives torque (fam::AchievableBox)
  // How hw/pmc/telemetry's motor_speed reads: "counts" (the real PMC, x 1.34587 rad/s, pmc_actuator.config
  // state_telemetry_scale) or "gazebo_rpm" (FSW's Gazebo PMC plugin: rpm, and 0 above 255,
  // simulation/src/gazebo_model_plugin_pmc/gazebo_model_plugin_pmc.cc).
  std::string pmc_telemetry = "counts";
  // FSW's controller the stand-in plays: "new" (gnc/ctl/src/ctl_ros.cc: gnc/ctl/enable and the flight mode
  // are separate flags, a flight mode never re-enables) or "old" (the autocode-era ctl.cc: one flag, set
  // by each flight mode).
  std::string ctl_version = "new";
  // FSW's robot config file whose nozzle trims (robot_stbd/port_nozzle_calibration) the PMCs apply, as
  // FSW's pmc_actuator Trim() does (rattle_core/nozzle_trims.h): absolute, or relative to the scenario
  // file (LoadScenarioFile makes it absolute and reads nozzle_trims). "": no trims.
  std::string robot_config;
  fam::NozzleTrims nozzle_trims;  // from robot_config
  // What the choreographer publishes on mob/inertia (iss.config world_inertia_*; 4 batteries, measured 2019).
  InertialParams inertia{9.583788668, Eigen::Vector3d(0.153427995, 0.14271405, 0.162302759),
                         Eigen::Vector3d(0.003713818, -0.000326347, -0.002532192)};
};

// The `nav:` block: gnc/ekf errors beyond the white noise of noise.measurement.
struct NavSpec {
  // Slowly varying bias (first-order Gauss-Markov), stationary standard deviations: position [m] and
  // attitude [rad]. Sparse-map localization is good to "several centimeters" (Astrobee FSW docs,
  // localization_manager); 2 cm and 0.5 deg are taken here.
  double position_bias = 0.02;
  double attitude_bias = 0.0087;
  double bias_time_constant = 30.0;  // [s]
  // gnc/ekf published at t describes (and is stamped with) the state of t - latency [s]: one 62.5 Hz IMU
  // propagation step (the EKF corrects camera delays internally, FSW docs, localization_manager).
  double latency = 0.016;
  double drop_rate = 0.01;  // fraction of gnc/ekf messages lost (a stress value, not a measured one)
};

// The `rattle:` block: COVARWEIGHT's settings (defaults in InfoWeightSettings) and the mode.
struct RattleSpec : InfoWeightSettings {
  bool info_aware = true;  // information-aware local planning
  // The robot starts as FSW's configuration (fsw.inertia's mass) knows it: the estimator calibrates the
  // thrust scale against that mass until the first model change (rattle_estimator/thrust_calibration.h).
  // false: the robot's mass is not FSW's configured one, the estimate is relative to the FAM's thrust model.
  // Default (the parser): true exactly when robot.truth.mass equals fsw.inertia.mass.
  bool thrust_calibration = true;
};

// Scenario events. Each is handled with std::visit, so a new event type is a compile error
// everywhere it must be handled (parser, validator, JSON, simulator).
struct AddObstacleEvent {
  Ellipsoid obstacle;  // the new obstacle
};
struct RemoveObstacleEvent {
  std::string name;  // obstacle to remove
};
struct AttachPayloadEvent {
  double mass = 0.0;                                  // added mass [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // added principal inertia [kg m^2]
  std::optional<Eigen::Vector3d> com_offset;          // CoM offset after the grasp, when given [m]
};
using EventAction = std::variant<AddObstacleEvent, RemoveObstacleEvent, AttachPayloadEvent>;

struct ScenarioEvent {
  double t = 0.0;  // sim time [s]
  EventAction action;
  // The YAML `type` of the action ("add_obstacle", ...).
  const char* TypeName() const;
};

// Overload set for std::visit over an EventAction.
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

struct Scenario {
  std::string name;
  std::int64_t seed = 1;
  double duration_limit = 400.0;  // sim time before the run is declared failed [s]
  double real_time_factor = 1.0;  // sim seconds per wall second
  Bounds bounds;
  PoseSpec start;
  GoalSpec goal;
  RobotSpec robot;
  std::vector<Ellipsoid> obstacles;
  std::vector<ScenarioEvent> events;  // sorted by time
  NoiseSpec noise;
  SimSpec sim;
  RattleSpec rattle;
  Actuator actuator = Actuator::kFswSim;
  FswSpec fsw;
  NavSpec nav;
};

// "fam" / "fsw_sim" / "ideal".
const char* ActuatorName(Actuator actuator);
// Whether the actuator is Astrobee's path (FAM, PMC commands, the FSW stand-ins): kFam or kFswSim.
bool FliesThroughFam(Actuator actuator);

// Parses and validates YAML text. Throws ScenarioError.
Scenario ParseScenario(const std::string& yaml_text);

// Reads, parses and validates a scenario file. Throws ScenarioError.
Scenario LoadScenarioFile(const std::string& path);

// Semantic checks (ranges, bounds, collisions, event consistency). Throws ScenarioError.
void ValidateScenario(const Scenario& scenario);

// Physically realisable principal inertia: all positive and each at most the sum of the other two.
bool InertiaFeasible(const Eigen::Vector3d& inertia);

}  // namespace rattle
