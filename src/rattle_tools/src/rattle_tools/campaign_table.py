"""The comparison of a campaign's two modes: per-mode statistics over the seeds, the informative over
non-informative ratios, and the table printed and written as comparison.md."""
import math

import numpy as np

from rattle_tools import campaign_stats as stats
from rattle_tools import summary as summary_mod

PARAMS = ("mass", "ixx", "iyy", "izz")
INERTIAS = ("ixx", "iyy", "izz")
SIGMA_RATIO_TARGET = 0.6  # informative mean final sigma <= 0.6 x non-informative, per inertia


def one_line(summary, exit_code):
    """A run in one line, for the progress output."""
    if summary is None:
        return "did not complete (exit %d)" % exit_code
    sig = summary.get("sigma") or {}
    return "%s, %s s, clearance %s m, %d collisions, sigma I [%s]" % (
        "goal" if summary["reached_goal"] else "NO GOAL",
        "%.1f" % summary["time_to_goal_s"] if summary.get("time_to_goal_s") is not None else "-",
        "%.3f" % summary["min_clearance_m"] if summary.get("min_clearance_m") is not None else "inf",
        summary["collisions"],
        ", ".join("%.2g" % sig.get(p, math.nan) for p in INERTIAS),
    )


def _mean(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(values)) if values else None


def _relative_error(summary, name):
    est, truth = summary.get("estimate"), summary.get("truth")
    if not est or not truth:
        return None
    return abs(est[name] - truth[name]) / truth[name]


def chi2_quantile(p, k):
    """Quantile p of chi-square(k) (Wilson-Hilferty; within 0.1 % for k >= 40)."""
    z = math.sqrt(2.0) * _erfinv(2.0 * p - 1.0)
    return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3


def _erfinv(y):
    # Newton on erf from Winitzki's start (|error| < 1e-12 after three steps).
    a = 0.147
    ln = math.log(1.0 - y * y)
    x = math.copysign(
        math.sqrt(math.sqrt((2.0 / (math.pi * a) + ln / 2.0) ** 2 - ln / a) - (2.0 / (math.pi * a) + ln / 2.0)), y
    )
    for _ in range(3):
        x -= (math.erf(x) - y) / (2.0 / math.sqrt(math.pi) * math.exp(-x * x))
    return x


def nees_stats(summaries):
    """Mean over runs of the time-averaged NEES (4 dof), and the 95 % band of the mean of that many
    chi-square(4) variables (chi2(4N) / N): conservative for time averages, whose variance is smaller."""
    values = [((s.get("estimator") or {}).get("nees_time_averaged")) for s in summaries]
    values = [v for v in values if v is not None and math.isfinite(v)]
    if not values:
        return None
    n = len(values)
    band = [chi2_quantile(0.025, 4 * n) / n, chi2_quantile(0.975, 4 * n) / n]
    mean = float(np.mean(values))
    return {
        "runs": n,
        "mean": mean,
        "band_95": band,
        "inside_band": bool(band[0] <= mean <= band[1]),
        "max_run": float(np.max(values)),
    }


def _tube_stats(summaries):
    tubes = [s.get("tube") for s in summaries if s.get("tube")]
    if not tubes:
        return None
    ticks = sum(t["ticks"] for t in tubes)
    return {
        "runs": len(tubes),
        "ticks": ticks,
        "true_error_inside_fraction": sum(t["true_error_inside_fraction"] * t["ticks"] for t in tubes) / ticks,
        "worst_run_inside_fraction": min(t["true_error_inside_fraction"] for t in tubes),
        "excursions": sum(t["excursions"] for t in tubes),
        "reinitialisations": sum(t["reinitialisations"] for t in tubes),
        "min_clearance_minus_z_m": _min_of(tubes, "min_clearance_minus_z_m"),
        "clearance_at_least_z_runs": sum(
            1 for t in tubes if t.get("min_clearance_minus_z_m") is not None and t["min_clearance_minus_z_m"] >= 0.0
        ),
        "nominal_clearance_minus_z_m": _min_of(tubes, "nominal_clearance_minus_z_m"),
    }


def _min_of(tubes, key):
    return min((t[key] for t in tubes if t.get(key) is not None), default=None)


def _mode_stats(runs):
    done = [r["summary"] for r in runs if r["summary"] is not None]
    reached = [s for s in done if s["reached_goal"] and s["collisions"] == 0]
    missed = {}
    for s in done:
        for component, count in (s.get("missed_periods") or {}).items():
            missed[component] = missed.get(component, 0) + count
    return {
        "runs": len(runs),
        "completed": len(done),
        "reached_goal": sum(1 for s in done if s["reached_goal"]),
        "reached_without_collision": len(reached),
        "collisions": int(sum(s["collisions"] for s in done)),
        "min_clearance_m": min(
            (s["min_clearance_m"] for s in done if s.get("min_clearance_m") is not None), default=None
        ),
        "time_to_goal_s": _mean([s.get("time_to_goal_s") for s in done]),
        "global_replans": _mean([s.get("global_replans") for s in done]),
        "global_retries": int(sum(s.get("global_retries") or 0 for s in done)),
        "local_retries": int(sum(s.get("local_retries") or 0 for s in done)),
        "local_fallbacks": int(sum(s.get("local_fallbacks") or 0 for s in done)),
        "local_time_limit_fallbacks": int(sum(s.get("local_time_limit_fallbacks") or 0 for s in done)),
        "local_planner_p95_ms": max(
            (
                ((s.get("timing_ms") or {}).get("local_planner") or {}).get("p95")
                for s in done
                if ((s.get("timing_ms") or {}).get("local_planner") or {}).get("p95") is not None
            ),
            default=None,
        ),
        "final_sigma": {p: _mean([(s.get("sigma") or {}).get(p) for s in done]) for p in PARAMS},
        "final_relative_error": {p: _mean([_relative_error(s, p) for s in done]) for p in PARAMS},
        "mean_inertia_relative_error": _mean([_mean([_relative_error(s, p) for p in INERTIAS]) for s in done]),
        "local_planner_p50_ms": _mean(
            [((s.get("timing_ms") or {}).get("local_planner") or {}).get("p50") for s in done]
        ),
        "missed_periods": missed,
        "nees": nees_stats(done),
        "model_changes": int(sum(((s.get("estimator") or {}).get("model_changes") or 0) for s in done)),
        # runs whose own time-averaged NEES is outside a run's band (summary.NEES_RUN_BAND): flagged, not averaged away
        "inconsistent_runs": [s.get("seed") for s in done if (s.get("estimator") or {}).get("inconsistent")],
        "learned_from_handover_s": {p: _learned_stats(done, p) for p in PARAMS},
        "learned_from_start_s": {p: _learned_stats(done, p, "from_start_s") for p in PARAMS},
        "learned_at_goal": _at_goal_stats(done),
        # mean over runs of each parameter's time-averaged e^2 / sigma^2 (chi-square(1): 1 when consistent)
        "nees_per_parameter": {
            p: _mean([((s.get("estimator") or {}).get("nees_per_parameter") or {}).get(p) for s in done])
            for p in PARAMS
        },
        "within_3_sigma_fraction": _mean(
            [
                float(np.mean(list(((s.get("estimator") or {}).get("within_3_sigma") or {}).values())))
                for s in done
                if (s.get("estimator") or {}).get("within_3_sigma")
            ]
        ),
        "tube": _tube_stats(done),
        "intervals": _intervals(runs, done),
    }


def _learned_stats(done, p, key="from_handover_s"):
    """Median time from RATTLE's hand-over (key "from_handover_s"; "from_start_s": from the run's start) until
    parameter p stayed learned (summary.LEARNED_WITHIN), over the runs that learned it, and how many did."""
    times = [(((s.get("estimator") or {}).get("learned") or {}).get(p) or {}).get(key) for s in done]
    got = [t for t in times if t is not None]
    return {"median_s": float(np.median(got)) if got else None, "learned": len(got), "runs": len(done)}


def _at_goal_stats(done):
    """Over the runs that arrived: how many had each parameter learned (summary.LEARNED_WITHIN) as the robot
    arrived, and how many had all four."""
    got = [((s.get("estimator") or {}).get("at_goal") or {}).get("learned") for s in done]
    got = [g for g in got if g]
    return {
        "runs": len(got),
        "all": sum(1 for g in got if all(g.values())),
        **{p: sum(1 for g in got if g.get(p)) for p in PARAMS},
    }


def _at_goal(mode, p):
    st = mode.get("learned_at_goal")
    if not st or not st["runs"]:
        return "-"
    return "%d/%d" % (st[p], st["runs"])


def _flagged(mode):
    runs = mode.get("inconsistent_runs")
    if runs is None:
        return "-"
    return "%d%s" % (len(runs), (" (%s)" % ", ".join(str(r) for r in runs)) if runs else "")


def _learned(mode, p, key="learned_from_handover_s"):
    st = (mode.get(key) or {}).get(p)
    if not st:
        return "-"
    return "%s in %d/%d" % (_fmt(st["median_s"], "%.1f"), st["learned"], st["runs"])


def _intervals(runs, done):
    """95 % intervals: success (reached without collision) and collision rates over every run (a run that did
    not complete counts as a failure), means of time to goal, clearance and final sigma over the completed."""
    ok = sum(1 for s in done if s["reached_goal"] and s["collisions"] == 0)
    return {
        "success_rate": stats.wilson(ok, len(runs)),
        "collision_rate": stats.wilson(sum(1 for s in done if s["collisions"] > 0), len(done)),
        "time_to_goal_s": stats.mean_interval([s.get("time_to_goal_s") for s in done]),
        "min_clearance_m": stats.mean_interval([s.get("min_clearance_m") for s in done]),
        "final_sigma": {p: stats.mean_interval([(s.get("sigma") or {}).get(p) for s in done]) for p in PARAMS},
    }


def _by_seed(runs, mode, value):
    return {r["seed"]: value(r["summary"]) for r in runs if r["mode"] == mode and r["summary"] is not None}


def _paired(seeds, runs):
    """Per-seed informative - non-informative differences (final sigma, time to goal, min clearance), and the
    sigma ratios' intervals from resampling the seeds together."""
    values = {
        "time_to_goal_s": lambda s: s.get("time_to_goal_s"),
        "min_clearance_m": lambda s: s.get("min_clearance_m"),
    }
    for p in PARAMS:
        values["sigma_" + p] = (lambda q: lambda s: (s.get("sigma") or {}).get(q))(p)
    diffs = {
        k: stats.paired(seeds, _by_seed(runs, "informative", f), _by_seed(runs, "non-informative", f))
        for k, f in values.items()
    }
    ratios, fam_ratios = {}, {}
    for p in PARAMS:
        a, b = _by_seed(runs, "informative", values["sigma_" + p]), _by_seed(
            runs, "non-informative", values["sigma_" + p]
        )
        ratios[p] = stats.ratio_interval([(a.get(s), b.get(s)) for s in seeds])
        f = (lambda q: lambda s: _fam_relative_sigma(s, q))(p)
        a, b = _by_seed(runs, "informative", f), _by_seed(runs, "non-informative", f)
        fam_ratios[p] = stats.ratio_interval([(a.get(s), b.get(s)) for s in seeds])
    return diffs, ratios, fam_ratios


def _fam_relative_sigma(summary, p):
    """Parameter p's final sigma relative to the FAM's thrust model: where the run calibrated the thrust scale k,
    without k's spread (which both modes share: it comes from FSW's configured mass); an uncalibrated run's sigma
    is that already. None for a calibrated run whose summary does not have it (one written before it was)."""
    estimator = summary.get("estimator") or {}
    if estimator.get("relative_to") == summary_mod.RELATIVE_TO_CALIBRATED:
        return ((estimator.get("calibration") or {}).get("fam_relative_sigma") or {}).get(p)
    return (summary.get("sigma") or {}).get(p)


def compare(name, seeds, runs):
    """campaign.json content (without the run list)."""
    by_mode = {mode: _mode_stats([r for r in runs if r["mode"] == mode]) for mode in ("informative", "non-informative")}
    info, plain = by_mode["informative"], by_mode["non-informative"]
    ratio = {}
    for p in PARAMS:
        a, b = info["final_sigma"][p], plain["final_sigma"][p]
        ratio[p] = a / b if a is not None and b else None
    inertia_ratio_ok = all(ratio[p] is not None and ratio[p] <= SIGMA_RATIO_TARGET for p in INERTIAS)
    ei, ep = info["mean_inertia_relative_error"], plain["mean_inertia_relative_error"]
    diffs, ratio_intervals, fam_ratio_intervals = _paired(seeds, runs)
    return {
        "scenario": name,
        "seeds": seeds,
        "modes": by_mode,
        "sigma_ratio_informative_over_non_informative": ratio,
        "sigma_ratio_intervals": ratio_intervals,
        "sigma_ratio_fam_relative_intervals": fam_ratio_intervals,
        "paired_differences": diffs,
        "sigma_ratio_target": SIGMA_RATIO_TARGET,
        "inertia_sigma_ratio_within_target": inertia_ratio_ok,
        "inertia_error_lower_when_informative": bool(ei is not None and ep is not None and ei < ep),
        "all_reached_without_collision": all(by_mode[m]["reached_without_collision"] == len(seeds) for m in by_mode),
    }


def _fmt(x, spec="%.3g"):
    return "-" if x is None else spec % x


def markdown(result):
    """The comparison table (GitHub markdown)."""
    info, plain = result["modes"]["informative"], result["modes"]["non-informative"]
    n = len(result["seeds"])
    rows = [
        (
            "reached goal, no collision",
            "%d/%d" % (info["reached_without_collision"], n),
            "%d/%d" % (plain["reached_without_collision"], n),
            "",
        ),
        ("collisions (total)", str(info["collisions"]), str(plain["collisions"]), ""),
        ("min clearance [m]", _fmt(info["min_clearance_m"], "%.3f"), _fmt(plain["min_clearance_m"], "%.3f"), ""),
        ("mean time to goal [s]", _fmt(info["time_to_goal_s"], "%.1f"), _fmt(plain["time_to_goal_s"], "%.1f"), ""),
        ("mean global replans", _fmt(info["global_replans"], "%.1f"), _fmt(plain["global_replans"], "%.1f"), ""),
        ("global plan retries (total)", str(info.get("global_retries", 0)), str(plain.get("global_retries", 0)), ""),
        ("local plan retries (total)", str(info.get("local_retries", 0)), str(plain.get("local_retries", 0)), ""),
        (
            "local plan fallbacks (total; time limit)",
            "%d; %d" % (info.get("local_fallbacks", 0), info.get("local_time_limit_fallbacks", 0)),
            "%d; %d" % (plain.get("local_fallbacks", 0), plain.get("local_time_limit_fallbacks", 0)),
            "",
        ),
        (
            "local planner p95, worst run [ms]",
            _fmt(info.get("local_planner_p95_ms"), "%.0f"),
            _fmt(plain.get("local_planner_p95_ms"), "%.0f"),
            "",
        ),
    ]
    ratio = result["sigma_ratio_informative_over_non_informative"]
    for p in PARAMS:
        rows.append(
            (
                "mean final sigma %s" % p,
                _fmt(info["final_sigma"][p]),
                _fmt(plain["final_sigma"][p]),
                _fmt(ratio[p], "%.2f"),
            )
        )
    for p in PARAMS:
        rows.append(
            (
                "mean final error %s [%%]" % p,
                _fmt(_pct(info["final_relative_error"][p]), "%.3f"),
                _fmt(_pct(plain["final_relative_error"][p]), "%.3f"),
                "",
            )
        )
    rows.append(
        (
            "mean inertia error [%]",
            _fmt(_pct(info["mean_inertia_relative_error"]), "%.3f"),
            _fmt(_pct(plain["mean_inertia_relative_error"]), "%.3f"),
            "",
        )
    )
    for key, label in (("mean", "time-averaged NEES (mean over runs)"),):
        a, b = info.get("nees"), plain.get("nees")
        rows.append(
            (
                label,
                _fmt(a and a[key], "%.2f"),
                _fmt(b and b[key], "%.2f"),
                "95 %% band [%.2f, %.2f]" % tuple((a or b)["band_95"]) if (a or b) else "",
            )
        )
    rows.append(
        (
            "runs with NEES outside a run's 95 % band (flagged)",
            _flagged(info),
            _flagged(plain),
            "[%.2f, %.2f]" % (0.484, 11.143),
        )
    )
    for p in PARAMS:
        rows.append(
            (
                "%s NEES, time-averaged (mean over runs; 1 when consistent)" % p,
                _fmt((info.get("nees_per_parameter") or {}).get(p), "%.2f"),
                _fmt((plain.get("nees_per_parameter") or {}).get(p), "%.2f"),
                "",
            )
        )
    for p in PARAMS:
        within = "1 %" if p == "mass" else "3 %"
        rows.append(
            ("%s learned (%s), median from hand-over [s]" % (p, within), _learned(info, p), _learned(plain, p), "")
        )
        rows.append(
            (
                "%s learned (%s), median from the start [s]" % (p, within),
                _learned(info, p, "learned_from_start_s"),
                _learned(plain, p, "learned_from_start_s"),
                "",
            )
        )
    for p in PARAMS + ("all",):
        within = "mass 1 %, inertias 3 %" if p == "all" else ("1 %" if p == "mass" else "3 %")
        rows.append(
            ("%s learned (%s) at the goal, runs that arrived" % (p, within), _at_goal(info, p), _at_goal(plain, p), "")
        )
    rows.append(
        ("model changes detected (total)", str(info.get("model_changes", 0)), str(plain.get("model_changes", 0)), "")
    )
    rows.append(
        (
            "parameters inside 3 sigma at the end",
            _fmt(_pct(info.get("within_3_sigma_fraction")), "%.0f%%"),
            _fmt(_pct(plain.get("within_3_sigma_fraction")), "%.0f%%"),
            "",
        )
    )
    ti, tp = info.get("tube"), plain.get("tube")
    rows.append(
        (
            "true error inside Z (ticks)",
            _fmt(_pct(ti and ti["true_error_inside_fraction"]), "%.2f%%"),
            _fmt(_pct(tp and tp["true_error_inside_fraction"]), "%.2f%%"),
            "",
        )
    )
    rows.append(
        (
            "min clearance - Z position bound [m]",
            _fmt(ti and ti["min_clearance_minus_z_m"], "%.3f"),
            _fmt(tp and tp["min_clearance_minus_z_m"], "%.3f"),
            "",
        )
    )
    rows.append(
        (
            "runs with clearance >= Z position bound",
            _fmt(ti and "%d/%d" % (ti["clearance_at_least_z_runs"], ti["runs"]), "%s"),
            _fmt(tp and "%d/%d" % (tp["clearance_at_least_z_runs"], tp["runs"]), "%s"),
            "",
        )
    )
    rows.append(
        (
            "tube's clearance: nominal's - Z position bound [m]",
            _fmt(ti and ti.get("nominal_clearance_minus_z_m"), "%.3f"),
            _fmt(tp and tp.get("nominal_clearance_minus_z_m"), "%.3f"),
            "",
        )
    )
    rows.append(
        (
            "local planner p50 [ms]",
            _fmt(info["local_planner_p50_ms"], "%.0f"),
            _fmt(plain["local_planner_p50_ms"], "%.0f"),
            "",
        )
    )
    rows.append(
        (
            "missed periods (all components)",
            str(sum(info["missed_periods"].values())),
            str(sum(plain["missed_periods"].values())),
            "",
        )
    )
    unit = result.get("unit", "seed")
    lines = [
        "# Campaign: %s%s, %ss %d..%d"
        % ("family " if unit == "draw" else "", result["scenario"], unit, result["seeds"][0], result["seeds"][-1]),
        "",
        "| | informative | non-informative | ratio |",
        "|---|---|---|---|",
    ]
    lines += ["| %s | %s | %s | %s |" % row for row in rows]
    lines += _interval_lines(result)
    lines += [
        "",
        "Inertia sigma ratio <= %.1f for Ixx, Iyy, Izz: %s. Mean inertia error lower when informative: %s."
        % (
            result["sigma_ratio_target"],
            "yes" if result["inertia_sigma_ratio_within_target"] else "NO",
            "yes" if result["inertia_error_lower_when_informative"] else "NO",
        ),
        "",
    ]
    return "\n".join(lines)


def _interval_lines(result):
    """The 95 % intervals: rates (Wilson), means and sigma ratios (bootstrap over runs / seeds), and the paired
    per-seed differences."""
    info, plain = result["modes"]["informative"].get("intervals"), result["modes"]["non-informative"].get("intervals")
    if not info or not plain:
        return []
    rows = [
        (
            "success rate (reached, no collision)",
            stats.fmt(info["success_rate"], "%.2f"),
            stats.fmt(plain["success_rate"], "%.2f"),
            "",
        ),
        ("collision rate", stats.fmt(info["collision_rate"], "%.2f"), stats.fmt(plain["collision_rate"], "%.2f"), ""),
        (
            "mean time to goal [s]",
            stats.fmt(info["time_to_goal_s"], "%.1f"),
            stats.fmt(plain["time_to_goal_s"], "%.1f"),
            stats.fmt((result.get("paired_differences") or {}).get("time_to_goal_s"), "%.1f"),
        ),
        (
            "mean min clearance [m]",
            stats.fmt(info["min_clearance_m"], "%.3f"),
            stats.fmt(plain["min_clearance_m"], "%.3f"),
            stats.fmt((result.get("paired_differences") or {}).get("min_clearance_m"), "%.3f"),
        ),
    ]
    for p in PARAMS:
        rows.append(
            (
                "mean final sigma %s" % p,
                stats.fmt(info["final_sigma"][p]),
                stats.fmt(plain["final_sigma"][p]),
                stats.fmt((result.get("paired_differences") or {}).get("sigma_" + p)),
            )
        )
    for p in PARAMS:
        rows.append(
            (
                "sigma ratio %s (informative / non-informative)" % p,
                stats.fmt((result.get("sigma_ratio_intervals") or {}).get(p), "%.3f"),
                "",
                "",
            )
        )
    for p in PARAMS:
        rows.append(
            (
                "sigma ratio %s relative to the FAM's thrust model (without the thrust scale's spread)" % p,
                stats.fmt((result.get("sigma_ratio_fam_relative_intervals") or {}).get(p), "%.3f"),
                "",
                "",
            )
        )
    return [
        "",
        "## 95 % intervals",
        "",
        "Rates: Wilson score intervals over the runs. Means: percentile bootstrap over the runs (%d resamples). "
        "Paired: informative - non-informative per seed, bootstrap over the seeds; the sigma ratios resample the "
        "seeds with both modes together." % stats.RESAMPLES,
        "",
        "| | informative | non-informative | paired difference |",
        "|---|---|---|---|",
    ] + ["| %s | %s | %s | %s |" % row for row in rows]


def _pct(x):
    return None if x is None else 100.0 * x
