# Default ISS scenario: cross the JEM-like test volume past a simulated wall, starting from a
# deliberately wrong parameter estimate (paper section IV). Schema: docs/scenarios-and-settings.md.
name: iss_default
seed: 1
duration_limit: 400          # s of sim time before the run is declared failed
real_time_factor: 1.0
bounds: {min: [10.3, -9.8, 4.2], max: [11.2, -7.5, 5.3]}   # limits on the robot's centre
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 0, 1]}      # quaternion x y z w
goal:  {position: [10.5, -7.8, 4.8], orientation: [0, 0, 0.7071068, 0.7071068], tolerance: 0.1}
robot:
  radius: 0.25               # bounding sphere used for collision checks and clearance
  truth: {mass: 9.583788668, inertia: [0.153427995, 0.14271405, 0.162302759], com_offset: [0.003713818, -0.000326347, -0.002532192]}   # ISS CoM (iss.config)
  estimate: {mass: 15.0, inertia: [0.1, 0.1, 0.1], sigma: [3.87, 0.0707, 0.0707, 0.0707]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
events: []
noise:
  process: [0.002, 0.002, 0.002, 0.0002, 0.0002, 0.0002]   # uniform disturbance bounds, body frame [N, N m]
  measurement: [0.002, 0.0005, 0.002, 0.0005]              # gnc/ekf sigma: position m, velocity m/s, attitude rad, rate rad/s
rattle: {info_aware: true}   # Gamma_0, alpha, beta, sigma_floor: the tuned defaults (docs/running.md, "Tuning")
# Flown through FSW's interfaces: the FAM's nozzles and, by default (`actuator: fsw_sim`), the PMCs of FSW's
# own simulator (gnc/pmc/src/pmc_sim.cc: x 1.28 of the FAM's thrust model, servo lag), whose thrust scale
# the estimator calibrates against FSW's configured mass (rattle.thrust_calibration), the flight mode
# ("off" at first, as on the ISS), FSW's controller holding the robot until the bridge hands over.
# gnc/ekf's errors beyond white noise are the schema's `nav:` defaults: a slow 2 cm position bias ("several
# centimetres", FSW's localization manager docs), the 0.5 deg attitude bias, 16 ms latency and 1 % drops.
# The controller's tube bounds them (docs/guarantees.md, "Tube": ~8 cm at the 2 cm bias) and both planners keep
# its clearance; from an obstacle the robot perceives (`perceived`, an event's obstacle by default) the
# bias cancels and less is needed.
