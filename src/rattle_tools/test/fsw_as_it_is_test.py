#!/usr/bin/python3
"""RATTLE on FSW as FSW's current code behaves, each run the whole stack through `rattle run` / `rattle faults`
(own master, real nodelets, FSW's stand-ins, the bridge):

- a robot already hovering at speed at t = 0 (fsw.initial_flight_mode nominal): FSW's pmc_actuator publishes
  hw/pmc/state on change and, in its current nodelet, not latched (hardware/pmc_actuator/src/
  pmc_actuator_nodelet/pmc_actuator_nodelet.cc), so the bridge hears no state; it must hand over within 2 s
  from the PMC telemetry and reach the goal;
- FSW's Gazebo PMC telemetry (rpm, 0 above 255: simulation/src/gazebo_model_plugin_pmc/
  gazebo_model_plugin_pmc.cc): the inverse FAM must detect it and give the same rattle/applied_wrench as with
  the real PMC's counts in the FAM-model world, and one as far from the truth through FSW's simulator's
  blower (deterministic runs, same seed);
- a STOP to FSW's choreographer while RATTLE flies (mobility/choreographer/src/choreographer_nodelet.cc), with
  FSW's current controller (gnc/ctl/src/ctl_ros.cc) and its older one (ctl.cc, re-enabled by every flight
  mode): the bridge hands back within 0.5 s, FSW's controller holds, the run ends at rest, the cause named."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np
import yaml

from rattle_tools import bag_data, workspace

RATTLE = workspace.binary("rattle_tools", "rattle")
DEFAULT = workspace.bringup_path("scenarios", "iss_default.yaml")


def _variant(folder, name, fsw, actuator=None):
    with open(DEFAULT) as f:
        text = yaml.safe_load(f)
    text["name"] = name
    if actuator:
        text["actuator"] = actuator
    text["fsw"] = dict(text.get("fsw") or {}, **fsw)
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(text, f, sort_keys=False)
    return path


def _run(scenario, out, *extra):
    result = subprocess.run(
        [RATTLE, "run", scenario, "--out", out, "--no-figures"] + list(extra),
        capture_output=True,
        text=True,
        timeout=900,
    )
    summary = None
    if os.path.isfile(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    return result, summary


class FswAsItIsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_hovering_at_speed_hands_over_without_a_pmc_state(self):
        path = _variant(self.tmp, "iss_hovering", {"initial_flight_mode": "nominal"})
        out = os.path.join(self.tmp, "hovering")
        result, summary = _run(path, out, "--deterministic", "--rtf", "max")
        self.assertIsNotNone(summary, result.stdout[-3000:] + result.stderr[-3000:])
        granted = summary["handover"]["rattle_in_control_at_s"]
        print(
            "hovering at speed: RATTLE in control at %.2f s, goal %s after %.1f s"
            % (granted, summary["reached_goal"], summary["time_to_goal_s"] or -1)
        )
        self.assertIsNotNone(granted)
        self.assertLessEqual(granted, 2.0)
        self.assertTrue(summary["reached_goal"], summary.get("coordinator"))
        self.assertEqual(summary["collisions"], 0)

    def test_gazebo_rpm_telemetry_gives_the_same_applied_wrench(self):
        # In the FAM-model world the impellers run at the model's speed: both conventions give the same wrench.
        # Through FSW's simulator's blower (the default) its impeller PID wanders by a count, which the real
        # PMC's counts correct and Gazebo's rpm (0 above 255) cannot: the wrenches differ by that, and both
        # are as far from the simulator's truth.
        for world, median_bound in (("fam", 1e-4), ("fsw_sim", 5e-3)):
            wrenches = {}
            for convention in ("counts", "gazebo_rpm"):
                path = _variant(
                    self.tmp, "iss_%s_%s" % (world, convention), {"pmc_telemetry": convention}, actuator=world
                )
                out = os.path.join(self.tmp, world + "_" + convention)
                result, summary = _run(path, out, "--deterministic", "--rtf", "max")
                self.assertIsNotNone(summary, result.stdout[-3000:] + result.stderr[-3000:])
                self.assertTrue(summary["reached_goal"], (world, convention, summary.get("coordinator")))
                data = bag_data.read(os.path.join(out, "run.bag"))
                wrenches[convention] = (
                    np.asarray(data.bridge_wrench_t),
                    np.asarray(data.bridge_wrench),
                    summary["bridge_wrench_error"],
                    np.asarray(data.command_t),
                    np.asarray(data.command),
                    np.asarray(data.wrench_t),
                    np.asarray(data.wrench),
                )
            (t_c, w_c, err_c, ct_c, c_c, tt_c, tw_c), (t_g, w_g, err_g, ct_g, c_g, tt_g, tw_g) = (
                wrenches["counts"],
                wrenches["gazebo_rpm"],
            )
            common, i_c, i_g = np.intersect1d(np.round(t_c, 6), np.round(t_g, 6), return_indices=True)
            # Where both runs commanded the same (to 0.5 mN): the difference is then the telemetry's alone. The
            # runs part after a while (the estimators see slightly different wrenches; at the 2 cm navigation
            # bias the plans then differ), and comparing the wrenches of different trajectories tests nothing.
            last_c = np.searchsorted(ct_c, t_c[i_c], side="right") - 1
            last_g = np.searchsorted(ct_g, t_g[i_g], side="right") - 1
            ok = (last_c >= 0) & (last_g >= 0)
            same = np.zeros(len(common), dtype=bool)
            same[ok] = np.linalg.norm(c_c[last_c[ok], :3] - c_g[last_g[ok], :3], axis=1) < 5e-4
            i_c, i_g = i_c[same], i_g[same]
            self.assertGreater(len(i_c), 500)
            diff = np.linalg.norm(w_c[i_c, :3] - w_g[i_g, :3], axis=1)
            print(
                "%s: applied wrench, Gazebo rpm telemetry against counts: %d commands alike, force difference median "
                "%.2e N, p95 %.2e N, max %.2e N; against the truth: %s (counts) / %s (gazebo_rpm)"
                % (world, len(i_c), np.median(diff), np.percentile(diff, 95), np.max(diff), err_c, err_g)
            )
            self.assertLess(np.median(diff), median_bound)
            if world == "fam":
                self.assertLess(np.percentile(diff, 95), 2e-3)
            else:
                # Against each run's own truth over the same stretch (the commands alike): whole-run means
                # compare different trajectories (the runs last differently after they part).
                def truth_error(t, w, tt, tw, i):
                    j = np.clip(np.searchsorted(tt, t[i], side="right") - 1, 0, len(tt) - 1)
                    return float(np.mean(np.linalg.norm(w[i, :3] - tw[j, :3], axis=1)))

                e_c, e_g = truth_error(t_c, w_c, tt_c, tw_c, i_c), truth_error(t_g, w_g, tt_g, tw_g, i_g)
                print(
                    "fsw_sim: force error against the truth over those commands: %.3e N (counts), %.3e N "
                    "(gazebo_rpm)" % (e_c, e_g)
                )
                self.assertAlmostEqual(e_g / e_c, 1.0, delta=0.05)

    def _faults(self, names, scenario="iss_default"):
        out = os.path.join(self.tmp, "faults_" + names.replace(",", "_"))
        result = subprocess.run(
            [RATTLE, "faults", scenario, "--only", names, "--inject-at", "30", "--out", out],
            capture_output=True,
            text=True,
            timeout=900,
        )
        path = os.path.join(out, "faults.json")
        self.assertTrue(os.path.isfile(path), result.stdout[-3000:] + result.stderr[-3000:])
        with open(path) as f:
            return {r["name"]: r for r in json.load(f)["faults"]}

    def test_stop_from_fsw_hands_back_with_either_controller(self):
        rows = self._faults("fsw_stop,fsw_stop_old_ctl")
        for name in ("fsw_stop", "fsw_stop_old_ctl"):
            row = rows[name]
            print(
                "%s: %s, hand-back %.2f s after the STOP, final speed %.4f m/s, %s"
                % (
                    name,
                    row["outcome"],
                    row["detection_s"] if row["detection_s"] is not None else -1,
                    row.get("final_speed_mps", -1),
                    row.get("handed_back"),
                )
            )
            self.assertEqual(row["collisions"], 0, row)
            self.assertEqual(row["outcome"], "safe stop", row)
            self.assertTrue(row["passed"], row)
            self.assertLessEqual(row["detection_s"], 0.5, row)
            self.assertTrue(row["fsw_holding_at_end"], row)
            self.assertIn("STOPPING", row["handed_back"] or "", row)


if __name__ == "__main__":
    unittest.main()
