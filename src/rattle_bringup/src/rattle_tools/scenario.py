"""Scenario loading through the C++ validator, so Python sees exactly what the nodes see."""
import json
import os
import subprocess

from rattle_tools.workspace import InputError, binary, bringup_path


def resolve(path_or_name):
    """A scenario path, or the name of one in rattle_bringup's scenarios/ (with or without .yaml)."""
    scenarios = bringup_path("scenarios")
    candidates = [path_or_name, os.path.join(scenarios, path_or_name), os.path.join(scenarios, path_or_name + ".yaml")]
    for c in candidates:
        if os.path.isfile(c):
            return os.path.abspath(c)
    raise InputError("scenario '%s' not found (looked for %s)" % (path_or_name, ", ".join(candidates)))


def load(path):
    """Validated scenario as a dict with every default filled in; InputError naming the bad key."""
    out = subprocess.run([binary("rattle_core", "rattle_validate_scenario"), path, "--json"],
                         capture_output=True, text=True, check=False)
    if out.returncode != 0:
        message = out.stderr.strip() or "invalid scenario %s" % path
        raise InputError(message[len("error: "):] if message.startswith("error: ") else message)
    scenario = json.loads(out.stdout)
    scenario["_file"] = os.path.abspath(path)  # where it came from (copied next to a run's results)
    return scenario


def flies_through_fsw(scenario):
    """Whether RATTLE flies this scenario through FSW's interfaces (FAM, PMC, flight mode, FSW's controller,
    the bridge): every `actuator: fam` scenario. `actuator: ideal` is for algorithm tests only: RATTLE then
    commands the body wrench directly and its estimator reads the simulator's ground truth."""
    return scenario.get("actuator") == "fam"
