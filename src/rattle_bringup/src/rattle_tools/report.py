"""The results of a recorded run: summary.json and the figures, written next to its bag."""
import json
import os
import shutil

from rattle_tools import bag_data, summary


def write(bag, scenario, mode, wall_time_s, seed, folder, with_figures=True):
    """Reads `bag`, writes `folder`/summary.json, a copy of the scenario file (scenario.yaml, so that
    `rattle plot` and a rerun need nothing else) and the figures (unless not `with_figures`: `rattle plot`
    draws them later from the bag); returns the summary dict."""
    shutil.copyfile(scenario["_file"], os.path.join(folder, "scenario.yaml"))
    data = bag_data.read(bag)
    result = summary.summarize(data, scenario, mode, wall_time_s, seed)
    if with_figures:
        from rattle_tools import figures  # matplotlib: only when drawing
    result["figures"] = figures.write_all(data, scenario, summary.clearances(data, scenario), folder, result["truth"],
                                          result["timing_ms"]) if with_figures else []
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(result, f, indent=2)
    return result
