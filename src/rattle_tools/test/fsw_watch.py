"""What the FSW-side tests watch on a live run: who commands the FAM (by publisher), the bridge's
hand-over messages, the truth, heartbeats and the ctl stand-in's diagnostics. Shared by handover_test.py
and handover_kill_test.py."""
import threading
import time

import numpy as np
import rospy
from diagnostic_msgs.msg import DiagnosticArray
from ff_msgs.msg import FamCommand, Heartbeat
from geometry_msgs.msg import InertiaStamped, PoseStamped, TwistStamped
from rattle_msgs.msg import Handover, Status

from rattle_tools import geometry

FSW_MANAGER = "/sim_manager"  # the simulator's manager: FSW's controller stand-in publishes from it
RATTLE_LLP = "/rattle_llp"  # RATTLE's controller
RATTLE_IN_CONTROL, FSW_IN_CONTROL = 5, 6


class Watch:
    def __init__(self, scenario):
        self.lock = threading.Lock()
        self.scenario = scenario
        self.commands = []  # (sim t, publisher)
        self.handovers = []  # Handover messages
        self.inertia = []  # (publisher, msg) on mob/inertia
        self.heartbeats = {}  # node -> [(wall t, msg)]
        self.ctl_diag = {}
        self.handover_diag = {}
        self.pose = []  # (sim t, position)
        self.speed = []  # (sim t, |v|)
        self.coordinator = []  # Status from the coordinator
        self.subs = [
            rospy.Subscriber("/gnc/ctl/command", FamCommand, self._on_command, queue_size=200, tcp_nodelay=True),
            rospy.Subscriber("/rattle/fsw/handover", Handover, self._on_handover, queue_size=20),
            rospy.Subscriber("/mob/inertia", InertiaStamped, self._on_inertia, queue_size=20),
            rospy.Subscriber("/heartbeat", Heartbeat, self._on_heartbeat, queue_size=200),
            rospy.Subscriber("/diagnostics", DiagnosticArray, self._on_diag, queue_size=50),
            rospy.Subscriber("/loc/truth/pose", PoseStamped, self._on_pose, queue_size=200),
            rospy.Subscriber("/loc/truth/twist", TwistStamped, self._on_twist, queue_size=200),
            rospy.Subscriber("/rattle/status", Status, self._on_status, queue_size=50),
        ]

    def _on_command(self, msg):
        with self.lock:
            self.commands.append((rospy.get_time(), msg._connection_header["callerid"]))

    def _on_handover(self, msg):
        with self.lock:
            self.handovers.append(msg)

    def _on_inertia(self, msg):
        with self.lock:
            self.inertia.append((msg._connection_header["callerid"], msg))

    def _on_heartbeat(self, msg):
        with self.lock:
            self.heartbeats.setdefault(msg.node, []).append((time.time(), msg))

    def _on_diag(self, msg):
        with self.lock:
            for s in msg.status:
                if s.name == "ctl":
                    self.ctl_diag = {kv.key: kv.value for kv in s.values}
                elif s.name == "rattle_handover":
                    self.handover_diag = {kv.key: kv.value for kv in s.values}

    def _on_pose(self, msg):
        p = msg.pose.position
        with self.lock:
            self.pose.append((msg.header.stamp.to_sec(), [p.x, p.y, p.z]))

    def _on_twist(self, msg):
        v = msg.twist.linear
        with self.lock:
            self.speed.append((msg.header.stamp.to_sec(), (v.x**2 + v.y**2 + v.z**2) ** 0.5))

    def _on_status(self, msg):
        if msg.node == "coordinator":
            with self.lock:
                self.coordinator.append(msg)

    # --- queries -------------------------------------------------------------------------------------
    def wait(self, predicate, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return
            time.sleep(0.05)
        raise AssertionError("timed out after %.0f s wall waiting for %s" % (timeout, what))

    def phase_time(self, phase):
        """Stamp of the first hand-over message in `phase` (None if none)."""
        return next((m.header.stamp.to_sec() for m in self.handovers if m.phase == phase), None)

    def publishers_between(self, t0, t1):
        return {p for t, p in self.commands if t0 <= t < t1}

    def sim_time(self):
        return rospy.get_time()

    def min_clearance(self):
        """Smallest clearance of the robot's sphere over the truth poses seen (scenario obstacles)."""
        with self.lock:
            points = np.asarray([p for _, p in self.pose])
        if not len(points):
            return float("inf")
        obstacles = self.scenario["obstacles"]
        return float(np.min(geometry.sphere_clearance(points, self.scenario["robot"]["radius"], obstacles)))
