# The consistency test's scenario: estimator_test with the simulator's mismatch left on — gnc/ekf's
# attitude and position biases and latency (the nav: defaults), ISS air drag, the centre of mass of
# iss.config in the truth and in FSW's configuration. The actuator stays ideal: this is the estimator
# core without the bridge (the closed-loop runs through the FAM are measured by `rattle nees`).
name: estimator_mismatch_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
actuator: ideal
