# Generalisation family (issue 31): one wall across a module, with one opening 0.7-1.1 m wide (a 0.5 m
# robot), start before it and goal after; modules unlike iss_default's; robots 7-16 kg with inertias off
# FSW's belief and centres of mass off FSW's by up to 5 mm; an astronaut appearing beside the path half the
# time; the schema's navigation defaults (no nav: override). Format: rattle_tools/family.py.
family: passage
base: ../iss_default.yaml
seed: 31
draws: 25
module:
  - {name: jem_bay, min: [10.3, -9.8, 4.2], max: [11.2, -7.5, 5.3]}
  - {name: lab_bay, min: [0.0, 0.0, 0.0], max: [1.4, 3.0, 1.3]}
  - {name: node_bay, min: [-0.6, -0.6, -0.6], max: [0.6, 2.4, 0.6]}
walls: {count: [1, 1], gap: [0.7, 1.1], thickness: 0.1, gap_axis: wide}
start_goal: {min_distance: 1.0, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  inertia: {min: [0.08, 0.08, 0.08], max: [0.26, 0.26, 0.26]}
  com_offset: 0.005
  com_error: 0.005
astronaut: {probability: 0.5, t: [5, 40], semi_axes: [0.12, 0.12, 0.4], placement: beside_path, distance_from_start: 0.3}
route: {clearance: 0.03}
nav: {}   # the schema's navigation defaults
