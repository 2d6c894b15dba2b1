# Noise-free scenario for the simulator rostests; events at known times.
name: sim_rostest
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 0, 1]}
robot: {truth: {com_offset: [0, 0, 0]}}   # a force through the origin is a force through the centre of mass
goal: {position: [10.5, -7.8, 4.8]}
noise: {process: [0, 0, 0, 0, 0, 0], measurement: [0, 0, 0, 0], imu: [0, 0]}
events:
  - {t: 3.0, type: add_obstacle, obstacle: {name: astronaut, center: [10.6, -8.3, 4.8], semi_axes: [0.2, 0.2, 0.4]}}
  - {t: 4.0, type: attach_payload, mass: 4.0, inertia: [0.05, 0.05, 0.05]}
# Algorithm test: the ideal actuator (per-axis clamp), no nav bias/latency/drops, no drag.
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
