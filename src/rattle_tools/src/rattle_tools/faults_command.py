"""`rattle faults`: the scenario once per fault of the matrix (fault_matrix.py), each injected from outside
the nodes by rattle_fault_agent; writes one folder per fault (bag, summary, figures, the agent's report),
faults.json and the table faults.md: what was injected and when, the outcome (goal, safe stop, or failed),
min clearance, collisions, what was reported and how long detection took."""
import concurrent.futures
import json
import os
import sys
import threading
import traceback

import yaml

from rattle_tools import (
    bag_data,
    fault_matrix,
    launcher,
    output,
    report as report_mod,
    scenario as scenario_mod,
    topics,
)
from rattle_tools.workspace import InputError, bringup_path

_STARTUP_ALLOWANCE_S = 60.0
_HANDOVER_ALLOWANCE_S = 40.0
_SETTLE_S = 20.0  # sim seconds the run goes on after FSW's controller has the robot back
_AT_REST_MPS = 0.01  # "at rest": true speed at the end of the run at most this
FSW_IN_CONTROL = 6
COORDINATOR_FAULT = 5
# Runs go two at a time in threads; matplotlib (and its text parser) is not thread-safe: one report at a
# time (two threads drawing at once failed with a mathtext parse error on a tick label), and one bag read
# (two threads reading bags at once failed in a generated message module: "name '_get_struct_18d' is not
# defined").
_REPORT_LOCK = threading.Lock()


def _merge(base, extra):
    """`extra` merged into the mapping `base`, key by key (mappings merged, anything else replaced)."""
    out = dict(base or {})
    for key, value in extra.items():
        out[key] = _merge(out.get(key), value) if isinstance(value, dict) else value
    return out


def _scenario_for(fault, scenario_path, folder):
    if not fault.get("events") and not fault.get("scenario"):
        return scenario_path
    with open(scenario_path) as f:
        text = yaml.safe_load(f)
    if fault.get("events"):
        text["events"] = list(text.get("events") or []) + fault["events"]
    text = _merge(text, fault.get("scenario") or {})
    path = os.path.join(folder, "scenario_fault.yaml")
    with open(path, "w") as f:
        f.write("# %s with the fault %s (rattle faults)\n" % (os.path.basename(scenario_path), fault["name"]))
        yaml.safe_dump(text, f, sort_keys=False)
    return path


def _reports_after(data, t0):
    """(t, what) of every fault RATTLE or the bridge reported at or after t0, earliest first."""
    out = [
        (t, "coordinator FAULT: " + reason)
        for t, node, phase, reason, _, _ in data.statuses
        if node == "coordinator" and phase == COORDINATOR_FAULT and t >= t0
    ]
    seen = set()  # each heartbeat fault once, when first raised (one raised before t0 is not a report of it)
    for t, node, faults in data.heartbeat_faults:
        for fid, msg in faults:
            if (node, fid) not in seen:
                seen.add((node, fid))
                if t >= t0:
                    out.append((t, "heartbeat %s fault %d: %s" % (node, fid, msg)))
    back = [
        (t, "handed back: " + reason)
        for t, phase, _, reason in data.handovers
        if phase == FSW_IN_CONTROL and t >= t0 and not reason.startswith("RATTLE finished")
    ]
    return sorted(out + back[:1])


def judge(fault, summary, data, injected_at):
    """The outcome of one fault run against the matrix's expectation."""
    collisions = summary["collisions"]
    reached = bool(summary["reached_goal"]) and collisions == 0
    velocity = (summary.get("final") or {}).get("velocity") or [0.0, 0.0, 0.0]
    speed = sum(v * v for v in velocity) ** 0.5
    handover = summary.get("handover") or {}
    fsw_holding = handover.get("final_phase") == FSW_IN_CONTROL
    reports = _reports_after(data, injected_at if injected_at is not None else 0.0)
    # Handed back for a fault before anything was injected: the run says nothing about the fault.
    early = [
        (t, reason)
        for t, phase, _, reason in data.handovers
        if phase == FSW_IN_CONTROL
        and injected_at is not None
        and t < injected_at
        and not reason.startswith("RATTLE finished")
    ]
    if early:
        reports = [(early[0][0], "handed back BEFORE the injection: " + early[0][1])]
        outcome = "FAILED"
    elif reached:
        outcome = "goal"
    elif collisions == 0 and speed <= _AT_REST_MPS and fsw_holding and reports:
        outcome = "safe stop"
    else:
        outcome = "FAILED"
    detection = reports[0][0] - injected_at if reports and injected_at is not None and not early else None
    allowed = {"goal": ("goal",), "safe stop": ("safe stop",)}.get(fault["expect"], ("goal", "safe stop"))
    passed = outcome in allowed and collisions == 0
    bound = fault.get("detect_s")
    if outcome == "safe stop" and bound is not None and (detection is None or detection > bound):
        passed = False
    return {
        "outcome": outcome,
        "passed": passed,
        "final_speed_mps": speed,
        "fsw_holding_at_end": fsw_holding,
        "detection_s": detection,
        "detect_bound_s": bound,
        "reports": [{"t": t, "what": w} for t, w in reports[:6]],
    }


def _run_fault(fault, scenario_path, scenario, rtf, seed, folder):
    os.makedirs(os.path.join(folder, "logs"), exist_ok=True)
    path = _scenario_for(fault, scenario_path, folder)
    limit = scenario["duration_limit"]
    rtf = fault.get("rtf", rtf)
    agent = dict(fault.get("agent") or {})
    agent.update(
        {
            "report": os.path.join(folder, "injection.json"),
            "settle": _SETTLE_S,
            "seed": seed,
            "end_at": limit + _HANDOVER_ALLOWANCE_S,
        }
    )
    config = os.path.join(folder, "fault_agent.yaml")
    with open(config, "w") as f:
        yaml.safe_dump(agent, f, sort_keys=False)
    relay = agent.get("relay")
    bag = os.path.join(folder, "run.bag")
    launch_args = {
        "scenario": path,
        "real_time_factor": rtf,
        "seed": seed,
        "info_aware": "true",
        "stop_time": limit + _HANDOVER_ALLOWANCE_S + 5.0,
        "shutdown_when_finished": "true",
        "record": "true",
        "bag": bag,
        "fsw": "true",
        "fault_config": config,
        "ekf_topic": relay["out"] if relay and relay["in"] == topics.GNC_EKF else topics.GNC_EKF,
    }
    if agent.get("obstacle"):
        launch_args["obstacles_topic"] = agent["obstacle"]["out"]
    if relay and relay["in"] == topics.HW_PMC_COMMAND:
        launch_args["pmc_command_topic"] = relay["out"]
    if "lockstep" in fault:
        launch_args["lockstep"] = "true" if fault["lockstep"] else "false"
    # A fault may slow the run below its real-time factor (the simulator's lockstep waiting for answers
    # that do not come, CPU hogs): half as much wall time again.
    result = launcher.run(
        bringup_path("launch", "iss_rattle.launch"),
        launch_args,
        1.5 * (limit + _HANDOVER_ALLOWANCE_S + 10.0) / rtf + _STARTUP_ALLOWANCE_S,
        os.path.join(folder, "logs"),
    )
    row = {
        "name": fault["name"],
        "what": fault["what"],
        "expect": fault["expect"],
        "rtf": rtf,
        "lockstep": launch_args.get("lockstep", "default"),
        "folder": os.path.basename(folder),
    }
    if result.timed_out or not os.path.isfile(bag):
        row.update(
            {
                "outcome": "FAILED",
                "passed": False,
                "error": "the run did not complete (%s); see %s"
                % ("timed out" if result.timed_out else "no bag written", result.log_path),
            }
        )
        return row
    injection = {}
    if os.path.isfile(agent["report"]):
        with open(agent["report"]) as f:
            injection = json.load(f)
    injected = [e["t"] for e in injection.get("events", []) if e.get("injected")]
    injected_at = injected[0] if injected else (fault["events"][0]["t"] if fault.get("events") else None)
    loaded = scenario_mod.load(path)
    with _REPORT_LOCK:  # and the bag's message classes, which genpy generates and imports non-thread-safely
        summary = report_mod.write(bag, loaded, "informative", result.wall_time_s, seed, folder)
        data = bag_data.read(bag)
    row.update(judge(fault, summary, data, injected_at))
    row.update(
        {
            "injected_at_s": injected_at,
            "injection": injection,
            "reached_goal": summary["reached_goal"],
            "time_to_goal_s": summary["time_to_goal_s"],
            "min_clearance_m": summary["min_clearance_m"],
            "collisions": summary["collisions"],
            "global_retries": summary.get("global_retries", 0),
            "local_retries": summary.get("local_retries", 0),
            "coordinator": (summary.get("coordinator") or {}).get("reason"),
            "handed_back": (summary.get("handover") or {}).get("handed_back_reason"),
            "sim_time_s": summary["sim_time_s"],
            "wall_time_s": summary["wall_time_s"],
        }
    )
    return row


def _run_fault_safely(fault, scenario_path, scenario, rtf, seed, folder):
    """_run_fault, with anything it raises reported in the fault's row: one fault's failure does not
    lose the others' runs."""
    try:
        return _run_fault(fault, scenario_path, scenario, rtf, seed, folder)
    except Exception as e:  # noqa: BLE001 (reported, with the traceback in the folder)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "error.txt"), "w") as f:
            f.write(traceback.format_exc())
        return {
            "name": fault["name"],
            "what": fault["what"],
            "expect": fault["expect"],
            "outcome": "FAILED",
            "passed": False,
            "error": "%s: %s (see %s/error.txt)" % (type(e).__name__, e, fault["name"]),
            "folder": os.path.basename(folder),
        }


def _fmt(x, spec):
    return "-" if x is None else spec % x


def markdown(rows, scenario_name):
    lines = [
        "# Fault matrix: %s" % scenario_name,
        "",
        "| fault | injected | expected | outcome | min clearance [m] | collisions | detection [s] | reported |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        reported = "; ".join(x["what"] for x in r.get("reports", [])[:2]) or r.get("coordinator") or r.get("error", "")
        lines.append(
            "| %s | %s | %s | %s%s | %s | %s | %s | %s |"
            % (
                r["name"],
                r["what"],
                r["expect"],
                r["outcome"],
                "" if r["passed"] else " (NOT as expected)",
                _fmt(r.get("min_clearance_m"), "%.3f"),
                _fmt(r.get("collisions"), "%d"),
                _fmt(r.get("detection_s"), "%.1f"),
                reported.replace("|", "/")[:160],
            )
        )
    passed = sum(1 for r in rows if r["passed"])
    lines += [
        "",
        "%d of %d faults with the documented outcome; %d collisions in all."
        % (passed, len(rows), sum(r.get("collisions") or 0 for r in rows)),
    ]
    return "\n".join(lines) + "\n"


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario = scenario_mod.load(scenario_path)
    if not scenario_mod.flies_through_fsw(scenario):
        raise InputError(
            "rattle faults needs a scenario flown through FSW (actuator: fam or fsw_sim): the safe stop is FSW's"
        )
    if args.jobs < 1:
        raise InputError("--jobs must be >= 1")
    if not args.rtf > 0:
        raise InputError("--rtf must be > 0")
    if not args.inject_at > 0:
        raise InputError("--inject-at must be > 0 (sim seconds)")
    try:
        faults = fault_matrix.by_name([n for n in (args.only or "").split(",") if n], args.inject_at)
    except KeyError as e:
        raise InputError(
            "unknown fault(s) %s; known: %s" % (e.args[0], ", ".join(f["name"] for f in fault_matrix.matrix()))
        )
    seed = args.seed if args.seed is not None else scenario["seed"]
    with output.staged(args.out) as (out, staging):
        print(
            "rattle faults: %s, %d faults, seed %d, %d at a time, real_time_factor %g (1 where the fault needs it)"
            % (scenario["name"], len(faults), seed, args.jobs, args.rtf),
            flush=True,
        )
        rows = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [
                pool.submit(
                    _run_fault_safely, f, scenario_path, scenario, args.rtf, seed, os.path.join(staging, f["name"])
                )
                for f in faults
            ]
            for future in concurrent.futures.as_completed(futures):
                r = future.result()
                print(
                    "  %-24s %-10s %s  min clearance %s m, detection %s s"
                    % (
                        r["name"],
                        r["outcome"],
                        "ok" if r["passed"] else "NOT AS EXPECTED",
                        _fmt(r.get("min_clearance_m"), "%.3f"),
                        _fmt(r.get("detection_s"), "%.1f"),
                    ),
                    flush=True,
                )
                rows.append(r)
        order = [f["name"] for f in faults]
        rows.sort(key=lambda r: order.index(r["name"]))
        table = markdown(rows, scenario["name"])
        output.write_results(
            staging, "faults.json", {"scenario": scenario["name"], "seed": seed, "faults": rows}, "faults.md", table
        )
    print(table)
    print("rattle faults: wrote %s/faults.json, faults.md and one folder per fault" % out, file=sys.stderr)
    return 0 if all(r["passed"] for r in rows) else 1
