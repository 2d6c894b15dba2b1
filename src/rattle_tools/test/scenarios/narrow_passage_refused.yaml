# iss_default with wall_a widened (and tall: no way round it at the ceiling) so that the only passage
# leaves less room than the tube needs at the navigation defaults (narrow_passage_test.py).
name: narrow_passage_refused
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
  - {name: wall_a, center: [10.59, -8.9, 4.75], semi_axes: [0.31, 0.1, 2.0]}   # 0.05-0.06 m beside the robot past it
events: []
noise:
  process: [0.002, 0.002, 0.002, 0.0002, 0.0002, 0.0002]   # uniform disturbance bounds, body frame [N, N m]
  measurement: [0.002, 0.0005, 0.002, 0.0005]              # gnc/ekf sigma: position m, velocity m/s, attitude rad, rate rad/s
rattle: {info_aware: true}   # Gamma_0, alpha, beta, sigma_floor: the tuned defaults (docs/running.md, "Tuning")
# The schema's navigation defaults (2 cm bias): the tube needs ~0.1 m beside the robot.
