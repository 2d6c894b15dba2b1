# Status of one PMC. Field for field Astrobee's ff_hw_msgs/PmcStatus.

uint8 motor_speed       # measured impeller speed, 0-255 (x 1.34587 = rad/s, pmc_actuator.config state_telemetry_scale)
uint8 motor_current     # current consumption, 0-255
uint8 v6_current        # 6 V rail current
uint16 pressure         # plenum pressure, 0-65535
uint8[] temperatures    # temperatures
uint8 status_1          # status 1 (PMC ICD codes)
uint8 status_2          # status 2 (PMC ICD codes)
uint8 command_id        # id of the command being executed
