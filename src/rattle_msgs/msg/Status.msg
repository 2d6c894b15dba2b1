# Phase of the RATTLE coordinator state machine, and why.
Header header
uint8 IDLE = 0
uint8 GLOBAL_PLANNING = 1
uint8 TRACKING = 2
uint8 REPLANNING = 3
uint8 DONE = 4
uint8 FAULT = 5
uint8 STOPPING = 6         # the coordinator: braking to rest, then FAULT with this reason
uint8 phase              # one of the constants above
string node              # node reporting
string reason            # human-readable reason for the phase or the last fault
uint32 global_replans    # global replans since start
uint32 faults            # faults reported since start
