#!/usr/bin/python3
"""The port kit's hand-over on iss_default through FSW's interfaces (handover.test starts iss_rattle.launch): before
RATTLE starts, FSW's controller holds the robot; while RATTLE flies, FSW's controller stays disabled across a new
mob/flight_mode (which re-enables FSW's older controller); a normal finish hands back to FSW's controller. On the
way: mob/inertia is published by the choreographer stand-in only, and the inertia relay forwards RATTLE's estimate
to it on request with FSW's centre of mass; every RATTLE nodelet's heartbeat arrives at 1 Hz without faults."""
import unittest

import rosgraph
import rospy
import rostest
from rattle_msgs.msg import ThrustCalibration
from rattle_msgs.srv import SetFlightMode
from std_srvs.srv import Trigger

from fsw_watch import FSW_IN_CONTROL, FSW_MANAGER, RATTLE_IN_CONTROL, RATTLE_LLP, Watch
from rattle_tools import scenario as scenario_mod

RATTLE_NODES = [
    "estimator",
    "control",
    "global_planner",
    "local_planner",
    "coordinator",
    "inverse_fam",
    "handover",
    "inertia_relay",
]


class HandoverTest(unittest.TestCase):
    def test_hold_handover_mode_change_finish(self):
        scenario = scenario_mod.load(rospy.get_param("~scenario"))
        w = Watch(scenario)
        w.wait(lambda: w.phase_time(RATTLE_IN_CONTROL) is not None, 90, "RATTLE in control")
        granted = w.phase_time(RATTLE_IN_CONTROL)
        with w.lock:
            before = w.publishers_between(0.0, granted)
            held = [s for t, s in w.speed if t < granted]
        # Before the hand-over only FSW's controller commanded the FAM, and the robot stayed put.
        self.assertEqual(before, {FSW_MANAGER}, "commands before the hand-over came from %s" % before)
        # At rest (the coordinator's speed tolerance): FSW's controller holds gnc/ekf's estimate, which wanders
        # with the 2 cm navigation bias (the robot then moves up to ~7 mm/s).
        self.assertTrue(held and max(held) < 0.01, "robot moved before the hand-over: %.4f m/s" % max(held or [0]))
        self.assertGreater(granted, 10.0, "handed over before the impellers could spin up (t = %.2f s)" % granted)

        # RATTLE flies: a new flight mode re-enables FSW's older controller (ctl.cc, on every mob/flight_mode), which
        # the bridge disables again; FSW's current one (ctl_ros.cc, fsw.ctl_version new) stays disabled, and the
        # bridge's request finds it so. The mode is selected anew at the same impeller speed: a change to
        # "difficult" (2500 -> 2800 rpm mid-run) was also re-disabled, but RATTLE's estimate and tube did not
        # ride through the impeller change and grazed wall_a in 1 of 3 runs (issue 15).
        w.wait(lambda: w.sim_time() > granted + 20.0, 60, "20 s of RATTLE flight")
        with w.lock:
            self.assertEqual(w.publishers_between(granted + 0.5, granted + 20.0), {RATTLE_LLP})
        rospy.wait_for_service("/mob/set_flight_mode", 10)
        t_change = w.sim_time()
        reply = rospy.ServiceProxy("/mob/set_flight_mode", SetFlightMode)("nominal")
        self.assertTrue(reply.success, reply.message)
        w.wait(lambda: w.sim_time() > t_change + 5.0, 30, "5 s after the flight-mode change")
        with w.lock:
            after = w.publishers_between(t_change + 1.0, t_change + 5.0)
            self.assertEqual(after, {RATTLE_LLP}, "FSW's controller commanded after the flight-mode change")
            self.assertTrue(w.handovers[-1].rattle_in_control, w.handovers[-1].reason)
            disables = float(w.ctl_diag.get("disables", 0))
            enables = float(w.ctl_diag.get("enables", 0))
        if scenario["fsw"]["ctl_version"] == "old":
            self.assertGreaterEqual(disables, 2, "FSW's controller was not disabled again (disables %g)" % disables)
        else:
            self.assertEqual((disables, enables), (1.0, 0.0), "FSW's current controller re-enabled by a flight mode")

        # The bridge's command watchdog counts only RATTLE's commands: FSW's controller's (before the grant)
        # were seen on gnc/ctl/command and left out.
        with w.lock:
            foreign = float(w.handover_diag.get("foreign_commands", 0))
        self.assertGreater(foreign, 100, "FSW's controller's commands not told apart (%g)" % foreign)

        # A normal finish hands back to FSW's controller, which holds the robot.
        w.wait(lambda: any(s.phase == 4 for s in w.coordinator), 200, "the coordinator's DONE")
        w.wait(lambda: w.phase_time(FSW_IN_CONTROL) is not None, 10, "the hand-back")
        back = w.phase_time(FSW_IN_CONTROL)
        with w.lock:
            reason = [m.reason for m in w.handovers if m.phase == FSW_IN_CONTROL][0]
        self.assertIn("RATTLE finished", reason)
        w.wait(lambda: w.sim_time() > back + 3.0, 30, "3 s after the hand-back")
        with w.lock:
            self.assertEqual(w.publishers_between(back + 1.0, back + 3.0), {FSW_MANAGER})
        self.assertGreater(w.min_clearance(), 0.0)

        # Inertia ownership: only the choreographer publishes mob/inertia; forwarding is on request only.
        master = rosgraph.Master("/handover_test")
        publishers = [nodes for topic, nodes in master.getSystemState()[0] if topic == "/mob/inertia"]
        self.assertEqual(publishers, [[FSW_MANAGER]])
        with w.lock:
            callers = {p for p, _ in w.inertia}
            com = w.inertia[-1][1].inertia.com
            n_before = len(w.inertia)
        self.assertEqual(callers, {FSW_MANAGER})
        self.assertEqual(n_before, 1, "mob/inertia changed without a request")
        rospy.wait_for_service("/rattle/fsw/forward_inertia", 10)
        reply = rospy.ServiceProxy("/rattle/fsw/forward_inertia", Trigger)()
        self.assertTrue(reply.success, reply.message)
        w.wait(lambda: len(w.inertia) > n_before, 10, "mob/inertia after forwarding")
        with w.lock:
            forwarded = w.inertia[-1][1].inertia
        # What is forwarded is RATTLE's model in the FAM's units (what FSW's controller commands in), the robot's
        # own mass over the thrust scale the estimator calibrated (k = 1.28 through FSW's simulator's blower).
        k = rospy.wait_for_message("/rattle/calibration", ThrustCalibration, 10).thrust_scale
        truth = scenario["robot"]["truth"]
        self.assertAlmostEqual(k, 1.29, delta=0.04)  # FSW's blower: 1.28 in steady state, 1.29-1.30 in closed loop
        self.assertAlmostEqual(forwarded.m * k / truth["mass"], 1.0, delta=0.02)
        self.assertAlmostEqual(forwarded.m / (truth["mass"] / 1.29), 1.0, delta=0.04)
        self.assertEqual((forwarded.com.x, forwarded.com.y, forwarded.com.z), (com.x, com.y, com.z))

        # Heartbeats: every RATTLE nodelet at 1 Hz (wall), none with a fault after a clean run.
        with w.lock:
            beats = {n: list(v) for n, v in w.heartbeats.items()}
        for node in RATTLE_NODES:
            self.assertIn(node, beats, "no heartbeat from %s (got %s)" % (node, sorted(beats)))
            stamps = [t for t, _ in beats[node]]
            rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
            self.assertGreater(len(stamps), 10, node)
            self.assertTrue(0.8 < rate < 1.3, "%s heartbeat at %.2f Hz" % (node, rate))
            faults = [f.msg for _, m in beats[node] for f in m.faults]
            self.assertEqual(faults, [], "%s raised %s" % (node, faults))
            self.assertTrue(beats[node][-1][1].nodelet_manager, node)


if __name__ == "__main__":
    rospy.init_node("handover_test")
    rostest.rosrun("rattle_tools", "handover", HandoverTest)
