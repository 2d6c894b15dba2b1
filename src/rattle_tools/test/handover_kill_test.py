#!/usr/bin/python3
"""The bridge's watchdog (handover_kill.test starts iss_rattle.launch): RATTLE's controller manager (the
LLP-like one) is killed with SIGKILL mid-run; the bridge hands back and FSW's controller commands again
within 1 s (sim time) of RATTLE's last command, alone, and the robot comes to rest without collision.
The coordinator reports the hand-back as its FAULT, in its heartbeat too."""
import os
import signal
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest

from fsw_watch import FSW_IN_CONTROL, FSW_MANAGER, RATTLE_IN_CONTROL, RATTLE_LLP, Watch
from rattle_tools import scenario as scenario_mod

COORDINATOR_FAULT = 205  # rattle_core/fault_table.h


class HandoverKillTest(unittest.TestCase):
    def test_killed_controller_hands_back(self):
        scenario = scenario_mod.load(rospy.get_param("~scenario"))
        w = Watch(scenario)
        w.wait(lambda: w.phase_time(RATTLE_IN_CONTROL) is not None, 90, "RATTLE in control")
        granted = w.phase_time(RATTLE_IN_CONTROL)
        # Kill it once RATTLE has the robot moving (there is then something to stop).
        w.wait(
            lambda: w.speed and w.speed[-1][0] > granted + 10.0 and w.speed[-1][1] > 0.02,
            120,
            "the robot moving at > 0.02 m/s under RATTLE",
        )

        uri = rosgraph.Master("/handover_kill_test").lookupNode(RATTLE_LLP)
        pid = xmlrpc.client.ServerProxy(uri).getPid("/handover_kill_test")[2]
        os.kill(pid, signal.SIGKILL)

        w.wait(lambda: w.phase_time(FSW_IN_CONTROL) is not None, 30, "the hand-back after the kill")
        back = w.phase_time(FSW_IN_CONTROL)
        with w.lock:
            last_rattle = max(t for t, p in w.commands if p == RATTLE_LLP)
            reason = [m.reason for m in w.handovers if m.phase == FSW_IN_CONTROL][0]
        print("last RATTLE command at %.3f s, handed back at %.3f s: %s" % (last_rattle, back, reason))
        self.assertIn("stale", reason)
        self.assertLess(back - last_rattle, 1.0)
        # FSW's controller, enabled again (the call retried each second until confirmed), commands alone.
        w.wait(lambda: FSW_MANAGER in w.publishers_between(back, back + 10.0), 60, "FSW's controller commanding")
        with w.lock:
            resumed = min(t for t, p in w.commands if p == FSW_MANAGER and t >= back)
            print(
                "FSW's controller commanding again %.3f s after the hand-back, %.3f s after RATTLE's last command"
                % (resumed - back, resumed - last_rattle)
            )
            self.assertLess(resumed - last_rattle, 1.0)
            self.assertEqual(w.publishers_between(resumed, resumed + 2.0), {FSW_MANAGER})
        # FSW's controller brings the robot to rest where it was handed the robot.
        w.wait(
            lambda: w.speed and w.speed[-1][0] > back + 5.0 and w.speed[-1][1] <= 0.01,
            120,
            "the robot at rest (|v| <= 0.01 m/s)",
        )
        self.assertGreater(w.min_clearance(), 0.0, "collision while stopping")
        w.wait(lambda: any(s.phase == 5 for s in w.coordinator), 20, "the coordinator's FAULT")
        w.wait(
            lambda: any(f.id == COORDINATOR_FAULT for _, m in w.heartbeats.get("coordinator", []) for f in m.faults),
            10,
            "the coordinator's fault in its heartbeat",
        )


if __name__ == "__main__":
    rospy.init_node("handover_kill_test")
    rostest.rosrun("rattle_tools", "handover_kill", HandoverKillTest)
