"""`rattle plot DIR`: the figures of a recorded run again, from DIR/run.bag (after a change to the plotting,
or for a bag recorded by `roslaunch launch/iss_rattle.launch record:=true`)."""
import json
import os
import shutil

from rattle_tools import bag_data, figures, scenario as scenario_mod, summary
from rattle_tools.workspace import InputError


def run(args):
    folder = os.path.abspath(args.dir)
    bag = os.path.join(folder, "run.bag")
    if not os.path.isfile(bag):
        raise InputError("%s: no run.bag in this folder" % folder)
    scenario_path = args.scenario or os.path.join(folder, "scenario.yaml")
    if not os.path.isfile(scenario_path) and not args.scenario:
        raise InputError("%s: no scenario.yaml in this folder; name the scenario with --scenario" % folder)
    scenario = scenario_mod.load(scenario_mod.resolve(scenario_path))
    previous = {}
    summary_path = os.path.join(folder, "summary.json")
    if os.path.isfile(summary_path):
        with open(summary_path) as f:
            previous = json.load(f)
    data = bag_data.read(bag)
    truth = previous.get("truth") or summary.summarize(data, scenario, "plot", 0.0, None)["truth"]
    timing = previous.get("timing_ms") or summary.component_timing(data)
    timing = {k: v for k, v in timing.items() if v}
    staging = os.path.join(folder, ".figures.partial")
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    try:
        names = figures.write_all(data, scenario, summary.clearances(data, scenario), staging, truth, timing)
        for name in names:
            os.replace(os.path.join(staging, name), os.path.join(folder, name))
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    print("rattle plot: wrote %s into %s" % (", ".join(names), folder))
    return 0
