# Telemetry of the PMCs on hw/pmc/telemetry. Field for field Astrobee's ff_hw_msgs/PmcTelemetry.

std_msgs/Header header             # stamp, frame

ff_hw_msgs/PmcStatus[] statuses    # one per PMC (normally two)
