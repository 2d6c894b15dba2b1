"""Runs a launch file headless with its own ROS master, bounded in wall time."""
import ctypes
import os
import signal
import socket
import subprocess
import time

from rattle_tools.workspace import free_port

_SHUTDOWN_GRACE_S = 20.0
_PR_SET_PDEATHSIG = 1
_MARK = "RATTLE_LAUNCH_ID"  # in the environment of every process of one launch (inherited)


def die_with_parent(sig=signal.SIGTERM):
    """Popen preexec_fn: the child gets `sig` when the thread that started it dies (Linux), so a run killed
    from outside (a campaign worker's SIGKILL) does not leave its ROS stack running."""

    def preexec():
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, int(sig))
        except OSError:
            pass

    return preexec


class LaunchResult:
    def __init__(self, returncode, wall_time_s, timed_out, log_path):
        self.returncode = returncode
        self.wall_time_s = wall_time_s
        self.timed_out = timed_out
        self.log_path = log_path


def run(launch_file, args, timeout_s, log_dir, finished_file=None, rosout=True):
    """roslaunch `launch_file` with `args` (dict) on a private master; returns a LaunchResult. With
    `finished_file`, the run is over once that file exists (a bag the recorder closed in a manager that has
    exited): the rest of the launch is then ended at once instead of process by process (2-3 s a run).
    Without `rosout`, the master is started here and roslaunch, finding it running, starts no rosout: the
    nodes' log lines stay in their own logs and on the console, and no process but the nodes' is on
    /clock (rosout received every /clock over TCP, which cost a deterministic run's manager a tenth of its
    loop in roscpp's poll thread)."""
    port = free_port()
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    env["ROS_IP"] = "127.0.0.1"
    env["ROS_LOG_DIR"] = log_dir
    env["ROSCONSOLE_STDOUT_LINE_BUFFERED"] = "1"
    env.pop("ROS_HOSTNAME", None)
    token = "%d-%s" % (os.getpid(), os.urandom(6).hex())
    env[_MARK] = token
    cmd = ["roslaunch", "-p", str(port), "--disable-title", launch_file] + ["%s:=%s" % kv for kv in args.items()]
    log_path = os.path.join(log_dir, "roslaunch.log")
    start = time.monotonic()
    timed_out = False
    master = None
    with open(log_path, "w") as log:
        if not rosout:
            master = subprocess.Popen(
                ["rosmaster", "--core", "-p", str(port), "-w", "3"],
                env=env,
                stdout=log,
                stderr=subprocess.STDOUT,
                start_new_session=True,
                preexec_fn=die_with_parent(signal.SIGINT),
            )
            _wait_for_master(port, master, start + min(timeout_s, _MASTER_START_S))
        proc = subprocess.Popen(
            cmd,
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=die_with_parent(signal.SIGINT),
        )
        try:
            if finished_file is None:
                proc.wait(timeout=timeout_s)
            else:
                _wait_for_file(proc, finished_file, start + timeout_s)
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=_SHUTDOWN_GRACE_S)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        _reap_group(proc.pid)
        if master is not None:  # ours, with nothing to save: ended at once (it took up to 2 s on SIGTERM)
            master.kill()
            master.wait()
        _reap_marked(token)
    return LaunchResult(proc.returncode, time.monotonic() - start, timed_out, log_path)


_MASTER_START_S = 20.0


def _wait_for_master(port, master, deadline):
    """Until the master on `port` accepts connections (or has died, or `deadline`: roslaunch then says so)."""
    while master.poll() is None and time.monotonic() < deadline:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                return
        except OSError:
            time.sleep(0.02)


def _wait_for_file(proc, path, deadline):
    """Until `proc` exits or `path` exists (then `proc`'s group is ended); TimeoutExpired at `deadline`."""
    while proc.poll() is None:
        if os.path.exists(path):
            try:
                proc.wait(timeout=0.3)  # an orderly end, if it comes at once
            except subprocess.TimeoutExpired:
                _reap_group(proc.pid, grace_s=1.0, proc=proc)
                proc.wait()
            return
        if time.monotonic() >= deadline:
            raise subprocess.TimeoutExpired(proc.args, 0)
        time.sleep(0.05)


def _group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except (ProcessLookupError, PermissionError):
        return False


def _marked(token):
    """Pids of the processes that carry `token` in their environment: every process of one launch. roslaunch
    starts each node, its master and rosout in a session of their own, so they are not in its process group,
    and a roslaunch that is ended before it has ended them leaves them behind (42 masters, rosouts and
    nodelets had piled up on this machine in an hour of runs)."""
    entry = ("%s=%s" % (_MARK, token)).encode()
    pids = []
    for name in os.listdir("/proc"):
        if not name.isdigit() or int(name) == os.getpid():
            continue
        try:
            with open("/proc/%s/environ" % name, "rb") as f:
                if entry in f.read().split(b"\0"):
                    pids.append(int(name))
        except OSError:  # gone meanwhile, or not ours
            pass
    return pids


def _reap_marked(token, grace_s=2.0):
    """Ends every process of the launch `token` that is still running: SIGTERM, then SIGKILL after `grace_s`."""

    def send(sig):
        for pid in _marked(token):
            _quietly(os.kill, pid, sig)

    _end(lambda: bool(_marked(token)), send, grace_s, 0.0)


def _reap_group(pgid, grace_s=_SHUTDOWN_GRACE_S, proc=None):
    """Ends whatever of the launch's process group outlived roslaunch: a roslaunch that died or gave up
    left its master and nodelets running (a campaign's failed runs kept ~40 processes busy for 15 minutes,
    slowing every later run). `proc`, the group's leader if ours, is reaped while waiting: as a zombie it
    kept the group alive for both graces (2 s a run)."""

    def alive():
        if proc is not None:
            proc.poll()
        return _group_alive(pgid)

    _end(alive, lambda sig: _quietly(os.killpg, pgid, sig), grace_s, 1.0)


def _quietly(kill, target, sig):
    try:
        kill(target, sig)
    except ProcessLookupError:  # gone meanwhile
        pass


def _end(alive, send, term_grace_s, kill_grace_s):
    """SIGTERM, then SIGKILL: each sent (send(sig)) while alive() and waited for up to its grace."""
    for sig, grace in ((signal.SIGTERM, term_grace_s), (signal.SIGKILL, kill_grace_s)):
        if not alive():
            return
        send(sig)
        deadline = time.monotonic() + grace
        while time.monotonic() < deadline and alive():
            time.sleep(0.05)
