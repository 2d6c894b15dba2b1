# High-level state of each PMC on hw/pmc/state. Field for field Astrobee's ff_hw_msgs/PmcState.

std_msgs/Header header           # stamp, frame

int32[] states                   # one per PMC
int32 UNKNOWN      = 0           # unknown
int32 RAMPING_UP   = 1           # impeller speeding up towards the command
int32 RAMPING_DOWN = 2           # impeller slowing down towards the command
int32 READY        = 3           # impeller at the commanded speed
