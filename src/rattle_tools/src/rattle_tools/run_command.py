"""`rattle run`: the whole RATTLE stack on a scenario (launch/iss_rattle.launch), recorded and summarised."""
import os
import shutil
import sys

from rattle_tools import launcher, output, report as report_mod, scenario as scenario_mod
from rattle_tools.workspace import InputError, bringup_path

_STARTUP_ALLOWANCE_S = 60.0
_AFTER_LIMIT_S = 5.0  # sim seconds the sim keeps running past the duration limit (the coordinator faults first)
# The duration limit counts from the hand-over; before it FSW sets the flight mode and the impellers spin
# up (fsw.impeller_spinup, 12.5 s by default) while FSW's controller holds the robot.
_HANDOVER_ALLOWANCE_S = 40.0


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario = scenario_mod.load(scenario_path)
    fsw = scenario_mod.flies_through_fsw(scenario)
    deterministic = bool(getattr(args, "deterministic", False))
    unpaced = args.rtf is not None and str(args.rtf).lower() == "max"
    separate = getattr(args, "separate_managers", False)
    if separate and (not deterministic or getattr(args, "one_process", False)):
        raise InputError("--separate-managers is for --deterministic runs, without --one-process")
    if unpaced and not deterministic:
        raise InputError("--rtf max needs --deterministic (only the components' answers pace the sim then)")
    if unpaced:
        rtf = "max"
    else:
        try:
            rtf = float(args.rtf) if args.rtf is not None else scenario["real_time_factor"]
        except ValueError:
            raise InputError("--rtf must be a number > 0 or 'max', not '%s'" % args.rtf)
        if not rtf > 0:
            raise InputError("--rtf must be > 0")
    seed = args.seed if args.seed is not None else scenario["seed"]
    mode = "non-informative" if args.no_info else "informative"
    limit = scenario["duration_limit"]
    out, staging = output.prepare(args.out)
    try:
        if getattr(args, "draw_prior", False):
            drawn = os.path.join(staging, "scenario_drawn_prior.yaml")
            prior = scenario_mod.draw_prior(scenario_path, seed, drawn)
            scenario_path, scenario = drawn, scenario_mod.load(drawn)
            print(
                "rattle run: prior mean drawn from N(truth, sigma^2): m %.3f kg, I [%.4f %.4f %.4f] kg m^2"
                % tuple(prior)
            )
        bag = os.path.join(staging, "run.bag")
        launch_args = {
            "scenario": scenario_path,
            "real_time_factor": 1.0 if unpaced else rtf,
            "seed": seed,
            "deterministic": "true" if deterministic else "false",
            "unpaced": "true" if unpaced else "false",
            "info_aware": "false" if args.no_info else "true",
            "stop_time": limit + _AFTER_LIMIT_S + (_HANDOVER_ALLOWANCE_S if fsw else 0.0),
            "shutdown_when_finished": "true",
            "record": "true",
            "bag": bag,
            "fsw": "true" if fsw else "false",
        }
        if deterministic:
            # The simulator waits for the recorder's subscription and every component's "ready" anyway.
            launch_args["start_delay"] = 0
        # Deterministic runs in one process unless asked: every message between components is then
        # intraprocess and in order (across managers an input for the next update can be read late).
        if getattr(args, "one_process", False) or (deterministic and not separate):
            launch_args["one_process"] = "true"
        print(
            "rattle run: %s (%s), seed %d, real_time_factor %s%s, at most %.0f s of sim time%s"
            % (
                scenario["name"],
                mode,
                seed,
                rtf,
                ", deterministic" if deterministic else "",
                limit,
                " after FSW hands over" if fsw else " (ideal actuator: no FSW below RATTLE)",
            )
        )
        # Recorded inside the simulator's manager (iss_rattle.launch's record_in_manager): the bag is closed
        # when that manager has exited, and the run is over then.
        in_manager = deterministic and launch_args.get("one_process") == "true"
        result = launcher.run(
            bringup_path("launch", "iss_rattle.launch"),
            launch_args,
            (limit + _AFTER_LIMIT_S + _HANDOVER_ALLOWANCE_S) / (1.0 if unpaced else rtf) + _STARTUP_ALLOWANCE_S,
            os.path.join(staging, "logs"),
            finished_file=bag if in_manager else None,
            rosout=not deterministic,
        )
        if result.timed_out or not os.path.isfile(bag):
            print(
                "rattle run: the run did not complete (%s); see %s"
                % ("timed out" if result.timed_out else "no bag written", result.log_path),
                file=sys.stderr,
            )
            return 1
        report = report_mod.write(
            bag, scenario, mode, result.wall_time_s, seed, staging, with_figures=not getattr(args, "no_figures", False)
        )
        output.commit(staging, out)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    print(
        "rattle run: %s after %.1f s of sim time (%.1f s wall): %s"
        % (
            "goal reached" if report["reached_goal"] else "goal NOT reached",
            report["sim_time_s"],
            report["wall_time_s"],
            (report["coordinator"] or {}).get("reason"),
        )
    )
    print(
        "rattle run: min clearance %s m, %d collisions, %d global replans"
        % (
            "%.3f" % report["min_clearance_m"] if report["min_clearance_m"] is not None else "inf",
            report["collisions"],
            report["global_replans"],
        )
    )
    bridge = report.get("bridge_wrench_error")
    if bridge:
        print(
            "rattle run: the estimator's wrench (FSW bridge, inverse FAM) vs the simulator's truth: force mean "
            "%.4f N, max %.4f N; torque mean %.2e N m, max %.2e N m"
            % (bridge["force_mean_n"], bridge["force_max_n"], bridge["torque_mean_nm"], bridge["torque_max_nm"])
        )
    if report["estimate"]:
        e, s = report["estimate"], report["sigma"]
        print(
            "rattle run: estimate m %.3f (sigma %.3g) kg, Ixx %.4f (%.2g), Iyy %.4f (%.2g), Izz %.4f (%.2g)"
            % (e["mass"], s["mass"], e["ixx"], s["ixx"], e["iyy"], s["iyy"], e["izz"], s["izz"])
        )
        est = report.get("estimator") or {}
        cal = est.get("calibration") or {}
        if cal.get("phase") in ("calibrating", "calibrated"):
            print(
                "rattle run: the robot's own parameters: thrust scale %.4f (sigma %.2g) %s against mob/inertia's "
                "%.3f kg%s"
                % (
                    cal["thrust_scale"],
                    cal["thrust_scale_sigma"],
                    cal["phase"],
                    cal["known_mass"],
                    "" if cal["phase"] == "calibrated" else " (the mass is that one)",
                )
            )
        elif est.get("relative_to") == "fam_thrust_model":
            print("rattle run: the estimate is relative to the FAM's thrust model (no thrust-scale calibration)")
    det = report.get("deterministic") or {}
    if det.get("on") and (det.get("timeouts") or det.get("late_inputs")):
        print(
            "rattle run: WARNING: not reproducible after all: %s components timed out, %s inputs arrived late "
            "(summary.json deterministic)" % (det.get("timeouts"), det.get("late_inputs"))
        )
    print(
        "rattle run: wrote %s/summary.json, run.bag and %s"
        % (out, ", ".join(report["figures"]) or "no figures (rattle plot %s draws them)" % out)
    )
    return 0 if report["reached_goal"] and report["collisions"] == 0 else 1
