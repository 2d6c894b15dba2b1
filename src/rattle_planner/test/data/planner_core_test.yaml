# The planner core tests' scenario: the ISS test volume and wall of iss_default, the paper's wrong
# prior, the goal yawed 90 deg (every value not given here is the scenario default).
name: planner_core_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8], orientation: [0, 0, 0.7071068, 0.7071068]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
# Algorithm test: the ideal actuator (per-axis clamp), no nav bias/latency/drops, no drag.
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
