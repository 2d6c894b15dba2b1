# Deterministic mode (`rattle run --deterministic`, rattle campaign's default): a component's answer to the
# simulator on sim/ack. The simulator does not step past a navigation update (gnc/ekf) until every component
# it waits for (its ~deterministic_components) has answered it, so a run does not depend on how fast the
# machine is. Each component answers on its own latched topic, sim/ack/<component>: every latest answer
# reaches a late subscriber, and one who waits for a single component reads only its answers.
# A link of the simulator's ~deterministic_chain (what follows the FAM's nozzles: the bridge's inverse FAM,
# then the estimator's wrench input) answers each message it received from the link before it, stamped as
# that message.
uint8 ANSWER = 0   # kind: the update (a chain link: the message) stamped header.stamp is answered
uint8 READY = 1    # kind: the component is ready, nothing answered yet (the simulator starts once all are)
Header header      # stamp: the gnc/ekf stamp answered (a chain link: the stamp of the message answered); 0 if READY
string component   # who answers (a name in the simulator's ~deterministic_components or ~deterministic_chain)
uint8 kind         # ANSWER or READY
uint16 published   # ANSWER: the gnc/ctl/command messages published for this update (the simulator then waits for
                   # the FAM's nozzles); from a chain link: the messages it published for the next link
uint32 late_inputs # inputs from other components so far that arrived after the update they were due at (the
                   # run is then not reproducible: the simulator reports the sum)
