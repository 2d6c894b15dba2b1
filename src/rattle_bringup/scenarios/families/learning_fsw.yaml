# Learning through FSW's own simulator's blower (issue 32): the `learning` family's robots (7-16 kg,
# inertias up to 60 % off FSW's configuration, the centre of mass off FSW's belief by up to 5 mm per axis,
# half the draws grasping a payload up to 0.15 m out) flown with `actuator: fsw_sim` (x 1.28 of the FAM's
# thrust model, servo lag: gnc/pmc/src/pmc_sim.cc) and a robot's nozzle trims (Queen's or Bumble's). The
# robot's own mass is FSW's configuration (measured to 0.5 %), so the estimator calibrates the thrust
# scale against it until the grasp (rattle.thrust_calibration). The schema's navigation defaults. The grasp
# comes after a calibration flight and before the goal (t 35-50 s; start and goal >= 1.5 m apart).
# Draws 1-30 have been looked at (1-10 while tuning); draws 36 on are held out (docs/learning.md).
# Format: rattle_tools/family.py (docs/running.md, "Scenario families").
family: learning_fsw
base: iss_default
seed: 3201
draws: 25
obstacles:
  count: [0, 1]
  semi_axes: {min: [0.05, 0.05, 0.1], max: [0.12, 0.12, 0.3]}
  keep_base: false
start_goal: {min_distance: 1.5, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  mass_known: 0.005
  inertia: {min: [0.06, 0.06, 0.06], max: [0.25, 0.25, 0.25]}
  com_offset: 0.005
  com_error: 0.005
payload: {probability: 0.5, t: [35, 50], mass: [1.0, 4.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.05, 0.05, 0.05]},
          offset: 0.15}
nav: {}
actuator: fsw_sim
rattle: {thrust_calibration: true}
fsw: {robot_config: [../robots/queen_trims.config, ../robots/bumble_trims.config]}
