#!/usr/bin/python3
"""A misspelt or mistyped parameter on a node of each package is a configuration error on
diagnostics naming the key (misspelt_params.test starts the nodes), and, for the nodelets, a fault
(INITIALIZATION_FAILED, the node's own id) in the node's FSW heartbeat naming it too, which FSW's
sys_monitor (its stand-in, loaded with rattle_fsw_bridge/config/fault_table_rattle.config) acts on against
that node; the simulator's nodes, not in the table, are unrecognized."""
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from ff_msgs.msg import Heartbeat

EXPECTED = {  # status name -> the bad key the message must name
    "astrobee_sim_lite": "/sim/real_time_factr",
    "rattle_estimator": "/estimator/theta_randomwalk",
    "rattle_control": "/control/qpos",
    "rattle_planner/local": "/local_planner/measurment_rate",
    "rattle_planner/global": "/global_planner/time_limit",
    "rattle_tools/viz": "/rattle_viz/scenarios",
    "rattle_bringup/record": "/record/topcs",
    "fam": "/fam/diagnostics_perod",
    "ctl": "/ctl/enabled",
    "choreographer": "/choreographer/initial_flight_mode",
    "rattle_inverse_fam": "/inverse_fam/impeller_ramp_rat",
    "rattle_handover": "/handover/command_timout",
}
HEARTBEAT_FAULTS = {  # heartbeat node -> the bad key its INITIALIZATION_FAILED fault must name
    "sim": "/sim/real_time_factr",
    "estimator": "/estimator/theta_randomwalk",
    "control": "/control/qpos",
    "local_planner": "/local_planner/measurment_rate",
    "global_planner": "/global_planner/time_limit",
    "fam": "/fam/diagnostics_perod",
    "ctl": "/ctl/enabled",
    "choreographer": "/choreographer/initial_flight_mode",
    "inverse_fam": "/inverse_fam/impeller_ramp_rat",
    "handover": "/handover/command_timout",
}
# RATTLE's nodes started here that rattle_fsw_bridge/config/fault_table_rattle.config lists.
RECIPE_NODES = ["estimator", "control", "local_planner", "global_planner", "inverse_fam", "handover"]
SIM_NODES = ["sim", "fam", "ctl", "choreographer"]  # the simulator's, not in FSW's fault table
# INITIALIZATION_FAILED, one id per node (rattle_core/fault_table.h).
INITIALIZATION_FAILED = {
    "estimator": 210,
    "control": 211,
    "local_planner": 212,
    "global_planner": 213,
    "coordinator": 214,
    "handover": 215,
    "inverse_fam": 216,
    "inertia_relay": 217,
    "sim": 290,
    "viz": 291,
    "fam": 292,
    "ctl": 293,
    "choreographer": 294,
    "scripted_wrench": 295,
}


class MisspeltParamsTest(unittest.TestCase):
    def test_each_node_names_its_bad_key(self):
        errors = {}
        lock = threading.Lock()

        monitor = {}

        def on_diag(msg):
            with lock:
                for s in msg.status:
                    if s.name == "sys_monitor":
                        monitor.clear()
                        monitor.update({kv.key: kv.value for kv in s.values})
                    if s.level == DiagnosticStatus.ERROR and s.message.startswith("configuration error"):
                        errors[s.name] = s.message

        faults = {}

        def on_heartbeat(msg):
            with lock:
                for f in msg.faults:
                    if f.id == INITIALIZATION_FAILED.get(msg.node):
                        faults[msg.node] = f.msg

        sub = rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag)
        sub_hb = rospy.Subscriber("/heartbeat", Heartbeat, on_heartbeat)
        deadline = time.time() + 30.0
        while time.time() < deadline:
            with lock:
                acted = all("fault %d" % INITIALIZATION_FAILED[n] in monitor for n in RECIPE_NODES) and set(
                    SIM_NODES
                ) <= set(monitor.get("unrecognized", "").split())
                if all(name in errors for name in EXPECTED) and all(n in faults for n in HEARTBEAT_FAULTS) and acted:
                    break
            time.sleep(0.2)
        sub.unregister()
        sub_hb.unregister()
        for node, key in HEARTBEAT_FAULTS.items():
            self.assertIn(node, faults, "no INITIALIZATION_FAILED in %s's heartbeat (got %s)" % (node, sorted(faults)))
            self.assertIn(key, faults[node], faults[node])
        for name, key in EXPECTED.items():
            self.assertIn(name, errors, "no configuration error from %s (got %s)" % (name, sorted(errors)))
            self.assertIn(key, errors[name], errors[name])
        # FSW's sys_monitor stand-in, with docs/porting.md's recipe: every RATTLE node's fault against that node.
        for node in RECIPE_NODES:
            key = "fault %d" % INITIALIZATION_FAILED[node]
            self.assertIn(key, monitor, "sys_monitor did not act on %s's INITIALIZATION_FAILED: %s" % (node, monitor))
            self.assertTrue(monitor[key].startswith(node + ":"), monitor[key])
        for node in SIM_NODES:  # not in FSW's table: heartbeats ignored
            self.assertIn(node, monitor.get("unrecognized", "").split(), monitor)
        self.assertIn("unknown key", errors["rattle_planner/local"])
        self.assertIn("must be a number", errors["rattle_planner/global"])


if __name__ == "__main__":
    rospy.init_node("misspelt_params_test")
    rostest.rosrun("rattle_tools", "misspelt_params", MisspeltParamsTest)
