#!/usr/bin/python3
"""Deterministic mode: the same scenario and seed run twice -- at real_time_factor 5 on a quiet machine, and
unpaced (--rtf max) with two CPU hogs running -- give the same run: the same estimate, sigma, minimum
clearance and time to goal in summary.json, no late input and no timed-out component, and the same bag
message for message (bag_compare: wall-clock fields and topics aside), every number within 1e-9 relative:
the controller's commands can differ in their last bits between runs (seen at 9e-14), which has not been
explained. In the layout campaigns use (--one-process: every message between components intraprocess,
in order). Each run has its own master; the scenario is the short hop of campaign_dask_test."""
import json
import multiprocessing
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rostest

from rattle_tools import bag_compare, workspace

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from campaign_dask_test import write_hop_scenario  # noqa: E402

RATTLE = workspace.binary("rattle_tools", "rattle")


def _hog():
    while True:
        pass


class Determinism(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.scenario = write_hop_scenario(self.tmp)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _run(self, name, rtf):
        out = os.path.join(self.tmp, name)
        result = subprocess.run(
            [
                RATTLE,
                "run",
                self.scenario,
                "--seed",
                "4",
                "--deterministic",
                "--one-process",
                "--rtf",
                rtf,
                "--no-figures",
                "--out",
                out,
            ],
            capture_output=True,
            text=True,
            timeout=400,
        )
        self.assertEqual(result.returncode, 0, result.stdout[-3000:] + result.stderr[-2000:])
        with open(os.path.join(out, "summary.json")) as f:
            return out, json.load(f)

    def test_same_seed_same_run_at_any_speed_and_load(self):
        quiet, a = self._run("quiet_rtf5", "5")
        hogs = [multiprocessing.Process(target=_hog, daemon=True) for _ in range(2)]
        for h in hogs:
            h.start()
        try:
            loaded, b = self._run("hogs_max", "max")
        finally:
            for h in hogs:
                h.terminate()
                h.join()
        for s in (a, b):
            self.assertTrue(s["deterministic"]["on"])
            self.assertEqual(s["deterministic"]["timeouts"], 0)
            self.assertEqual(s["deterministic"]["late_inputs"], 0)
            self.assertTrue(s["reached_goal"])
        self.assertEqual(a["real_time_factor"]["target"], 5.0)
        for key in (
            "estimate",
            "sigma",
            "min_clearance_m",
            "time_to_goal_s",
            "collisions",
            "local_plans",
            "global_replans",
            "distance_travelled_m",
            "final",
        ):
            self.assertEqual(a[key], b[key], key)
        worst = [0.0]
        diffs = bag_compare.compare(
            os.path.join(quiet, "run.bag"), os.path.join(loaded, "run.bag"), rel_tol=1e-9, worst=worst
        )
        self.assertEqual(diffs, [])
        print("bags: the same messages; largest relative difference %.3g" % worst[0])
        print(
            "real-time factor: %.1f (target 5), %.1f (unpaced, two CPU hogs)"
            % (a["real_time_factor"]["sim_loop"], b["real_time_factor"]["sim_loop"])
        )


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "determinism", Determinism, sys.argv)
