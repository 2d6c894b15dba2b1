"""The fault agent (scripts/rattle_fault_agent): injects one fault into a running RATTLE stack from outside
its nodes (rattle faults).

Everything it does goes through ROS or the process table, as a real fault would: a relay between a
publisher and RATTLE's subscribers (RATTLE is launched reading the relay's output), SIGKILL to a node's
process, a nodelet unloaded and loaded again through its manager's services, CPU hogs. Production code
carries no test hooks. All times are sim (ROS) time. Private parameters:

  ~relay: {in, out, drop_rate, latency, jitter, duplicate_rate, reorder_rate, outage_start, outage_duration}
      republishes `in` on `out`: drops a fraction, delays by latency +- jitter (order kept), duplicates,
      swaps a message with the next, and drops everything stamped in [outage_start, outage_start + duration)
      (a message without a header: received in it).
  ~kill: {node, at}           SIGKILL the process of `node` (e.g. /rattle_mlp) at sim time `at`
  ~restart: {manager, name, type, at, params}   unload nodelet `name` from `manager`, then load it again
                              (with `params` set in its private namespace first)
  ~cpu_hogs: {count, at}      start `count` busy processes at `at` (ended with the agent)
  ~obstacle: {in, out, at, semi_axes, name}   rattle/obstacles -> out, with an obstacle centred on the
                              robot's estimated position added at `at`
  ~stop: {at, service}        a STOP to FSW's choreographer (service, default mob/stop) at `at`
  ~settle: 20.0               end the run this long after FSW's controller has the robot back
  ~end_at: 400.0              ... or at this sim time at the latest
  ~seed: 1                    seeds the relay's random choices
  ~report: path               JSON written as the run goes: what was injected, when, and the end

The agent is launched required: its exit ends the run. The relay's choices (RelayPolicy), the injections' schedule
and the run's end (Schedule) and the report (Report) are ROS-free, in rattle_tools/fault_policy.py (unit
tested: test/fault_agent_test.py); the classes here carry the messages.
"""
import os
import random
import signal
import subprocess
import sys
import threading
import xmlrpc.client

import rosgraph
import roslib.message
import rospy
from ff_msgs.msg import EkfState
from geometry_msgs.msg import Point, Vector3
from rattle_msgs.msg import Ellipsoid, EllipsoidArray, Handover
from std_srvs.srv import Trigger

from rattle_tools import topics
from rattle_tools.fault_policy import RelayPolicy, Report, Schedule, message_time

FSW_IN_CONTROL, RATTLE_IN_CONTROL = 6, 5
# nodelet's command line (libnodeletlib-tools); rosrun's lookup took seconds on a loaded machine.
NODELET = next(
    (p for p in ("/usr/lib/nodelet/nodelet", "/opt/ros/noetic/lib/nodelet/nodelet") if os.path.exists(p)), "nodelet"
)


class Relay:
    """in -> out through a RelayPolicy (the message's time: its header's stamp, else when it arrived)."""

    def __init__(self, cfg, rng, report):
        self.policy = RelayPolicy(cfg, rng)
        self.cfg, self.report = self.policy.cfg, report
        self.pub = None
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber(cfg["in"], rospy.AnyMsg, self.on_message, queue_size=200, tcp_nodelay=True)

    def on_message(self, raw):
        if self.pub is None:
            self.cls = roslib.message.get_message_class(raw._connection_header["type"])
            self.pub = rospy.Publisher(self.cfg["out"], self.cls, queue_size=200, tcp_nodelay=True)
        msg = self.cls()
        msg.deserialize(raw._buff)
        now = rospy.get_time()
        t = message_time(msg, now)
        with self.lock:
            out, began = self.policy.receive(msg, t, now)
        if began:
            self.report.event(
                t, "outage of %s begins (%.1f s)" % (self.cfg["in"], self.cfg["outage_duration"]), injected=True
            )
        for m in out:  # no delay: passed on at once, from this callback
            self.pub.publish(m)

    def run_delays(self):
        """Publishes the delayed messages when due (a thread; sim time)."""
        while not rospy.is_shutdown():
            try:
                rospy.sleep(0.002)
            except rospy.ROSInterruptException:
                return
            if self.pub is not None:
                self.flush(rospy.get_time())

    def flush(self, now):
        with self.lock:
            out = self.policy.due(now)
        for m in out:
            self.pub.publish(m)


class ObstacleInjector:
    """rattle/obstacles -> `out` as the simulator publishes it, plus, from sim time `at`, an obstacle centred
    on the robot's estimated position then (a detection on the robot: an astronaut grabbing it, a
    perception fault). The simulator's own obstacle set, by which collisions are measured, is unchanged."""

    def __init__(self, cfg, report):
        self.cfg, self.report = cfg, report
        self.lock = threading.Lock()
        self.last = None  # the simulator's last set
        self.added = None  # the injected obstacle, once in
        self.position = None  # estimated position (gnc/ekf)
        self.pub = rospy.Publisher(cfg["out"], EllipsoidArray, queue_size=2, latch=True)
        rospy.Subscriber(cfg["in"], EllipsoidArray, self.on_obstacles, queue_size=5)
        rospy.Subscriber(topics.GNC_EKF, EkfState, self.on_ekf, queue_size=1)

    def on_ekf(self, msg):
        with self.lock:
            self.position = msg.pose.position

    def on_obstacles(self, msg):
        with self.lock:
            self.last = msg
            self._publish()

    def _publish(self):  # under lock
        if self.last is None:
            return
        out = type(self.last)()
        out.header = self.last.header
        out.revision = self.last.revision + (1000000 if self.added is not None else 0)
        out.ellipsoids = list(self.last.ellipsoids) + ([self.added] if self.added is not None else [])
        self.pub.publish(out)

    def inject(self, now):
        with self.lock:
            if self.position is None:
                raise RuntimeError("no gnc/ekf yet: no robot position to put the obstacle on")
            a = self.cfg.get("semi_axes", [0.3, 0.3, 0.3])
            e = Ellipsoid(
                name=self.cfg.get("name", "fault_on_robot"),
                center=Point(self.position.x, self.position.y, self.position.z),
                semi_axes=Vector3(*a),
            )
            self.added = e
            if self.last is not None:
                self.last.header.stamp = rospy.Time.from_sec(now)
            self._publish()
        self.report.event(
            now,
            "obstacle %s (semi-axes %s m) at the robot (%.2f, %.2f, %.2f)"
            % (e.name, a, e.center.x, e.center.y, e.center.z),
            injected=True,
        )


def _die_with_parent():
    """preexec_fn: the child gets SIGKILL when the agent dies, however it dies (Linux prctl PR_SET_PDEATHSIG)."""
    import ctypes

    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)


def node_pid(name):
    master = rosgraph.Master("/rattle_fault_agent")
    uri = master.lookupNode(name)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/rattle_fault_agent")
    if code != 1:
        raise RuntimeError("%s did not give its pid" % name)
    return int(pid)


class Agent:
    def __init__(self):
        self.report = Report(rospy.get_param("~report", ""), log=rospy.logwarn)
        self.rng = random.Random(int(rospy.get_param("~seed", 1)))
        self.kill = rospy.get_param("~kill", None)
        self.restart = rospy.get_param("~restart", None)
        self.hogs_cfg = rospy.get_param("~cpu_hogs", None)
        self.stop = rospy.get_param("~stop", None)
        self.hogs = []
        self.loader = None
        self.relay = Relay(rospy.get_param("~relay"), self.rng, self.report) if rospy.has_param("~relay") else None
        self.obstacle = (
            ObstacleInjector(rospy.get_param("~obstacle"), self.report) if rospy.has_param("~obstacle") else None
        )
        self.schedule = Schedule(float(rospy.get_param("~settle", 20.0)), float(rospy.get_param("~end_at", 400.0)))
        self.done = threading.Event()
        if self.kill:
            self.schedule.add(self.kill["at"], self.do_kill)
        if self.restart:
            self.schedule.add(self.restart["at"], self.do_restart)
        if self.hogs_cfg:
            self.schedule.add(self.hogs_cfg.get("at", 0.0), self.do_hogs)
        if self.obstacle:
            self.schedule.add(self.obstacle.cfg["at"], self.obstacle.inject)
        if self.stop:
            self.schedule.add(self.stop["at"], self.do_stop)
        rospy.Subscriber(topics.FSW_HANDOVER, Handover, self.on_handover, queue_size=10)
        # Injections and the end on a 20 Hz sim-time timer (a /clock subscriber of its own would take every
        # simulator step through Python: at 500 Hz that starved the relay).
        self.timer = rospy.Timer(rospy.Duration(0.05), lambda event: self.on_clock(rospy.get_time()))
        if self.relay is not None and self.relay.policy.delays():
            threading.Thread(target=self.relay.run_delays, daemon=True).start()

    def on_handover(self, msg):
        t = rospy.get_time()
        said = self.schedule.handover(t, msg.phase == RATTLE_IN_CONTROL, msg.phase == FSW_IN_CONTROL)
        if said == "back":
            self.report.event(t, "FSW's controller has the robot back: " + msg.reason)
        elif said:
            self.report.event(t, said)

    def on_clock(self, now):
        for fn in self.schedule.tick(now):
            threading.Thread(target=self.guarded, args=(fn, now), daemon=True).start()
        if self.schedule.why:
            self.done.set()

    def guarded(self, fn, now):
        try:
            fn(now)
        except Exception as e:  # reported, and the run goes on: the matrix shows the injection failed
            self.report.event(now, "injection failed: %s" % e)

    def do_kill(self, now):
        name = rospy.resolve_name(self.kill["node"])
        pid = node_pid(name)
        os.kill(pid, signal.SIGKILL)
        self.report.event(now, "SIGKILL to %s (pid %d)" % (name, pid), injected=True)

    def do_restart(self, now):
        # The launch's loader process for the nodelet is SIGKILLed first (loaded with --no-bond, its death
        # leaves the nodelet running; a second loader of the same name would make ROS shut the first one
        # down, which then unloads whatever runs under that name); then the nodelet is unloaded through its
        # manager and loaded again by a loader of our own, with nodelet's command line (Debian ships no
        # Python bindings of its services). Its parameters are still on the parameter server.
        manager = rospy.resolve_name(self.restart["manager"])
        name = rospy.resolve_name(self.restart["name"])
        os.kill(node_pid(name), signal.SIGKILL)
        out = subprocess.run([NODELET, "unload", name, manager], capture_output=True, text=True, timeout=20)
        self.report.event(
            now,
            "unloaded %s from %s (%s)" % (name, manager, "ok" if out.returncode == 0 else out.stderr.strip()[-120:]),
            injected=True,
        )
        for key, value in (self.restart.get("params") or {}).items():  # e.g. a solver limit that makes it fail
            rospy.set_param(name + "/" + key, value)
        remaps = ["%s:=%s" % kv for kv in self.restart.get("remap", {}).items()]
        namespace, _, base = name.rpartition("/")
        self.loader = subprocess.Popen(
            [
                NODELET,
                "load",
                self.restart["type"],
                manager,
                "__name:=" + base,
                "__ns:=" + (namespace or "/"),
                "--no-bond",
            ]
            + remaps,
            preexec_fn=_die_with_parent,
        )
        self.report.event(rospy.get_time(), "loading %s again" % name)

    def do_stop(self, now):
        # A STOP motion goal to FSW's choreographer (an operator's stop, or a fault response's stopAllMotion),
        # through the choreographer stand-in's mob/stop.
        name = rospy.resolve_name(self.stop.get("service", topics.MOB_STOP))
        rospy.wait_for_service(name, 5.0)
        reply = rospy.ServiceProxy(name, Trigger)()
        self.report.event(now, "STOP to FSW's choreographer (%s): %s" % (name, reply.message), injected=reply.success)

    def do_hogs(self, now):
        count = int(self.hogs_cfg.get("count", 2))
        for _ in range(count):
            self.hogs.append(subprocess.Popen([sys.executable, "-c", "while True: pass"], preexec_fn=_die_with_parent))
        self.report.event(now, "%d CPU hogs started" % count, injected=True)

    def spin(self):
        while not rospy.is_shutdown() and not self.done.wait(0.2):
            pass
        self.end()

    def stop_children(self):
        """The hogs and our own nodelet loader (roslaunch does not know them: left behind they outlived the run)."""
        for p in self.hogs + ([self.loader] if self.loader is not None else []):
            if p.poll() is None:
                p.kill()
                p.wait()

    def end(self):
        self.stop_children()
        if self.relay is not None:
            self.report.set("relay", self.relay.policy.counts)
        self.report.set("ended", {"t": rospy.get_time(), "why": self.schedule.why or "the launch shut down"})


def main():
    rospy.init_node("fault_agent")
    agent = Agent()
    rospy.on_shutdown(agent.stop_children)
    agent.spin()


if __name__ == "__main__":
    main()
