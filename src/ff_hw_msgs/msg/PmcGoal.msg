# Commanded state of one propulsion module (PMC). Field for field Astrobee's ff_hw_msgs/PmcGoal.

uint8 motor_speed             # impeller speed command, 0-255 (x 1.26246 = rad/s, pmc_actuator.config state_command_scale)
uint8[6] nozzle_positions     # servo positions, 0 (closed, 15.68 deg) - 255 (open, 79.91 deg)
