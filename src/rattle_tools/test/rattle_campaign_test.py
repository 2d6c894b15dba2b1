#!/usr/bin/python3
"""`rattle campaign` over one seed, deterministic and unpaced (the defaults): both modes run at once (each
its own master), every run reaches the goal without a collision, and the campaign folder holds the
per-run folders (summaries and bags, no per-run figures), campaign.json, comparison.md and the comparison
figures; `rattle plot` then draws a run's figures from its bag.
Bad input to both commands exits 2 and writes nothing."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import rostest

from rattle_tools import workspace

RATTLE = workspace.binary("rattle_tools", "rattle")  # the installed command (devel-space wrapper here)


class RattleCampaignTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_one_seed_both_modes_then_plot(self):
        out = os.path.join(self.tmp, "campaign")
        result = subprocess.run(
            [RATTLE, "campaign", "iss_default", "--seeds", "1", "--out", out],
            capture_output=True,
            text=True,
            timeout=300,
        )
        self.assertIn("real_time_factor max, deterministic", result.stdout)
        self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-3000:])
        with open(os.path.join(out, "campaign.json")) as f:
            campaign = json.load(f)
        for mode in ("informative", "non-informative"):
            stats = campaign["modes"][mode]
            self.assertEqual(stats["reached_without_collision"], 1, mode)
            self.assertEqual(stats["collisions"], 0, mode)
            self.assertTrue(os.path.isfile(os.path.join(out, mode, "seed_1", "run.bag")), mode)
            with open(os.path.join(out, mode, "seed_1", "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual(summary["info_aware"], mode == "informative")
            self.assertTrue(summary["deterministic"]["on"], mode)
            self.assertEqual(summary["deterministic"]["timeouts"], 0, mode)
            self.assertGreater(summary["real_time_factor"]["sim_loop"], 1.0, mode)
            for component in ("global_planner", "local_planner", "controller", "mrpi", "estimator"):
                self.assertIn(component, summary["timing_ms"], mode)
                self.assertGreater(summary["timing_ms"][component]["n"], 0, (mode, component))
        # The information weighting's effect, even on one seed: Ixx and Iyy are far better known.
        ratio = campaign["sigma_ratio_informative_over_non_informative"]
        self.assertLess(ratio["ixx"], 0.6)
        self.assertLess(ratio["iyy"], 0.6)
        for name in ("comparison.md", "campaign_information.png", "campaign_estimates.png", "campaign_sigma.png"):
            self.assertTrue(os.path.isfile(os.path.join(out, name)), name)
        self.assertFalse(os.path.exists(out + ".partial"))

        run = os.path.join(out, "informative", "seed_1")
        self.assertFalse(os.path.exists(os.path.join(run, "plans.png")))  # per-run figures: rattle plot
        plot = subprocess.run([RATTLE, "plot", run], capture_output=True, text=True, timeout=120)
        self.assertEqual(plot.returncode, 0, plot.stdout + plot.stderr)
        for name in ("trajectory.png", "estimates.png", "information.png", "tube.png", "plans.png", "timing.png"):
            self.assertTrue(os.path.isfile(os.path.join(run, name)), name)

    def test_bad_input_exits_2_and_writes_nothing(self):
        out = os.path.join(self.tmp, "c")
        for args, words in (
            (["campaign", "no_such_scenario", "--seeds", "1", "--out", out], ["not found"]),
            (["campaign", "iss_default", "--seeds", "0", "--out", out], ["--seeds"]),
            (["plot", os.path.join(self.tmp, "nothing_here")], ["no run.bag"]),
        ):
            result = subprocess.run([RATTLE] + args, capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
            for w in words:
                self.assertIn(w, result.stderr)
            self.assertFalse(os.path.exists(out))
            self.assertFalse(os.path.exists(out + ".partial"))


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "rattle_campaign", RattleCampaignTest)
