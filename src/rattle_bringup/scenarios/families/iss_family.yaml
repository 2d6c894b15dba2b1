# A family of ISS scenarios (rattle campaign iss_family --draws N): the JEM-like volume of iss_default with
# random obstacles, start and goal, robot truth, payload grasps, an astronaut appearing, and noise levels.
# Format: rattle_tools/family.py (docs/running.md, "Scenario families"). Draw k is the same file on any machine.
family: iss_family
base: iss_default
seed: 1
draws: 100
obstacles:
  count: [0, 2]
  semi_axes: {min: [0.05, 0.05, 0.1], max: [0.15, 0.15, 0.4]}
  keep_base: false
start_goal: {min_distance: 1.0, clearance: 0.1, yaw: true}
truth:
  mass: [8.0, 12.0]
  inertia: {min: [0.12, 0.12, 0.12], max: [0.19, 0.19, 0.19]}
  com_offset: 0.005
payload: {probability: 0.25, t: [30, 60], mass: [1.0, 4.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.05, 0.05, 0.05]}}
astronaut: {probability: 0.25, t: [5, 15], semi_axes: [0.12, 0.12, 0.4], distance_from_start: 0.6}
noise: {scale: [0.5, 2.0]}
