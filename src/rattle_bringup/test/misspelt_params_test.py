#!/usr/bin/python3
"""A misspelt or mistyped parameter on a node of each package is a configuration error on
diagnostics naming the key (misspelt_params.test starts the nodes)."""
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

EXPECTED = {  # status name -> the bad key the message must name
    "astrobee_sim_lite": "/sim/real_time_factr",
    "rattle_estimator": "/estimator/theta_randomwalk",
    "rattle_control": "/control/qpos",
    "rattle_planner/local": "/local_planner/measurment_rate",
    "rattle_planner/global": "/global_planner/time_limit",
    "rattle_bringup/viz": "/rattle_viz/scenarios",
    "rattle_bringup/record": "/record/topcs",
    "fam": "/fam/diagnostics_perod",
    "ctl": "/ctl/enabled",
    "choreographer": "/choreographer/initial_flight_mode",
}


class MisspeltParamsTest(unittest.TestCase):
    def test_each_node_names_its_bad_key(self):
        errors = {}
        lock = threading.Lock()

        def on_diag(msg):
            with lock:
                for s in msg.status:
                    if s.level == DiagnosticStatus.ERROR and s.message.startswith("configuration error"):
                        errors[s.name] = s.message

        sub = rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag)
        deadline = time.time() + 30.0
        while time.time() < deadline:
            with lock:
                if all(name in errors for name in EXPECTED):
                    break
            time.sleep(0.2)
        sub.unregister()
        for name, key in EXPECTED.items():
            self.assertIn(name, errors, "no configuration error from %s (got %s)" % (name, sorted(errors)))
            self.assertIn(key, errors[name], errors[name])
        self.assertIn("unknown key", errors["rattle_planner/local"])
        self.assertIn("must be a number", errors["rattle_planner/global"])


if __name__ == "__main__":
    rospy.init_node("misspelt_params_test")
    rostest.rosrun("rattle_bringup", "misspelt_params", MisspeltParamsTest)
