"""`rattle bench`: runs every component benchmark and merges them into bench.json."""
import json
import os
import subprocess
import tempfile

from rattle_tools import output, scenario as scenario_mod
from rattle_tools.workspace import binary, package_dir


# (package, executable, extra arguments): each takes OUT.json, a scenario file, then the extras.
# The planner benchmark loads the planners' shipped configs, as the nodes do.
def _benchmarks():
    planner_config = os.path.join(package_dir("rattle_planner"), "config")
    return [
        ("rattle_core", "rattle_core_bench", []),
        ("astrobee_sim_lite", "astrobee_sim_lite_bench", []),
        (
            "rattle_estimator",
            "rattle_estimator_bench",
            [os.path.join(package_dir("astrobee_sim_lite"), "config", "excitation_120s.yaml")],
        ),
        ("rattle_control", "rattle_control_bench", []),
        # The local planner's information on fixed problems is compared with the planner of 077f240.
        (
            "rattle_planner",
            "rattle_planner_bench",
            [
                "100",
                os.path.join(planner_config, "global_planner.yaml"),
                os.path.join(planner_config, "local_planner.yaml"),
                os.path.join(package_dir("rattle_planner"), "bench", "local_reference_077f240.json"),
            ],
        ),
    ]


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario_mod.load(scenario_path)
    os.makedirs(args.out, exist_ok=True)
    merged = {}
    with tempfile.TemporaryDirectory() as tmp:
        for package, name, extra in _benchmarks():
            part = os.path.join(tmp, name + ".json")
            # One core, as the design's figures are stated.
            subprocess.run(["taskset", "-c", "0", binary(package, name), part, scenario_path] + extra, check=True)
            with open(part) as f:
                merged.update(json.load(f))
            # The planner benchmark's per-problem figures (the local planner's fixed problems).
            problems = os.path.join(tmp, name + "_local_problems.json")
            if os.path.exists(problems):
                os.replace(problems, os.path.join(args.out, "local_planner_problems.json"))
    path = os.path.join(args.out, "bench.json")
    output.write_json(path, merged, indent=2, sort_keys=True)
    print("rattle bench: wrote %s (%d components)" % (path, len(merged)))
    return 0
