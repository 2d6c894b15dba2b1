"""Reads a recorded run into numpy arrays (topics matched by suffix, so any robot namespace works)."""
import math

import numpy as np
import rosbag

from rattle_tools import bag_scan, topics

_TRUTH_POSE = topics.LOC_TRUTH_POSE
_TRUTH_TWIST = topics.LOC_TRUTH_TWIST
_EKF = topics.GNC_EKF
_WRENCH = topics.SIM_APPLIED_WRENCH
_BRIDGE_WRENCH = topics.APPLIED_WRENCH  # the FSW bridge's inverse FAM (torque about the told CoM)
_HANDOVER = topics.FSW_HANDOVER
_FSW_INERTIA = topics.MOB_INERTIA
_COMMAND = topics.GNC_CTL_COMMAND
_OBSTACLES = topics.OBSTACLES  # what the robot knows (a perceived obstacle where it sees it)
_TRUTH_OBSTACLES = topics.LOC_TRUTH_OBSTACLES  # where they are (bags before it: rattle/obstacles, the same then)
_DIAGNOSTICS = topics.DIAGNOSTICS.lstrip("/")  # matched as a suffix
_PARAM_EST = topics.PARAM_EST
_COM_EST = topics.COM_EST
_CALIBRATION = topics.CALIBRATION
# rattle_msgs/ThrustCalibration's phases in which its theta is the robot's own (calibrated against a known mass).
CALIBRATION_PHASES = {0: "off", 1: "waiting", 2: "calibrating", 3: "calibrated", 4: "uncalibrated"}
_CALIBRATED_PHASES = (2, 3)
_STATUS = topics.STATUS
_GLOBAL_PLAN = topics.GLOBAL_PLAN
_LOCAL_PLAN = topics.LOCAL_PLAN
_INFO_WEIGHTS = topics.INFO_WEIGHTS
_TUBE = topics.TUBE
_TUBE_STATE = topics.TUBE_STATE
TUBE_PARTS = ("force_error", "mass", "white", "bias", "latency")  # rattle_msgs/Tube's z_part_*
_HEARTBEAT = topics.HEARTBEAT
# What read() deserializes (by the end of the topic name).
_READ = (
    _TRUTH_POSE,
    _TRUTH_TWIST,
    _EKF,
    _WRENCH,
    _BRIDGE_WRENCH,
    _HANDOVER,
    _FSW_INERTIA,
    _COMMAND,
    _OBSTACLES,
    _TRUTH_OBSTACLES,
    _DIAGNOSTICS,
    _PARAM_EST,
    _COM_EST,
    _CALIBRATION,
    _STATUS,
    _GLOBAL_PLAN,
    _LOCAL_PLAN,
    _INFO_WEIGHTS,
    _TUBE,
    _TUBE_STATE,
    _HEARTBEAT,
)


class RunData:
    """Time series of one run."""

    def __init__(self):
        self.pose_t, self.position, self.orientation = [], [], []
        self.twist_t, self.velocity, self.omega = [], [], []
        self.ekf_t = []
        self.wrench_t, self.wrench = [], []
        self.bridge_wrench_t, self.bridge_wrench = [], []
        self.handovers = []  # (t, phase, rattle_in_control, reason)
        self.heartbeat_faults = []  # (t, node, [(id, msg)]) for every heartbeat that carries faults
        self.fsw_com = None  # the centre of mass FSW was told (last mob/inertia)
        self.com_estimate = None  # the last rattle/com_est: (stamp, com, sigma, com_believed)
        self.command_t, self.command = [], []
        self.obstacle_sets = []  # (t, [ {name, center, semi_axes} ]): the truth (clearances, collisions)
        self.reported_obstacle_sets = []  # ... as rattle/obstacles told the robot
        self.estimate_t, self.theta, self.sigma, self.covariance = [], [], [], []
        # rattle/calibration: (t, phase, thrust_scale, its sigma, known_mass, theta, sigma, covariance). When the
        # last one is calibrated, finish() makes theta / sigma / covariance the robot's parameters from it and
        # keeps rattle/param_est's (relative to the FAM's thrust model) as fam_theta / fam_sigma.
        self.calibration = []
        self.calibrated = False
        self.fam_theta, self.fam_sigma = [], []
        self._finished = False  # finish() ran
        self.estimate_resets = 0
        self.model_changes = 0  # model changes the estimator detected (covariance re-inflated)
        self.diagnostics = {}  # name -> {key: value} of the latest message
        self.counts = {}
        self.non_finite = 0
        self.statuses = []  # (t, node, phase, reason, global_replans, faults)
        self.global_plans = []  # (t, plan_id, solve_time_s)
        self.local_plans = []  # (t, plan_id, solve_time_s, fallback, reason, fim_diag, gamma)
        self.global_paths = []  # (t, plan_id, n x 3 positions)
        self.local_paths = []  # (t, plan_id, n x 3 positions)
        self.weights_t, self.gamma, self.weights_sigma, self.weights_active = [], [], [], []
        self.sigma_floor, self.alpha = None, None
        self.tube_t, self.tube_sigma_mass, self.tube_mass, self.tube_z_max = [], [], [], []
        self.tube_sets = []  # (t, H (m x 6), h (m), feasible) of every rattle/tube
        self.tube_parts = []  # (t, {part: position half-width [m]}) of every rattle/tube that has them
        self.tube_state_t, self.tube_nominal, self.tube_inside = [], [], []  # rattle/tube_state per tick
        self.tube_excursions, self.tube_reinitialisations = 0, 0

    def finish(self):
        """Arrays from the lists, and a calibrated run's theta made the robot's own; once (read() calls it: a
        second call would take the robot's theta for the FAM-relative one)."""
        if self._finished:
            return self
        self._finished = True
        if self.calibration and self.calibration[-1][1] in _CALIBRATED_PHASES:
            self.calibrated = True
            self.fam_theta, self.fam_sigma = self.theta, self.sigma
            self.estimate_t = [c[0] for c in self.calibration]
            self.theta = [c[5] for c in self.calibration]
            self.sigma = [c[6] for c in self.calibration]
            self.covariance = [c[7] for c in self.calibration]
        for name in (
            "pose_t",
            "position",
            "orientation",
            "twist_t",
            "velocity",
            "omega",
            "ekf_t",
            "wrench_t",
            "wrench",
            "bridge_wrench_t",
            "bridge_wrench",
            "command_t",
            "command",
            "estimate_t",
            "theta",
            "sigma",
            "covariance",
            "fam_theta",
            "fam_sigma",
            "weights_t",
            "gamma",
            "weights_sigma",
            "weights_active",
            "tube_t",
            "tube_sigma_mass",
            "tube_mass",
            "tube_z_max",
            "tube_state_t",
            "tube_nominal",
            "tube_inside",
        ):
            setattr(self, name, np.asarray(getattr(self, name), dtype=float))
        return self

    def obstacles_at(self, t):
        """The obstacle set in force at time t."""
        current = []
        for stamp, obstacles in self.obstacle_sets:
            if stamp <= t + 1e-9:
                current = obstacles
        return current


def _finite(values):
    return all(math.isfinite(v) for v in values)


def _positions(plan):
    """The plan's positions as an n x 3 array (the first three of each state)."""
    n = len(plan.times)
    if n == 0 or plan.state_dim < 3 or len(plan.states) != n * plan.state_dim:
        return np.zeros((0, 3))
    return np.asarray(plan.states, dtype=float).reshape(n, plan.state_dim)[:, :3]


def shutoff_times(data):
    """Per parameter, the first time COVARWEIGHT switched an active weight off (None if never)."""
    out, was_active = [None] * 4, [False] * 4
    for t, active in zip(data.weights_t, data.weights_active):
        for i in range(4):
            if out[i] is None and was_active[i] and not active[i]:
                out[i] = float(t)
            was_active[i] |= bool(active[i])
    return out


def _read_with_rosbag(path):
    """bag_scan.read's result for a bag it does not read (compressed): counts from the index."""
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info().topics
        counts = {topic: int(t.message_count) for topic, t in info.items()}
        wanted = [topic for topic in info if topic.endswith(_READ)]
        return counts, [(topic, msg) for topic, msg, _ in bag.read_messages(topics=wanted)]


# The navigation update's topics, decoded all at once from their bytes (_bulk): a Header, then `strings` more
# strings, then the columns read: (name, dtype, count). A message of each per update is most of a bag, and
# deserializing them one by one was most of a run's report.
_BULK = {
    _TRUTH_POSE: (0, [("pose", "<f8", 7)]),
    _TRUTH_TWIST: (0, [("twist", "<f8", 6)]),
    _EKF: (1, [("pose", "<f8", 7), ("velocity", "<f8", 3), ("omega", "<f8", 3)]),
    _WRENCH: (0, [("wrench", "<f8", 6)]),
    _BRIDGE_WRENCH: (0, [("wrench", "<f8", 6)]),
    _COMMAND: (0, [("wrench", "<f8", 6)]),
    _TUBE_STATE: (
        0,
        [("states", "<f8", 12), ("inside", "u1", 1), ("reinitialised", "u1", 1), ("excursions", "<u8", 1)],
    ),
}


class _NotAlike(Exception):
    """A bulk topic whose messages differ in length: read message by message instead."""


def _bulk(raws, strings, layout):
    """(stamps, {column: n x count array}) of serialized messages laid out as _BULK says."""
    if not raws:
        return np.zeros(0), {name: np.zeros((0, count), dtype=dtype) for name, dtype, count in layout}
    n = len(raws[0])
    if any(len(r) != n for r in raws):
        raise _NotAlike()
    rows = np.frombuffer(b"".join(raws), dtype=np.uint8).reshape(len(raws), n)

    def column(offset, dtype, count):
        size = np.dtype(dtype).itemsize * count
        if offset + size > n:
            raise _NotAlike()
        return np.ascontiguousarray(rows[:, offset : offset + size]).view(dtype).reshape(len(raws), count)

    offset = 12  # the header's seq and stamp; then its frame_id and the strings that follow
    for _ in range(1 + strings):
        lengths = column(offset, "<u4", 1)[:, 0]
        if (lengths != lengths[0]).any():
            raise _NotAlike()
        offset += 4 + int(lengths[0])
    stamp = column(4, "<u4", 2).astype(float)
    out = {}
    for name, dtype, count in layout:
        out[name] = column(offset, dtype, count)
        offset += np.dtype(dtype).itemsize * count
    return stamp[:, 0] + stamp[:, 1] / 1e9, out  # as genpy's to_sec()


def _non_finite(values):
    return int((~np.isfinite(values)).any(axis=1).sum()) if len(values) else 0


def _take_bulk(data, raws):
    """RunData's per-update series from the bulk topics' bytes ({suffix: [bytes]})."""
    for suffix, (strings, layout) in _BULK.items():
        t, c = _bulk(raws.get(suffix, []), strings, layout)
        if suffix == _TRUTH_POSE:
            data.non_finite += _non_finite(c["pose"])
            data.pose_t, data.position, data.orientation = list(t), c["pose"][:, :3], c["pose"][:, 3:]
        elif suffix == _TRUTH_TWIST:
            data.non_finite += _non_finite(c["twist"])
            data.twist_t, data.velocity, data.omega = list(t), c["twist"][:, :3], c["twist"][:, 3:]
        elif suffix == _EKF:
            checked = np.hstack([c["pose"][:, :3], c["velocity"], c["omega"], c["pose"][:, 6:7]])
            data.non_finite += _non_finite(checked)
            data.ekf_t = list(t)
        elif suffix in (_WRENCH, _BRIDGE_WRENCH):
            data.non_finite += _non_finite(c["wrench"])
            if suffix == _BRIDGE_WRENCH:
                data.bridge_wrench_t, data.bridge_wrench = list(t), c["wrench"]
            else:
                data.wrench_t, data.wrench = list(t), c["wrench"]
        elif suffix == _COMMAND:
            data.command_t, data.command = list(t), c["wrench"]
        elif suffix == _TUBE_STATE:
            data.tube_state_t, data.tube_nominal = list(t), c["states"][:, :6]
            data.tube_inside = c["inside"][:, 0].astype(float)
            if len(t):
                data.tube_excursions = int(c["excursions"][-1, 0])
            data.tube_reinitialisations += int(c["reinitialised"].astype(bool).sum())


def _bulk_suffix(topic):
    """The _BULK key `topic` ends with."""
    return next(suffix for suffix in _BULK if topic.endswith(suffix))


def read(path):
    """RunData of the bag at `path`."""
    try:
        return _read(path, bulk=True)
    except _NotAlike:
        return _read(path, bulk=False)


def _read(path, bulk):
    data = RunData()
    # Only the topics read below are deserialized (the clock, TF, IMU and PMC telemetry are half the
    # messages and most of the reading time).
    raws = {}
    try:
        data.counts, messages = bag_scan.read(path, _READ, raw=tuple(_BULK) if bulk else ())
    except bag_scan.Unsupported:
        data.counts, messages = _read_with_rosbag(path)
        bulk = False
    for topic, msg in messages:
        if bulk and isinstance(msg, bytes):
            raws.setdefault(_bulk_suffix(topic), []).append(msg)
            continue
        if topic.endswith(_TRUTH_POSE):
            p, q = msg.pose.position, msg.pose.orientation
            vals = [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
            data.non_finite += 0 if _finite(vals) else 1
            data.pose_t.append(msg.header.stamp.to_sec())
            data.position.append(vals[:3])
            data.orientation.append(vals[3:])
        elif topic.endswith(_TRUTH_TWIST):
            lin, ang = msg.twist.linear, msg.twist.angular
            vals = [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
            data.non_finite += 0 if _finite(vals) else 1
            data.twist_t.append(msg.header.stamp.to_sec())
            data.velocity.append(vals[:3])
            data.omega.append(vals[3:])
        elif topic.endswith(_EKF):
            vals = [
                msg.pose.position.x,
                msg.pose.position.y,
                msg.pose.position.z,
                msg.velocity.x,
                msg.velocity.y,
                msg.velocity.z,
                msg.omega.x,
                msg.omega.y,
                msg.omega.z,
                msg.pose.orientation.w,
            ]
            data.non_finite += 0 if _finite(vals) else 1
            data.ekf_t.append(msg.header.stamp.to_sec())
        elif topic.endswith(_WRENCH) or topic.endswith(_BRIDGE_WRENCH):
            f, tq = msg.wrench.force, msg.wrench.torque
            vals = [f.x, f.y, f.z, tq.x, tq.y, tq.z]
            data.non_finite += 0 if _finite(vals) else 1
            bridge = topic.endswith(_BRIDGE_WRENCH)
            (data.bridge_wrench_t if bridge else data.wrench_t).append(msg.header.stamp.to_sec())
            (data.bridge_wrench if bridge else data.wrench).append(vals)
        elif topic.endswith(_HEARTBEAT):
            if msg.faults:
                data.heartbeat_faults.append((msg.header.stamp.to_sec(), msg.node, [(f.id, f.msg) for f in msg.faults]))
        elif topic.endswith(_HANDOVER):
            data.handovers.append((msg.header.stamp.to_sec(), msg.phase, msg.rattle_in_control, msg.reason))
        elif topic.endswith(_FSW_INERTIA) and not topic.endswith("inertia_est"):
            data.fsw_com = [msg.inertia.com.x, msg.inertia.com.y, msg.inertia.com.z]
        elif topic.endswith(_COMMAND):
            f, tq = msg.wrench.force, msg.wrench.torque
            data.command_t.append(msg.header.stamp.to_sec())
            data.command.append([f.x, f.y, f.z, tq.x, tq.y, tq.z])
        elif topic.endswith(_OBSTACLES) or topic.endswith(_TRUTH_OBSTACLES):
            obstacles = [
                {
                    "name": e.name,
                    "center": [e.center.x, e.center.y, e.center.z],
                    "semi_axes": [e.semi_axes.x, e.semi_axes.y, e.semi_axes.z],
                    "perceived": bool(getattr(e, "perceived", False)),
                }
                for e in msg.ellipsoids
            ]
            sets = data.obstacle_sets if topic.endswith(_TRUTH_OBSTACLES) else data.reported_obstacle_sets
            sets.append((msg.header.stamp.to_sec(), obstacles))
        elif topic.endswith(_PARAM_EST):
            vals = list(msg.theta) + list(msg.sigma)
            data.non_finite += 0 if _finite(vals) else 1
            data.estimate_t.append(msg.header.stamp.to_sec())
            data.theta.append(list(msg.theta))
            data.sigma.append(list(msg.sigma))
            data.covariance.append(list(msg.covariance))
            data.estimate_resets = msg.reset_count
            data.model_changes = msg.model_change_count
        elif topic.endswith(_CALIBRATION):
            vals = list(msg.theta) + list(msg.sigma) + [msg.thrust_scale]
            data.non_finite += 0 if _finite(vals) else 1
            data.calibration.append(
                (
                    msg.header.stamp.to_sec(),
                    msg.phase,
                    msg.thrust_scale,
                    msg.thrust_scale_sigma,
                    msg.known_mass,
                    list(msg.theta),
                    list(msg.sigma),
                    list(msg.covariance),
                )
            )
        elif topic.endswith(_COM_EST):
            data.com_estimate = (msg.header.stamp.to_sec(), list(msg.com), list(msg.sigma), list(msg.com_believed))
        elif topic.endswith(_STATUS):
            data.statuses.append(
                (msg.header.stamp.to_sec(), msg.node, msg.phase, msg.reason, msg.global_replans, msg.faults)
            )
        elif topic.endswith(_GLOBAL_PLAN) and not topic.endswith("markers"):
            data.non_finite += 0 if _finite(msg.states) else 1
            data.global_plans.append((msg.header.stamp.to_sec(), msg.plan_id, msg.solve_time))
            data.global_paths.append((msg.header.stamp.to_sec(), msg.plan_id, _positions(msg)))
        elif topic.endswith(_LOCAL_PLAN):
            data.non_finite += 0 if _finite(list(msg.states) + list(msg.wrenches)) else 1
            data.local_plans.append(
                (
                    msg.header.stamp.to_sec(),
                    msg.plan_id,
                    msg.solve_time,
                    msg.fallback,
                    msg.reason,
                    list(msg.fim_diag),
                    list(msg.gamma),
                )
            )
            data.local_paths.append((msg.header.stamp.to_sec(), msg.plan_id, _positions(msg)))
        elif topic.endswith(_INFO_WEIGHTS):
            data.weights_t.append(msg.header.stamp.to_sec())
            data.gamma.append(list(msg.gamma))
            data.weights_sigma.append(list(msg.sigma))
            data.weights_active.append([bool(a) for a in msg.active])
            data.sigma_floor, data.alpha = list(msg.sigma_floor), msg.alpha
        elif topic.endswith(_TUBE):
            data.tube_t.append(msg.header.stamp.to_sec())
            data.tube_mass.append(msg.mass)
            data.tube_sigma_mass.append(msg.sigma_mass)
            data.tube_z_max.append([msg.z_max[0], msg.z_max[3]])
            rows = len(msg.z_h)
            data.tube_sets.append(
                (
                    msg.header.stamp.to_sec(),
                    np.asarray(msg.z_H, dtype=float).reshape(rows, 6),
                    np.asarray(msg.z_h, dtype=float),
                    bool(getattr(msg, "feasible", True)),
                )
            )
            if hasattr(msg, "z_part_bias"):  # bags from before the tube published its parts have none
                data.tube_parts.append(
                    (msg.header.stamp.to_sec(), {part: getattr(msg, "z_part_" + part) for part in TUBE_PARTS})
                )
        elif topic.endswith(_TUBE_STATE):
            data.tube_state_t.append(msg.header.stamp.to_sec())
            data.tube_nominal.append(list(msg.nominal_position) + list(msg.nominal_velocity))
            data.tube_inside.append(1.0 if msg.inside else 0.0)
            data.tube_excursions = msg.excursions
            data.tube_reinitialisations += 1 if msg.reinitialised else 0
        elif topic.endswith(_DIAGNOSTICS):
            for status in msg.status:
                values = {}
                for kv in status.values:
                    try:
                        values[kv.key] = float(kv.value)
                    except ValueError:
                        values[kv.key] = kv.value
                values["_level"] = status.level
                values["_message"] = status.message
                data.diagnostics[status.name] = values
    if bulk:
        _take_bulk(data, raws)
    if not data.obstacle_sets:  # a bag from before loc/truth/obstacles: rattle/obstacles was the truth then
        data.obstacle_sets = list(data.reported_obstacle_sets)
    data.obstacle_sets.sort(key=lambda item: item[0])
    data.reported_obstacle_sets.sort(key=lambda item: item[0])
    return data.finish()
