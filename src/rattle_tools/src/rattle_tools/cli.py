"""rattle: run RATTLE ISS scenarios headless, and benchmark the components.

The command line of the workspace: the installed `rattle` script, the top-level ./rattle and
`python3 -m rattle_tools.cli` all run main().

  rattle run SCENARIO --out DIR [--no-info] [--seed N] [--rtf X | --deterministic [--rtf max]] [--draw-prior]
  rattle campaign SCENARIO --seeds N | FAMILY [--draws N] --out DIR [--jobs J | --scheduler ADDRESS]
                  [--rtf max|X] [--nondeterministic] [--first-seed S] [--draw-prior] [--figures] [--resume]
  rattle faults SCENARIO --out DIR [--only NAME,...] [--jobs J] [--rtf X] [--seed N] [--inject-at T]
  rattle plot DIR [--scenario SCENARIO]
  rattle sim SCENARIO --out DIR [--rtf X] [--seed N] [--duration T] [--profile FILE]
  rattle replay BAG [--scenario SCENARIO | --robot FILE] [--robot-config FILE] [--ns NS] [--json FILE]
  rattle validate SCENARIO
  rattle bench [--out DIR] [--scenario SCENARIO]
  rattle missions --out DIR [--draws N] [--first-draw K] [--families A,B] [--jobs J] [--report-only]

SCENARIO is a path or the name of a file in scenarios/. Exit codes: 0 success, 1 the run failed,
2 bad input (the message names the problem).
"""
import argparse
import importlib
import os
import sys

from rattle_tools import fault_matrix, scenario as scenario_mod
from rattle_tools.workspace import InputError

# Each command's module, imported when it runs (matplotlib and dask cost a `rattle run` 2 s otherwise: a
# campaign starts one per run).
_COMMANDS = {
    "run": "run_command",
    "campaign": "campaign_command",
    "faults": "faults_command",
    "plot": "plot_command",
    "sim": "sim_command",
    "replay": "replay_command",
    "bench": "bench_command",
    "missions": "missions",
}


def main(argv=None):
    """Runs the command in `argv` (default: sys.argv); returns the exit code."""
    parser = argparse.ArgumentParser(prog="rattle", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="run the whole RATTLE stack on a scenario, headless, to the goal or a fault")
    p.add_argument("scenario")
    p.add_argument("--out", required=True, help="output folder (replaced only when the run completes)")
    p.add_argument("--no-info", action="store_true", help="non-informative planning (Gamma = 0)")
    p.add_argument("--seed", type=int, default=None, help="random seed (default: the scenario's)")
    p.add_argument(
        "--rtf", default=None, help="real-time factor (default: the scenario's), or 'max' with --deterministic"
    )
    p.add_argument(
        "--deterministic",
        action="store_true",
        help="sim time waits for every component's answer to each navigation update, solvers stop on "
        "iteration limits: the same seed gives the same run on any machine at any load",
    )
    p.add_argument(
        "--draw-prior",
        action="store_true",
        help="draw the estimator's prior mean from N(truth, sigma^2) with the seed (consistency runs)",
    )
    p.add_argument("--no-figures", action="store_true", help="summary only; `rattle plot DIR` draws the figures later")
    p.add_argument(
        "--one-process",
        action="store_true",
        help="RATTLE's nodelets in the simulator's manager (no TCP between them): faster; the robot's "
        "layout keeps the LLP- and MLP-like managers apart (the default with --deterministic)",
    )
    p.add_argument(
        "--separate-managers",
        action="store_true",
        help="with --deterministic: the robot's layout of managers (then an input sent for the next "
        "update can cross processes late under load: counted in summary.json)",
    )

    p = sub.add_parser(
        "campaign", help="run a scenario over many seeds (or a family's draws) in both modes and " "compare them"
    )
    p.add_argument(
        "scenario",
        help="a scenario, or a family file (top-level `family:`: scenarios drawn from "
        "distributions, see rattle_tools/family.py)",
    )
    p.add_argument("--seeds", type=int, default=None, help="number of seeds per mode (a scenario)")
    p.add_argument(
        "--draws",
        type=int,
        default=None,
        help="number of scenarios drawn (a family file; default: the family's `draws`)",
    )
    p.add_argument("--out", required=True, help="output folder (replaced only when the campaign completes)")
    p.add_argument("--first-seed", type=int, default=1, help="first seed, or first draw (default 1)")
    p.add_argument(
        "--jobs",
        type=int,
        default=2,
        help="local dask workers, each running one run at a time with its own master (default 2)",
    )
    p.add_argument(
        "--scheduler",
        default=None,
        help="address of a running dask scheduler (tcp://HOST:PORT) whose workers have the workspace "
        "sourced: runs go to its workers instead of local ones",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="complete an interrupted campaign in --out: only runs without a complete folder are run",
    )
    p.add_argument(
        "--rtf",
        default=None,
        help="real-time factor of every run, or 'max' (deterministic runs only; the default, 5 with "
        "--nondeterministic)",
    )
    p.add_argument(
        "--nondeterministic",
        action="store_true",
        help="runs paced against the wall clock as `rattle run` without --deterministic (then --rtf "
        "is a number, default 5)",
    )
    p.add_argument(
        "--figures",
        action="store_true",
        help="every run draws its own figures too (default: the campaign's only; rattle plot DIR later)",
    )
    p.add_argument("--draw-prior", action="store_true", help="every run draws its prior mean (see rattle run)")

    p = sub.add_parser("faults", help="run a scenario once per fault of the fault matrix and tabulate the outcomes")
    p.add_argument("scenario")
    p.add_argument("--out", required=True, help="output folder (replaced only when the matrix completes)")
    p.add_argument("--only", default=None, help="comma-separated fault names (default: the whole matrix)")
    p.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    p.add_argument("--rtf", type=float, default=5.0, help="real-time factor where the fault allows (default 5)")
    p.add_argument("--seed", type=int, default=None, help="random seed (default: the scenario's)")
    p.add_argument(
        "--inject-at",
        type=float,
        default=fault_matrix.INJECT_AT_S,
        help="sim time of the mid-run injections (default %.0f s)" % fault_matrix.INJECT_AT_S,
    )

    p = sub.add_parser("plot", help="write the figures of a recorded run folder again from its run.bag")
    p.add_argument("dir")
    p.add_argument("--scenario", default=None, help="scenario of the run (default: DIR/scenario.yaml)")

    p = sub.add_parser("sim", help="run the simulator on a scenario with a scripted wrench profile")
    p.add_argument("scenario")
    p.add_argument("--out", required=True, help="output folder (replaced only when the run completes)")
    p.add_argument("--rtf", type=float, default=None, help="real-time factor (default: the scenario's)")
    p.add_argument("--seed", type=int, default=None, help="random seed (default: the scenario's)")
    p.add_argument("--duration", type=float, default=80.0, help="sim seconds to run (default 80)")
    p.add_argument("--profile", default=None, help="wrench profile YAML (default: astrobee_sim_lite demo profile)")

    p = sub.add_parser("replay", help="run the parameter estimator offline over a recorded bag")
    p.add_argument("bag")
    p.add_argument("--scenario", default=None, help="prior and noise (default: the estimator's built-in defaults)")
    p.add_argument(
        "--robot",
        default=None,
        help="prior and noise for a bag from the robot: the estimator's settings keys (prior_theta, "
        "prior_sigma, com_offset, sigma_velocity ...), e.g. rattle_estimator/config/astrobee_robot.yaml",
    )
    p.add_argument(
        "--robot-config",
        default=None,
        help="FSW's robot config (astrobee/config/robots/NAME.config) whose nozzle trims the inverse FAM "
        "applies to a bag's hw/pmc/command (default: the scenario's fsw.robot_config)",
    )
    p.add_argument("--ns", default="", help="robot namespace the bag was recorded under, e.g. /queen")
    p.add_argument("--json", default=None, help="also write the final estimate as JSON")

    p = sub.add_parser("validate", help="check a scenario file")
    p.add_argument("scenario")

    p = sub.add_parser("bench", help="run the component benchmarks")
    p.add_argument("--out", default=os.path.join("results", "bench"))
    p.add_argument("--scenario", default="iss_default")

    p = sub.add_parser(
        "missions",
        help="the generalisation benchmark: each scenario family a deterministic "
        "campaign in both modes, and how the missions ended",
    )
    p.add_argument("--out", required=True)
    p.add_argument("--draws", type=int, default=25, help="draws per family (default 25)")
    p.add_argument("--first-draw", type=int, default=1)
    p.add_argument(
        "--families",
        type=lambda v: [x for x in v.split(",") if x],
        default=None,
        help="comma-separated names in scenarios/families/ (default: %s)"
        % ",".join(("passage", "slalom", "corridor", "cluttered_node")),
    )
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--report-only", action="store_true", help="report the campaigns already in --out")

    args = parser.parse_args(argv)
    try:
        if args.command == "validate":
            s = scenario_mod.load(scenario_mod.resolve(args.scenario))
            print("%s: ok (%d obstacles, %d events)" % (s["name"], len(s["obstacles"]), len(s["events"])))
            return 0
        if args.command in _COMMANDS:
            return importlib.import_module("rattle_tools." + _COMMANDS[args.command]).run(args)
    except InputError as e:
        print("rattle: error: %s" % e, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return 2


if __name__ == "__main__":
    sys.exit(main())
