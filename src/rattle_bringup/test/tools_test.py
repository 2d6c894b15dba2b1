#!/usr/bin/python3
"""Unit tests of rattle_tools (no master): geometry against the C++ distance's shared cases, the
summary's clearance and timing, and the campaign comparison table."""
import os
import types
import unittest

import numpy as np
import rospkg
import yaml

from rattle_tools import campaign_table, geometry, summary

CASES = os.path.join(rospkg.RosPack().get_path("rattle_core"), "test", "data", "ellipsoid_distance_cases.yaml")


class Geometry(unittest.TestCase):
    def test_matches_the_cases_shared_with_cpp(self):
        with open(CASES) as f:
            cases = yaml.safe_load(f)["cases"]
        self.assertGreaterEqual(len(cases), 10)
        for c in cases:
            d = geometry.signed_distance([c["point"]], c["center"], c["semi_axes"])[0]
            self.assertAlmostEqual(d, c["distance"], delta=1e-6, msg=str(c))

    def test_sphere_clearance_takes_the_nearest_obstacle(self):
        obstacles = [{"center": [0, 0, 0], "semi_axes": [1, 1, 1]}, {"center": [5, 0, 0], "semi_axes": [1, 2, 3]}]
        inside = np.array([0.3, 0.2, 0.1])
        got = geometry.sphere_clearance([[2.5, 0, 0], inside], 0.25, obstacles)
        np.testing.assert_allclose(got, [1.25, np.linalg.norm(inside) - 1.0 - 0.25], atol=1e-9)


def _data(times, positions, obstacle_sets, diagnostics=None):
    return types.SimpleNamespace(pose_t=np.asarray(times, float), position=np.asarray(positions, float),
                                 obstacle_sets=obstacle_sets, diagnostics=diagnostics or {})


class Summary(unittest.TestCase):
    def test_clearance_uses_the_obstacles_in_force_at_each_time(self):
        wall = {"center": [1.0, 0, 0], "semi_axes": [0.1, 0.1, 0.1]}
        data = _data([0.0, 1.0, 2.0], [[0.5, 0, 0]] * 3, [(0.0, []), (1.5, [wall])])
        got = summary.clearances(data, {"robot": {"radius": 0.25}})
        self.assertTrue(np.isinf(got[0]) and np.isinf(got[1]))
        self.assertAlmostEqual(got[2], 0.5 - 0.1 - 0.25)

    def test_component_timing_reads_each_nodes_diagnostics(self):
        keys = {"solve_ms_n": 8, "solve_ms_p50": 180.0, "solve_ms_p95": 900.0, "solve_ms_max": 1100.0,
                "solve_ms_period": 12000.0, "solve_ms_missed": 0}
        status, prefix = summary.TIMED_COMPONENTS["local_planner"]
        keys = {k.replace("solve_ms", prefix): v for k, v in keys.items()}
        out = summary.component_timing(_data([], np.zeros((0, 3)), [], {status: keys}))
        self.assertEqual(out["local_planner"]["n"], 8)
        self.assertEqual(out["local_planner"]["p95"], 900.0)
        self.assertIsNone(out["controller"])


def _run(mode, seed, sigma_ixx, reached=True):
    truth = {"mass": 9.58, "ixx": 0.153, "iyy": 0.143, "izz": 0.162}
    est = dict(truth, ixx=truth["ixx"] * (1.001 if mode == "informative" else 1.1))
    return {"mode": mode, "seed": seed, "exit_code": 0 if reached else 1, "folder": "",
            "summary": {"reached_goal": reached, "collisions": 0, "min_clearance_m": 0.01, "time_to_goal_s": 80.0,
                        "global_replans": 1, "truth": truth, "estimate": est,
                        "sigma": {"mass": 0.01, "ixx": sigma_ixx, "iyy": sigma_ixx, "izz": sigma_ixx},
                        "timing_ms": {}, "missed_periods": {"controller": 1}}}


class CampaignTable(unittest.TestCase):
    def test_ratios_and_verdicts(self):
        runs = [_run("informative", 1, 1e-4), _run("informative", 2, 3e-4),
                _run("non-informative", 1, 1e-2), _run("non-informative", 2, 1e-2)]
        result = campaign_table.compare("iss_default", [1, 2], runs)
        self.assertAlmostEqual(result["sigma_ratio_informative_over_non_informative"]["ixx"], 0.02)
        self.assertTrue(result["inertia_sigma_ratio_within_target"])
        self.assertTrue(result["inertia_error_lower_when_informative"])
        self.assertTrue(result["all_reached_without_collision"])
        self.assertEqual(result["modes"]["informative"]["missed_periods"], {"controller": 2})
        table = campaign_table.markdown(result)
        self.assertIn("| reached goal, no collision | 2/2 | 2/2 |  |", table)

    def test_a_failed_run_fails_the_campaign(self):
        runs = [_run("informative", 1, 1e-4, reached=False), _run("non-informative", 1, 1e-2)]
        result = campaign_table.compare("iss_default", [1], runs)
        self.assertFalse(result["all_reached_without_collision"])
        self.assertIn("0/1", campaign_table.markdown(result))


if __name__ == "__main__":
    unittest.main()
