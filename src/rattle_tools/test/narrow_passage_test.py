#!/usr/bin/python3
"""A scenario whose only passage is narrower than the tube allows (test/scenarios/narrow_passage_refused.yaml:
iss_default's wall_a widened, the schema's navigation defaults) ends in a FAULT that names the passage and what
flying it needs, within 30 s of sim time after the hand-over, with the robot at rest and no collision; the
global planner never routes the robot into it (one clearance model: clearance_model.h)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from rattle_tools import missions, workspace

RATTLE = workspace.binary("rattle_tools", "rattle")
SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "narrow_passage_refused.yaml")


class NarrowPassageTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_refused_within_30_s_at_rest(self):
        out = os.path.join(self.tmp, "run")
        r = subprocess.run(
            [RATTLE, "run", SCENARIO, "--out", out, "--deterministic", "--one-process", "--no-figures"],
            capture_output=True,
            text=True,
            timeout=600,
        )
        self.assertNotEqual(r.returncode, 0, r.stdout[-3000:])  # the goal is not reached
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        reason = s["coordinator"]["reason"]
        print(reason)
        self.assertFalse(s["reached_goal"])
        self.assertEqual(s["collisions"], 0)
        self.assertIn("no route flyable with the current tube", reason)
        self.assertIn("beside the robot", reason)
        self.assertIn("flying needs", reason)
        granted, back = s["handover"]["rattle_in_control_at_s"], s["handover"]["handed_back_at_s"]
        self.assertIsNotNone(granted)
        self.assertIsNotNone(back)
        print("in control at %.3f s, refused and handed back at %.3f s" % (granted, back))
        self.assertLessEqual(back - granted, 30.0)
        speed = sum(v * v for v in s["final"]["velocity"]) ** 0.5
        print("final speed %.4f m/s" % speed)
        self.assertLess(speed, 0.01)
        # The check independent of the planner agrees: no route from where the robot stopped keeps what the
        # guarantee needs (the benchmark's rattle_tools.missions.classify).
        room = missions.refusal_room(out, SCENARIO, s)
        print("independent route check: %s" % room)
        self.assertEqual(missions.classify(s, None, room)[0], "refused", missions.classify(s, None, room)[1])


if __name__ == "__main__":
    unittest.main()
