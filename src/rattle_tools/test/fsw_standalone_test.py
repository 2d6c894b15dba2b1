#!/usr/bin/python3
"""rattle_fsw.launch with no simulator and no use_sim_time waits for gnc/ekf without error: its three
managers stay up, every RATTLE nodelet sends its heartbeat without a fault, nothing reports an error on
diagnostics, the bridge waits for FSW and the coordinator is IDLE."""
import threading
import time
import unittest

import rosnode
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from ff_msgs.msg import Heartbeat
from rattle_msgs.msg import Handover, Status

NODES = [
    "estimator",
    "control",
    "global_planner",
    "local_planner",
    "coordinator",
    "inverse_fam",
    "handover",
    "inertia_relay",
]


class FswStandaloneTest(unittest.TestCase):
    def test_waits_for_gnc_ekf(self):
        self.assertFalse(rospy.get_param("/use_sim_time", False), "use_sim_time set without a simulator")
        lock = threading.Lock()
        beats, errors, handover, coordinator = {}, [], [], []

        def on_beat(m):
            with lock:
                beats.setdefault(m.node, []).append(m)

        def on_diag(m):
            with lock:
                errors.extend("%s: %s" % (s.name, s.message) for s in m.status if s.level == DiagnosticStatus.ERROR)

        def on_handover(m):
            with lock:
                handover.append(m)

        def on_status(m):
            if m.node == "coordinator":
                with lock:
                    coordinator.append(m)

        subs = [
            rospy.Subscriber("/heartbeat", Heartbeat, on_beat, queue_size=100),
            rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=100),
            rospy.Subscriber("/rattle/fsw/handover", Handover, on_handover),
            rospy.Subscriber("/rattle/status", Status, on_status),
        ]
        time.sleep(12.0)
        for s in subs:
            s.unregister()
        for manager in ("/rattle_llp", "/rattle_mlp", "/fsw_bridge"):
            self.assertTrue(rosnode.rosnode_ping(manager, max_count=1), manager + " is not running")
        with lock:
            for node in NODES:
                self.assertGreaterEqual(
                    len(beats.get(node, [])), 5, "heartbeats from %s: %d" % (node, len(beats.get(node, [])))
                )
                faults = [f.msg for m in beats[node] for f in m.faults]
                self.assertEqual(faults, [], "%s raised %s" % (node, faults))
            self.assertEqual(errors, [])
            self.assertTrue(
                handover and handover[-1].phase == 0 and not handover[-1].rattle_in_control,
                handover[-1].reason if handover else "no rattle/fsw/handover",
            )
            self.assertTrue(coordinator and coordinator[-1].phase == 0, "coordinator not IDLE")


if __name__ == "__main__":
    rospy.init_node("fsw_standalone_test")
    rostest.rosrun("rattle_tools", "fsw_standalone", FswStandaloneTest)
