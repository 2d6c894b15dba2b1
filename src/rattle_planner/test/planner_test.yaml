# The default ISS geometry with a well-known model (so the tube MPC tracks from the start) and little
# noise, for the global planner rostest.
name: planner_rostest
bounds: {min: [10.3, -9.8, 4.2], max: [11.2, -7.5, 5.3]}
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 0, 1]}
goal: {position: [10.5, -7.8, 4.8], orientation: [0, 0, 0, 1], tolerance: 0.1}
robot:
  radius: 0.25
  truth: {mass: 9.583788668, inertia: [0.153427995, 0.14271405, 0.162302759], com_offset: [0, 0, 0]}
  estimate: {mass: 9.6, inertia: [0.153, 0.143, 0.162], sigma: [0.05, 0.001, 0.001, 0.001]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
noise: {process: [0.0005, 0.0005, 0.0005, 0.00005, 0.00005, 0.00005], measurement: [0.0005, 0.0001, 0.0005, 0.0001], imu: [0, 0]}
# Algorithm test: the ideal actuator (per-axis clamp), no nav bias/latency/drops, no drag.
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
