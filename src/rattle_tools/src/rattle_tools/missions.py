"""The generalisation benchmark (`rattle missions`): the scenario families under scenarios/families/, each a
deterministic campaign in both modes, and per family and mode how the missions ended.

A run ends well when it reaches the goal with no collision, or when it refuses correctly: a FAULT that
names the narrowest passage ("no route flyable with the current tube"), at rest, where no route from where
the robot stopped keeps the clearance the guarantee needs (the planner's "flying needs X m") from every
obstacle with the robot Z's position bound inside the bounds (the planners shrink the bounds by it):
rattle_tools.route's bottleneck, the check independent of the planner, in the obstacles as the robot was told
of them when it refused (a perceived obstacle, the crew, is seen displaced by the navigation bias of the
moment) and, printed beside, as they were. A draw whose only contact began as an obstacle appeared (its
event put the crew on the robot, wherever the robot's route took it) is invalid: listed, and left out of
every figure. Everything else is a failure, listed with its cause."""
import json
import math
import os
import re

import numpy as np
import yaml

from rattle_tools import bag_data, family
from rattle_tools import route as route_mod

FAMILIES = ("passage", "slalom", "corridor", "cluttered_node")
_NEEDS = re.compile(r"flying needs ([0-9.]+) m")
INERTIAS = ("ixx", "iyy", "izz")


def classify(summary, route, room=None):
    """(outcome, detail) of one run: outcome is goal, refused (correctly), or failed. `room`: for a refusal,
    refusal_room's {"seen", "truth"}; without it (no bag) the draw's zero-error bottleneck from the start."""
    if summary is None:
        return "failed", "did not complete"
    if summary["collisions"]:
        detail = "collision (min clearance %s m, out of bounds by %.3f m)" % (
            _fmt(summary.get("min_clearance_m")),
            summary.get("bounds_excursion_m") or 0.0,
        )
        if summary.get("collisions_by_appearance", 0) >= summary["collisions"]:
            return "invalid", "an obstacle appeared on the robot: " + detail
        return "failed", detail
    if summary["reached_goal"]:
        return "goal", ""
    faults = summary.get("faults") or []
    reason = faults[-1] if faults else "no goal within the duration limit (%.0f s)" % summary.get("sim_time_s", 0.0)
    refusal = next((f for f in faults if "no route flyable" in f), None)
    if refusal:
        needs = _NEEDS.search(refusal)
        needed = float(needs.group(1)) if needs else math.inf
        speed = np.linalg.norm((summary.get("final") or {}).get("velocity") or [0.0, 0.0, 0.0])
        hand = summary.get("handover") or {}
        after = None
        if hand.get("handed_back_at_s") is not None and hand.get("rattle_in_control_at_s") is not None:
            after = hand["handed_back_at_s"] - hand["rattle_in_control_at_s"]
        seen = (route or {}).get("bottleneck_m") if room is None else room.get("seen")
        where = (
            "(zero error, from the start: %s m)" % _fmt((route or {}).get("bottleneck_m"))
            if room is None
            else "from where it stopped, as the robot saw the world (as it was: %s m)" % _fmt(room.get("truth"))
        )
        detail = "refused: needs %.3f m, the best route leaves %s m %s%s, final speed %.3f m/s" % (
            needed,
            _fmt(seen),
            where,
            "" if after is None else ", %.1f s after the hand-over" % after,
            speed,
        )
        # Within 30 s of when the route could have closed: the hand-over, or an obstacle appearing after it.
        late = (room or {}).get("after_s", after)
        if seen is not None and seen < needed and speed < 0.01 and (late is None or late <= 30.0):
            return "refused", detail
        return "failed", "wrongly " + detail
    return "failed", reason[:200]


def refusal_room(run_folder, draw_yaml, summary):
    """For a refusal: the best route's clearance (rattle_tools.route's bottleneck) from the robot's final
    position to the goal with the bounds shrunk by Z's position bound then (rattle/tube, as the planners
    shrink them), in the obstacles rattle/obstacles held when RATTLE handed back ("seen") and in the truth's
    then ("truth"), and how long after the route could have closed it came ("after_s": from the hand-over or
    the last obstacle that appeared before the refusal, whichever is later), from the run's bag; else None."""
    faults = (summary or {}).get("faults") or []
    refusal = next((f for f in faults if "no route flyable" in f), None)
    bag = os.path.join(run_folder, "run.bag")
    final = ((summary or {}).get("final") or {}).get("position")
    if refusal is None or final is None or not os.path.isfile(bag) or not os.path.isfile(draw_yaml):
        return None
    data = bag_data.read(bag)
    hand = summary.get("handover") or {}
    back = hand.get("handed_back_at_s")
    back = summary.get("sim_time_s", math.inf) if back is None else back
    tube_t = np.asarray(data.tube_t, dtype=float)
    before = np.flatnonzero(tube_t <= back + 1e-9)
    shrink = float(data.tube_z_max[before[-1], 0]) if len(before) else 0.0
    with open(draw_yaml) as f:
        scene = family.load_scenario(yaml.safe_load(f))
    goal = scene["goal"]["position"]
    out = {}
    for key, sets in (("seen", data.reported_obstacle_sets), ("truth", data.obstacle_sets)):
        held = [obstacles for t, obstacles in sets if t <= back + 1e-9]
        grid = route_mod.Grid(
            dict(scene, obstacles=held[-1] if held else scene["obstacles"]),
            family.ROUTE_RESOLUTION,
            shrink=shrink,
            keep=(final, goal),
        )
        room = route_mod.bottleneck(grid, final, goal)
        out[key] = float(room) if math.isfinite(room) else -math.inf
    appeared = [t for t, _ in data.obstacle_sets[1:] if t <= back + 1e-9]
    since = max([hand.get("rattle_in_control_at_s") or 0.0] + appeared)
    out["after_s"] = back - since if math.isfinite(back) else None
    return out


def _fmt(x):
    return "-" if x is None else "%.3f" % x


def family_report(campaign):
    """Per mode: the counts, the ratios and the failures of one family's campaign.json (its runs' summaries
    read from their folders)."""
    draws = campaign.get("draws") or {}
    out = {}
    outcomes = {
        (r["mode"], r["seed"]): classify(
            r.get("summary"), (draws.get(str(r["seed"])) or {}).get("route"), r.get("refusal_room")
        )
        for r in campaign["runs"]
    }
    # A draw whose event put an obstacle on the robot tests nothing the stack does: left out of both modes
    # (the two modes compare the same draws), listed where it happened.
    invalid_draws = {seed for (_, seed), (outcome, _) in outcomes.items() if outcome == "invalid"}
    for mode in ("informative", "non-informative"):
        runs = [r for r in campaign["runs"] if r["mode"] == mode]
        rows = []
        for r in runs:
            summary = r.get("summary")
            route = (draws.get(str(r["seed"])) or {}).get("route")
            outcome, detail = outcomes[(mode, r["seed"])]
            if r["seed"] in invalid_draws and outcome != "invalid":
                outcome, detail = "invalid", "left out: the other mode's run of this draw is invalid (%s: %s)" % (
                    outcome,
                    detail or "-",
                )
            lb = (route or {}).get("lower_bound_s")
            t = (summary or {}).get("time_to_goal_s")
            tube = (summary or {}).get("tube") or {}
            rows.append(
                {
                    "draw": r["seed"],
                    "outcome": outcome,
                    "detail": detail,
                    "time_ratio": t / lb if (t is not None and lb) else None,
                    "replans": (summary or {}).get("global_replans"),
                    "ticks": tube.get("ticks") or 0,
                    "inside": tube.get("true_error_inside_fraction"),
                    "infeasible_moving_ticks": tube.get("infeasible_moving_ticks"),
                    # the information effect is judged where the mission ended: at the goal when reached
                    "sigma": (summary or {}).get("sigma_at_goal") or (summary or {}).get("sigma"),
                    "grasps_before_end": _grasps_before_end(summary, draws.get(str(r["seed"]))),
                }
            )
        invalid_rows = [r for r in rows if r["outcome"] == "invalid"]
        invalid = len(invalid_rows)
        rows = [r for r in rows if r["outcome"] != "invalid"]
        n = len(rows)
        goal = sum(r["outcome"] == "goal" for r in rows)
        refused = sum(r["outcome"] == "refused" for r in rows)
        ticks = sum(r["ticks"] for r in rows)
        inside = sum(r["ticks"] * r["inside"] for r in rows if r["inside"] is not None)
        ratios = [r["time_ratio"] for r in rows if r["time_ratio"] is not None]
        out[mode] = {
            "draws": n,
            "invalid": invalid,
            "goal": goal,
            "refused": refused,
            "ends_well_fraction": (goal + refused) / n if n else None,
            "refused_fraction": refused / n if n else None,
            "collisions": sum(1 for r in rows if r["detail"].startswith("collision")),
            "true_error_inside_fraction": inside / ticks if ticks else None,
            "infeasible_moving_ticks": sum(r["infeasible_moving_ticks"] or 0 for r in rows),
            "median_time_over_lower_bound": float(np.median(ratios)) if ratios else None,
            "median_replans": float(np.median([r["replans"] for r in rows if r["replans"] is not None]))
            if rows
            else None,
            "final_sigma_mean": {p: _mean([(r["sigma"] or {}).get(p) for r in rows]) for p in INERTIAS},
            "failures": ["draw %d: %s" % (r["draw"], r["detail"]) for r in rows if r["outcome"] == "failed"],
            "refusals": ["draw %d: %s" % (r["draw"], r["detail"]) for r in rows if r["outcome"] == "refused"],
            "invalid_draws": ["draw %d: %s" % (r["draw"], r["detail"]) for r in invalid_rows],
        }
        out[mode]["rows"] = rows
    info, non = out["informative"]["final_sigma_mean"], out["non-informative"]["final_sigma_mean"]
    out["sigma_ratio_all_draws"] = {p: (info[p] / non[p] if info[p] and non[p] else None) for p in INERTIAS}
    # Judged draw by draw, the same robot and scene in both modes: the ratio of the two final sigmas, and over
    # the draws their geometric mean (ratios average in the log). A mean of sigmas would be the statistic of
    # the few largest: runs that ended just after a grasp re-inflated the covariance. And like with like: a
    # draw whose grasp came before one mode's end and after the other's compares a covariance just
    # re-inflated with one that had the whole flight (an informative run is slower, so it meets a late grasp
    # more often). Those draws are left out, and counted.
    pairs = {}
    for mode in ("informative", "non-informative"):
        for r in out[mode].pop("rows"):
            pairs.setdefault(r["draw"], {})[mode] = r
    same = [
        p
        for p in pairs.values()
        if len(p) == 2
        and p["informative"]["grasps_before_end"] is not None
        and p["informative"]["grasps_before_end"] == p["non-informative"]["grasps_before_end"]
    ]
    out["sigma_pairs"] = len(same)
    out["sigma_pairs_left_out"] = sorted(d for d, p in pairs.items() if not any(p is q for q in same))
    ratio = {}
    for p in INERTIAS:
        logs = []
        for q in same:
            a, b = (q["informative"]["sigma"] or {}).get(p), (q["non-informative"]["sigma"] or {}).get(p)
            if a and b and math.isfinite(a) and math.isfinite(b) and a > 0 and b > 0:
                logs.append(math.log(a / b))
        ratio[p] = math.exp(float(np.mean(logs))) if logs else None
    out["sigma_ratio"] = ratio
    return out


def _grasps_before_end(summary, draw):
    """How many of the draw's grasps had happened when the run ended (at DONE, else at the end of the run);
    None when unknown."""
    if summary is None:
        return None
    grasps = (draw or {}).get("grasps_s")
    if grasps is None:
        return 0 if not (draw or {}).get("payload") else None
    end = (summary.get("coordinator") or {}).get("done_at_s")
    if end is None:
        end = summary.get("sim_time_s")
    if end is None:
        return None
    return sum(1 for t in grasps if t <= end)


def _mean(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(values)) if values else None


def load_campaign(folder):
    """campaign.json of a finished campaign, each run with its summary."""
    with open(os.path.join(folder, "campaign.json")) as f:
        campaign = json.load(f)
    for seed, draw in (campaign.get("draws") or {}).items():
        path = os.path.join(folder, "draws", "draw_%s.yaml" % seed)
        if "grasps_s" not in draw and os.path.isfile(path):  # a campaign from before describe() kept them
            with open(path) as f:
                draw["grasps_s"] = family.grasp_times((yaml.safe_load(f) or {}).get("events"))
    for r in campaign["runs"]:
        path = os.path.join(folder, r["folder"], "summary.json")
        r["summary"] = json.load(open(path)) if os.path.isfile(path) else None
        r["refusal_room"] = refusal_room(
            os.path.join(folder, r["folder"]), os.path.join(folder, "draws", "draw_%s.yaml" % r["seed"]), r["summary"]
        )
    return campaign


def markdown(reports):
    lines = [
        "| family | mode | draws | goal | refused | ends well | collisions | true error in Z | "
        "moving w/o tube (ticks) | time / lower bound (median) | replans (median) | sigma info/non-info "
        "(Ixx, Iyy, Izz) |",
        "|" + "---|" * 12,
    ]
    for name, rep in reports.items():
        for mode in ("informative", "non-informative"):
            m = rep[mode]
            ratio = rep["sigma_ratio"]
            lines.append(
                "| %s | %s | %s | %d | %d | %s | %d | %s | %d | %s | %s | %s |"
                % (
                    name,
                    mode,
                    "%d" % m["draws"] + (" (+%d invalid)" % m["invalid"] if m.get("invalid") else ""),
                    m["goal"],
                    m["refused"],
                    _pct(m["ends_well_fraction"]),
                    m["collisions"],
                    _pct(m["true_error_inside_fraction"], 3),
                    m["infeasible_moving_ticks"],
                    _fmt2(m["median_time_over_lower_bound"]),
                    _fmt2(m["median_replans"]),
                    ", ".join(_fmt2(ratio[p]) for p in INERTIAS) if mode == "informative" else "",
                )
            )
    lines.append("")
    for name, rep in reports.items():
        left = rep.get("sigma_pairs_left_out") or []
        lines.append(
            "- %s: sigma ratio (geometric mean over draws) on %d draws%s; the ratio of the mean sigmas "
            "over every draw %s"
            % (
                name,
                rep.get("sigma_pairs", 0),
                " (left out, a grasp between the two modes' ends or no end: %s)" % ", ".join(map(str, left))
                if left
                else "",
                ", ".join(_fmt2(rep["sigma_ratio_all_draws"][p]) for p in INERTIAS),
            )
        )
    for name, rep in reports.items():
        for mode in ("informative", "non-informative"):
            for kind, label in (("failures", "failure"), ("refusals", "refusal"), ("invalid_draws", "invalid draw")):
                for line in rep[mode].get(kind, []):
                    lines.append("- %s, %s, %s: %s" % (name, mode, label, line))
    return "\n".join(lines) + "\n"


def _pct(x, digits=0):
    return "-" if x is None else ("%." + str(digits) + "f %%") % (100.0 * x)


def _fmt2(x):
    return "-" if x is None else "%.2f" % x


def families_folder():
    from rattle_tools import workspace

    return workspace.bringup_path(os.path.join("scenarios", "families"))


def run(args):
    """`rattle missions`: a deterministic campaign per family (rattle campaign FAMILY --draws N), then the
    report, printed and written to OUT/missions.md and OUT/missions.json."""
    from rattle_tools import campaign_command, output

    families = args.families or list(FAMILIES)
    os.makedirs(args.out, exist_ok=True)
    reports = {}
    for name in families:
        path = os.path.join(families_folder(), name + ".yaml")
        folder = os.path.join(args.out, name)
        if not (getattr(args, "report_only", False) and os.path.isfile(os.path.join(folder, "campaign.json"))):
            campaign_command.run(_campaign_args(path, folder, args))
        reports[name] = family_report(load_campaign(folder))
    text = markdown(reports)
    print(text)
    output.write_results(
        args.out,
        "missions.json",
        {"families": reports, "draws": args.draws, "first_draw": args.first_draw},
        "missions.md",
        text,
    )
    return 0


class _CampaignArgs:
    pass


def _campaign_args(path, folder, args):
    a = _CampaignArgs()
    a.scenario, a.out, a.draws, a.first_seed, a.jobs = path, folder, args.draws, args.first_draw, args.jobs
    a.seeds, a.scheduler, a.resume, a.rtf, a.nondeterministic, a.figures, a.draw_prior = (
        None,
        None,
        os.path.isdir(folder + ".partial"),
        None,
        False,
        False,
        False,
    )
    return a
