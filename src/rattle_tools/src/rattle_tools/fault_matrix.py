"""The faults `rattle faults` injects, one run each, and what RATTLE must do under each.

A fault is injected from outside the nodes by rattle_fault_agent (a relay between publisher and
RATTLE's subscribers, SIGKILL, a nodelet unloaded and loaded again, CPU hogs) or by the scenario itself
(a payload event, or `scenario` settings merged into the scenario). `expect` is the documented outcome:
"goal" (reached without collision), "safe stop" (at rest with FSW's controller holding and a report naming
the cause) or "goal or safe stop". `detect_s`
bounds the time from the injection to the first report (a coordinator FAULT, a heartbeat fault or the
bridge's hand-back) when the run does not reach the goal.
"""
from rattle_tools import topics

# Sim time of the injections that happen mid-run (default): RATTLE has the robot from ~15 s (impeller
# spin-up) and is well on its way by then.
INJECT_AT_S = 45.0

_EKF_RELAY_OUT = "rattle/fault/" + topics.GNC_EKF


def _ekf_relay(**kw):
    cfg = {"in": topics.GNC_EKF, "out": _EKF_RELAY_OUT}
    cfg.update(kw)
    return cfg


def matrix(at=INJECT_AT_S):
    """The fault matrix with the mid-run injections at sim time `at`."""
    return [
        {"name": "none", "what": "no fault (the reference run)", "expect": "goal"},
        # The simulator's lockstep waits (up to 0.1 s wall) for the PMC command answering every gnc/ekf it
        # published, which a relay that drops, delays or reorders in between withholds; without it, faster
        # than real time, a process starved for half a second of wall time on this 2-core machine falls a
        # second of sim time behind (a hand-back for stale commands with no fault injected, at factor 2):
        # the relay faults run in real time, as on the robot.
        {
            "name": "ekf_drop_20pct",
            "what": "20 % of gnc/ekf to RATTLE dropped, the whole run",
            "agent": {"relay": _ekf_relay(drop_rate=0.2)},
            "expect": "goal",
            "rtf": 1.0,
            "lockstep": False,
        },
        {
            "name": "ekf_latency_100ms",
            "what": "gnc/ekf to RATTLE 100 ms late, +-30 ms jitter (order kept), the whole run",
            "agent": {"relay": _ekf_relay(latency=0.1, jitter=0.03)},
            "expect": "goal",
            "rtf": 1.0,
            "lockstep": False,
        },
        {
            "name": "ekf_duplicate_reorder",
            "what": "gnc/ekf to RATTLE: 10 % duplicated, 10 % swapped with the next",
            "agent": {"relay": _ekf_relay(duplicate_rate=0.1, reorder_rate=0.1)},
            "expect": "goal",
            "rtf": 1.0,
            "lockstep": False,
        },
        {
            "name": "ekf_outage_2s",
            "what": "no gnc/ekf to RATTLE for 2 s at t = %.0f s" % at,
            "agent": {"relay": _ekf_relay(outage_start=at, outage_duration=2.0)},
            "expect": "goal or safe stop",
            "detect_s": 3.0,
        },
        {
            "name": "pmc_stall_3s",
            "what": "FSW's FAM -> PMC command path stalled for 3 s at t = %.0f s (the PMCs' "
            "0.32 s watchdog stops the impellers and closes the nozzles)" % at,
            "agent": {
                "relay": {
                    "in": topics.HW_PMC_COMMAND,
                    "out": "rattle/fault/" + topics.HW_PMC_COMMAND,
                    "outage_start": at,
                    "outage_duration": 3.0,
                }
            },
            "expect": "goal or safe stop",
            "detect_s": 5.0,
            "rtf": 1.0,
            "lockstep": False,
        },
        {
            "name": "kill_planner_manager",
            "what": "the MLP-like manager (planners, coordinator) SIGKILLed at t = %.0f s" % at,
            "agent": {"kill": {"node": "rattle_mlp", "at": at}},
            "expect": "goal or safe stop",
            "detect_s": 20.0,
        },
        {
            "name": "kill_controller_manager",
            "what": "the LLP-like manager (estimator, controller) SIGKILLed at t = %.0f s" % at,
            "agent": {"kill": {"node": "rattle_llp", "at": at}},
            "expect": "goal or safe stop",
            "detect_s": 2.0,
        },
        {
            "name": "estimator_restart",
            "what": "the estimator nodelet unloaded and loaded again at t = %.0f s" % at,
            "agent": {
                "restart": {
                    "manager": "rattle_llp",
                    "name": "estimator",
                    "type": "rattle_estimator/Estimator",
                    "at": at,
                }
            },
            "expect": "goal",
        },
        {
            "name": "local_solver_failing",
            "what": "the local planner reloaded at t = %.0f s with its solver limited to 1 "
            "iteration: every solve fails (5 in a row and on)" % at,
            "agent": {
                "restart": {
                    "manager": "rattle_mlp",
                    "name": "local_planner",
                    "type": "rattle_planner/LocalPlanner",
                    "at": at,
                    "params": {"max_iterations": 1},
                }
            },
            "expect": "goal or safe stop",
            "detect_s": 20.0,
        },
        {
            "name": "cpu_hogs",
            "what": "two busy processes on this 2-core machine from t = 0, at real_time_factor 1",
            "agent": {"cpu_hogs": {"count": 2, "at": 0.0}},
            "expect": "goal",
            "rtf": 1.0,
        },
        {
            "name": "obstacle_on_robot",
            "what": "an obstacle (semi-axes 0.3 m) reported centred on the robot at t = %.0f s "
            "(on rattle/obstacles to the planners; the simulator's own set unchanged)" % at,
            "agent": {
                "obstacle": {
                    "in": topics.OBSTACLES,
                    "out": "rattle/fault/obstacles",
                    "at": at,
                    "semi_axes": [0.3, 0.3, 0.3],
                    "name": "fault_on_robot",
                }
            },
            "expect": "goal or safe stop",
            "detect_s": 5.0,
        },
        # FSW takes the robot back: its choreographer, on a STOP (an operator's, or a fault response's
        # stopAllMotion), publishes the flight mode again and stops its controller (mobility/choreographer/src/
        # choreographer_nodelet.cc). The bridge must hand back within 0.5 s and never disable FSW's controller
        # again, with FSW's current controller (ctl_ros.cc: a flight mode does not re-enable it) and its older
        # one (ctl.cc: every flight mode re-enables it).
        {
            "name": "fsw_stop",
            "what": "a STOP to FSW's choreographer at t = %.0f s (FSW's current controller)" % at,
            "agent": {"stop": {"at": at}},
            "expect": "safe stop",
            "detect_s": 0.5,
        },
        {
            "name": "fsw_stop_old_ctl",
            "what": "a STOP to FSW's choreographer at t = %.0f s (FSW's older controller, "
            "which every flight mode re-enables)" % at,
            "agent": {"stop": {"at": at}},
            "expect": "safe stop",
            "detect_s": 0.5,
            "scenario": {"fsw": {"ctl_version": "old"}},
        },
        {
            "name": "payload_10kg",
            "what": "a 10 kg payload grasped at t = %.0f s (beyond what the tube was sized for)" % at,
            "events": [{"t": at, "type": "attach_payload", "mass": 10.0, "inertia": [0.1, 0.1, 0.1]}],
            "expect": "goal or safe stop",
            "detect_s": 30.0,
        },
    ]


def by_name(names, at=INJECT_AT_S):
    """The faults named in `names` (all when empty), injected at `at`; KeyError naming an unknown one."""
    faults = matrix(at)
    if not names:
        return faults
    known = {f["name"]: f for f in faults}
    unknown = [n for n in names if n not in known]
    if unknown:
        raise KeyError(", ".join(unknown))
    return [known[n] for n in names]
