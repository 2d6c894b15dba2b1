# The estimator tests' scenario: the ISS test volume, Astrobee's true parameters and the paper's
# deliberately wrong prior (every value not given here is the scenario default).
name: estimator_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
# Algorithm test: the ideal actuator (per-axis clamp), no nav bias/latency/drops, no drag.
actuator: ideal
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
sim: {drag_coefficient: 0}
