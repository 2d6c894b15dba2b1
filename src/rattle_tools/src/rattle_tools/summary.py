"""summary.json of a run (the keys docs/running.md, "Reading the figures", lists, plus what the run itself adds)."""
import math

import numpy as np

from rattle_tools import bag_data, geometry


def clearances(data, scenario):
    """Clearance of the robot sphere at every truth pose, against the obstacles in force then."""
    return clearances_at(data, scenario, data.pose_t, data.position)


def clearances_at(data, scenario, t, positions):
    """Clearance of the robot sphere centred at `positions` (rows, at times `t`), against the obstacles in
    force at each time."""
    radius = scenario["robot"]["radius"]
    out = np.full(len(t), np.inf)
    if not data.obstacle_sets:
        return out
    stamps = [s for s, _ in data.obstacle_sets] + [np.inf]
    for i, (start, obstacles) in enumerate(data.obstacle_sets):
        mask = (t >= start - 1e-9) & (t < stamps[i + 1] - 1e-9)
        if i == 0:
            mask |= t < start
        if obstacles and mask.any():
            out[mask] = geometry.sphere_clearance(positions[mask], radius, obstacles)
    return out


def _estimate_at(data, t):
    """The index of the last estimate at or before sim time t; None without one (or without t)."""
    if t is None or not len(data.estimate_t):
        return None
    k = int(np.searchsorted(np.asarray(data.estimate_t, dtype=float), t + 1e-9, side="right")) - 1
    return k if k >= 0 else None


def _sigma_at(data, t):
    """The estimate's sigma (named) of the last estimate at or before sim time t; None without one."""
    k = _estimate_at(data, t) if len(data.sigma) else None
    return _named(data.sigma[k]) if k is not None else None


def _angle_between(q1, q2):
    d = min(1.0, abs(float(np.dot(q1, q2)) / (np.linalg.norm(q1) * np.linalg.norm(q2))))
    return 2.0 * math.acos(d)


PARAM_NAMES = ("mass", "ixx", "iyy", "izz")  # theta's components, in order


def _named(values):
    return {n: float(values[i]) for i, n in enumerate(PARAM_NAMES)}


def _finite_or_none(x):
    return float(x) if x is not None and math.isfinite(x) else None


def truth_theta_at(scenario, t):
    """The simulator's theta = [m, Ixx, Iyy, Izz] at sim time t: robot.truth plus every payload attached by
    then (the simulator adds mass and inertia, astrobee_sim_lite/simulator.cc)."""
    truth = scenario["robot"]["truth"]
    theta = np.array([truth["mass"]] + list(truth["inertia"]), dtype=float)
    for e in scenario.get("events") or []:
        if e.get("type") == "attach_payload" and e["t"] <= t:
            theta += np.array([e["mass"]] + list(e["inertia"]), dtype=float)
    return theta


def truth_com_at(scenario, t):
    """The simulator's centre of mass (body frame) at sim time t: robot.truth's, or the last payload's own
    com_offset attached by then (astrobee_sim_lite/simulator.cc takes it as the robot's)."""
    com = np.array(scenario["robot"]["truth"].get("com_offset") or [0.0, 0.0, 0.0], dtype=float)
    for e in scenario.get("events") or []:
        if e.get("type") == "attach_payload" and e["t"] <= t and e.get("com_offset") is not None:
            com = np.array(e["com_offset"], dtype=float)
    return com


def _com_report(data, scenario):
    """The estimated centre of mass at the end against the truth: error, sigma, inside 3 sigma per axis, and
    how far FSW's belief was."""
    if data.com_estimate is None:
        return None
    t, com, sigma, believed = data.com_estimate
    truth = truth_com_at(scenario, t)
    err = np.asarray(com) - truth
    return {
        "estimate_m": [float(x) for x in com],
        "truth_m": [float(x) for x in truth],
        "error_m": [float(x) for x in err],
        "sigma_m": [float(x) for x in sigma],
        "within_3_sigma": [bool(abs(e) <= 3 * s) for e, s in zip(err, sigma)],
        "belief_error_m": float(np.linalg.norm(np.asarray(believed) - truth)),
    }


# Time-averaged NEES: one sample per this much stamp time, and none this close after a payload event
# (the estimator cannot know of a grasp before it has seen its effect).
NEES_PERIOD_S = 1.0
NEES_EVENT_SKIP_S = 10.0


def _nees_samples(data, scenario):
    """The estimates NEES is sampled at: (index, error against the truth in force) one per NEES_PERIOD_S of
    stamp time, none within NEES_EVENT_SKIP_S after a payload event."""
    events = [e["t"] for e in scenario.get("events") or [] if e.get("type") == "attach_payload"]
    next_t = -math.inf
    for i, (t, theta) in enumerate(zip(data.estimate_t, data.theta)):
        if t < next_t or any(0.0 <= t - te < NEES_EVENT_SKIP_S for te in events):
            continue
        next_t = t + NEES_PERIOD_S
        yield i, np.asarray(theta) - truth_theta_at(scenario, t)


def time_averaged_nees(data, scenario):
    """Mean over the run of (theta - truth)' P^-1 (theta - truth) at 1 Hz of the estimate's stamps (4 dof:
    chi-square(4) for a consistent filter, mean 4), with the number of samples."""
    if not len(data.covariance):
        return None, 0
    values = []
    for i, err in _nees_samples(data, scenario):
        cov = data.covariance[i]
        try:
            values.append(float(err @ np.linalg.solve(np.asarray(cov).reshape(4, 4), err)))
        except np.linalg.LinAlgError:
            continue
    return (float(np.mean(values)) if values else None), len(values)


# summary.json's estimator.relative_to for a run whose thrust scale was calibrated (its theta the robot's own).
RELATIVE_TO_CALIBRATED = "robot (thrust scale calibrated against mob/inertia's mass)"
# Learned: the mass within 1 %, each inertia within 3 % of the truth in force (issue 32's figures).
LEARNED_WITHIN = (0.01, 0.03, 0.03, 0.03)
# One run's time-averaged NEES outside the 95 % band of a single chi-square(4) is flagged (the time average
# of correlated samples varies less than one sample, so this flags fewer runs than it could).
NEES_RUN_BAND = (0.484, 11.143)


def learning_times(data, scenario, handover_at):
    """Per parameter, the stamp from which the relative error against the truth in force stays within
    LEARNED_WITHIN to the end (None: not learned at the end), from the start and from RATTLE's hand-over."""
    out = {}
    if not len(data.theta):
        return out
    t = np.asarray(data.estimate_t, float)
    truth = np.array([truth_theta_at(scenario, x) for x in t])
    rel = np.abs(np.asarray(data.theta, float) - truth) / truth
    for i, n in enumerate(PARAM_NAMES):
        bad = np.nonzero(rel[:, i] > LEARNED_WITHIN[i])[0]
        if len(bad) and bad[-1] == len(t) - 1:
            at = None
        else:
            at = float(t[bad[-1] + 1]) if len(bad) else float(t[0])
        out[n] = {
            "from_start_s": at,
            "from_handover_s": (max(0.0, at - handover_at) if at is not None and handover_at is not None else None),
        }
    return out


def at_goal(data, scenario, t):
    """The estimate as the robot arrived (the last at or before sim time t): its relative error against the
    truth in force then, and whether each parameter was learned (LEARNED_WITHIN); None without an arrival."""
    k = _estimate_at(data, t) if len(data.theta) else None
    if k is None:
        return None
    truth = truth_theta_at(scenario, float(data.estimate_t[k]))
    rel = np.abs(np.asarray(data.theta[k], float) - truth) / truth
    return {
        "t_s": float(data.estimate_t[k]),
        "relative_error": {n: float(rel[i]) for i, n in enumerate(PARAM_NAMES)},
        "learned": {n: bool(rel[i] <= LEARNED_WITHIN[i]) for i, n in enumerate(PARAM_NAMES)},
    }


def nees_per_parameter(data, scenario):
    """Time-averaged e_i^2 / sigma_i^2 per parameter (chi-square(1): mean 1), sampled as time_averaged_nees."""
    values = [
        (err / np.maximum(np.asarray(data.sigma[i], float), 1e-300)) ** 2 for i, err in _nees_samples(data, scenario)
    ]
    if not values:
        return None
    mean = np.mean(values, axis=0)
    return {n: float(mean[i]) for i, n in enumerate(PARAM_NAMES)}


def _calibration_report(data):
    """The thrust-scale calibration at the end (rattle/calibration), or None when the run has none."""
    if not data.calibration:
        return None
    t, phase, k, k_sigma, known_mass = data.calibration[-1][:5]
    frozen = next((c[0] for c in data.calibration if c[1] == 3), None)
    return {
        "phase": bag_data.CALIBRATION_PHASES.get(phase, str(phase)),
        "thrust_scale": k,
        "thrust_scale_sigma": k_sigma,
        "known_mass": known_mass,
        "frozen_at_s": frozen,
        "fam_relative_estimate": _named(data.fam_theta[-1]) if data.calibrated and len(data.fam_theta) else None,
        "fam_relative_sigma": _named(data.fam_sigma[-1]) if data.calibrated and len(data.fam_sigma) else None,
    }


def _estimator_report(data, truth, scenario, goal_at=None):
    """Final relative errors, whether the truth lies within 3 sigma per parameter, the time-averaged NEES (and
    whether it is outside a run's band), per parameter, and when each parameter was learned."""
    if not len(data.theta):
        return None
    final, sigma = data.theta[-1], data.sigma[-1]
    nees, samples = time_averaged_nees(data, scenario)
    handover_at = (handover_report(data) or {}).get("rattle_in_control_at_s")
    return {
        "final_relative_error": {n: abs(final[i] - truth[n]) / truth[n] for i, n in enumerate(PARAM_NAMES)},
        "within_3_sigma": {n: bool(abs(final[i] - truth[n]) <= 3 * sigma[i]) for i, n in enumerate(PARAM_NAMES)},
        "nees_time_averaged": nees,
        "nees_samples": samples,
        "nees_per_parameter": nees_per_parameter(data, scenario),
        "inconsistent": (bool(not NEES_RUN_BAND[0] <= nees <= NEES_RUN_BAND[1]) if nees is not None else None),
        "learned": learning_times(data, scenario, handover_at),
        "at_goal": at_goal(data, scenario, goal_at),
        # With FSW's simulator's blower (actuator: fsw_sim) the applied force is not what the FAM's model
        # says: uncalibrated, theta is then relative to the FAM's thrust model (issue 32), not the robot's own.
        "relative_to": (
            RELATIVE_TO_CALIBRATED
            if data.calibrated
            else "fam_thrust_model"
            if scenario.get("actuator") == "fsw_sim"
            else "robot"
        ),
        "calibration": _calibration_report(data),
        "resets": int(data.estimate_resets),
        "model_changes": int(data.model_changes),
        "estimates": int(len(data.theta)),
        "centre_of_mass": _com_report(data, scenario),
    }


# timing_ms component -> (diagnostics status name, key prefix); each node counts its own compute times
# and the ones longer than its period (summary.json's timing_ms).
TIMED_COMPONENTS = {
    "global_planner": ("rattle_planner/global", "solve_ms"),
    "local_planner": ("rattle_planner/local", "solve_ms"),
    "controller": ("rattle_control", "tick_ms"),
    "mrpi": ("rattle_control", "mrpi_ms"),
    "estimator": ("rattle_estimator", "update_ms"),
}


def component_timing(data):
    """{component: {n, p50, p95, max, period, missed}} [ms] from each node's last diagnostics."""
    out = {}
    for component, (status, prefix) in TIMED_COMPONENTS.items():
        values = data.diagnostics.get(status, {})
        if prefix + "_n" not in values:
            out[component] = None
            continue
        out[component] = {
            "n": int(values[prefix + "_n"]),
            "p50": values[prefix + "_p50"],
            "p95": values[prefix + "_p95"],
            "max": values[prefix + "_max"],
            "period": values[prefix + "_period"],
            "missed": int(values[prefix + "_missed"]),
        }
    return out


def _coordinator_report(data):
    """Outcome of a RATTLE run from the coordinator's rattle/status."""
    coordinator = [s for s in data.statuses if s[1] == "coordinator"]
    final = coordinator[-1] if coordinator else None
    # The coordinator's own time to the goal (from its start to DONE); its status stream alone may not show
    # the start: rattle/status is sampled, and a fast first global plan leaves GLOBAL_PLANNING unpublished.
    start = next((s[0] for s in coordinator if s[2] in (1, 2, 3)), None)  # planning / tracking
    done = next((s[0] for s in coordinator if s[2] == 4), None)  # DONE
    own_time = data.diagnostics.get("rattle_planner/coordinator", {}).get("time_to_goal_s")
    faults = [s[3] for s in coordinator if s[2] == 5]
    timing = component_timing(data)
    return {
        "phase": final[2] if final else None,
        "reason": final[3] if final else None,
        "done": bool(final and final[2] == 4),
        "time_to_goal_s": (
            None
            if done is None
            else own_time
            if own_time is not None and own_time > 0.0
            else (done - start)
            if start is not None
            else None
        ),
        # when it was DONE, in sim time (time_to_goal_s counts from the coordinator's start, the hand-over)
        "done_at_s": done,
        "global_replans": int(final[4]) if final else 0,
        "faults": faults,
        "timing_ms": {k: v for k, v in timing.items() if v is not None},
        "missed_periods": {k: v["missed"] for k, v in timing.items() if v is not None},
        "local_plans": len(data.local_plans),
        "local_fallbacks": sum(1 for p in data.local_plans if p[3]),
        "global_retries": int(data.diagnostics.get("rattle_planner/global", {}).get("retries", 0)),
        "local_retries": int(data.diagnostics.get("rattle_planner/local", {}).get("retries", 0)),
        "local_time_limit_fallbacks": int(
            data.diagnostics.get("rattle_planner/local", {}).get("time_limit_fallbacks", 0)
        ),
    }


def bridge_wrench_error(data):
    """How far the FSW bridge's wrench (what RATTLE's estimator was given) is from the simulator's ground
    truth: at each truth sample, the bridge wrench in force then (zero-order hold), the truth's torque moved
    to the centre of mass the FAM was told. None without both topics."""
    if not len(data.bridge_wrench_t) or not len(data.wrench_t) or data.fsw_com is None:
        return None
    com = np.asarray(data.fsw_com)
    truth = np.asarray(data.wrench)
    # tau_com = tau_origin + (origin - com) x F
    truth_torque = truth[:, 3:] + np.cross(-com, truth[:, :3])
    idx = np.searchsorted(data.bridge_wrench_t, data.wrench_t, side="right") - 1
    ok = idx >= 0
    if not np.any(ok):
        return None
    bridge = data.bridge_wrench[idx[ok]]
    df = np.linalg.norm(bridge[:, :3] - truth[ok, :3], axis=1)
    dt = np.linalg.norm(bridge[:, 3:] - truth_torque[ok], axis=1)
    return {
        "samples": int(np.sum(ok)),
        "force_mean_n": float(np.mean(df)),
        "force_max_n": float(np.max(df)),
        "torque_mean_nm": float(np.mean(dt)),
        "torque_max_nm": float(np.max(dt)),
    }


def handover_report(data):
    """When the FSW bridge gave RATTLE control and took it back, and why (None without the bridge)."""
    if not data.handovers:
        return None
    granted = next((t for t, _, in_control, _ in data.handovers if in_control), None)
    back = next(((t, reason) for t, phase, in_control, reason in data.handovers if phase == 6), None)
    return {
        "rattle_in_control_at_s": granted,
        "handed_back_at_s": back[0] if back else None,
        "handed_back_reason": back[1] if back else None,
        "final_phase": int(data.handovers[-1][1]),
    }


def tube_report(data, scenario, clear):
    """The tube against the truth: at every control tick (rattle/tube_state) the true error x - z_bar (truth
    interpolated to the tick's stamp) against the Z in force then (rattle/tube's half-spaces), the measured
    error's excursions the controller counted; the robot's clearance less Z's position bound at each truth
    pose (and that bound at the robot's closest approach), and the tube's own clearance: the nominal's
    clearance less Z's position bound at each tick (>= 0: the tube z_bar (+) Z, which holds the robot, is
    clear of every obstacle)."""
    if not len(data.tube_state_t) or not data.tube_sets or len(data.pose_t) < 2 or len(data.twist_t) < 2:
        return None
    t = data.tube_state_t
    truth = np.column_stack(
        [np.interp(t, data.pose_t, data.position[:, i]) for i in range(3)]
        + [np.interp(t, data.twist_t, data.velocity[:, i]) for i in range(3)]
    )
    error = truth - data.tube_nominal
    set_t = np.array([s[0] for s in data.tube_sets])
    which = np.clip(np.searchsorted(set_t, t, side="right") - 1, 0, len(set_t) - 1)
    inside = np.zeros(len(t), dtype=bool)
    feasible = np.array([bool(data.tube_sets[k][3]) for k in which], dtype=bool)
    # Ticks without a feasible tube (the controller holds: no nominal force), and of those the ticks the
    # nominal still moved (> 2 mm/s): flown without a guarantee.
    moving = np.linalg.norm(data.tube_nominal[:, 3:], axis=1) > 0.002
    for k in np.unique(which):
        _, h_mat, h_vec, _ = data.tube_sets[k]
        mask = which == k
        if len(h_vec):
            inside[mask] = np.all(error[mask] @ h_mat.T <= h_vec + 1e-12, axis=1)
    z_p = np.interp(data.pose_t, data.tube_t, data.tube_z_max[:, 0]) if len(data.tube_t) else np.zeros(len(clear))
    margin = clear - z_p
    z_tick = np.interp(t, data.tube_t, data.tube_z_max[:, 0]) if len(data.tube_t) else np.zeros(len(t))
    tube_clear = clearances_at(data, scenario, t, data.tube_nominal[:, :3]) - z_tick
    return {
        "ticks": int(len(t)),
        "true_error_inside_fraction": float(np.mean(inside)),
        "infeasible_ticks": int(np.sum(~feasible)),
        "infeasible_moving_ticks": int(np.sum(~feasible & moving)),
        "measured_error_inside_fraction": float(np.mean(data.tube_inside)),
        "excursions": int(data.tube_excursions),
        "reinitialisations": int(data.tube_reinitialisations),
        "z_position_max_m": float(np.max(data.tube_z_max[:, 0])) if len(data.tube_z_max) else None,
        "z_position_final_m": float(data.tube_z_max[-1, 0]) if len(data.tube_z_max) else None,
        "min_clearance_minus_z_m": float(np.min(margin)) if len(margin) else None,
        "z_position_at_min_clearance_m": float(z_p[np.argmin(clear)]) if len(clear) else None,
        "nominal_clearance_minus_z_m": float(np.min(tube_clear)) if len(tube_clear) else None,
        "z_position_parts_m": tube_parts(data),
    }


def tube_parts(data):
    """What Z's position bound was made of (rattle/tube's parts, each alone), at the first tube, the last
    and where the bound was largest; None for a bag without them."""
    if not data.tube_parts:
        return None
    z_at = dict(zip(data.tube_t, data.tube_z_max[:, 0]))
    largest = max(data.tube_parts, key=lambda p: z_at.get(p[0], 0.0))
    return {
        name: dict(
            t=float(p[0]), z_position_m=float(z_at.get(p[0], float("nan"))), **{k: float(v) for k, v in p[1].items()}
        )
        for name, p in (("first", data.tube_parts[0]), ("largest", largest), ("last", data.tube_parts[-1]))
    }


def bounds_excursion(data, scenario):
    """How far outside the scenario's bounds the truth's centre is at each pose [m] (0 inside)."""
    if not len(data.pose_t) or "bounds" not in scenario:
        return np.zeros(len(data.pose_t))
    lo, hi = np.asarray(scenario["bounds"]["min"], float), np.asarray(scenario["bounds"]["max"], float)
    return np.max(np.maximum(lo - data.position, data.position - hi).clip(min=0.0), axis=1)


def collisions_by_appearance(data, clear, in_collision, radius):
    """How many contact onsets an obstacle's appearance made: at the first sample after the obstacle set
    changed, the robot (clear at the sample before) touches an obstacle that the set before did not hold
    (an event placed it on the robot). A bounds excursion or an obstacle already there is the robot's own."""
    if len(data.obstacle_sets) < 2 or len(clear) < 2:
        return 0
    stamps = np.array([t for t, _ in data.obstacle_sets], dtype=float)
    t = np.asarray(data.pose_t, dtype=float)
    count = 0
    for i in np.flatnonzero(in_collision[1:] & ~in_collision[:-1]) + 1:
        k = int(np.searchsorted(stamps, t[i] + 1e-9, side="right")) - 1
        if k < 1 or stamps[k] <= t[i - 1] + 1e-9 or not clear[i] < 0.0:
            continue  # no change of the set since the sample before, or not an obstacle's contact
        before = {o.get("name") for o in data.obstacle_sets[k - 1][1]}
        touched = [
            o
            for o in data.obstacle_sets[k][1]
            if geometry.sphere_clearance(data.position[i : i + 1], radius, [o])[0] < 0.0
        ]
        if touched and all(o.get("name") not in before for o in touched):
            count += 1
    return count


def summarize(data, scenario, mode, wall_time_s, seed):
    """Dict for summary.json. `data` is bag_data.RunData, `scenario` the validated scenario dict."""
    goal = scenario["goal"]
    clear = clearances(data, scenario)
    # The bounds limit the robot's centre (the module's walls are a radius beyond): leaving them is contact
    # too, counted with the obstacles' (a passage draw's robot once sank 1.8 m through the floor unseen).
    outside = bounds_excursion(data, scenario)
    in_collision = (clear < 0.0) | (outside > 0.0) if len(outside) == len(clear) else clear < 0.0
    collisions = int(np.sum(in_collision[1:] & ~in_collision[:-1]) + (1 if len(clear) and in_collision[0] else 0))
    appeared = collisions_by_appearance(data, clear, in_collision, scenario["robot"]["radius"])

    time_to_goal = None
    reached = False
    if len(data.pose_t):
        dist = np.linalg.norm(data.position - np.asarray(goal["position"]), axis=1)
        speed = np.linalg.norm(data.velocity, axis=1) if len(data.velocity) == len(dist) else np.zeros(len(dist))
        for k in np.nonzero(dist <= goal["tolerance"])[0]:
            if (
                _angle_between(data.orientation[k], goal["orientation"]) <= goal["attitude_tolerance"]
                and speed[k] < 0.01
            ):
                time_to_goal = float(data.pose_t[k])
                break
        reached = bool(
            dist[-1] <= goal["tolerance"]
            and _angle_between(data.orientation[-1], goal["orientation"]) <= goal["attitude_tolerance"]
        )

    sim_diag = data.diagnostics.get("astrobee_sim_lite", {})
    truth = {
        "mass": sim_diag.get("true_mass", scenario["robot"]["truth"]["mass"]),
        "ixx": sim_diag.get("true_ixx", scenario["robot"]["truth"]["inertia"][0]),
        "iyy": sim_diag.get("true_iyy", scenario["robot"]["truth"]["inertia"][1]),
        "izz": sim_diag.get("true_izz", scenario["robot"]["truth"]["inertia"][2]),
    }
    sim_time = float(data.pose_t[-1]) if len(data.pose_t) else 0.0
    steps = np.linalg.norm(np.diff(data.position, axis=0), axis=1) if len(data.position) > 1 else np.zeros(0)
    ekf_rate = (len(data.ekf_t) - 1) / (data.ekf_t[-1] - data.ekf_t[0]) if len(data.ekf_t) > 1 else 0.0
    faults = []
    if data.non_finite:
        faults.append("%d non-finite messages recorded" % data.non_finite)
    if sim_diag.get("state_faults", 0):
        faults.append("simulator reported %d non-finite states" % sim_diag["state_faults"])
    min_clear = float(np.min(clear)) if len(clear) else math.inf

    rattle = _coordinator_report(data) if mode in ("informative", "non-informative") else None
    if rattle:
        reached = reached and rattle["done"]
        time_to_goal = rattle["time_to_goal_s"]
        faults += rattle["faults"]

    return {
        "scenario": scenario["name"],
        "seed": seed,
        "mode": mode,
        "info_aware": (mode == "informative") if rattle else None,
        "reached_goal": reached,
        "time_to_goal_s": time_to_goal,
        "min_clearance_m": _finite_or_none(min_clear),
        "collisions": collisions,
        # ... of which began as an obstacle appeared (an event placed it on the robot: not the robot's motion)
        "collisions_by_appearance": appeared,
        "bounds_excursion_m": float(np.max(outside)) if len(outside) else 0.0,
        "truth": truth,
        "prior": _named([scenario["robot"]["estimate"]["mass"]] + list(scenario["robot"]["estimate"]["inertia"])),
        "estimate": _named(data.theta[-1]) if len(data.theta) else None,
        "sigma": _named(data.sigma[-1]) if len(data.sigma) else None,
        # ... as the robot arrived: the mission's end (a run holds at the goal for a while after it, and a grasp
        # there re-inflates the covariance of a mission already flown)
        "sigma_at_goal": _sigma_at(data, rattle["done_at_s"] if rattle else time_to_goal),
        "global_replans": rattle["global_replans"] if rattle else 0,
        "global_retries": rattle["global_retries"] if rattle else 0,
        "local_retries": rattle["local_retries"] if rattle else 0,
        "local_plans": rattle["local_plans"] if rattle else 0,
        "local_fallbacks": rattle["local_fallbacks"] if rattle else 0,
        "local_time_limit_fallbacks": rattle["local_time_limit_fallbacks"] if rattle else 0,
        "timing_ms": rattle["timing_ms"] if rattle else {},
        "missed_periods": rattle["missed_periods"] if rattle else {},
        "faults": faults,
        "sim_time_s": sim_time,
        "wall_time_s": wall_time_s,
        "real_time_factor": {
            "target": sim_diag.get("real_time_factor_target"),
            "achieved": sim_time / wall_time_s if wall_time_s > 0 else None,
            # the sim loop's own (from its first step, without start-up and report)
            "sim_loop": sim_diag.get("real_time_factor_achieved"),
        },
        # deterministic mode: sim time waited for every component's answer (timeouts: a component that did
        # not answer; late inputs: another component's input that arrived after the update it was due at --
        # either way the run was not deterministic after all); the wall time spent waiting
        "deterministic": {
            "on": bool(sim_diag.get("deterministic")),
            "timeouts": sim_diag.get("deterministic_timeouts"),
            "late_inputs": sim_diag.get("deterministic_late_inputs"),
            "answer_wait_s": sim_diag.get("answer_wait_s"),
        },
        "distance_travelled_m": float(np.sum(steps)),
        "bridge_wrench_error": bridge_wrench_error(data),
        "handover": handover_report(data),
        "max_speed_mps": float(np.max(np.linalg.norm(data.velocity, axis=1))) if len(data.velocity) else 0.0,
        "final": {
            "position": data.position[-1].tolist() if len(data.position) else None,
            "orientation": data.orientation[-1].tolist() if len(data.orientation) else None,
            "velocity": data.velocity[-1].tolist() if len(data.velocity) else None,
        },
        "sim": {
            k: sim_diag.get(k)
            for k in (
                "commands",
                "saturated",
                "rejected_nonfinite",
                "watchdog_trips",
                "events_applied",
                "state_faults",
                "pacing_overruns",
            )
        },
        "rates_hz": {"gnc/ekf": ekf_rate},
        "messages": data.counts,
        "non_finite_messages": data.non_finite,
        "estimator": _estimator_report(
            data, truth, scenario, (rattle["done_at_s"] if rattle else None) if reached else None
        ),
        "tube": tube_report(data, scenario, clear),
        "coordinator": rattle,
    }
