"""The fault agent's decisions, ROS-free (scripts/rattle_fault_agent, rattle_tools/fault_agent.py carry the
messages): what the relay does with each message (RelayPolicy), when each injection fires and when the run
ends (Schedule), and the agent's report (Report). Unit tested in test/fault_agent_test.py."""
import heapq
import json
import os
import threading


class Report:
    """The agent's JSON report, rewritten whole (aside, then renamed) at every event; `log(text)` is told each."""

    def __init__(self, path, log=None):
        self.path = path
        self.log = log
        self.data = {"events": [], "ended": None}
        self.lock = threading.Lock()

    def event(self, t, what, **extra):
        with self.lock:
            self.data["events"].append(dict({"t": t, "what": what}, **extra))
            self._write()
        if self.log:
            self.log("rattle_fault_agent: t=%.2f s: %s" % (t, what))

    def set(self, key, value):
        with self.lock:
            self.data[key] = value
            self._write()

    def _write(self):
        if not self.path:
            return
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.data, f, indent=2)
        os.replace(tmp, self.path)


def message_time(msg, now):
    """The sim time a message belongs to: its header's stamp, or `now` for a message without one. An outage
    is the messages of a sim-time window, not those this process happens to read in it (a loaded machine
    delays a Python subscriber's callbacks by a second or more)."""
    header = getattr(msg, "header", None)
    stamp = getattr(header, "stamp", None)
    if stamp is None or stamp.is_zero():
        return now
    return stamp.to_sec()


class RelayPolicy:
    """What the relay does with each message (ROS-free): drops a fraction, delays by latency +- jitter (order
    kept), duplicates, swaps a message with the next, and drops everything of the outage window (by the
    message's own time). Messages are opaque; the caller publishes what it returns."""

    DEFAULTS = {
        "drop_rate": 0.0,
        "latency": 0.0,
        "jitter": 0.0,
        "duplicate_rate": 0.0,
        "reorder_rate": 0.0,
        "outage_start": -1.0,
        "outage_duration": 0.0,
    }

    def __init__(self, cfg, rng):
        self.cfg = dict(self.DEFAULTS)
        self.cfg.update(cfg)
        self.rng = rng
        self.queue = []  # (due, seq, msg)
        self.seq = 0
        self.last_due = 0.0
        self.held = None
        self.counts = {"in": 0, "out": 0, "dropped": 0, "outage_dropped": 0, "duplicated": 0, "swapped": 0}
        self.outage_began = False  # set once, by the outage's first message

    def delays(self):
        return self.cfg["latency"] > 0.0 or self.cfg["jitter"] > 0.0

    def receive(self, msg, t, now):
        """A message of time t (its stamp) received at `now`: the messages to publish at once (a list), the
        delayed ones queued for due(). Returns (to publish, True if this message began the outage)."""
        c = self.cfg
        self.counts["in"] += 1
        start, duration = c["outage_start"], c["outage_duration"]
        if start >= 0.0 and start <= t < start + duration:
            self.counts["outage_dropped"] += 1
            began = not self.outage_began
            self.outage_began = True
            return [], began
        if self.rng.random() < c["drop_rate"]:
            self.counts["dropped"] += 1
            return [], False
        copies = [msg]
        if self.rng.random() < c["duplicate_rate"]:
            copies.append(msg)
            self.counts["duplicated"] += 1
        if self.held is None and self.rng.random() < c["reorder_rate"]:
            self.held = copies  # sent after the next message
            self.counts["swapped"] += 1
            return [], False
        if self.held is not None:
            copies, self.held = copies + self.held, None
        if not self.delays():
            self.counts["out"] += len(copies)
            return copies, False
        delay = max(0.0, c["latency"] + self.rng.uniform(-c["jitter"], c["jitter"]))
        due = max(now + delay, self.last_due)
        self.last_due = due
        for m in copies:
            self.seq += 1
            heapq.heappush(self.queue, (due, self.seq, m))
        return [], False

    def due(self, now):
        """The delayed messages due by `now`, in order."""
        out = []
        while self.queue and self.queue[0][0] <= now:
            out.append(heapq.heappop(self.queue)[2])
        self.counts["out"] += len(out)
        return out


class Schedule:
    """When each injection fires (once, at its sim time) and when the run ends: `settle` after FSW's controller
    has the robot back from RATTLE, or at `end_at` at the latest (ROS-free)."""

    def __init__(self, settle, end_at):
        self.settle, self.end_at = settle, end_at
        self.jobs = []  # [at or None once fired, fn]
        self.granted = False
        self.back_at = None
        self.why = None  # why the run ended, once it has

    def add(self, at, fn):
        self.jobs.append([float(at), fn])

    def handover(self, t, rattle_in_control, fsw_in_control):
        """A hand-over phase at t: returns what to report ("RATTLE in control", "back"), or None."""
        if rattle_in_control and not self.granted:
            self.granted = True
            return "RATTLE in control"
        if fsw_in_control and self.granted and self.back_at is None:
            self.back_at = t
            return "back"
        return None

    def tick(self, now):
        """The jobs due at `now` (each once); sets `why` when the run is over."""
        due = []
        for job in self.jobs:
            if job[0] is not None and now >= job[0]:
                due.append(job[1])
                job[0] = None
        if self.back_at is not None and now >= self.back_at + self.settle:
            self.why = "settled %.0f s after the hand-back" % self.settle
        elif now >= self.end_at:
            self.why = "end_at reached"
        return due
