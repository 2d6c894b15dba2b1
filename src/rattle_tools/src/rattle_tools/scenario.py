"""Scenario loading through the C++ validator, so Python sees exactly what the nodes see."""
import json
import os
import subprocess

from rattle_tools.workspace import InputError, binary, bringup_path


def resolve(path_or_name):
    """A scenario path, or the name of one in rattle_bringup's scenarios/ or of a family file in
    scenarios/families/ (with or without .yaml)."""
    scenarios = bringup_path("scenarios")
    families = os.path.join(scenarios, "families")
    candidates = [path_or_name] + [
        os.path.join(d, path_or_name + ext) for d in (scenarios, families) for ext in ("", ".yaml")
    ]
    for c in candidates:
        if os.path.isfile(c):
            return os.path.abspath(c)
    raise InputError("scenario '%s' not found (looked for %s)" % (path_or_name, ", ".join(candidates)))


def load(path):
    """Validated scenario as a dict with every default filled in; InputError naming the bad key."""
    out = subprocess.run(
        [binary("rattle_core", "rattle_validate_scenario"), path, "--json"],
        capture_output=True,
        text=True,
        encoding="utf-8",
        errors="replace",
        check=False,
    )
    if out.returncode != 0:
        message = out.stderr.strip() or "invalid scenario %s" % path
        raise InputError(message[len("error: ") :] if message.startswith("error: ") else message)
    scenario = json.loads(out.stdout)
    scenario["_file"] = os.path.abspath(path)  # where it came from (copied next to a run's results)
    return scenario


def flies_through_fsw(scenario):
    """Whether RATTLE flies this scenario through FSW's interfaces (FAM, PMC, flight mode, FSW's controller,
    the bridge): every `actuator: fam` or `fsw_sim` scenario. `actuator: ideal` is for algorithm tests only:
    RATTLE then commands the body wrench directly and its estimator reads the simulator's ground truth."""
    return scenario.get("actuator") in ("fam", "fsw_sim")


def draw_prior(path, seed, out_path):
    """A copy of the scenario file at `path` with robot.estimate drawn from N(truth, sigma^2) (each parameter
    independently, with the scenario's prior sigma; redrawn until the mass exceeds 1 kg and the inertias are
    positive and satisfy the triangle inequality), written to `out_path`; returns the drawn estimate. The
    random stream is the seed's own (numpy's PCG64 seeded with [seed, 0x5e1f]), so a seed gives the same prior on
    any machine."""
    import numpy as np
    import yaml

    scenario = load(path)
    with open(path) as f:
        text = yaml.safe_load(f)
    truth = scenario["robot"]["truth"]
    mean = np.array([truth["mass"]] + list(truth["inertia"]), dtype=float)
    sigma = np.array(scenario["robot"]["estimate"]["sigma"], dtype=float)
    rng = np.random.Generator(np.random.PCG64([seed, 0x5E1F]))
    while True:
        draw = mean + sigma * rng.standard_normal(4)
        i = draw[1:]
        if draw[0] > 1.0 and np.all(i > 0) and all(i[k] <= i[(k + 1) % 3] + i[(k + 2) % 3] for k in range(3)):
            break
    robot = text.setdefault("robot", {})
    estimate = dict(robot.get("estimate") or {})
    estimate.update(
        {"mass": float(draw[0]), "inertia": [float(v) for v in draw[1:]], "sigma": [float(v) for v in sigma]}
    )
    robot["estimate"] = estimate
    with open(out_path, "w") as f:
        f.write(
            "# %s with the prior mean drawn from N(truth, sigma^2), seed %d (rattle run --draw-prior)\n"
            % (os.path.basename(path), seed)
        )
        yaml.safe_dump(text, f, sort_keys=False)
    return draw.tolist()
