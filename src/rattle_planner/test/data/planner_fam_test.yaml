# planner_core_test on the FAM actuator: the scenario's force/torque box is the FAM's achievable one.
name: planner_fam_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8], orientation: [0, 0, 0.7071068, 0.7071068]}
obstacles:
  - {name: wall_a, center: [10.55, -8.9, 4.75], semi_axes: [0.25, 0.1, 0.55]}
actuator: fam
