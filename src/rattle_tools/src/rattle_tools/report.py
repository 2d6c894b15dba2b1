"""The results of a recorded run: summary.json, the estimate's time series and the figures, written next to
its bag."""
import os
import re

import numpy as np
import yaml

from rattle_tools import bag_data, output, summary


ESTIMATES = "estimates.npz"


def copy_scenario(source, target):
    """The scenario file next to a run's results. A relative fsw.robot_config (a path from the scenario's own
    folder) is made absolute in the copy, which then lives elsewhere; the rest of the file is copied as it is."""
    with open(source) as f:
        text = f.read()
    config = ((yaml.safe_load(text) or {}).get("fsw") or {}).get("robot_config")
    if isinstance(config, str) and config and not os.path.isabs(config):
        absolute = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(source)), config))
        # Only the line that holds it (the file's comments and spelling kept); a flow mapping is rewritten too.
        pattern = re.compile(r"(robot_config\s*:\s*)(['\"]?)" + re.escape(config) + r"\2")
        text, n = pattern.subn(lambda m: m.group(1) + absolute, text, count=1)
        if n != 1:
            raise ValueError("%s: fsw.robot_config %r not found in the text" % (source, config))
    with open(target, "w") as f:
        f.write(text)


def write(bag, scenario, mode, wall_time_s, seed, folder, with_figures=True):
    """Reads `bag`, writes `folder`/summary.json, a copy of the scenario file (scenario.yaml, so that
    `rattle plot` and a rerun need nothing else) and the figures (unless not `with_figures`: `rattle plot`
    draws them later from the bag); returns the summary dict. Also `folder`/estimates.npz: rattle/param_est's
    t, theta and sigma (ESTIMATES), what a campaign's comparison figures draw, so that they need not open
    every run's bag again (that was most of a 100-run campaign's report)."""
    copy_scenario(scenario["_file"], os.path.join(folder, "scenario.yaml"))
    data = bag_data.read(bag)
    result = summary.summarize(data, scenario, mode, wall_time_s, seed)
    if with_figures:
        from rattle_tools import figures  # matplotlib: only when drawing
    result["figures"] = (
        figures.write_all(
            data, scenario, summary.clearances(data, scenario), folder, result["truth"], result["timing_ms"]
        )
        if with_figures
        else []
    )
    np.savez(
        os.path.join(folder, ESTIMATES),
        t=data.estimate_t,
        theta=np.reshape(data.theta, (-1, 4)),
        sigma=np.reshape(data.sigma, (-1, 4)),
    )
    # Last, and whole or not at all (written aside, then renamed): a folder with a summary is complete, and
    # `rattle campaign --resume` trusts it whenever the campaign was interrupted.
    output.write_json(os.path.join(folder, "summary.json"), result, indent=2)
    return result
