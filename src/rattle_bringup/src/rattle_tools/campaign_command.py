"""`rattle campaign`: a scenario over many seeds in both modes (informative and non-informative), each run a
`rattle run` with its own ROS master, submitted as tasks to a dask.distributed cluster (campaign_engine);
writes the per-run folders, campaign.json, a comparison table with intervals (comparison.md) and the
comparison figures (paper Figs. 8-9).

The campaign is built in OUT.partial, which is kept when the campaign is interrupted: `--resume` then
re-runs only the runs without a complete folder (a run's folder appears only once the run completed)."""
import json
import os
import shutil
import sys
import time

from rattle_tools import campaign_engine, campaign_figures, campaign_table, output, scenario as scenario_mod
from rattle_tools.workspace import InputError

MODES = ("informative", "non-informative")


def parse_rtf(text):
    """--rtf: a positive number."""
    try:
        value = float(text)
    except ValueError:
        raise InputError("--rtf must be a number > 0, not '%s'" % text)
    if not value > 0:
        raise InputError("--rtf must be > 0")
    return value


class Progress:
    """Runs done / failed / ETA: one line rewritten in place on a terminal, else a line per finished run."""

    def __init__(self, total, already_done, stream=sys.stdout):
        self.total, self.done, self.failed = total, already_done, 0
        self.to_run = total - already_done
        self.start = time.monotonic()
        self.stream = stream
        self.tty = stream.isatty()

    def line(self):
        finished = self.done + self.failed
        ran = finished - (self.total - self.to_run)
        elapsed = time.monotonic() - self.start
        eta = "-" if ran <= 0 else "%.0f s" % (elapsed / ran * (self.total - finished))
        width = 30
        bar = "#" * int(round(width * finished / max(1, self.total)))
        return "[%-*s] %d/%d done, %d failed, %.0f s elapsed, ETA %s" % (width, bar, self.done, self.total,
                                                                         self.failed, elapsed, eta)

    def finished(self, message, ok):
        if ok:
            self.done += 1
        else:
            self.failed += 1
        if self.tty:
            self.stream.write("\r\033[K%s\n%s" % (message, self.line()))
        else:
            self.stream.write("%s   (%s)\n" % (message, self.line()))
        self.stream.flush()

    def note(self, message):
        self.stream.write(("\r\033[K%s\n%s" % (message, self.line())) if self.tty else message + "\n")
        self.stream.flush()

    def close(self):
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def _load_run(folder, mode, seed):
    with open(os.path.join(folder, "summary.json")) as f:
        return {"mode": mode, "seed": seed, "exit_code": 0, "summary": json.load(f), "folder": folder}


def _complete(folder):
    return os.path.isfile(os.path.join(folder, "summary.json"))


def open_campaign(out, resume):
    """(absolute out, the campaign's working folder OUT.partial): fresh, or on --resume the interrupted one
    (or the finished campaign's own folder, moved back to be completed again)."""
    out = os.path.abspath(out)
    partial = out + ".partial"
    if os.path.exists(out) and not os.path.isdir(out):
        raise InputError("--out %s exists and is not a folder" % out)
    if resume:
        if not os.path.isdir(partial):
            if not os.path.isdir(out):
                raise InputError("--resume: no campaign at %s (nor %s)" % (out, partial))
            os.rename(out, partial)
        os.makedirs(os.path.join(partial, "logs"), exist_ok=True)
        return out, partial
    return output.prepare(out)


def run_runs(todo, jobs, scheduler, progress, one_line):
    """Runs todo's {key: (spec, folder, log_path)} on the cluster; returns {key: run dict}."""
    finished = {}

    def on_done(spec, result, attempt, error, final):
        _, folder, log_path = todo[spec.key]
        label = "  %-15s seed %3d" % (spec.mode, spec.seed)
        if result is None:
            if final:
                finished[spec.key] = {"mode": spec.mode, "seed": spec.seed, "exit_code": -1, "summary": None,
                                      "folder": folder, "error": error}
                progress.finished("%s: failed twice (%s)" % (label, error), False)
            else:
                progress.note("%s: attempt %d lost (%s)" % (label, attempt, error))
            return
        with open(log_path, "w") as f:
            f.write(result["log"])
        campaign_engine.unpack(result, folder)
        r = {"mode": spec.mode, "seed": spec.seed, "exit_code": result["exit_code"], "summary": result["summary"],
             "folder": folder, "host": result["host"], "attempts": attempt, "wall_s": result["wall_s"]}
        finished[spec.key] = r
        progress.finished("%s: %s" % (label, one_line(r)), r["summary"] is not None)

    with campaign_engine.Cluster(jobs, scheduler) as cluster:
        if scheduler:
            progress.note("rattle campaign: scheduler %s, %d workers" % (scheduler, cluster.workers()))
        cluster.run([spec for spec, _, _ in todo.values()], on_done)
    return finished


def _one_line(r):
    line = campaign_table.one_line(r["summary"], r["exit_code"])
    achieved = _achieved_rtf(r["summary"])
    if achieved is not None:
        line += ", real_time_factor %.1f" % achieved
    return line


def _achieved_rtf(summary):
    return ((summary or {}).get("real_time_factor") or {}).get("achieved")


def run(args):
    scenario_path = scenario_mod.resolve(args.scenario)
    scenario = scenario_mod.load(scenario_path)
    if args.seeds < 1:
        raise InputError("--seeds must be >= 1")
    if args.jobs < 1:
        raise InputError("--jobs must be >= 1")
    rtf = parse_rtf(args.rtf)
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    with open(scenario_path) as f:
        scenario_text = f.read()
    out, staging = open_campaign(args.out, getattr(args, "resume", False))
    try:
        jobs = [(mode, seed) for seed in seeds for mode in MODES]
        todo, runs = {}, []
        for mode, seed in jobs:
            key = "%s/seed_%d" % (mode, seed)
            folder = os.path.join(staging, mode, "seed_%d" % seed)
            if _complete(folder):
                runs.append(_load_run(folder, mode, seed))
                continue
            spec = campaign_engine.RunSpec(key, os.path.basename(scenario_path), scenario_text, mode, seed, rtf,
                                           getattr(args, "draw_prior", False))
            os.makedirs(os.path.dirname(folder), exist_ok=True)
            todo[key] = (spec, folder, os.path.join(staging, "logs", "%s_seed_%d.log" % (mode, seed)))
        engine = ("scheduler %s" % args.scheduler) if getattr(args, "scheduler", None) else \
            "%d local dask workers" % args.jobs
        print("rattle campaign: %s, seeds %d..%d, both modes (%d runs%s), %s, real_time_factor %s" %
              (scenario["name"], seeds[0], seeds[-1], len(jobs),
               "; resumed: %d complete, %d to run" % (len(runs), len(todo)) if getattr(args, "resume", False) else "",
               engine, rtf), flush=True)
        progress = Progress(len(jobs), len(runs))
        if todo:
            runs += run_runs(todo, args.jobs, getattr(args, "scheduler", None), progress, _one_line).values()
        progress.close()
        result = finish(scenario["name"], seeds, runs, staging)
    except KeyboardInterrupt:
        print("\nrattle campaign: interrupted; the completed runs are kept in %s (rattle campaign ... --resume)" %
              staging, file=sys.stderr)
        raise
    output.commit(staging, out)
    table = campaign_table.markdown(result)
    print(table)
    print("rattle campaign: wrote %s/campaign.json, comparison.md, %s and one folder per run" %
          (out, ", ".join(result["figures"])))
    return 0 if result["all_reached_without_collision"] else 1


def finish(name, seeds, runs, staging):
    """campaign.json, comparison.md and the figures in `staging`; returns campaign.json's content."""
    runs.sort(key=lambda r: (MODES.index(r["mode"]), r["seed"]))
    result = campaign_table.compare(name, seeds, runs)
    result["figures"] = campaign_figures.write_all(runs, result, staging)
    result["runs"] = [dict({k: v for k, v in r.items() if k != "summary"}, folder=os.path.relpath(r["folder"], staging))
                      for r in runs]
    # per run: sim time / wall time of the whole `rattle run` (start-up and report included)
    result["real_time_factor_achieved"] = {"%s/seed_%d" % (r["mode"], r["seed"]): _achieved_rtf(r["summary"])
                                           for r in runs if r["summary"]}
    output.write_results(staging, "campaign.json", result, "comparison.md", campaign_table.markdown(result))
    return result
