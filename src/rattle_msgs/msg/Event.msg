# Something a RATTLE component did, on rattle/events: the coordinator's inputs from the planners, and the
# controller's reports. rattle/status carries the coordinator's own phase only. Not latched: an event is
# heard by whoever is connected when it happens (a late subscriber gets no stale one).
Header header                       # when it happened (the publisher's clock: sim time in the simulator)
uint8 GLOBAL_PLANNING_STARTED = 1   # a global plan (the first, a replan, or a retry of either) is searched; reason: why
uint8 GLOBAL_PLAN_READY = 2         # a new global plan is on rattle/global_plan; reason: what it is
uint8 GLOBAL_PLAN_KEPT = 3          # the search ended without a better plan: the current one stays; reason: why
uint8 GLOBAL_PLAN_WAITING = 4       # no plan fits the current tube: holding until it shrinks; reason: why
uint8 GLOBAL_PLANNING_FAILED = 5    # no global plan and none to keep: the mission cannot go on
uint8 LOCAL_PLAN_MISSED = 6         # no local plan this period (retried); reason: the solver's
uint8 LOCAL_PLAN_FALLBACK = 7       # the local plan flown is a fallback (braking, or the previous remainder)
uint8 LOCAL_PLANNING_FAILED = 8     # local planning failed its retries in a row: the mission cannot go on
uint8 CONTROL_MODE = 9              # the controller changed mode; reason: the mode's name
uint8 TUBE_EXCURSION = 10           # the measured error left the tube (at most 1 Hz); reason: the counts
uint8 event                         # one of the constants above
string source                       # the component: global_planner, local_planner, control
string reason                       # human-readable
uint32 global_replans               # global planner: replans so far; 0 from the others
