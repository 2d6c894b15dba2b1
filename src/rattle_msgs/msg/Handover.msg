# Who flies the robot: FSW's own controller or RATTLE's (rattle_fsw_bridge/Handover, latched on
# rattle/fsw/handover, on every change). RATTLE's controller commands gnc/ctl/command only while
# rattle_in_control is true; its planners and coordinator start when it first becomes true.
Header header
uint8 WAITING_FOR_FSW = 0      # no mob/flight_mode, mob/inertia or hw/pmc/state heard yet
uint8 SETTING_FLIGHT_MODE = 1  # asked for a flight mode with the impellers on
uint8 SPINNING_UP = 2          # waiting for every PMC to report READY
uint8 WAITING_FOR_RATTLE = 3   # waiting for the heartbeat of RATTLE's controller
uint8 DISABLING_FSW_CTL = 4    # gnc/ctl/enable false requested
uint8 RATTLE_IN_CONTROL = 5    # RATTLE's controller commands the FAM; FSW's stays disabled
uint8 FSW_IN_CONTROL = 6       # handed back: FSW's controller holds the robot (RATTLE finished, faulted, went stale, shut down)
uint8 phase
bool rattle_in_control
string reason                  # why this phase (for FSW_IN_CONTROL: why control was handed back)
uint32 handbacks               # hand-backs to FSW's controller since start
uint32 redisables              # times FSW's controller was disabled again after a flight-mode change
