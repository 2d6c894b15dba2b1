#!/usr/bin/python3
"""`rattle run` on bad input: a missing file, a malformed scenario, a start in collision and options that do
not go together each exit 2 with a message naming the problem and leave no (half-written) output folder."""
import os
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rostest

from rattle_tools import workspace

RATTLE = workspace.binary("rattle_tools", "rattle")  # the installed command (devel-space wrapper here)
BAD = os.path.join(rospkg.RosPack().get_path("rattle_core"), "test", "data", "bad_scenarios")


class RattleRunBadInputTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.out = os.path.join(self.tmp, "out")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _run(self, scenario, *extra):
        return subprocess.run(
            [RATTLE, "run", scenario, "--out", self.out, "--rtf", "5"] + list(extra),
            capture_output=True,
            text=True,
            timeout=60,
        )

    def _expect_refused(self, scenario, words, *extra):
        result = self._run(scenario, *extra)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        for w in words:
            self.assertIn(w, result.stderr)
        self.assertFalse(os.path.exists(self.out), "output folder written")
        self.assertFalse(os.path.exists(self.out + ".partial"), "staging folder left behind")

    def test_missing_file(self):
        self._expect_refused(os.path.join(self.tmp, "no_such_scenario.yaml"), ["not found"])

    def test_malformed_scenario(self):
        self._expect_refused(os.path.join(BAD, "unknown_key.yaml"), ["rattle: error:", "unknown"])

    def test_start_in_collision(self):
        self._expect_refused(os.path.join(BAD, "start_in_obstacle.yaml"), ["start.position", "collision"])

    def test_separate_managers_without_deterministic(self):
        self._expect_refused("iss_default", ["--separate-managers", "--deterministic"], "--separate-managers")


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "rattle_command", RattleRunBadInputTest)
