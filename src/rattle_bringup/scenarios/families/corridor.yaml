# Generalisation family (issue 31): a clear corridor 1.1-1.6 m wide and 3-4 m long where an astronaut
# appears on the straight path at t = 3-11 s (before the hand-over at ~12 s: never on the robot); robots
# 7-16 kg, centres of mass off FSW's; the schema's
# navigation defaults.
family: corridor
base: ../iss_default.yaml
seed: 33
draws: 25
module:
  - {name: corridor_a, min: [0.0, 0.0, 0.0], max: [1.1, 4.0, 1.1]}
  - {name: corridor_b, min: [0.0, 0.0, 0.0], max: [1.6, 3.2, 1.2]}
  - {name: corridor_c, min: [0.0, 0.0, 0.0], max: [1.3, 3.6, 0.9]}
start_goal: {min_distance: 2.2, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  inertia: {min: [0.08, 0.08, 0.08], max: [0.26, 0.26, 0.26]}
  com_offset: 0.005
  com_error: 0.005
astronaut: {probability: 1.0, t: [3, 11], semi_axes: [0.15, 0.15, 0.4], placement: on_path, distance_from_start: 0.3}
route: {clearance: 0.03}
nav: {}   # the schema's navigation defaults
