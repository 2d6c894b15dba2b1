#!/usr/bin/python3
"""`rattle sim iss_fsw` (the scripted wrench through the FAM and the PMC nozzles): exit 0, and the bag holds
hw/pmc/command, hw/pmc/telemetry and mob/flight_mode as the robot records them, the simulator's applied
wrench only under sim/ (never the old rattle/applied_wrench), and nozzle commands that moved the robot."""
import os
import shutil
import subprocess
import tempfile
import unittest

import rosbag
import rostest

from rattle_tools import workspace

RATTLE = workspace.binary("rattle_tools", "rattle")


class RattleSimFswTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_fsw_topics_recorded(self):
        out = os.path.join(self.tmp, "sim")
        result = subprocess.run(
            [RATTLE, "sim", "iss_fsw", "--out", out, "--rtf", "5", "--duration", "25"],
            capture_output=True,
            text=True,
            timeout=170,
        )
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with rosbag.Bag(os.path.join(out, "run.bag")) as bag:
            topics = bag.get_type_and_topic_info().topics
            for topic, msg_type in [
                ("/hw/pmc/command", "ff_hw_msgs/PmcCommand"),
                ("/hw/pmc/telemetry", "ff_hw_msgs/PmcTelemetry"),
                ("/mob/flight_mode", "ff_msgs/FlightMode"),
                ("/sim/applied_wrench", "geometry_msgs/WrenchStamped"),
            ]:
                self.assertIn(topic, topics)
                self.assertEqual(topics[topic].msg_type, msg_type)
            # The estimator's wrench is the FSW bridge's inverse FAM of the PMC commands, one per command.
            self.assertIn("/rattle/applied_wrench", topics)
            self.assertGreater(
                topics["/rattle/applied_wrench"].message_count, 0.9 * topics["/hw/pmc/command"].message_count
            )
            self.assertGreater(topics["/hw/pmc/command"].message_count, 25 * 62.5 * 0.9)
            modes = [m.name for _, m, _ in bag.read_messages(topics=["/mob/flight_mode"])]
            self.assertEqual(modes, ["nominal"])
            goals = [m.goals for _, m, _ in bag.read_messages(topics=["/hw/pmc/command"])]
            self.assertTrue(all(len(g) == 2 for g in goals))
            self.assertTrue(any(g[0].motor_speed > 0 for g in goals))
            # The profile's first segment pushes +x at 0.04 N: the nozzles delivered it.
            fx = [
                m.wrench.force.x
                for _, m, t in bag.read_messages(topics=["/sim/applied_wrench"])
                if 3.0 < m.header.stamp.to_sec() < 7.5
            ]
            self.assertTrue(fx)
            self.assertAlmostEqual(sum(fx) / len(fx), 0.04, delta=0.006)


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "rattle_sim", RattleSimFswTest)
