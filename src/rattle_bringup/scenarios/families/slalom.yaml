# Generalisation family (issue 31): two or three walls across a long module with openings on alternate
# sides (0.75-1.1 m for a 0.5 m robot): a slalom; robots 7-16 kg unlike FSW's configuration, centres of
# mass off FSW's by up to 5 mm, a payload grasp in a quarter of the draws; the schema's navigation defaults.
family: slalom
base: ../iss_default.yaml
seed: 32
draws: 25
module:
  - {name: lab_aisle, min: [0.0, 0.0, 0.0], max: [1.3, 4.2, 1.2]}
  - {name: jem_aisle, min: [0.0, 0.0, 0.0], max: [1.1, 3.6, 1.1]}
walls: {count: [2, 3], gap: [0.75, 1.1], thickness: 0.1, gap_axis: wide, alternate: true}
start_goal: {min_distance: 1.5, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  inertia: {min: [0.08, 0.08, 0.08], max: [0.26, 0.26, 0.26]}
  com_offset: 0.005
  com_error: 0.005
payload: {probability: 0.25, t: [30, 90], mass: [1.0, 4.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.05, 0.05, 0.05]}}
route: {clearance: 0.03}
nav: {}   # the schema's navigation defaults
