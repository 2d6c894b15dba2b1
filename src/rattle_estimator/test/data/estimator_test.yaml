# The estimator tests' scenario: the ISS test volume, Astrobee's true parameters and the paper's
# deliberately wrong prior (every value not given here is the scenario default).
name: estimator_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
