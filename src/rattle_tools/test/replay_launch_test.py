#!/usr/bin/python3
"""A recorded `rattle run` bag replays through launch/replay.launch to the same final estimate: the whole stack on
iss_default (its own master, real_time_factor 5), then replay.launch (another master) with the robot's own topics
from the bag through the bridge's inverse FAM; replay_plotter's estimate at the stamp of the last recorded one
must equal it (relative 1e-4: unloaded the difference is 0; under the whole suite's load it was 3.0e-6 once, the
live estimator's inputs arriving in another order than the recorder stored them), with as many estimates as were
recorded. The same bag filtered to the robot's topics (`rosbag filter`) replays offline (`rattle replay`) to the
live final estimate within 1e-3 relative; filtered to gnc/ekf alone it is refused with exit 2 naming the missing
topics. A robot unlike FSW's belief (test/scenarios/replay_unlike_fsw.yaml: mass, inertias and centre of mass off
FSW's configuration, a grasp, FSW's simulator's blower, Queen's nozzle trims), flown deterministically, replays
offline from its robot topics alone to the live final estimate within 1e-3 (the inverse FAM applying the
scenario's nozzle trims; without them the mass was 1.3 % off)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import rostest

from rattle_tools import workspace

RATTLE = workspace.binary("rattle_tools", "rattle")  # the installed command (devel-space wrapper here)
ROBOT_TOPICS = [
    "/gnc/ekf",
    "/hw/pmc/command",
    "/hw/pmc/telemetry",
    "/mob/flight_mode",
    "/mob/inertia",
    "/gnc/ctl/command",
]


class ReplayLaunchTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _filter(self, run, path, expr):
        """rosbag filter of the run's bag into path."""
        f = subprocess.run(
            ["rosbag", "filter", os.path.join(run, "run.bag"), path, expr], capture_output=True, text=True, timeout=240
        )
        self.assertEqual(f.returncode, 0, f.stderr[-2000:])

    def _replay(self, bag, run, name, *extra):
        """`rattle replay` of bag with the run's scenario (and extra arguments), its stdout and its JSON."""
        estimate = os.path.join(self.tmp, name + ".json")
        offline = subprocess.run(
            [RATTLE, "replay", bag, "--scenario", os.path.join(run, "scenario.yaml"), "--json", estimate] + list(extra),
            capture_output=True,
            text=True,
            timeout=120,
        )
        self.assertEqual(offline.returncode, 0, offline.stdout + offline.stderr)
        with open(estimate) as f:
            return offline.stdout, json.load(f)

    def test_recorded_run_replays_to_the_same_estimate(self):
        run = os.path.join(self.tmp, "run")
        result = subprocess.run(
            [RATTLE, "run", "iss_default", "--out", run, "--rtf", "5"], capture_output=True, text=True, timeout=240
        )
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        # rattle/param_est's last estimate (relative to the FAM's thrust model); the summary's `estimate` is the
        # robot's own when the thrust scale was calibrated (rattle/calibration).
        calibration = summary["estimator"]["calibration"] or {}
        recorded = calibration.get("fam_relative_estimate") or summary["estimate"]
        port = workspace.free_port()
        env = dict(
            os.environ,
            ROS_MASTER_URI="http://127.0.0.1:%d" % port,
            ROS_IP="127.0.0.1",
            ROS_LOG_DIR=os.path.join(self.tmp, "logs"),
        )
        env.pop("ROS_HOSTNAME", None)
        out = os.path.join(run, "replay")
        replay = subprocess.run(
            [
                "roslaunch",
                "-p",
                str(port),
                workspace.bringup_path("launch", "replay.launch"),
                "bag:=" + os.path.join(run, "run.bag"),
                "scenario:=" + os.path.join(run, "scenario.yaml"),
                "out:=" + out,
                "rate:=20",
            ],
            capture_output=True,
            text=True,
            timeout=240,
            env=env,
        )
        self.assertEqual(replay.returncode, 0, replay.stdout[-3000:] + replay.stderr[-3000:])
        with open(os.path.join(out, "replay_estimate.json")) as f:
            replayed = json.load(f)
        print(
            "replayed %d estimates (recorded %d), max relative difference %.3g"
            % (replayed["estimates"], replayed["recorded_estimates"], replayed["max_relative_difference"])
        )
        self.assertEqual(replayed["estimates"], replayed["recorded_estimates"])
        self.assertLess(replayed["max_relative_difference"], 1e-4)
        for name, value in recorded.items():
            self.assertAlmostEqual(replayed["replayed_at_recorded_final"][name] / value, 1.0, delta=1e-4)
        self.assertTrue(os.path.isfile(os.path.join(out, "replay_estimates.png")))

        robot_bag, ekf_bag = os.path.join(self.tmp, "robot.bag"), os.path.join(self.tmp, "ekf.bag")
        self._filter(run, robot_bag, "topic in %r" % (ROBOT_TOPICS,))
        self._filter(run, ekf_bag, "topic == '/gnc/ekf'")
        stdout, replayed = self._replay(robot_bag, run, "robot_replay")
        self.assertIn("inverse FAM", stdout)
        for value, name in zip(replayed["theta"], ("mass", "ixx", "iyy", "izz")):
            print("robot-topic replay %s: %.9g (live %.9g)" % (name, value, recorded[name]))
            self.assertAlmostEqual(value / recorded[name], 1.0, delta=1e-3)
        refused = subprocess.run(
            [RATTLE, "replay", ekf_bag, "--scenario", os.path.join(run, "scenario.yaml")],
            capture_output=True,
            text=True,
            timeout=120,
        )
        self.assertEqual(refused.returncode, 2, refused.stdout + refused.stderr)
        for topic in ("hw/pmc/command", "mob/inertia"):
            self.assertIn(topic, refused.stderr)

    def test_a_robot_unlike_fsws_belief_replays_from_its_robot_topics(self):
        run = os.path.join(self.tmp, "unlike")
        scenario = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "replay_unlike_fsw.yaml")
        result = subprocess.run(
            [RATTLE, "run", scenario, "--out", run, "--deterministic", "--rtf", "max", "--no-figures"],
            capture_output=True,
            text=True,
            timeout=300,
        )
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        self.assertGreaterEqual(summary["estimator"]["model_changes"], 1, "the grasp was not detected")
        recorded = summary["estimator"]["calibration"]["fam_relative_estimate"]
        robot_bag = os.path.join(self.tmp, "unlike_robot.bag")
        self._filter(run, robot_bag, "topic in %r" % (ROBOT_TOPICS,))
        _, replayed = self._replay(robot_bag, run, "unlike_replay")
        self.assertEqual(replayed["wrench_source"], "hw/pmc/command (inverse FAM)")
        self.assertGreaterEqual(replayed["model_changes"], 1)
        for value, name in zip(replayed["theta"], ("mass", "ixx", "iyy", "izz")):
            print("unlike FSW's belief, robot-topic replay %s: %.9g (live %.9g)" % (name, value, recorded[name]))
            self.assertAlmostEqual(value / recorded[name], 1.0, delta=1e-3)
        # The trims matter: with another robot's (Bumble's for Queen's) the same bag replays off by more than the
        # replay's own tolerance (1e-3; 2.8e-3 measured on 2026-12-25: the centre of mass, learnt, takes up part of
        # a trim's torque; 1.2e-2 with the origin's velocity as the state).
        bumble = workspace.bringup_path("scenarios", "robots", "bumble_trims.config")
        mass = self._replay(robot_bag, run, "unlike_bumble", "--robot-config", bumble)[1]["theta"][0]
        print("the same bag with Bumble's trims: mass %.9g (%.2g off)" % (mass, abs(mass / recorded["mass"] - 1.0)))
        self.assertGreater(abs(mass / recorded["mass"] - 1.0), 1e-3)


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "replay_launch", ReplayLaunchTest)
