# control_test.yaml on the FAM actuator: the scenario's force and torque box is the FAM's.
name: control_fam_settings
start: {position: [10.9, -9.6, 4.8], orientation: [0, 0, 0, 1]}
goal: {position: [10.9, -9.2, 4.8]}
actuator: fam
