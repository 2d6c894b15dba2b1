# What FSW's mobility subsystem (the choreographer) is doing, on mob/state (latched). Field for field
# Astrobee's ff_msgs/MotionState (nasa/astrobee communications/ff_msgs/msg/MotionState.msg, the version
# with fsm_event and fsm_state; older versions number the states past HALTING differently, so RATTLE's
# bridge reads only the state byte, whose values below STOPPING agree across versions).

std_msgs/Header header

int8 state
int8 INITIALIZING        = 0
int8 IDLE                = 1
int8 STOPPED             = 2
int8 IDLING              = 3
int8 STOPPING            = 4
int8 PREPPING            = 5
int8 BOOTSTRAPPING       = 6
int8 PLANNING            = 7
int8 PREPARING           = 8
int8 CONTROLLING         = 9
int8 REPLANNING          = 10
int8 HALTING             = 11

# The last (event) -> [state] transition, readable
string fsm_event
string fsm_state
