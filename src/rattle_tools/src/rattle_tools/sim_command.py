"""`rattle sim`: the simulator on a scenario driven by a scripted wrench profile, recorded and summarised."""
import os
import shutil
import sys

from rattle_tools import launcher, output, report as report_mod, scenario as scenario_mod, topics
from rattle_tools.workspace import InputError, bringup_path

_STARTUP_ALLOWANCE_S = 60.0


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario = scenario_mod.load(scenario_path)
    if args.rtf is not None and not args.rtf > 0:
        raise InputError("--rtf must be > 0")
    if not args.duration > 0:
        raise InputError("--duration must be > 0")
    profile = os.path.abspath(args.profile) if args.profile else None
    if profile and not os.path.isfile(profile):
        raise InputError("profile %s not found" % profile)
    rtf = args.rtf if args.rtf is not None else scenario["real_time_factor"]
    seed = args.seed if args.seed is not None else scenario["seed"]
    out, staging = output.prepare(args.out)
    try:
        launch_args = {
            "scenario": scenario_path,
            "real_time_factor": rtf,
            "seed": seed,
            "stop_time": args.duration,
            "record": "true",
            "bag": os.path.join(staging, "run.bag"),
        }
        if profile:
            launch_args["profile"] = profile
        if not scenario_mod.flies_through_fsw(scenario):
            launch_args["applied_wrench"] = topics.SIM_APPLIED_WRENCH  # no PMC commands to invert
        print("rattle sim: %s, %.0f s of sim time at real_time_factor %g" % (scenario["name"], args.duration, rtf))
        result = launcher.run(
            bringup_path("launch", "sim_scripted.launch"),
            launch_args,
            args.duration / rtf + _STARTUP_ALLOWANCE_S,
            os.path.join(staging, "logs"),
        )
        bag = os.path.join(staging, "run.bag")
        if result.timed_out or not os.path.isfile(bag):
            print(
                "rattle sim: the run did not complete (%s); see %s"
                % ("timed out" if result.timed_out else "no bag written", result.log_path),
                file=sys.stderr,
            )
            return 1
        report = report_mod.write(bag, scenario, "scripted_wrench", result.wall_time_s, seed, staging)
        output.commit(staging, out)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    print(
        "rattle sim: %.1f s simulated in %.1f s wall, %.2f m travelled, min clearance %.3f m, %d collisions"
        % (
            report["sim_time_s"],
            report["wall_time_s"],
            report["distance_travelled_m"],
            report["min_clearance_m"] if report["min_clearance_m"] is not None else float("inf"),
            report["collisions"],
        )
    )
    if report["estimate"]:
        err = report["estimator"]["final_relative_error"]
        print(
            "rattle sim: final estimate m %.3f kg, Ixx %.4f, Iyy %.4f, Izz %.4f (errors %.2f%%, %.2f%%, %.2f%%, %.2f%%)"
            % (
                report["estimate"]["mass"],
                report["estimate"]["ixx"],
                report["estimate"]["iyy"],
                report["estimate"]["izz"],
                100 * err["mass"],
                100 * err["ixx"],
                100 * err["iyy"],
                100 * err["izz"],
            )
        )
    print("rattle sim: wrote %s/summary.json, run.bag and %s" % (out, ", ".join(report["figures"])))
    return 0
