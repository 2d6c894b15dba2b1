#!/usr/bin/python3
"""`rattle faults` on two faults of the matrix, each injected from outside the nodes into the whole stack
(its own master, real nodelets, FSW's stand-ins, the bridge): the planner manager (MLP-like) SIGKILLed
mid-run, and a 2 s outage of gnc/ekf to RATTLE through the fault agent's relay. Each must end in the
documented way: the robot at rest with FSW's controller holding, a fault naming the cause, no collision,
detection within the matrix's bound."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from rattle_tools import workspace

RATTLE = workspace.binary("rattle_tools", "rattle")


class RattleFaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()
        cls.out = os.path.join(cls.tmp, "faults")
        cls.result = subprocess.run(
            [
                RATTLE,
                "faults",
                "iss_default",
                "--only",
                "kill_planner_manager,ekf_outage_2s",
                "--inject-at",
                "25",
                "--out",
                cls.out,
            ],
            capture_output=True,
            text=True,
            timeout=900,
        )
        path = os.path.join(cls.out, "faults.json")
        cls.rows = {}
        if os.path.isfile(path):
            with open(path) as f:
                cls.rows = {r["name"]: r for r in json.load(f)["faults"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def _row(self, name):
        self.assertIn(name, self.rows, self.result.stdout[-3000:] + self.result.stderr[-3000:])
        return self.rows[name]

    def _expect_safe_stop(self, row, cause):
        self.assertEqual(row["collisions"], 0, row)
        self.assertEqual(row["outcome"], "safe stop", row)
        self.assertTrue(row["passed"], row)
        self.assertLessEqual(row["final_speed_mps"], 0.01, row)
        self.assertTrue(row["fsw_holding_at_end"], row)
        self.assertIsNotNone(row["detection_s"], row)
        self.assertGreaterEqual(row["detection_s"], 0.0, row)
        self.assertLessEqual(row["detection_s"], row["detect_bound_s"], row)
        self.assertIn(cause, row["handed_back"] or "", row)
        self.assertGreater(row["min_clearance_m"], 0.0, row)

    def test_command_and_table(self):
        self.assertEqual(self.result.returncode, 0, self.result.stdout[-3000:] + self.result.stderr[-3000:])
        with open(os.path.join(self.out, "faults.md")) as f:
            table = f.read()
        self.assertIn("| kill_planner_manager |", table)
        self.assertIn("2 of 2 faults with the documented outcome; 0 collisions", table)

    def test_killed_planner_manager(self):
        row = self._row("kill_planner_manager")
        self.assertTrue(any("SIGKILL" in e["what"] and e.get("injected") for e in row["injection"]["events"]), row)
        self.assertAlmostEqual(row["injected_at_s"], 25.0, delta=0.5)
        self._expect_safe_stop(row, "heartbeat of RATTLE's 'coordinator' lost")

    def test_gnc_ekf_outage(self):
        row = self._row("ekf_outage_2s")
        relay = row["injection"]["relay"]
        # 2 s of 62.5 Hz gnc/ekf withheld (the simulator's 1 % drops aside), the rest passed on.
        self.assertGreater(relay["outage_dropped"], 100, relay)
        self.assertLess(relay["outage_dropped"], 130, relay)
        self.assertGreater(relay["out"], 1000, relay)
        self._expect_safe_stop(row, "gnc/ekf stale")


if __name__ == "__main__":
    unittest.main()
