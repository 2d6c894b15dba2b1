# Deterministic mode (`rattle run --deterministic`, rattle campaign's default): a component's answer to the
# simulator on sim/ack. The simulator does not step past a navigation update (gnc/ekf) until every component
# it waits for (its ~deterministic_components) has answered it, so a run does not depend on how fast the
# machine is. Each component's publisher is latched: its latest answer reaches a late subscriber.
uint8 READY = 255  # commands: the component is ready, nothing answered yet (the simulator starts once all are)
Header header      # stamp: the gnc/ekf stamp answered
string component   # who answers (a name in the simulator's ~deterministic_components)
uint8 commands     # gnc/ctl/command messages published for this update (the simulator then waits for the FAM's nozzles), or READY
