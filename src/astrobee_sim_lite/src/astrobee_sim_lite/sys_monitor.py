"""The parts of FSW's system monitor (management/sys_monitor/src/sys_monitor.cc) that decide what becomes of
a node's heartbeat and faults, ROS-free:

- the fault table (management/fault_table.config: subsystems -> nodes -> faults, each fault
  {id, warning, blocking, response = command(name, args...), key, description, heartbeat = {timeout_sec,
  misses}?}) is read with the first entry of an id kept (`all_faults_.emplace`), nodes in
  `nodes_not_running` skipped;
- a heartbeat from a node not in the table is "unrecognized" (logged once) and its faults are not acted on;
- a fault in a listed node's heartbeat is added, with the entry of its id (whichever node that entry is
  under), and its response is sent; it is removed when the heartbeat no longer carries it;
- a fault with a `heartbeat` entry makes a watchdog for its node, started by the node's first heartbeat and
  reset by each: silent for more than misses timer periods of timeout_sec (the timer fires each
  timeout_sec; the fault is raised when its miss count, counted from 0, reaches misses) raises it, "Didn't
  receive a heartbeat from <node>"; a watchdog not started startup_time_sec after the start raises it,
  "Never received heartbeat from <node>" (default 90 s, sys_monitor.config startup_time_sec).

Times are the caller's (seconds). `sys_monitor_ros` wires it to ROS."""
from astrobee_sim_lite import lua_config


class FaultEntry:
    def __init__(self, node, cfg):
        self.node = node
        self.id = int(cfg["id"])
        self.key = cfg.get("key", "")
        self.blocking = bool(cfg.get("blocking", False))
        self.warning = bool(cfg.get("warning", False))
        response = cfg.get("response") or {"call": "command", "args": ["noOp"]}
        args = response.get("args") or ["noOp"]
        self.response = args[0]
        self.response_args = list(args[1:])
        self.description = str(cfg.get("description", ""))[:64]
        self.heartbeat = cfg.get("heartbeat")


class Watchdog:
    def __init__(self, node, fault_id, timeout, misses):
        self.node, self.fault_id, self.timeout, self.misses = node, fault_id, float(timeout), float(misses)
        self.started = False
        self.last = None
        self.missed = 0
        self.fired = False

    def heard(self, t):
        self.started = True
        self.last = t
        self.missed = 0


class SysMonitor:
    """`tables`: the parsed configuration (lua_config.parse_files of sys_monitor.config and fault_table.config)."""

    def __init__(self, config, start_time=0.0):
        self.start_time = start_time
        self.startup_time = float(config.get("startup_time_sec", 90))
        not_running = set(config.get("nodes_not_running") or [])
        self.faults = {}  # id -> the first FaultEntry with it
        self.listed = set()  # nodes in the table
        self.watchdogs = {}  # node -> Watchdog
        self.duplicates = []  # (id, node kept, node ignored)
        for subsystem in config.get("subsystems") or []:
            for node in subsystem.get("nodes") or []:
                name = node["name"]
                if name in not_running:
                    continue
                self.listed.add(name)
                for cfg in node.get("faults") or []:
                    entry = FaultEntry(name, cfg)
                    if entry.id in self.faults:
                        self.duplicates.append((entry.id, self.faults[entry.id].node, name))
                    else:
                        self.faults[entry.id] = entry
                    if entry.heartbeat:
                        self.watchdogs[name] = Watchdog(
                            name, entry.id, entry.heartbeat["timeout_sec"], entry.heartbeat["misses"]
                        )
        self.unrecognized = []  # nodes whose heartbeat is not acted on, in the order first heard
        self.active = {}  # id -> (the node the entry is under, message, the node that raised it)
        self.responses = []  # (t, response, args, fault id)
        self.log = []  # (t, text)
        self._startup_checked = False

    def _add(self, t, fault_id, message, raised_by):
        if fault_id in self.active or fault_id not in self.faults:
            return
        entry = self.faults[fault_id]
        self.active[fault_id] = (entry.node, message, raised_by)
        self.responses.append((t, entry.response, entry.response_args, fault_id))

    def on_heartbeat(self, t, node, fault_ids_and_messages):
        """A heartbeat of `node` at `t` carrying [(id, message), ...]."""
        if node in self.watchdogs:
            self.watchdogs[node].heard(t)
        if node not in self.listed:
            if node not in self.unrecognized:
                self.unrecognized.append(node)
                self.log.append((t, "Heartbeat unrecognized from %s!" % node))
            return
        carried = set()
        for fault_id, message in fault_ids_and_messages:
            carried.add(fault_id)
            self._add(t, fault_id, message, node)
        # Faults this node raised and no longer carries are cleared (a heartbeat fault is not in a heartbeat).
        for fault_id in [f for f, (_, _, by) in self.active.items() if by == node and f not in carried]:
            del self.active[fault_id]

    def step(self, t):
        """Timers up to `t`: the watchdogs and the startup check."""
        for w in self.watchdogs.values():
            if not w.started or w.fired:
                continue
            while t - w.last >= (w.missed + 1) * w.timeout:
                w.missed += 1
                if w.missed > w.misses:
                    w.fired = True
                    self._add(t, w.fault_id, "Didn't receive a heartbeat from " + w.node, w.node)
                    break
        if not self._startup_checked and t - self.start_time >= self.startup_time:
            self._startup_checked = True
            for w in self.watchdogs.values():
                if not w.started:
                    self._add(t, w.fault_id, "Never received heartbeat from " + w.node, w.node)


def load(paths, start_time=0.0, node_files=(), startup_time=None):
    """A SysMonitor over FSW-format configuration files, read in order, with each of `node_files` (a file of
    node entries, FSW's fault_table.config format inside a subsystem's `nodes`) one more subsystem."""
    config = lua_config.parse_files(paths)
    subsystems = list(config.get("subsystems") or [])
    for path in node_files:
        with open(path) as f:
            nodes = lua_config.parse("nodes = {\n%s\n}\n" % f.read())["nodes"]
        subsystems.append({"name": path, "nodes": nodes})
    config["subsystems"] = subsystems
    if startup_time is not None:
        config["startup_time_sec"] = startup_time
    return SysMonitor(config, start_time)
