#!/usr/bin/python3
"""The sys_monitor stand-in's core against FSW's behaviour (management/sys_monitor/src/sys_monitor.cc), and
RATTLE's fault-table recipe (rattle_fsw_bridge/config/fault_table_rattle.config) read by it: every RATTLE
fault id attributed to the node that raises it, no HEARTBEAT_MISSING at boot or while RATTLE is not running.
The old recipe (id 200 shared by every node, a heartbeat watchdog on each) is kept here as the counter-example."""
import os
import unittest

import rospkg

from astrobee_sim_lite import lua_config, sys_monitor

RECIPE = os.path.join(rospkg.RosPack().get_path("rattle_fsw_bridge"), "config", "fault_table_rattle.config")
# One of FSW's own entries (astrobee/config/management/fault_table.config, subsystem hardware).
FSW_ENTRY = """{name="pmc_actuator", faults={
  {id=13, warning=false, blocking=false, response=command("idlePropulsion"), key="HEARTBEAT_MISSING",
   description="No Heartbeat from PMC Actuator", heartbeat={timeout_sec=1.1, misses=1.0}},
}},"""
OLD_RECIPE = """{name="control", faults={
  {id=209, warning=false, blocking=true, response=command("stopAllMotion"), key="HEARTBEAT_MISSING",
   description="No Heartbeat from RATTLE's controller", heartbeat={timeout_sec=1.1, misses=1.0}},
  {id=200, warning=false, blocking=true, response=command("unloadNodelet", "control", ""),
   key="INITIALIZATION_FAILED", description="RATTLE controller configuration error"},
}},
{name="estimator", faults={
  {id=200, warning=false, blocking=true, response=command("noOp"), key="INITIALIZATION_FAILED",
   description="RATTLE estimator configuration error"},
}},"""
RATTLE_NODES = {
    "estimator": 210,
    "control": 211,
    "local_planner": 212,
    "global_planner": 213,
    "coordinator": 214,
    "handover": 215,
    "inverse_fam": 216,
    "inertia_relay": 217,
}


def table(rattle_nodes):
    with open(RECIPE) as f:
        recipe = f.read()
    text = 'startup_time_sec = 60\nsubsystems = {\n  {name="hardware", nodes={\n%s\n  }},\n%s\n}\n' % (
        FSW_ENTRY,
        '  {name="rattle", nodes={\n%s\n  }},' % rattle_nodes if rattle_nodes else "",
    )
    return sys_monitor.SysMonitor(lua_config.parse(text.replace("%RECIPE%", recipe)))


class LuaConfigTest(unittest.TestCase):
    def test_reads_fsw_constructs(self):
        env = lua_config.parse(
            "-- comment\nrobot_stbd_nozzle_calibration = {{0,0,0,0,0,0},{0,5,0,5,0,0}}\n"
            'x = {name="a", response=command("unloadNodelet", "b", ""), t={timeout_sec=1.1}, '
            "ok=true}\ny = x\n"
        )
        self.assertEqual(env["robot_stbd_nozzle_calibration"][1], [0, 5, 0, 5, 0, 0])
        self.assertEqual(env["x"]["response"], {"call": "command", "args": ["unloadNodelet", "b", ""]})
        self.assertEqual(env["y"]["t"]["timeout_sec"], 1.1)
        self.assertTrue(env["x"]["ok"])
        with self.assertRaises(lua_config.LuaError):
            lua_config.parse("x = 1 + 2")


class SysMonitorTest(unittest.TestCase):
    def test_unrecognized_heartbeat_is_ignored(self):
        m = table("")
        m.on_heartbeat(1.0, "estimator", [(210, "configuration error: x")])
        self.assertEqual(m.unrecognized, ["estimator"])
        self.assertEqual(m.active, {})
        self.assertIn("Heartbeat unrecognized from estimator!", [text for _, text in m.log])

    def test_listed_watchdog_never_heard_faults_at_startup(self):
        m = table("")
        m.step(59.0)
        self.assertEqual(m.active, {})
        m.step(60.0)
        self.assertEqual(m.active[13][1], "Never received heartbeat from pmc_actuator")

    def test_watchdog_fires_after_misses_plus_one_periods(self):
        m = table("")
        m.on_heartbeat(1.0, "pmc_actuator", [])
        m.step(1.0 + 2 * 1.1 - 0.01)
        self.assertNotIn(13, m.active)
        m.step(1.0 + 2 * 1.1 + 0.01)
        self.assertEqual(m.active[13][1], "Didn't receive a heartbeat from pmc_actuator")

    def test_first_entry_of_an_id_is_kept(self):
        m = table(OLD_RECIPE)
        self.assertEqual(m.duplicates, [(200, "control", "estimator")])
        m.on_heartbeat(1.0, "estimator", [(200, "configuration error: theta")])
        self.assertEqual(m.active[200][0], "control")  # the estimator's fault, reported against the controller
        # ... and its heartbeat watchdog faults at startup while RATTLE is not running.
        m.step(61.0)
        self.assertIn(209, m.active)

    def test_rattle_recipe_is_honoured(self):
        m = table("%RECIPE%")
        self.assertEqual(m.duplicates, [])
        self.assertEqual(set(RATTLE_NODES) & m.listed, set(RATTLE_NODES))
        # RATTLE not running at all: nothing of RATTLE's is raised, ever.
        m.on_heartbeat(0.5, "pmc_actuator", [])
        for t in range(1, 200):
            m.on_heartbeat(float(t), "pmc_actuator", [])
            m.step(float(t))
        self.assertEqual(m.active, {})
        # Each node's faults, its INITIALIZATION_FAILED included, against that node.
        for node, init_id in RATTLE_NODES.items():
            m.on_heartbeat(200.0, node, [(init_id, "configuration error")])
        m.on_heartbeat(200.0, "control", [(211, "configuration error"), (202, "gnc/ekf stale")])
        for node, init_id in RATTLE_NODES.items():
            self.assertEqual(m.active[init_id][0], node)
        self.assertEqual(m.active[202][0], "control")
        self.assertEqual(m.unrecognized, [])
        # A fault no longer in the heartbeat is cleared.
        m.on_heartbeat(201.0, "control", [(211, "configuration error")])
        self.assertNotIn(202, m.active)


if __name__ == "__main__":
    unittest.main()
