# fsw_test.yaml with FSW's older controller (ctl.cc: every flight mode re-enables it): the FAM actuator,
# impellers quick to spin up, a small disturbance (so a robot nobody holds drifts), no nav errors.
name: fsw_rostest_old_ctl
seed: 3
start: {position: [10.8, -8.6, 4.8], orientation: [0, 0, 0, 1]}
goal: {position: [10.5, -7.8, 4.8]}
noise: {process: [0.003, 0.003, 0.003, 0.0003, 0.0003, 0.0003], measurement: [0, 0, 0, 0], imu: [0, 0]}
nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}
actuator: fam
fsw: {initial_flight_mode: nominal, impeller_spinup: 2.0, pmc_timeout: 2.0, ctl_version: old}
