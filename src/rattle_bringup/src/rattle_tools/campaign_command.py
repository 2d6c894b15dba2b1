"""`rattle campaign`: a scenario over many seeds in both modes (informative and non-informative), several
runs at a time, each `rattle run` with its own ROS master; writes the per-run folders, campaign.json, a
comparison table (comparison.md) and the comparison figures (paper Figs. 8-9)."""
import concurrent.futures
import json
import os
import subprocess
import sys

from rattle_tools import campaign_figures, campaign_table, output, scenario as scenario_mod
from rattle_tools.workspace import InputError

MODES = ("informative", "non-informative")


def _run_one(scenario_path, mode, seed, rtf, folder, log_path, draw_prior=False):
    cmd = [sys.executable, "-m", "rattle_tools.cli", "run", scenario_path, "--out", folder, "--seed", str(seed),
           "--rtf", repr(rtf)] + (["--no-info"] if mode == "non-informative" else []) + \
          (["--draw-prior"] if draw_prior else [])
    with open(log_path, "w") as log:
        code = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    summary_path = os.path.join(folder, "summary.json")
    if not os.path.isfile(summary_path):
        return {"mode": mode, "seed": seed, "exit_code": code, "summary": None, "folder": folder}
    with open(summary_path) as f:
        return {"mode": mode, "seed": seed, "exit_code": code, "summary": json.load(f), "folder": folder}


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario = scenario_mod.load(scenario_path)
    if args.seeds < 1:
        raise InputError("--seeds must be >= 1")
    if args.jobs < 1:
        raise InputError("--jobs must be >= 1")
    if not args.rtf > 0:
        raise InputError("--rtf must be > 0")
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    with output.staged(args.out) as (out, staging):
        jobs = [(mode, seed) for seed in seeds for mode in MODES]
        print("rattle campaign: %s, seeds %d..%d, both modes (%d runs), %d at a time, real_time_factor %g" %
              (scenario["name"], seeds[0], seeds[-1], len(jobs), args.jobs, args.rtf))
        runs = []
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(_run_one, scenario_path, mode, seed, args.rtf,
                                   os.path.join(staging, mode, "seed_%d" % seed),
                                   os.path.join(staging, "logs", "%s_seed_%d.log" % (mode, seed)),
                                   getattr(args, "draw_prior", False))
                       for mode, seed in jobs]
            for future in concurrent.futures.as_completed(futures):
                r = future.result()
                s = r["summary"]
                print("  %-15s seed %3d: %s" % (r["mode"], r["seed"], campaign_table.one_line(s, r["exit_code"])),
                      flush=True)
                runs.append(r)
        runs.sort(key=lambda r: (MODES.index(r["mode"]), r["seed"]))
        result = campaign_table.compare(scenario["name"], seeds, runs)
        result["figures"] = campaign_figures.write_all(runs, result, staging)
        for r in runs:
            r["folder"] = os.path.relpath(r["folder"], staging)
        result["runs"] = [{k: v for k, v in r.items() if k != "summary"} for r in runs]
        table = campaign_table.markdown(result)
        output.write_results(staging, "campaign.json", result, "comparison.md", table)
    print(table)
    print("rattle campaign: wrote %s/campaign.json, comparison.md, %s and one folder per run" %
          (out, ", ".join(result["figures"])))
    return 0 if result["all_reached_without_collision"] else 1
