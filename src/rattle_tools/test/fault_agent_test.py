#!/usr/bin/python3
"""The fault agent's decisions without ROS (rattle_tools/fault_policy.py): the relay's outage by the messages'
own time, drops and duplicates at their rates, order kept under jitter, a swap with the next message; each
injection fired once at its time; the run's end after the hand-back or at end_at; the report rewritten whole."""
import json
import os
import random
import tempfile
import unittest

from rattle_tools.fault_policy import RelayPolicy, Report, Schedule, message_time


class Stamp:
    def __init__(self, t):
        self.t = t

    def is_zero(self):
        return self.t == 0.0

    def to_sec(self):
        return self.t


class Msg:
    def __init__(self, t=None):
        if t is not None:
            self.header = type("Header", (), {"stamp": Stamp(t)})()


class RelayPolicyTest(unittest.TestCase):
    def test_the_outage_is_the_messages_of_its_window_whenever_they_arrive(self):
        p = RelayPolicy({"outage_start": 10.0, "outage_duration": 2.0}, random.Random(1))
        out, began = p.receive("late", 11.0, 15.0)  # stamped in the window, read 4 s later: dropped
        self.assertEqual((out, began), ([], True))
        self.assertEqual(p.receive("again", 11.5, 15.0), ([], False))  # the outage began once
        self.assertEqual(p.receive("after", 12.0, 12.0), (["after"], False))  # the window is half open
        self.assertEqual(p.counts["outage_dropped"], 2)
        self.assertEqual(message_time(Msg(11.0), 20.0), 11.0)
        self.assertEqual(message_time(Msg(), 20.0), 20.0)  # no header: when it arrived
        self.assertEqual(message_time(Msg(0.0), 20.0), 20.0)  # a zero stamp too

    def test_drops_and_duplicates_at_their_rates(self):
        p = RelayPolicy({"drop_rate": 0.2, "duplicate_rate": 0.1}, random.Random(3))
        sent = sum(len(p.receive(k, k * 0.01, k * 0.01)[0]) for k in range(10000))
        self.assertAlmostEqual(p.counts["dropped"] / 10000.0, 0.2, delta=0.015)
        self.assertAlmostEqual(p.counts["duplicated"] / 8000.0, 0.1, delta=0.015)
        self.assertEqual(sent, 10000 - p.counts["dropped"] + p.counts["duplicated"])
        self.assertEqual(p.counts["out"], sent)

    def test_latency_and_jitter_keep_the_order(self):
        p = RelayPolicy({"latency": 0.1, "jitter": 0.08}, random.Random(5))
        for k in range(200):
            self.assertEqual(p.receive(k, 0.01 * k, 0.01 * k), ([], False))
        self.assertEqual(p.due(0.01), [])  # nothing before the shortest delay
        got = p.due(10.0)
        self.assertEqual(got, list(range(200)))
        self.assertEqual(p.counts["out"], 200)

    def test_a_swapped_message_goes_after_the_next(self):
        p = RelayPolicy({"reorder_rate": 1.0}, random.Random(1))
        self.assertEqual(p.receive("a", 0.0, 0.0), ([], False))  # held
        self.assertEqual(p.receive("b", 0.1, 0.1), (["b", "a"], False))  # one held at a time
        self.assertEqual(p.counts["swapped"], 1)


class ScheduleTest(unittest.TestCase):
    def test_each_injection_fires_once_at_its_time(self):
        s = Schedule(settle=20.0, end_at=400.0)
        s.add(30.0, "kill")
        s.add(10, "hogs")
        self.assertEqual(s.tick(5.0), [])
        self.assertEqual(s.tick(10.0), ["hogs"])
        self.assertEqual(s.tick(31.0), ["kill"])
        self.assertEqual(s.tick(50.0), [])
        self.assertIsNone(s.why)

    def test_the_run_ends_settle_after_the_hand_back_or_at_end_at(self):
        s = Schedule(settle=20.0, end_at=400.0)
        self.assertIsNone(s.handover(5.0, rattle_in_control=False, fsw_in_control=True))  # FSW holds before RATTLE
        self.assertEqual(s.handover(12.0, True, False), "RATTLE in control")
        self.assertIsNone(s.handover(13.0, True, False))
        self.assertEqual(s.handover(100.0, False, True), "back")
        self.assertIsNone(s.handover(101.0, False, True))
        s.tick(119.9)
        self.assertIsNone(s.why)
        s.tick(120.0)
        self.assertEqual(s.why, "settled 20 s after the hand-back")
        never = Schedule(settle=20.0, end_at=400.0)
        never.tick(400.0)
        self.assertEqual(never.why, "end_at reached")


class ReportTest(unittest.TestCase):
    def test_every_event_rewrites_the_whole_report(self):
        told = []
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "report.json")
            r = Report(path, log=told.append)
            r.event(1.5, "SIGKILL to /rattle_mlp", injected=True)
            r.set("ended", {"t": 9.0, "why": "end_at reached"})
            with open(path) as f:
                data = json.load(f)
            self.assertEqual(data["events"], [{"t": 1.5, "what": "SIGKILL to /rattle_mlp", "injected": True}])
            self.assertEqual(data["ended"]["why"], "end_at reached")
            self.assertFalse(os.path.exists(path + ".tmp"))
        self.assertEqual(told, ["rattle_fault_agent: t=1.50 s: SIGKILL to /rattle_mlp"])


if __name__ == "__main__":
    unittest.main()
