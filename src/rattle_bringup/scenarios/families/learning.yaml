# Learning when the robot is not what FSW believes (issue 32): robots 7-16 kg with inertias up to 60 % off
# FSW's configuration (iss.config: 0.143-0.162 kg m^2), their centre of mass off FSW's belief by up to
# 5 mm per axis, half the draws grasping a payload whose own centre is up to 0.15 m out, the schema's
# navigation defaults. The open JEM-like volume of iss_default with up to one random rack, so a draw's
# run is about learning, not about a passage. Draws 1-5 tuned; draws 6 on are held out.
# Format: rattle_tools/family.py (docs/running.md, "Scenario families").
family: learning
base: iss_default
seed: 32
draws: 25
obstacles:
  count: [0, 1]
  semi_axes: {min: [0.05, 0.05, 0.1], max: [0.12, 0.12, 0.3]}
  keep_base: false
start_goal: {min_distance: 1.0, clearance: 0.1, yaw: true}
truth:
  mass: [7.0, 16.0]
  inertia: {min: [0.06, 0.06, 0.06], max: [0.25, 0.25, 0.25]}
  com_offset: 0.005
  com_error: 0.005
payload: {probability: 0.5, t: [40, 70], mass: [1.0, 4.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.05, 0.05, 0.05]},
          offset: 0.15}
nav: {}
# The FAM-model blower (exact: what the centre of mass does alone, without the thrust scale of the default
# world); learning_fsw.yaml is the same robots through FSW's simulator's blower.
actuator: fam
