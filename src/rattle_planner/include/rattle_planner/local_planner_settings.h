#pragma once
// Settings of the information-aware local planner (rattle_planner/README.md, "Local planner"), with the
// shipped, tuned values as defaults; the scenario supplies the robot and noise
// (LocalSettingsFromScenario). ROS-free.

#include <Eigen/Core>
#include <string>

#include "rattle_core/info_weight_settings.h"
#include "rattle_core/rigid_body_model.h"
#include "rattle_core/scenario.h"
#include "rattle_core/settings_table.h"

namespace rattle_planner {

using rattle::SettingsError;

struct LocalPlannerSettings {
  int horizon_nodes = 40;        // N
  double dt = 0.3;               // node spacing [s]; N dt = 12 s = the replan period T_l
  double force_max = 0.15;       // per world axis [N]
  double torque_max = 0.015;     // per body axis [N m]
  double max_speed = 0.05;       // [m/s]
  double terminal_speed = 0.01;  // |v_N| limit [m/s]: a plan ends nearly at rest, so the robot can always
                                 //   stop safely once it has flown it (0.005 m at 0.15 N on 15 kg)
  double max_rate = 0.1745;      // |omega| limit (Astrobee nominal) [rad/s]
  double q_pos = 10.0;           // state weights
  double q_vel = 5.0;
  double q_att = 1.0;  // on 4 (1 - (q . q_ref)^2) ~ angle^2
  double q_rate = 1.0;
  double terminal_weight = 10.0;  // multiplies the state weights at node N (terminal position weight 100)
  double r_force = 1.0;           // input weights
  double r_torque = 1.0;
  double robot_radius = 0.25;     // [m]
  double obstacle_margin = 0.02;  // beyond the robot radius at every node [m]: the 7.5 mm the robot can cut
                                  //   a corner between nodes, and 12.5 mm for the nominal's lag behind the
                                  //   plan and the true error's share of Z used, so the robot's own clearance
                                  //   stays above Z's bound (at 0.01: 3.8 mm below it in 2 of 20 runs). The
                                  //   local planner node adds the controller's tube (sqrt(3) z_box + z_round,
                                  //   rattle/tube) to it; the sum (<= 0.048 measured) stays below the global
                                  //   planner's 0.06 so its plans are feasible here
  // Speeds that survive a grasp: near an obstacle or a bound the robot flies only as fast as a robot
  // payload_max heavier (robot.max_payload) could still stop, braking each axis at brake_force after
  // brake_reaction: at every node the point where that robot would come to rest keeps the same clearance
  // as the node (the "stopping rows"; brake_force 0: none). The grasp is not known until the estimator
  // detects it (seconds), and after a grasp the controller brakes at the force its box leaves (the Stop law:
  // half the box without a tube), not the plan's.
  double payload_max = 10.0;   // [kg]
  double brake_force = 0.033;  // per axis [N] (LocalSettingsFromScenario: half robot.force_limit's least)
  // The reaction covers the estimator's detection of the grasp: 1.4-3.4 s after a 10 kg grasp in
  // rattle faults' payload_10kg seeds 1-10 (at 0.5 s, seed 3 left the bounds by 0.8-3.5 cm).
  double brake_reaction = 3.0;  // [s]
  // A perceived obstacle (Ellipsoid::perceived: the robot sees it in its navigation frame, where the slow
  // navigation bias cancels) needs this much less margin than the others [m] (the node sets it from
  // rattle/tube: the bias's share of Z less the perception's staleness).
  double perceived_relief = 0.0;
  double sigma_velocity = 0.0005;  // measurement noise of the velocity the estimator uses [m/s]
  double sigma_rate = 0.0005;      // ... and of the rate [rad/s]
  // Independent measurements per second behind the plan's Fisher information (each node stands for
  // dt x this many). The sensitivity FIM counting every 62.5 Hz sample as independent, and ignoring
  // the process disturbance the estimator must average out, planned ~100x the information the
  // estimator then realised on iss_default, so plans barely excited the inertias. At 1 Hz planned
  // and realised information agree within a few times (~8e7 planned per 12 s plan, ~1e8 realised).
  double measurement_rate = 1.0;
  // Fading memory of the rate's sensitivities to the inertias behind the Fisher information [s] (0: none,
  // the sensitivity since the horizon's start). The estimator does not integrate a rate over a whole
  // horizon: the disturbance torque limits what it remembers to about sigma_rate / sqrt(rate x torque
  // noise / I^2) (1.4 s on iss_default), so what it learns an inertia from is the torque over that window
  // (information ~ torque^2), not a rate held for long (which the plain sensitivity rewards). (The mass's
  // window is ~8 s, most of a horizon: its sensitivity is not faded.) Off by default: at 1.4 s with
  // measurement_rate 1 the faded information is small beside the estimate's own and the plans excited
  // less (Izz sigma 7.2e-5 against 5.4e-5 without, 4 iss_default runs); the rate that goes with a memory
  // (the estimator's 62.5 Hz in principle) and the weights would have to be re-tuned together.
  double sensitivity_memory = 0.0;
  // The information term. "regularised" (default): sum_i Gamma_i kappa_i [(F + diag(sigma^-2))^-1]_ii,
  // the horizon's information added to the current estimate's, so it is finite before anything is
  // excited and says how much the plan would shrink the remaining variance. "paper": eq. 5's
  // Gamma^T diag(F^-1) kappa on the horizon's information alone (F + 1e-6 diag(sigma^-2), only so
  // that an unexcited axis gives a large finite cost rather than a singular matrix).
  std::string info_form = "regularised";
  // kappa_i = 1 / sigma_floor_i^2 (the scenario's floors replace these, see LocalSettingsFromScenario).
  rattle::Theta info_normalization = rattle::InfoWeightSettings().sigma_floor.cwiseAbs2().cwiseInverse();
  // Solve the torques' and the forces' NLPs one after the other (they are separable: local_nlp_part.h)
  // instead of one NLP of both: the same optimum, each KKT system a quarter of the dense one's size.
  bool decoupled = true;
  // Nodes each planned input is held for (move blocking; 1: an input per node). 2 (0.6 s) halves the NLP:
  // make bench, node-like chain p50 74 / p95 97 ms against 119 / 164 ms at 1, the information on the fixed
  // problems within 2.1 % of 077f240's planner (the excitation's periods are 6-12 s).
  int input_hold = 2;
  // The NLP solver: "interior_point" (dense_ip.h: the condensed Newton system, a dense Cholesky per
  // iteration) or "ipopt" (Ipopt with MUMPS on the sparse KKT system). Both take the iteration and time
  // limits, the tolerance and the acceptable-objective-change stop below. make bench, fixed problems, one
  // core: 12.5 ms p50 against 93 ms for Ipopt on the same NLP, the information term within 1 %.
  std::string solver = "interior_point";
  int max_iterations = 200;  // of both parts together
  double time_limit = 1.0;   // CPU time of both parts together [s] (Ipopt: max_cpu_time)
  double tolerance = 1e-4;   // tol (objective within ~1e-5 relative of the 1e-6 answer, 30 % fewer iterations)
  // Ipopt's barrier update (solver "ipopt" only), "monotone" or "adaptive": adaptive measured faster with the decoupled
  // parts and the tracking warm start (make bench, node-like chain: p50 88 / p95 137 ms against 101 / 221 ms, 49
  // against 85 iterations; the same information on the fixed problems).
  std::string mu_strategy = "adaptive";
  // Early stop: a feasible point whose objective changed by less than this (relative) over
  // `acceptable_iterations` iterations is accepted. The informative objective is flat near its
  // optimum (the excitation pattern keeps improving by fractions of a percent for tens of
  // iterations), so this is where the time goes.
  double acceptable_objective_change = 3e-3;
  int acceptable_iterations = 3;
  int solver_print_level = 0;       // Ipopt print_level (0 silent, 5 per-iteration log on stdout); the interior
                                    //   point prints a line per iteration at >= 1
  int bounds_stride = 2;            // position bounds on every this-many-th node (and the last), tightened
                                    //   by max_speed * dt * floor(stride / 2) so the nodes between stay inside
  double waypoint_tolerance = 0.1;  // reported: does the plan end within this of its reference [m]

  void Validate() const;  // throws SettingsError naming the field
};

// The keys of LocalPlannerSettings (its field names) bound to `s`, with their ranges.
void DescribeLocalPlannerSettings(LocalPlannerSettings* s, rattle::SettingsTable* table);

// Settings from the scenario: robot radius, measurement noise, noise floors, force/torque limits.
LocalPlannerSettings LocalSettingsFromScenario(const rattle::Scenario& scenario);

}  // namespace rattle_planner
