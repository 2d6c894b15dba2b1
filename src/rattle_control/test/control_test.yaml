# Quiet default-like scenario for the controller rostest: small noise, no obstacles.
name: control_rostest
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 0, 1]}
goal: {position: [10.9, -9.2, 4.8]}
robot:
  estimate: {mass: 9.6, inertia: [0.153, 0.143, 0.162], sigma: [0.05, 0.001, 0.001, 0.001]}
noise: {process: [0.0005, 0.0005, 0.0005, 0.00005, 0.00005, 0.00005], measurement: [0, 0, 0, 0], imu: [0, 0]}
# Algorithm test: the ideal actuator (per-axis clamp), no nav bias/latency/drops, no drag.
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
