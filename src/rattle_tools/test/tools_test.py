#!/usr/bin/python3
"""Unit tests of rattle_tools (no master): geometry against the C++ distance's shared cases, the
summary's clearance and timing, and the campaign comparison table."""
import os
import socket
import subprocess
import time
import types
import unittest

import numpy as np
import rospkg
import yaml

from rattle_msgs.msg import Plan, Tube

from rattle_tools import (
    bag_data,
    bag_scan,
    campaign_stats,
    campaign_table,
    family,
    fault_matrix,
    faults_command,
    geometry,
    launcher,
    missions,
    plan_markers,
    route,
    summary,
    workspace,
)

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


class Route(unittest.TestCase):
    # A wall across a 1 x 3 x 1 box (limits on a 0.25 m robot's centre) with a 0.8 m opening: the best route
    # leaves (0.8 - 0.5) / 2 = 0.15 m beside the robot; the shortest route is the straight line through it;
    # closed, there is none.
    SCENE = {
        "bounds": {"min": [0, 0, 0], "max": [1.0, 3.0, 1.0]},
        "robot": {"radius": 0.25},
        "obstacles": [
            {"center": [-0.6, 1.5, 0.5], "semi_axes": [0.7, 0.05, 3.0]},  # x up to 0.1
            {"center": [1.6, 1.5, 0.5], "semi_axes": [0.7, 0.05, 3.0]},
        ],
    }  # x from 0.9

    def test_bottleneck_shortest_route_and_time(self):
        grid = route.Grid(self.SCENE, 0.02)
        start, goal = [0.5, 0.3, 0.5], [0.5, 2.7, 0.5]
        self.assertAlmostEqual(route.bottleneck(grid, start, goal), 0.15, delta=0.025)
        self.assertAlmostEqual(route.shortest(grid, start, goal, 0.03), 2.4, delta=0.01)
        closed = route.Grid(
            dict(
                self.SCENE,
                obstacles=self.SCENE["obstacles"] + [{"center": [0.5, 1.5, 0.5], "semi_axes": [0.45, 0.05, 3.0]}],
            ),
            0.02,
        )
        self.assertEqual(route.bottleneck(closed, start, goal), -np.inf)
        self.assertIsNone(route.shortest(closed, start, goal, 0.03))
        self.assertAlmostEqual(route.min_time(2.4, 0.005, 0.05), 2.4 / 0.05 + 0.05 / 0.005)
        self.assertAlmostEqual(route.min_time(0.1, 0.005, 0.05), 2.0 * np.sqrt(0.1 / 0.005))


class GeneralisationFamilies(unittest.TestCase):
    def test_the_generalisation_families_draw_what_they_say(self):
        folder = missions.families_folder()
        for name in missions.FAMILIES:
            fam = family.Family(os.path.join(folder, name + ".yaml"))
            text, _ = fam.draw(1)
            self.assertNotIn("nav", text, name)  # the schema's navigation defaults
            lo, hi = np.array(text["bounds"]["min"]), np.array(text["bounds"]["max"])
            start, goal = np.array(text["start"]["position"]), np.array(text["goal"]["position"])
            self.assertTrue(np.all(start >= lo) and np.all(start <= hi) and np.all(goal >= lo) and np.all(goal <= hi))
            walls = [o for o in text["obstacles"] if o["name"].startswith("wall_")]
            if name in ("passage", "slalom"):
                self.assertTrue(walls, name)
                axis = int(np.argmax(hi - lo))
                self.assertLess(start[axis], min(o["center"][axis] for o in walls), name)
                self.assertGreater(goal[axis], max(o["center"][axis] for o in walls), name)
            crew = [e for e in text["events"] if e["type"] == "add_obstacle"]
            for e in crew:  # never on the start or the goal
                d = [geometry.sphere_clearance([p], 0.25, [e["obstacle"]])[0] for p in (start, goal)]
                self.assertGreater(min(d), 0.0, name)

    def test_a_base_event_on_a_drawn_start_is_dropped(self):
        base = os.path.join(workspace_scenarios(), "iss_replan.yaml")
        with open(base) as f:
            events = yaml.safe_load(f)["events"]
        crew = next(e for e in events if e["type"] == "add_obstacle")
        spec = {
            "family": "t",
            "base": base,
            "seed": 3,
            "start_goal": {"min_distance": 0.5, "clearance": 0.05, "yaw": False},
        }
        path = os.path.join(self._tmp(), "f.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(spec, f)
        fam = family.Family(path)
        kept = dropped = 0
        for k in range(1, 40):
            text, _ = fam.draw(k)
            start, goal = np.array(text["start"]["position"]), np.array(text["goal"]["position"])
            on = min(geometry.sphere_clearance([p], 0.25 + 0.05, [crew["obstacle"]])[0] for p in (start, goal)) <= 0.0
            there = any(e.get("obstacle", {}).get("name") == crew["obstacle"]["name"] for e in text["events"])
            self.assertFalse(on and there, "draw %d keeps the crew on its start or goal" % k)
            kept += there
            dropped += not there
        self.assertGreater(kept, 0)
        self.assertGreater(dropped, 0)

    def _tmp(self):
        import tempfile

        d = tempfile.mkdtemp()
        self.addCleanup(lambda: __import__("shutil").rmtree(d, ignore_errors=True))
        return d


def workspace_scenarios():
    return os.path.join(rospkg.RosPack().get_path("rattle_bringup"), "scenarios")


class Missions(unittest.TestCase):
    def test_outcomes(self):
        goal = {"collisions": 0, "reached_goal": True}
        self.assertEqual(missions.classify(goal, {})[0], "goal")
        self.assertEqual(missions.classify(dict(goal, collisions=1), {})[0], "failed")
        refusal = {
            "collisions": 0,
            "reached_goal": False,
            "final": {"velocity": [0.001, 0, 0]},
            "faults": ["global planning failed: no route flyable with the current tube: ... flying needs 0.106 m"],
            "handover": {"rattle_in_control_at_s": 12.0, "handed_back_at_s": 20.0},
        }
        self.assertEqual(missions.classify(refusal, {"bottleneck_m": 0.09})[0], "refused")
        self.assertEqual(missions.classify(refusal, {"bottleneck_m": 0.12})[0], "failed")  # the route was there
        late = dict(refusal, handover={"rattle_in_control_at_s": 12.0, "handed_back_at_s": 42.5})
        self.assertEqual(missions.classify(late, {"bottleneck_m": 0.09})[0], "failed")  # not within 30 s
        moving = dict(refusal, final={"velocity": [0.03, 0, 0]})
        self.assertEqual(missions.classify(moving, {"bottleneck_m": 0.09})[0], "failed")  # not at rest
        # From where the robot stopped, as it saw the world: that decides, not the zero-error route.
        self.assertEqual(
            missions.classify(refusal, {"bottleneck_m": 0.12}, {"seen": 0.08, "truth": 0.09})[0], "refused"
        )
        self.assertEqual(missions.classify(refusal, {"bottleneck_m": 0.09}, {"seen": 0.11, "truth": 0.11})[0], "failed")
        self.assertEqual(missions.classify(None, {})[0], "failed")
        # Contact only from an obstacle that appeared on the robot: the draw's event, counted apart.
        appeared = dict(goal, reached_goal=False, collisions=1, collisions_by_appearance=1)
        self.assertEqual(missions.classify(appeared, {})[0], "invalid")
        self.assertEqual(missions.classify(dict(appeared, collisions=2), {})[0], "failed")


def _data(times, positions, obstacle_sets, diagnostics=None):
    return types.SimpleNamespace(
        pose_t=np.asarray(times, float),
        position=np.asarray(positions, float),
        obstacle_sets=obstacle_sets,
        diagnostics=diagnostics or {},
    )


class Summary(unittest.TestCase):
    def test_clearance_uses_the_obstacles_in_force_at_each_time(self):
        wall = {"center": [1.0, 0, 0], "semi_axes": [0.1, 0.1, 0.1]}
        data = _data([0.0, 1.0, 2.0], [[0.5, 0, 0]] * 3, [(0.0, []), (1.5, [wall])])
        got = summary.clearances(data, {"robot": {"radius": 0.25}})
        self.assertTrue(np.isinf(got[0]) and np.isinf(got[1]))
        self.assertAlmostEqual(got[2], 0.5 - 0.1 - 0.25)

    def test_tube_report_gives_the_robots_and_the_tubes_clearance_less_z(self):
        wall = {"center": [1.0, 0, 0], "semi_axes": [0.1, 0.1, 0.1]}
        t = np.array([0.0, 1.0, 2.0])
        data = _data(t, [[0.0, 0, 0], [0.56, 0, 0], [0.0, 0, 0]], [(0.0, [wall])])
        data.twist_t, data.velocity = t, np.zeros((3, 3))
        data.tube_state_t, data.tube_inside = t, np.ones(3, dtype=bool)
        data.tube_nominal = np.array([[0.0, 0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0, 0], [0.0, 0, 0, 0, 0, 0]])
        data.tube_t, data.tube_z_max = np.array([0.0]), np.array([[0.08, 0.01]])
        box = np.vstack([np.eye(6), -np.eye(6)])  # |e_i| <= 0.08 (position), 0.01 (velocity)
        data.tube_sets = [(0.0, box, np.array([0.08] * 3 + [0.01] * 3 + [0.08] * 3 + [0.01] * 3), True)]
        data.tube_excursions = data.tube_reinitialisations = 0
        data.tube_parts = [(0.0, {"bias": 0.07, "white": 0.001})]
        scenario = {"robot": {"radius": 0.25}}
        out = summary.tube_report(data, scenario, summary.clearances(data, scenario))
        self.assertEqual(out["true_error_inside_fraction"], 1.0)
        self.assertEqual(out["infeasible_ticks"], 0)
        self.assertEqual(
            out["z_position_parts_m"]["largest"], {"t": 0.0, "z_position_m": 0.08, "bias": 0.07, "white": 0.001}
        )
        # The wall's face is at x = 0.9; the robot is 0.06 m nearer it than the nominal, inside Z.
        self.assertAlmostEqual(out["min_clearance_minus_z_m"], (0.9 - 0.56 - 0.25) - 0.08)
        self.assertAlmostEqual(out["z_position_at_min_clearance_m"], 0.08)
        self.assertAlmostEqual(out["nominal_clearance_minus_z_m"], (0.9 - 0.5 - 0.25) - 0.08)

    def test_a_contact_that_began_as_an_obstacle_appeared_is_counted_as_the_events(self):
        crew = {"name": "crew", "center": [0.3, 0, 0], "semi_axes": [0.1, 0.1, 0.1]}
        wall = {"name": "wall", "center": [2.0, 0, 0], "semi_axes": [0.1, 0.1, 0.1]}
        # The crew appears at t = 1.5 on the robot (clear at 1.0, in contact at 2.0); later the robot drives
        # into the wall by itself (clear at 3.0, in contact at 4.0).
        data = _data(
            [0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
            [[0, 0, 0]] * 3 + [[1.4, 0, 0], [1.75, 0, 0], [1.75, 0, 0]],
            [(0.0, [wall]), (1.5, [wall, crew]), (2.5, [wall])],
        )
        clear = summary.clearances(data, {"robot": {"radius": 0.25}})
        in_contact = clear < 0.0
        self.assertEqual(list(in_contact), [False, False, True, False, True, True])
        self.assertEqual(summary.collisions_by_appearance(data, clear, in_contact, 0.25), 1)
        # The set changing just before the robot drives into the wall (the crew removed) is not the crew's.
        data.obstacle_sets[2] = (3.5, [wall])
        clear = summary.clearances(data, {"robot": {"radius": 0.25}})
        in_contact = clear < 0.0
        self.assertEqual(summary.collisions_by_appearance(data, clear, in_contact, 0.25), 1)

    def test_sigma_at_the_goal_is_the_last_estimate_by_then(self):
        data = types.SimpleNamespace(
            estimate_t=[1.0, 2.0, 3.0],
            sigma=np.array([[1.0, 0.1, 0.1, 0.1], [0.5, 0.05, 0.05, 0.05], [2.0, 0.2, 0.2, 0.2]]),
        )
        self.assertEqual(summary._sigma_at(data, 2.5)["ixx"], 0.05)  # a later re-inflation (a grasp) is not it
        self.assertEqual(summary._sigma_at(data, 2.0)["mass"], 0.5)
        self.assertIsNone(summary._sigma_at(data, 0.5))
        self.assertIsNone(summary._sigma_at(data, None))
        # the coordinator's time to the goal counts from its start; DONE's own stamp is the sim time to read at
        run = types.SimpleNamespace(
            statuses=[
                (0.0, "coordinator", 0, "", 0, 0),
                (12.3, "coordinator", 2, "", 0, 0),
                (112.7, "coordinator", 4, "", 0, 0),
            ],
            diagnostics={"rattle_planner/coordinator": {"time_to_goal_s": 100.4}},
            local_plans=[],
        )
        report = summary._coordinator_report(run)
        self.assertAlmostEqual(report["time_to_goal_s"], 100.4)
        self.assertAlmostEqual(report["done_at_s"], 112.7)
        # the benchmark judges the information effect there
        rows = {
            "runs": [
                {
                    "mode": m,
                    "seed": 1,
                    "summary": {
                        "collisions": 0,
                        "reached_goal": True,
                        "sigma": {"ixx": 9.0, "iyy": 9.0, "izz": 9.0},
                        "sigma_at_goal": {"ixx": s, "iyy": s, "izz": s},
                    },
                }
                for m, s in (("informative", 0.01), ("non-informative", 0.04))
            ]
        }
        self.assertAlmostEqual(missions.family_report(rows)["sigma_ratio"]["izz"], 0.25)

    def test_the_information_effect_is_judged_draw_by_draw_and_like_with_like(self):
        def run(mode, seed, s, done_at):
            return {
                "mode": mode,
                "seed": seed,
                "summary": {
                    "collisions": 0,
                    "reached_goal": True,
                    "coordinator": {"done_at_s": done_at},
                    "sigma_at_goal": {"ixx": s, "iyy": s, "izz": s},
                },
            }

        campaign = {
            "draws": {
                "1": {"payload": False},
                "2": {"payload": False},
                "3": {"payload": True, "grasps_s": [80.0]},
                "4": {"payload": True, "grasps_s": [50.0]},
            },
            "runs": [
                run("informative", 1, 0.01, 60.0),
                run("non-informative", 1, 0.04, 50.0),
                run("informative", 2, 0.02, 60.0),
                run("non-informative", 2, 0.02, 50.0),
                # the grasp at 80 s came before the informative run's end only: left out
                run("informative", 3, 9.0, 81.0),
                run("non-informative", 3, 0.001, 70.0),
                # both ended after the grasp at 50 s: compared
                run("informative", 4, 0.5, 90.0),
                run("non-informative", 4, 1.0, 70.0),
            ],
        }
        report = missions.family_report(campaign)
        self.assertEqual(report["sigma_pairs"], 3)
        self.assertEqual(report["sigma_pairs_left_out"], [3])
        self.assertAlmostEqual(report["sigma_ratio"]["izz"], (0.25 * 1.0 * 0.5) ** (1.0 / 3.0))
        # the ratio of the mean sigmas over every draw is still there, and is the few largest sigmas' statistic
        self.assertAlmostEqual(
            report["sigma_ratio_all_draws"]["izz"], (0.01 + 0.02 + 9.0 + 0.5) / (0.04 + 0.02 + 0.001 + 1.0)
        )

    def test_leaving_the_bounds_is_measured(self):
        data = _data([0.0, 1.0, 2.0], [[0.5, 0.5, 0.5], [0.5, 0.5, -0.2], [0.5, 1.3, 0.5]], [])
        got = summary.bounds_excursion(data, {"bounds": {"min": [0, 0, 0], "max": [1, 1, 1]}})
        np.testing.assert_allclose(got, [0.0, 0.2, 0.3])

    def test_learning_times_and_per_parameter_nees_against_the_truth_in_force(self):
        # The mass reaches 1 % at t = 2 and keeps it; Ixx leaves 3 % again at the end (not learned); a grasp at
        # t = 3 moves the truth, which the learning time follows.
        scenario = {
            "robot": {"truth": {"mass": 10.0, "inertia": [0.1, 0.1, 0.1]}},
            "events": [{"t": 3.0, "type": "attach_payload", "mass": 0.0, "inertia": [0.0, 0.0, 0.1]}],
        }
        data = types.SimpleNamespace(
            estimate_t=[0.0, 1.0, 2.0, 3.0, 4.0],
            theta=[
                [12.0, 0.2, 0.1, 0.1],
                [10.5, 0.1, 0.1, 0.1],
                [10.05, 0.1, 0.1, 0.1],
                [10.05, 0.1, 0.1, 0.1],
                [10.0, 0.2, 0.1, 0.2],
            ],
            sigma=[[1.0, 0.1, 0.01, 0.01]] * 5,
        )
        got = summary.learning_times(data, scenario, handover_at=1.5)
        self.assertEqual(got["mass"], {"from_start_s": 2.0, "from_handover_s": 0.5})
        self.assertIsNone(got["ixx"]["from_start_s"])
        self.assertEqual(got["iyy"]["from_start_s"], 0.0)
        self.assertEqual(got["izz"]["from_start_s"], 4.0)  # 0.1 against 0.2 at t = 3 after the grasp
        nees = summary.nees_per_parameter(data, scenario)  # t = 0, 1, 2 (t >= 3 is within 10 s of the grasp)
        self.assertAlmostEqual(nees["mass"], (4.0 + 0.25 + 0.0025) / 3)
        self.assertAlmostEqual(nees["ixx"], 1.0 / 3)
        # As the robot arrived at t = 3.5: the estimate of t = 3 against the truth after the grasp.
        arrived = summary.at_goal(data, scenario, 3.5)
        self.assertEqual(arrived["t_s"], 3.0)
        self.assertAlmostEqual(arrived["relative_error"]["mass"], 0.005)
        self.assertAlmostEqual(arrived["relative_error"]["izz"], 0.5)
        self.assertEqual(arrived["learned"], {"mass": True, "ixx": True, "iyy": True, "izz": False})
        self.assertIsNone(summary.at_goal(data, scenario, None))  # never arrived

    def test_component_timing_reads_each_nodes_diagnostics(self):
        keys = {
            "solve_ms_n": 8,
            "solve_ms_p50": 180.0,
            "solve_ms_p95": 900.0,
            "solve_ms_max": 1100.0,
            "solve_ms_period": 12000.0,
            "solve_ms_missed": 0,
        }
        status, prefix = summary.TIMED_COMPONENTS["local_planner"]
        keys = {k.replace("solve_ms", prefix): v for k, v in keys.items()}
        out = summary.component_timing(_data([], np.zeros((0, 3)), [], {status: keys}))
        self.assertEqual(out["local_planner"]["n"], 8)
        self.assertEqual(out["local_planner"]["p95"], 900.0)
        self.assertIsNone(out["controller"])


def _two_seeds(informative_sigma_ixx, plain_sigma_ixx):
    """Seeds 1 and 2 in both modes, each run with its own sigma (_run's sigma_ixx)."""
    return [_run("informative", s, x) for s, x in zip((1, 2), informative_sigma_ixx)] + [
        _run("non-informative", s, x) for s, x in zip((1, 2), plain_sigma_ixx)
    ]


def _run(mode, seed, sigma_ixx, reached=True):
    truth = {"mass": 9.58, "ixx": 0.153, "iyy": 0.143, "izz": 0.162}
    est = dict(truth, ixx=truth["ixx"] * (1.001 if mode == "informative" else 1.1))
    return {
        "mode": mode,
        "seed": seed,
        "exit_code": 0 if reached else 1,
        "folder": "",
        "summary": {
            "reached_goal": reached,
            "collisions": 0,
            "min_clearance_m": 0.01,
            "time_to_goal_s": 80.0,
            "global_replans": 1,
            "global_retries": seed,
            "local_retries": 2 * seed,
            "local_fallbacks": seed,
            "local_time_limit_fallbacks": seed - 1,
            "truth": truth,
            "estimate": est,
            "sigma": {"mass": 0.01, "ixx": sigma_ixx, "iyy": sigma_ixx, "izz": sigma_ixx},
            "timing_ms": {"local_planner": {"n": 6, "p50": 40.0, "p95": 90.0 * seed}},
            "missed_periods": {"controller": 1},
        },
    }


class CampaignTable(unittest.TestCase):
    def test_ratios_and_verdicts(self):
        runs = _two_seeds((1e-4, 3e-4), (1e-2, 1e-2))
        result = campaign_table.compare("iss_default", [1, 2], runs)
        self.assertAlmostEqual(result["sigma_ratio_informative_over_non_informative"]["ixx"], 0.02)
        self.assertTrue(result["inertia_sigma_ratio_within_target"])
        self.assertTrue(result["inertia_error_lower_when_informative"])
        self.assertTrue(result["all_reached_without_collision"])
        self.assertEqual(result["modes"]["informative"]["missed_periods"], {"controller": 2})
        table = campaign_table.markdown(result)
        self.assertIn("| reached goal, no collision | 2/2 | 2/2 |  |", table)
        self.assertIn("| global plan retries (total) | 3 | 3 |  |", table)
        self.assertIn("| local plan retries (total) | 6 | 6 |  |", table)
        self.assertIn("| local plan fallbacks (total; time limit) | 3; 1 | 3; 1 |  |", table)
        self.assertIn("| local planner p95, worst run [ms] | 180 | 180 |  |", table)

    def test_learning_times_and_nees_per_parameter(self):
        runs = _two_seeds((1e-4, 3e-4), (1e-2, 1e-2))
        for r, (handover, start, nees) in zip(
            runs, ((2.0, 14.0, 0.5), (4.0, 16.0, 1.5), (None, None, 3.0), (8.0, 20.0, 5.0))
        ):
            r["summary"]["estimator"] = {
                "learned": {"mass": {"from_handover_s": handover, "from_start_s": start}},
                "nees_per_parameter": {"mass": nees, "ixx": 1.0},
            }
        runs[0]["summary"]["estimator"]["at_goal"] = {"learned": {"mass": True, "ixx": True, "iyy": True, "izz": True}}
        runs[1]["summary"]["estimator"]["at_goal"] = {"learned": {"mass": False, "ixx": True, "iyy": True, "izz": True}}
        table = campaign_table.markdown(campaign_table.compare("iss_default", [1, 2], runs))
        self.assertIn("| mass learned (1 %) at the goal, runs that arrived | 1/2 | - |  |", table)
        self.assertIn("| all learned (mass 1 %, inertias 3 %) at the goal, runs that arrived | 1/2 | - |  |", table)
        self.assertIn("| mass learned (1 %), median from hand-over [s] | 3.0 in 2/2 | 8.0 in 1/2 |  |", table)
        self.assertIn("| mass learned (1 %), median from the start [s] | 15.0 in 2/2 | 20.0 in 1/2 |  |", table)
        self.assertIn("| mass NEES, time-averaged (mean over runs; 1 when consistent) | 1.00 | 4.00 |  |", table)

    def test_sigma_ratio_relative_to_the_fams_thrust_model(self):
        # A calibrated run's sigma holds the thrust scale's spread, common to both modes; the FAM-relative ratio
        # leaves it out (an uncalibrated run's sigma is already relative to the FAM's model).
        runs = _two_seeds((1e-3, 1e-3), (2e-3, 2e-3))
        for r, fam in zip(runs, (1e-4, None, 1e-3, None)):
            if fam is not None:
                calibration = {"fam_relative_sigma": {"mass": 0.01, "ixx": fam, "iyy": fam, "izz": fam}}
                r["summary"]["estimator"] = {"calibration": calibration, "relative_to": summary.RELATIVE_TO_CALIBRATED}
        result = campaign_table.compare("iss_default", [1, 2], runs)
        self.assertAlmostEqual(result["sigma_ratio_informative_over_non_informative"]["ixx"], 0.5)
        interval = result["sigma_ratio_fam_relative_intervals"]["ixx"]
        self.assertAlmostEqual(
            interval["ratio"], (1e-4 + 1e-3) / (1e-3 + 2e-3)
        )  # the ratio of the means over the seeds
        self.assertIn("sigma ratio ixx relative to the FAM's thrust model", campaign_table.markdown(result))

    def test_a_failed_run_fails_the_campaign(self):
        runs = [_run("informative", 1, 1e-4, reached=False), _run("non-informative", 1, 1e-2)]
        result = campaign_table.compare("iss_default", [1], runs)
        self.assertFalse(result["all_reached_without_collision"])
        self.assertIn("0/1", campaign_table.markdown(result))


class Topics(unittest.TestCase):
    def test_every_name_of_topics_h_is_read_and_the_launch_files_use_only_those(self):
        import glob
        import re

        from rattle_tools import topics, workspace

        with open(topics.header_path()) as f:
            text = f.read()
        self.assertEqual(len(topics.NAMES), text.count("constexpr char"))  # none missed (split lines too)
        self.assertEqual(topics.GNC_EKF, "gnc/ekf")
        self.assertEqual(topics.MOB_SET_FLIGHT_MODE, "mob/set_flight_mode")  # clang-format split its line
        self.assertEqual(topics.python_name("kHwPmcCommand"), "HW_PMC_COMMAND")
        names = set(topics.NAMES.values())
        launch = glob.glob(workspace.bringup_path("launch", "*.launch"))
        launch += glob.glob(os.path.join(workspace.package_dir("astrobee_sim_lite"), "launch", "*.launch"))
        used = set()
        for path in launch:
            with open(path) as f:
                used.update(re.findall(r'"((?:gnc|hw|mob|loc|rattle|sim)/[a-z_/]+)"', f.read()))
        used = {u for u in used if not u.startswith("rattle/fault/")}  # the fault agent's relay outputs
        self.assertTrue(used)
        self.assertEqual(used - names, set())


class RunScenarioCopy(unittest.TestCase):
    def test_a_relative_robot_config_is_made_absolute_and_the_rest_kept(self):
        import tempfile
        from rattle_tools import report

        with tempfile.TemporaryDirectory() as tmp:
            source = os.path.join(tmp, "scenes", "s.yaml")
            os.makedirs(os.path.dirname(source))
            with open(source, "w") as f:
                f.write(
                    "# a comment kept\nname: s\nfsw:\n  robot_config: ../robots/q.config   # trims\nactuator: fam\n"
                )
            report.copy_scenario(source, os.path.join(tmp, "copy.yaml"))
            with open(os.path.join(tmp, "copy.yaml")) as f:
                text = f.read()
            self.assertIn("# a comment kept", text)
            self.assertIn("robot_config: %s   # trims" % os.path.join(tmp, "robots", "q.config"), text)
            self.assertEqual(yaml.safe_load(text)["actuator"], "fam")
            with open(source, "w") as f:
                f.write("name: s\nactuator: fam\n")
            report.copy_scenario(source, os.path.join(tmp, "copy.yaml"))
            with open(os.path.join(tmp, "copy.yaml")) as f:
                self.assertEqual(f.read(), "name: s\nactuator: fam\n")


class CampaignStats(unittest.TestCase):
    def test_wilson_matches_the_published_interval(self):
        # Newcombe (1998), case 1: 81 of 263 -> 0.2553 to 0.3662; and 0 of 10 -> [0, 0.2775].
        w = campaign_stats.wilson(81, 263)
        self.assertAlmostEqual(w["ci95"][0], 0.2553, places=4)
        self.assertAlmostEqual(w["ci95"][1], 0.3662, places=4)
        self.assertEqual(campaign_stats.wilson(0, 10)["ci95"][0], 0.0)
        self.assertAlmostEqual(campaign_stats.wilson(0, 10)["ci95"][1], 0.2775, places=4)
        self.assertIsNone(campaign_stats.wilson(0, 0))

    def test_bootstrap_interval_covers_the_mean_and_narrows_with_more_runs(self):
        rng = np.random.default_rng(3)
        few, many = rng.normal(5.0, 1.0, 10), rng.normal(5.0, 1.0, 400)
        a, b = campaign_stats.mean_interval(few), campaign_stats.mean_interval(list(many) + [None, float("nan")])
        self.assertEqual(b["n"], 400)
        for s in (a, b):
            self.assertLess(s["ci95"][0], s["mean"])
            self.assertGreater(s["ci95"][1], s["mean"])
        self.assertLess(b["ci95"][1] - b["ci95"][0], 0.5 * (a["ci95"][1] - a["ci95"][0]))
        # ~ 2 x 1.96 sigma / sqrt(n) for the mean of 400 unit-variance draws
        self.assertAlmostEqual(b["ci95"][1] - b["ci95"][0], 2 * 1.96 / 20.0, delta=0.03)
        self.assertEqual(campaign_stats.mean_interval(few), a)  # seeded: reproducible
        self.assertIsNone(campaign_stats.mean_interval([None]))
        self.assertIsNone(campaign_stats.mean_interval([1.0])["ci95"])

    def test_paired_differences_and_ratio_resample_seeds_together(self):
        info = {1: 1.0, 2: 2.0, 3: 3.0, 4: None}
        plain = {1: 2.0, 2: 4.0, 3: 6.0, 4: 1.0}
        d = campaign_stats.paired([1, 2, 3, 4], info, plain)
        self.assertEqual(d["n"], 3)
        self.assertEqual(d["per_seed"], {"1": -1.0, "2": -2.0, "3": -3.0})
        self.assertAlmostEqual(d["mean"], -2.0)
        r = campaign_stats.ratio_interval([(info[s], plain[s]) for s in (1, 2, 3)])
        self.assertAlmostEqual(r["ratio"], 0.5)
        self.assertAlmostEqual(r["ci95"][0], 0.5)  # every pair has ratio 0.5: so has every resample
        self.assertAlmostEqual(r["ci95"][1], 0.5)

    def test_campaign_table_carries_the_intervals(self):
        runs = (
            [_run("informative", s, 1e-4 * s) for s in (1, 2, 3)]
            + [_run("non-informative", s, 1e-2) for s in (1, 2, 3)]
            + [{"mode": "informative", "seed": 4, "exit_code": 1, "summary": None}]
        )
        result = campaign_table.compare("iss_default", [1, 2, 3, 4], runs)
        success = result["modes"]["informative"]["intervals"]["success_rate"]
        self.assertEqual((success["k"], success["n"]), (3, 4))  # the run that did not complete is a failure
        self.assertAlmostEqual(result["paired_differences"]["sigma_ixx"]["mean"], 2e-4 - 1e-2)
        self.assertAlmostEqual(result["sigma_ratio_intervals"]["ixx"]["ratio"], 0.02)
        table = campaign_table.markdown(result)
        self.assertIn("## 95 % intervals", table)
        self.assertIn("| success rate (reached, no collision) | 0.75 [", table)


class Families(unittest.TestCase):
    def setUp(self):
        import tempfile

        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        import shutil

        shutil.rmtree(self.tmp, ignore_errors=True)

    def _family(self, **extra):
        from rattle_tools import scenario

        with open(scenario.resolve("iss_family")) as f:
            spec = yaml.safe_load(f)
        spec.update(extra)
        path = os.path.join(self.tmp, "fam.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(spec, f)
        return path, spec

    def test_draws_are_valid_reproducible_and_inside_the_ranges(self):
        from rattle_tools import scenario

        path, spec = self._family()
        fam = family.Family(path)
        a, _ = fam.draw(7)
        b, _ = family.Family(path).draw(7)
        self.assertEqual(a, b)  # the same draw from a fresh family object
        self.assertNotEqual(fam.draw(8)[0], a)
        payloads = astronauts = 0
        for k in range(1, 41):
            out, attempts = fam.write(k, self.tmp)
            s = scenario.load(out)  # the validator accepts it (start and goal free and inside the bounds)
            self.assertEqual(s["name"], "iss_family_draw_%d" % k)
            truth = s["robot"]["truth"]
            self.assertTrue(spec["truth"]["mass"][0] <= truth["mass"] <= spec["truth"]["mass"][1])
            for i in range(3):
                self.assertTrue(
                    spec["truth"]["inertia"]["min"][i] - 1e-9
                    <= truth["inertia"][i]
                    <= spec["truth"]["inertia"]["max"][i] + 1e-9
                )
            # FSW is configured with the drawn centre of mass (no com_error in the family)
            self.assertEqual(s["fsw"]["inertia"]["com_offset"], truth["com_offset"])
            self.assertTrue(all(abs(c) <= spec["truth"]["com_offset"] for c in truth["com_offset"]))
            drawn = [o for o in s["obstacles"]]
            self.assertLessEqual(len(drawn), spec["obstacles"]["count"][1])
            start, goal = np.array(s["start"]["position"]), np.array(s["goal"]["position"])
            self.assertGreaterEqual(np.linalg.norm(goal - start), spec["start_goal"]["min_distance"])
            kinds = [e["type"] for e in s["events"]]
            payloads += "attach_payload" in kinds
            astronauts += "add_obstacle" in kinds
        # 40 draws at probability 0.25: both kinds of event occur, neither every time
        self.assertTrue(0 < payloads < 40 and 0 < astronauts < 40, (payloads, astronauts))

    def test_com_error_makes_fsw_belief_wrong_within_its_bound(self):
        from rattle_tools import scenario

        path, spec = self._family(truth={"mass": [8.0, 12.0], "com_offset": 0.005, "com_error": 0.003})
        errors = []
        for k in range(1, 11):
            s = scenario.load(family.Family(path).write(k, self.tmp)[0])
            err = np.array(s["fsw"]["inertia"]["com_offset"]) - np.array(s["robot"]["truth"]["com_offset"])
            self.assertTrue(np.all(np.abs(err) <= 0.003 + 1e-5), err)
            errors.append(np.linalg.norm(err))
        self.assertGreater(min(errors), 0.0)  # every draw's belief is off

    def test_bad_family_files_name_the_problem(self):
        from rattle_tools.workspace import InputError

        for extra, words in (
            ({"obstacles": {"count": [3, 1], "semi_axes": {"min": [0.1] * 3, "max": [0.2] * 3}}}, "obstacles"),
            ({"truth": {"mass": [5.0]}}, "mass"),
            ({"truth": {"com_offset": -0.01}}, "com_offset"),
            ({"truth": {"com_error": 0.002}}, "com_error"),
            ({"payload": {"probability": 1.5, "t": [1, 2], "mass": [1, 2]}}, "probability"),
            ({"colour": "red"}, "colour"),
        ):
            path, _ = self._family(**extra)
            with self.assertRaises(InputError) as ctx:
                family.Family(path)
            self.assertIn(words, str(ctx.exception))
        self.assertTrue(family.is_family(self._family()[0]))
        self.assertFalse(family.is_family(os.path.join(os.path.dirname(CASES), "ellipsoid_distance_cases.yaml")))


def _plan(positions, dim=13):
    p = Plan()
    p.state_dim = dim
    p.times = [0.3 * i for i in range(len(positions))]
    for x in positions:
        p.states += list(x) + [0.0] * (dim - 3)
    return p


class FaultJudgement(unittest.TestCase):
    FAULT = {"name": "x", "expect": "goal or safe stop", "detect_s": 2.0}

    @staticmethod
    def _summary(reached=False, collisions=0, speed=0.0, final_phase=6):
        return {
            "reached_goal": reached,
            "collisions": collisions,
            "final": {"velocity": [speed, 0.0, 0.0]},
            "handover": {"final_phase": final_phase},
        }

    @staticmethod
    def _data(statuses=(), heartbeats=(), handovers=()):
        return types.SimpleNamespace(
            statuses=list(statuses), heartbeat_faults=list(heartbeats), handovers=list(handovers)
        )

    def test_safe_stop_needs_rest_fsw_and_a_report_in_time(self):
        handed_back = [(45.4, 6, False, "RATTLE's controller faulted: gnc/ekf stale")]
        data = self._data(
            statuses=[
                (44.0, "coordinator", 2, "tracking", 0, 0),
                (45.6, "coordinator", 5, "control handed back", 0, 1),
            ],
            heartbeats=[(45.3, "control", [(202, "gnc/ekf stale")]), (46.3, "control", [(202, "again")])],
            handovers=handed_back,
        )
        r = faults_command.judge(self.FAULT, self._summary(), data, 45.0)
        self.assertEqual(r["outcome"], "safe stop")
        self.assertTrue(r["passed"])
        self.assertAlmostEqual(r["detection_s"], 0.3)
        self.assertEqual(len(r["reports"]), 3)  # each heartbeat fault once, the coordinator, the hand-back
        # Detected too late, still moving, FSW not holding, nothing reported, or a collision: not as documented.
        late = self._data(
            heartbeats=[(48.0, "control", [(202, "late")])],
            handovers=[(48.5, 6, False, "RATTLE's controller faulted: late")],
        )
        self.assertFalse(faults_command.judge(self.FAULT, self._summary(), late, 45.0)["passed"])
        for summary_, data_ in (
            (self._summary(speed=0.02), data),
            (self._summary(final_phase=5), data),
            (self._summary(), self._data()),
            (self._summary(collisions=1), data),
        ):
            r = faults_command.judge(self.FAULT, summary_, data_, 45.0)
            self.assertEqual(r["outcome"], "FAILED", (summary_, r))
            self.assertFalse(r["passed"])
        # Reports from before the injection do not count, nor does a fault raised before it and still
        # carried by later heartbeats; a hand-back before the injection fails the run.
        early = self._data(
            heartbeats=[(10.0, "control", [(202, "old")]), (50.0, "control", [(202, "old")])], handovers=[]
        )
        self.assertEqual(faults_command.judge(self.FAULT, self._summary(), early, 45.0)["outcome"], "FAILED")
        spurious = self._data(
            heartbeats=[(46.0, "control", [(202, "x")])],
            handovers=[(33.0, 6, False, "RATTLE's gnc/ctl/command stale (last 1.05 s ago)")],
        )
        r = faults_command.judge(self.FAULT, self._summary(), spurious, 45.0)
        self.assertEqual(r["outcome"], "FAILED")
        self.assertIsNone(r["detection_s"])
        self.assertIn("BEFORE the injection", r["reports"][0]["what"])

    def test_goal_only_faults_fail_on_a_safe_stop(self):
        data = self._data(handovers=[(50.0, 6, False, "heartbeat of RATTLE's 'coordinator' lost")])
        r = faults_command.judge(dict(self.FAULT, expect="goal"), self._summary(), data, 45.0)
        self.assertEqual(r["outcome"], "safe stop")
        self.assertFalse(r["passed"])
        ok = faults_command.judge(dict(self.FAULT, expect="goal"), self._summary(reached=True), self._data(), None)
        self.assertEqual(ok["outcome"], "goal")
        self.assertTrue(ok["passed"])
        self.assertIsNone(ok["detection_s"])
        # A normal finish's hand-back is not a fault report.
        finished = self._data(handovers=[(150.0, 6, False, "RATTLE finished: goal reached")])
        self.assertEqual(faults_command.judge(self.FAULT, self._summary(), finished, 0.0)["reports"], [])

    def test_matrix_names_are_unique_and_injections_move_with_the_time(self):
        names = [f["name"] for f in fault_matrix.matrix()]
        self.assertEqual(len(names), len(set(names)))
        late = {f["name"]: f for f in fault_matrix.matrix(60.0)}
        self.assertEqual(late["kill_planner_manager"]["agent"]["kill"]["at"], 60.0)
        self.assertEqual(late["ekf_outage_2s"]["agent"]["relay"]["outage_start"], 60.0)
        self.assertEqual(late["payload_10kg"]["events"][0]["t"], 60.0)
        with self.assertRaises(KeyError):
            fault_matrix.by_name(["no_such_fault"])


class Launcher(unittest.TestCase):
    def test_what_outlives_the_launch_is_ended(self):
        # A "roslaunch" that exits and leaves two children behind in its process group.
        proc = subprocess.Popen(["sh", "-c", "sleep 300 & sleep 300 & exit 0"], start_new_session=True)
        proc.wait()
        self.assertTrue(launcher._group_alive(proc.pid))
        start = time.monotonic()
        launcher._reap_group(proc.pid)
        self.assertFalse(launcher._group_alive(proc.pid))
        self.assertLess(time.monotonic() - start, 10.0)

    def test_what_left_the_launch_in_its_own_session_is_ended(self):
        # As roslaunch starts its master and nodes: each in a session of its own (not in the launch's group).
        env = dict(os.environ, **{launcher._MARK: "test-%d" % os.getpid()})
        proc = subprocess.Popen(["setsid", "sh", "-c", "sleep 300 & exec sleep 300"], env=env)
        deadline = time.monotonic() + 5.0
        while len(launcher._marked("test-%d" % os.getpid())) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertEqual(len(launcher._marked("test-%d" % os.getpid())), 2)
        self.assertEqual(launcher._marked("another-launch"), [])
        launcher._reap_marked("test-%d" % os.getpid())
        proc.wait(timeout=5)
        deadline = time.monotonic() + 5.0
        while launcher._marked("test-%d" % os.getpid()) and time.monotonic() < deadline:
            time.sleep(0.05)  # the orphaned sleep: its zombie is reaped by init
        self.assertEqual(launcher._marked("test-%d" % os.getpid()), [])


class FreePort(unittest.TestCase):
    def test_a_private_masters_port_is_free_and_below_the_ephemeral_range(self):
        low, _ = workspace._ephemeral_range()
        ports = {workspace.free_port() for _ in range(20)}
        for port in ports:
            self.assertLess(port, low)
            with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
                s.bind(("127.0.0.1", port))  # free when handed out
        self.assertGreater(len(ports), 1)  # drawn, not one fixed port every run shares


class BagScan(unittest.TestCase):
    """bag_scan against rosbag's reader on bags rosbag wrote as a recorder does (each connection in time
    order): connections in the chunks, several chunks, two publishers of one topic, equal times."""

    def _bag(self, compression):
        import rosbag
        import rospy
        from std_msgs.msg import Float64, String

        path = "/tmp/rattle_bag_scan_test_%d_%s.bag" % (os.getpid(), compression)
        self.addCleanup(lambda: os.path.exists(path) and os.remove(path))

        def header(callerid, msg_type):
            return {
                "topic": "/robot/rattle/status",
                "type": msg_type._type,
                "md5sum": msg_type._md5sum,
                "message_definition": msg_type._full_text,
                "callerid": callerid,
            }

        with rosbag.Bag(path, "w", compression=compression, chunk_threshold=4096) as bag:
            for i in range(600):
                t = rospy.Time(1, 0) + rospy.Duration(0.016 * (i // 2))  # pairs of equal times
                bag.write("/robot/gnc/ekf_like", Float64(data=0.5 * i), t)
                if i % 50 == 0:
                    bag.write(
                        "/robot/rattle/status",
                        String(data="s%d" % i),
                        t,
                        connection_header=header("/planner" if i % 100 == 0 else "/control", String),
                    )
                    bag.write("/other", String(data="not read"), t)
        return path

    def test_same_messages_and_order_as_rosbag(self):
        import rosbag

        path = self._bag("none")
        counts, got = bag_scan.read(path, ("gnc/ekf_like", "rattle/status"))
        with rosbag.Bag(path) as bag:
            want = [(t, m) for t, m, _ in bag.read_messages(topics=["/robot/gnc/ekf_like", "/robot/rattle/status"])]
            info = bag.get_type_and_topic_info().topics
        self.assertEqual(counts, {name: t.message_count for name, t in info.items()})
        self.assertEqual(len(got), 612)
        self.assertEqual([(t, m.data) for t, m in got], [(t, m.data) for t, m in want])

    def test_compressed_bag_is_left_to_rosbag(self):
        with self.assertRaises(bag_scan.Unsupported):
            bag_scan.read(self._bag("bz2"), ("rattle/status",))


class BagDataBulk(unittest.TestCase):
    """The run report's bulk decoding of the per-update topics equals message-by-message deserialization,
    and messages that are not all alike (a frame_id of another length) fall back to it."""

    def _bag(self, frames):
        import rosbag
        import rospy
        from geometry_msgs.msg import PoseStamped, WrenchStamped

        path = "/tmp/rattle_bag_bulk_test_%d_%d.bag" % (os.getpid(), len(set(frames)))
        self.addCleanup(lambda: os.path.exists(path) and os.remove(path))
        with rosbag.Bag(path, "w") as bag:
            for i, frame in enumerate(frames):
                t = rospy.Time(1, 0) + rospy.Duration(0.016 * i)
                pose = PoseStamped()
                pose.header.stamp, pose.header.frame_id = t, frame
                pose.pose.position.x, pose.pose.orientation.w = 0.01 * i, 1.0
                pose.pose.orientation.z = float("nan") if i == 3 else 0.0
                bag.write("/loc/truth/pose", pose, t)
                wrench = WrenchStamped()
                wrench.header.stamp, wrench.header.frame_id = t, "body"
                wrench.wrench.force.y, wrench.wrench.torque.z = -0.5 * i, 1e-3 * i
                bag.write("/sim/applied_wrench", wrench, t)
        return path

    def _same(self, path):
        bulk, one_by_one = bag_data.read(path), bag_data._read(path, bulk=False)
        for name in ("pose_t", "position", "orientation", "wrench_t", "wrench"):
            np.testing.assert_array_equal(getattr(bulk, name), getattr(one_by_one, name), err_msg=name)
        self.assertEqual(bulk.non_finite, one_by_one.non_finite)
        return bulk

    def test_bulk_equals_one_by_one(self):
        data = self._same(self._bag(["world"] * 50))
        self.assertEqual(data.position.shape, (50, 3))
        self.assertEqual(data.non_finite, 1)  # the NaN orientation
        self.assertAlmostEqual(data.wrench[7, 1], -3.5)

    def test_messages_of_other_lengths_are_read_one_by_one(self):
        with self.assertRaises(bag_data._NotAlike):
            bag_data._read(self._bag(["world"] * 10 + ["w"] * 10), bulk=True)
        data = self._same(self._bag(["world"] * 10 + ["w"] * 10))
        self.assertEqual(len(data.pose_t), 20)


class PlanMarkers(unittest.TestCase):
    def test_every_global_plan_newest_opaque(self):
        plans = [_plan([[0, 0, 0], [1, 0, 0]], 6), _plan([[0, 0, 0], [0, 1, 0]], 6)]
        markers = plan_markers.global_plan_markers(plans, None)
        self.assertEqual(len(markers), 2)
        self.assertEqual({m.id for m in markers}, {0, 1})
        newest = [m for m in markers if m.id == 1][0]
        self.assertEqual(newest.color.a, 1.0)
        self.assertEqual((newest.points[1].x, newest.points[1].y), (0.0, 1.0))
        self.assertLess([m for m in markers if m.id == 0][0].color.a, 1.0)

    def test_local_plan_and_tube_around_it(self):
        tube = Tube()
        tube.z_max = [0.01, 0.02, 0.0001, 0, 0, 0]
        markers = plan_markers.local_plan_markers(_plan([[1, 2, 3], [1.1, 2, 3], [1.2, 2, 3]]), tube, None)
        box = [m for m in markers if m.ns == "tube"][0]
        self.assertEqual(len(box.points), 3)
        self.assertAlmostEqual(box.points[2].x, 1.2)
        self.assertEqual((box.scale.x, box.scale.y, box.scale.z), (0.02, 0.04, 0.002))

    def test_goal_tolerance_sphere(self):
        goal = {"position": [10.5, -7.8, 4.8], "orientation": [0, 0, 0.7071068, 0.7071068], "tolerance": 0.1}
        sphere, arrow = plan_markers.goal_markers(goal, None)
        self.assertAlmostEqual(sphere.scale.x, 0.2)
        self.assertAlmostEqual(arrow.pose.orientation.z, 0.7071068)


if __name__ == "__main__":
    unittest.main()
