# A robot unlike FSW's belief for the replay test (replay_launch_test.py): learning_fsw's draw 16 (issue 32) as
# drawn on 2026-12-25 -- 13.0 kg where FSW's configuration is measured to 0.5 %, inertias 0.11-0.22 kg m^2 against
# iss.config's, the centre of mass 4 mm off FSW's belief, a 3.9 kg grasp at 49.6 s moving it 3.6 cm, FSW's
# simulator's blower, Queen's nozzle trims. Goal after ~148 s (deterministic), the grasp detected, k calibrated.
name: replay_unlike_fsw
seed: 16
duration_limit: 400
real_time_factor: 1.0
bounds:
  min: [10.3, -9.8, 4.2]
  max: [11.2, -7.5, 5.3]
start:
  position: [10.932, -7.8206, 5.0348]
  orientation: [0, 0, 0, 1]
goal:
  position: [10.639, -9.2335, 5.0104]
  orientation: [0.0, 0.0, -0.2946, 0.9556]
  tolerance: 0.1
robot:
  radius: 0.25
  truth:
    mass: 13.0243
    inertia: [0.11301, 0.19938, 0.2243]
    com_offset: [-0.00451, 0.00128, -0.00289]
  estimate:
    mass: 15.0
    inertia: [0.1, 0.1, 0.1]
    sigma: [3.87, 0.0707, 0.0707, 0.0707]
obstacles:
- name: drawn_0
  center: [11.083, -8.4594, 4.3594]
  semi_axes: [0.0575, 0.1116, 0.2601]
events:
- t: 49.63
  type: attach_payload
  mass: 3.937
  inertia: [0.0243, 0.04127, 0.04976]
  com_offset: [-0.00454, 0.02133, 0.03226]
noise:
  process: [0.002, 0.002, 0.002, 0.0002, 0.0002, 0.0002]
  measurement: [0.002, 0.0005, 0.002, 0.0005]
rattle: {info_aware: true, thrust_calibration: true}
fsw:
  inertia:
    com_offset: [-0.00067, -0.00235, -0.00352]
    mass: 12.9887
  robot_config: ../../../rattle_bringup/scenarios/robots/queen_trims.config
actuator: fsw_sim
