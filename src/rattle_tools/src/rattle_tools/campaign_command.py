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

import yaml

from rattle_tools import (
    campaign_engine,
    campaign_figures,
    campaign_table,
    family as family_mod,
    output,
    scenario as scenario_mod,
)
from rattle_tools.workspace import InputError

MODES = ("informative", "non-informative")


def parse_rtf(text, deterministic):
    """--rtf: a positive number, or "max" (deterministic runs: the sim paced only by the components)."""
    if str(text).lower() == "max":
        if not deterministic:
            raise InputError("--rtf max needs deterministic runs (without --nondeterministic)")
        return "max"
    try:
        value = float(text)
    except ValueError:
        raise InputError("--rtf must be a number > 0 or 'max', not '%s'" % text)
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
        return "[%-*s] %d/%d done, %d failed, %.0f s elapsed, ETA %s" % (
            width,
            bar,
            self.done,
            self.total,
            self.failed,
            elapsed,
            eta,
        )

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
        label = "  %-28s" % spec.key
        if result is None:
            if final:
                finished[spec.key] = {
                    "mode": spec.mode,
                    "seed": spec.seed,
                    "exit_code": -1,
                    "summary": None,
                    "folder": folder,
                    "error": error,
                }
                progress.finished("%s: failed twice (%s)" % (label, error), False)
            else:
                progress.note("%s: attempt %d lost (%s)" % (label, attempt, error))
            return
        with open(log_path, "w") as f:
            f.write(result["log"])
        campaign_engine.unpack(result, folder)
        r = {
            "mode": spec.mode,
            "seed": spec.seed,
            "exit_code": result["exit_code"],
            "summary": result["summary"],
            "folder": folder,
            "host": result["host"],
            "attempts": attempt,
            "wall_s": result["wall_s"],
        }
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


def _plan_scenario(args, staging):
    """[(index, scenario name, scenario file text)] of the campaign, its name and its unit ("seed" or "draw").
    A scenario runs over --seeds seeds; a family file over --draws draws (each draw's file written to
    staging/draws/, once: a resumed campaign reuses the draws it made)."""
    path = scenario_mod.resolve(args.scenario)
    if family_mod.is_family(path):
        fam = family_mod.Family(path)
        n = args.draws if getattr(args, "draws", None) is not None else fam.default_draws
        if n < 1:
            raise InputError("--draws must be >= 1")
        first = args.first_seed
        items, described = [], {}
        folder = os.path.join(staging, "draws")
        for k in range(first, first + n):
            draw_path = os.path.join(folder, "draw_%d.yaml" % k)
            if not os.path.isfile(draw_path):
                fam.write(k, folder)
            with open(draw_path) as f:
                text = f.read()
            route_path = os.path.join(folder, "draw_%d.route.json" % k)
            route = None
            if os.path.isfile(route_path):
                with open(route_path) as f:
                    route = json.load(f)
            described[str(k)] = family_mod.describe(yaml.safe_load(text), route)
            items.append((k, "draw_%d.yaml" % k, text))
        return items, {"family": fam.name, "file": os.path.basename(path), "draws": described}, "draw"
    if getattr(args, "draws", None) is not None:
        raise InputError("--draws is for a family file (a top-level `family:`); %s is a scenario: use --seeds" % path)
    scenario = scenario_mod.load(path)
    if args.seeds is None or args.seeds < 1:
        raise InputError("--seeds must be >= 1")
    with open(path) as f:
        text = f.read()
    return (
        [(seed, os.path.basename(path), text) for seed in range(args.first_seed, args.first_seed + args.seeds)],
        {"scenario": scenario["name"]},
        "seed",
    )


def run(args):
    if args.jobs < 1:
        raise InputError("--jobs must be >= 1")
    deterministic = not getattr(args, "nondeterministic", False)
    given = getattr(args, "rtf", None)
    rtf = parse_rtf(given if given is not None else ("max" if deterministic else "5"), deterministic)
    scenario_mod.resolve(args.scenario)  # a missing file is bad input before any folder is made
    out, staging = open_campaign(args.out, getattr(args, "resume", False))
    try:
        items, about, unit = _plan_scenario(args, staging)
    except BaseException:
        if not getattr(args, "resume", False):
            shutil.rmtree(staging, ignore_errors=True)
        raise
    name = about.get("family") or about["scenario"]
    seeds = [k for k, _, _ in items]
    try:
        todo, runs = {}, []
        for k, scenario_name, text in items:
            for mode in MODES:
                key = "%s/%s_%d" % (mode, unit, k)
                folder = os.path.join(staging, key)
                if not _complete(folder) and _complete(folder + ".delivered"):
                    # A run a worker finished and moved next to its folder, interrupted before it was put in place.
                    campaign_engine.unpack({"delivered": folder + ".delivered"}, folder)
                if _complete(folder):
                    runs.append(_load_run(folder, mode, k))
                    continue
                spec = campaign_engine.RunSpec(
                    key,
                    scenario_name,
                    text,
                    mode,
                    k,
                    rtf,
                    getattr(args, "draw_prior", False),
                    deterministic,
                    getattr(args, "figures", False),
                )
                spec.folder = os.path.abspath(folder)  # used by a LocalCluster's workers only
                os.makedirs(os.path.dirname(folder), exist_ok=True)
                todo[key] = (spec, folder, os.path.join(staging, "logs", "%s_%s_%d.log" % (mode, unit, k)))
        engine = (
            ("scheduler %s" % args.scheduler)
            if getattr(args, "scheduler", None)
            else "%d local dask workers" % args.jobs
        )
        print(
            "rattle campaign: %s%s, %ss %d..%d, both modes (%d runs%s), %s, real_time_factor %s, %s"
            % (
                "family " if unit == "draw" else "",
                name,
                unit,
                seeds[0],
                seeds[-1],
                2 * len(items),
                "; resumed: %d complete, %d to run" % (len(runs), len(todo)) if getattr(args, "resume", False) else "",
                engine,
                rtf,
                "deterministic" if deterministic else "paced against the wall clock",
            ),
            flush=True,
        )
        progress = Progress(2 * len(items), len(runs))
        if todo:
            runs += run_runs(todo, args.jobs, getattr(args, "scheduler", None), progress, _one_line).values()
        progress.close()
        result = finish(name, seeds, runs, staging, about, unit)
    except KeyboardInterrupt:
        print(
            "\nrattle campaign: interrupted; the completed runs are kept in %s (rattle campaign ... --resume)"
            % staging,
            file=sys.stderr,
        )
        raise
    output.commit(staging, out)
    table = campaign_table.markdown(result)
    print(table)
    print(
        "rattle campaign: wrote %s/campaign.json, comparison.md, %s and one folder per run"
        % (out, ", ".join(result["figures"]))
    )
    return 0 if result["all_reached_without_collision"] else 1


def finish(name, seeds, runs, staging, about, unit="seed"):
    """campaign.json, comparison.md and the figures in `staging`; returns campaign.json's content."""
    runs.sort(key=lambda r: (MODES.index(r["mode"]), r["seed"]))
    result = campaign_table.compare(name, seeds, runs)
    result["unit"] = unit
    result.update({k: v for k, v in about.items() if k != "scenario"})
    result["figures"] = campaign_figures.write_all(runs, result, staging)
    result["runs"] = [
        dict({k: v for k, v in r.items() if k != "summary"}, folder=os.path.relpath(r["folder"], staging)) for r in runs
    ]
    # per run: sim time / wall time of the whole `rattle run` (start-up and report included)
    result["real_time_factor_achieved"] = {
        "%s/%s_%d" % (r["mode"], unit, r["seed"]): _achieved_rtf(r["summary"]) for r in runs if r["summary"]
    }
    output.write_results(staging, "campaign.json", result, "comparison.md", campaign_table.markdown(result))
    return result
