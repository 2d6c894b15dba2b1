# Generalisation family (issue 31): a node-like module 1.6-2.0 m across with 2-4 stowage bags and racks
# (ellipsoids) and an astronaut appearing beside the robot's start (inside the planners' margin, not
# touching it: the plan must get away first) half the time; robots 7-16 kg, payload grasps; the schema's
# navigation defaults.
family: cluttered_node
base: ../iss_default.yaml
seed: 34
draws: 25
module:
  - {name: node_a, min: [0.0, 0.0, 0.0], max: [1.6, 1.8, 1.6]}
  - {name: node_b, min: [0.0, 0.0, 0.0], max: [2.0, 2.0, 1.4]}
obstacles:
  count: [2, 4]
  semi_axes: {min: [0.08, 0.08, 0.1], max: [0.25, 0.25, 0.45]}
  keep_base: false
start_goal: {min_distance: 1.2, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  inertia: {min: [0.08, 0.08, 0.08], max: [0.26, 0.26, 0.26]}
  com_offset: 0.005
  com_error: 0.005
payload: {probability: 0.25, t: [30, 90], mass: [1.0, 4.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.05, 0.05, 0.05]}}
astronaut: {probability: 0.5, t: [3, 10], semi_axes: [0.12, 0.12, 0.4], placement: beside_start}
route: {clearance: 0.03}
nav: {}   # the schema's navigation defaults
