"""Scenario families: a `family:` file draws scenarios from distributions around a base scenario.

    family: iss_random            # the family's name
    base: iss_default             # a scenario (path or name): every key not drawn is the base's
    seed: 1                       # the draws' random stream (draw k uses PCG64([seed, k, attempt]))
    obstacles:                    # ellipsoids, centres uniform in the bounds, axis-aligned
      count: [0, 3]               #   [min, max] number (uniform integer)
      semi_axes: {min: [0.05, 0.05, 0.05], max: [0.25, 0.25, 0.5]}
      keep_base: true             #   keep the base scenario's obstacles as well
    start_goal:                   # start and goal uniform in the bounds (shrunk by the robot's radius)
      min_distance: 1.0           #   [m] between them
      clearance: 0.15             #   [m] free space around each beyond the robot's radius
      yaw: true                   #   goal attitude: a yaw drawn uniformly (else the base's)
    truth:                        # the robot's true parameters (the estimator's prior stays the base's)
      mass: [8.0, 14.0]
      inertia: {min: [0.12, 0.12, 0.12], max: [0.2, 0.2, 0.2]}   # redrawn to satisfy the triangle inequality
      com_offset: 0.005           #   each axis uniform in +- this [m]; FSW is configured with it (fsw.inertia)
      com_error: 0.0              #   [m] ... off by each axis uniform in +- this (FSW's belief is wrong)
    payload: {probability: 0.3, t: [30, 80], mass: [1.0, 5.0],
              inertia: {min: [0.02, 0.02, 0.02], max: [0.06, 0.06, 0.06]},
              offset: 0.2}            #   the payload's own centre, each axis uniform in +- this [m] (body frame):
                                  #   the event's com_offset is the robot's with it (none: the robot's stays)
    astronaut: {probability: 0.3, t: [5, 15], semi_axes: [0.12, 0.12, 0.4], distance_from_start: 0.6}
    noise: {scale: [0.5, 2.0]}    # process and measurement noise of the base, times a factor drawn uniformly
    module:                       # the volume, one of these drawn uniformly (limits on the robot's centre);
      - {name: lab, min: [0, 0, 0], max: [1.0, 4.0, 1.0]}   #   the base's obstacles and events are dropped
    walls:                        # walls across the volume's longest axis, each with one opening
      count: [1, 2]
      gap: [0.7, 1.1]             #   the opening, obstacle face to face [m]
      thickness: 0.1              #   [m]
      gap_axis: wide              #   the opening spans the narrow cross axis and is placed along the wide one
      alternate: false            #   a slalom: successive openings on alternate sides
    astronaut: {..., placement: anywhere}   # or on_path, beside_path (on the start-goal line, or beside it),
                                  #   beside_start (inside the planners' margin, not touching: an escape)
    route: {clearance: 0.03}      # reject draws with no route keeping this beyond contact at zero error
    nav: {}                       # the draws' nav: block, replacing the base's ({}: the schema's defaults)
    actuator: fsw_sim             # the draws' actuator (else the base's)
    rattle: {thrust_calibration: true}   # merged over the base's rattle: block
    fsw: {robot_config: [a.config, b.config]}   # merged over the base's fsw: block; a robot_config list is
                                  #   drawn from uniformly (paths relative to the family file)
    truth: {mass_known: 0.005}    # FSW is configured with the drawn mass (fsw.inertia.mass), off by a
                                  #   relative normal error of this sigma (the robot's own mass is measured)

With `walls`, the start is drawn before the first wall and the goal after the last. Base events whose
obstacle lands on a drawn start or goal are dropped. Every section is optional (absent: the base's value).
A draw is a complete scenario file, validated by the
same C++ validator as every scenario (start and goal free and in bounds ...); an invalid draw is drawn again
(a new attempt of the same stream), so draw k is the same file on any machine."""
import copy
import json
import math
import os
import tempfile

import numpy as np
import yaml

from rattle_tools import route as route_mod
from rattle_tools import scenario as scenario_mod
from rattle_tools.workspace import InputError

# Attempts per draw (each its own stream, so a draw found in fewer is the same whatever this is). A family at
# the edge of what its bounds allow makes a candidate in ~2 % of attempts (learning_fsw: start and goal 1.5 m
# apart in a 2.3 m module), where 200 left draw 66 with none.
MAX_ATTEMPTS = 2000
_SECTIONS = {
    "family",
    "base",
    "seed",
    "draws",
    "obstacles",
    "start_goal",
    "truth",
    "payload",
    "astronaut",
    "noise",
    "module",
    "walls",
    "route",
    "nav",
    "actuator",
    "rattle",
    "fsw",
}
_PLACEMENTS = ("anywhere", "on_path", "beside_path", "beside_start")
ROUTE_RESOLUTION = 0.03  # [m] grid of the route checks (rattle_tools.route)


def is_family(path):
    """Whether the YAML file at `path` is a family file (a top-level `family:` key)."""
    try:
        with open(path) as f:
            text = yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return False
    return isinstance(text, dict) and "family" in text


def _box(box, name):
    """(min, max) of a {name, min, max} entry, checked."""
    try:
        lo, hi = np.array(box["min"], dtype=float), np.array(box["max"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise InputError("family: %s must be {name, min: [3 numbers], max: [3 numbers]}, not %r" % (name, box))
    if (
        lo.shape != (3,)
        or hi.shape != (3,)
        or not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)))
        or np.any(lo > hi)
    ):
        raise InputError("family: %s must be {name, min: [3 numbers], max: [3 numbers]} with min <= max" % name)
    return lo, hi


def _range(spec, key, n=None, section=""):
    """[lo, hi] from the family's spec, checked (n-vectors: {min: [...], max: [...]})."""
    name = section + "." + key if section else key
    if key not in spec:
        raise InputError("family: %s is missing" % name)
    if n is None:
        v = spec[key]
        if not (
            isinstance(v, (list, tuple))
            and len(v) == 2
            and all(isinstance(x, (int, float)) for x in v)
            and v[0] <= v[1]
        ):
            raise InputError("family: %s must be [min, max] with min <= max, not %r" % (name, v))
        return float(v[0]), float(v[1])
    v = spec[key]
    try:
        lo, hi = np.array(v["min"], dtype=float), np.array(v["max"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise InputError("family: %s must be {min: [%d numbers], max: [%d numbers]}, not %r" % (name, n, n, v))
    if (
        lo.shape != (n,)
        or hi.shape != (n,)
        or np.any(lo > hi)
        or not np.all(np.isfinite(lo))
        or not np.all(np.isfinite(hi))
    ):
        raise InputError("family: %s must be {min: [%d numbers], max: [%d numbers]} with min <= max" % (name, n, n))
    return lo, hi


class Family:
    def __init__(self, path):
        with open(path) as f:
            try:
                spec = yaml.safe_load(f)
            except yaml.YAMLError as e:
                raise InputError("family %s: not YAML: %s" % (path, e))
        if not isinstance(spec, dict) or "family" not in spec:
            raise InputError("%s is not a family file (no top-level `family:`)" % path)
        unknown = set(spec) - _SECTIONS
        if unknown:
            raise InputError(
                "family %s: unknown keys %s (known: %s)"
                % (path, ", ".join(sorted(unknown)), ", ".join(sorted(_SECTIONS)))
            )
        self.path = os.path.abspath(path)
        self.name = str(spec["family"])
        self.spec = spec
        self.seed = int(spec.get("seed", 1))
        self.default_draws = int(spec.get("draws", 100))
        base = spec.get("base", "iss_default")
        candidate = os.path.join(os.path.dirname(self.path), str(base))
        base_path = scenario_mod.resolve(candidate if os.path.isfile(candidate) else str(base))
        with open(base_path) as f:
            self.base_text = yaml.safe_load(f)
        self.base = scenario_mod.load(base_path)  # validated, defaults filled in
        self._check()

    def _check(self):
        s = self.spec
        self.no_route = 0  # draws rejected because no route kept route.clearance
        if "obstacles" in s:
            _range(s["obstacles"], "count", section="obstacles")
            _range(s["obstacles"], "semi_axes", 3, "obstacles")
        if "truth" in s:
            t = s["truth"]
            if "mass" in t:
                _range(t, "mass", section="truth")
            if "inertia" in t:
                _range(t, "inertia", 3, "truth")
            for key in ("com_offset", "com_error"):
                if key in t and not (isinstance(t[key], (int, float)) and 0.0 <= t[key] <= 0.05):
                    raise InputError("family: truth.%s must be a number of metres in [0, 0.05], not %r" % (key, t[key]))
            if "com_error" in t and "com_offset" not in t:
                raise InputError("family: truth.com_error needs truth.com_offset (the error is about the drawn one)")
            if "mass_known" in t:
                if "mass" not in t:
                    raise InputError("family: truth.mass_known needs truth.mass (FSW's belief is about the drawn one)")
                if not (isinstance(t["mass_known"], (int, float)) and 0.0 <= t["mass_known"] <= 0.1):
                    raise InputError(
                        "family: truth.mass_known must be a relative error in [0, 0.1], not %r" % (t["mass_known"],)
                    )
        if "actuator" in s and s["actuator"] not in ("fam", "fsw_sim", "ideal"):
            raise InputError("family: actuator must be one of fam, fsw_sim, ideal, not %r" % (s["actuator"],))
        for block in ("rattle", "fsw"):
            if block in s and not isinstance(s[block], dict):
                raise InputError("family: %s must be a mapping (merged over the base's %s: block)" % (block, block))
        for c in self._robot_configs():
            if not isinstance(c, str) or not os.path.isfile(self._relative(c)):
                raise InputError(
                    "family: fsw.robot_config %r is not a file (paths are relative to %s)"
                    % (c, os.path.dirname(self.path))
                )
        for event in ("payload", "astronaut"):
            if event in s:
                p = s[event].get("probability", 1.0)
                if not 0.0 <= p <= 1.0:
                    raise InputError("family: %s.probability must be in [0, 1], not %r" % (event, p))
                _range(s[event], "t", section=event)
        if "payload" in s:
            _range(s["payload"], "mass", section="payload")
            off = s["payload"].get("offset", 0.0)
            if not (isinstance(off, (int, float)) and 0.0 <= off <= 0.5):
                raise InputError("family: payload.offset must be a number of metres in [0, 0.5], not %r" % (off,))
        if "noise" in s:
            _range(s["noise"], "scale", section="noise")
        if "module" in s:
            m = s["module"]
            if not isinstance(m, list) or not m:
                raise InputError("family: module must be a list of {name, min, max}")
            for i, box in enumerate(m):
                lo, hi = _box(box, "module[%d]" % i)
                if np.any(hi - lo < 0.1):
                    raise InputError("family: module[%d] is thinner than 0.1 m on an axis" % i)
        if "walls" in s:
            w = s["walls"]
            _range(w, "count", section="walls")
            lo, hi = _range(w, "gap", section="walls")
            if lo <= 0.0:
                raise InputError("family: walls.gap must be positive")
            if w.get("gap_axis", "wide") not in ("wide", "narrow"):
                raise InputError("family: walls.gap_axis must be wide or narrow, not %r" % w.get("gap_axis"))
        if "astronaut" in s and s["astronaut"].get("placement", "anywhere") not in _PLACEMENTS:
            raise InputError(
                "family: astronaut.placement must be one of %s, not %r"
                % (", ".join(_PLACEMENTS), s["astronaut"].get("placement"))
            )
        if "nav" in s and not isinstance(s["nav"], dict):
            raise InputError("family: nav must be a mapping (the draws' nav: block; {} for the schema's defaults)")
        if "route" in s:
            c = (s["route"] or {}).get("clearance", 0.03)
            if not isinstance(c, (int, float)) or not 0.0 <= c < 1.0:
                raise InputError("family: route.clearance must be a number of metres in [0, 1), not %r" % c)

    def _robot_configs(self):
        """fsw.robot_config as a list (one file or a list to draw from; [] when not given)."""
        configs = (self.spec.get("fsw") or {}).get("robot_config")
        return [] if configs is None else configs if isinstance(configs, list) else [configs]

    def _relative(self, path):
        return path if os.path.isabs(path) else os.path.join(os.path.dirname(self.path), path)

    def draw(self, k):
        """(scenario dict for YAML, attempts) of draw k (k >= 1); InputError if no valid draw was found."""
        last = None
        for attempt in range(MAX_ATTEMPTS):
            rng = np.random.Generator(np.random.PCG64([self.seed, k, attempt]))
            text = self._draw_once(rng, k)
            if text is None:
                continue
            ok, why = self._validate(text)
            if ok:
                return text, attempt + 1
            last = why
        raise InputError("family %s: no valid draw %d in %d attempts (last: %s)" % (self.name, k, MAX_ATTEMPTS, last))

    def _validate(self, text):
        try:
            load_scenario(text)
            return True, None
        except InputError as e:
            return False, str(e)

    def _draw_once(self, rng, k):
        s, base = self.spec, self.base
        text = copy.deepcopy(self.base_text)
        text["name"] = "%s_draw_%d" % (self.name, k)
        text["seed"] = k
        lo, hi = np.array(base["bounds"]["min"], float), np.array(base["bounds"]["max"], float)
        radius = float(base["robot"]["radius"])
        obstacles = list(copy.deepcopy(text.get("obstacles") or []))
        base_events = list(text.get("events") or [])
        if "module" in s:
            box = s["module"][int(rng.integers(len(s["module"])))]
            lo, hi = _box(box, "module")
            text["bounds"] = {"min": _round(lo), "max": _round(hi)}
            obstacles, base_events = [], []  # they belong to the base's volume
        if "obstacles" in s:
            o = s["obstacles"]
            if not o.get("keep_base", True):
                obstacles = []
            n_lo, n_hi = _range(o, "count")
            a_lo, a_hi = _range(o, "semi_axes", 3)
            for i in range(int(rng.integers(int(n_lo), int(n_hi) + 1))):
                obstacles.append(
                    {
                        "name": "drawn_%d" % i,
                        "center": _round(rng.uniform(lo, hi)),
                        "semi_axes": _round(rng.uniform(a_lo, a_hi)),
                    }
                )
        walls = _walls(s["walls"], rng, lo, hi, radius) if "walls" in s else None
        if walls is not None:
            obstacles += walls["obstacles"]
        text["obstacles"] = obstacles
        if "start_goal" in s or walls is not None:
            sg = s.get("start_goal") or {}
            margin = radius + float(sg.get("clearance", 0.1))
            inner_lo, inner_hi = lo + radius, hi - radius
            if np.any(inner_lo > inner_hi):
                raise InputError("family %s: the bounds are smaller than the robot" % self.name)
            if walls is not None:  # before the first wall, after the last
                a = walls["axis"]
                s_lo, s_hi, g_lo, g_hi = inner_lo.copy(), inner_hi.copy(), inner_lo.copy(), inner_hi.copy()
                s_hi[a] = min(inner_hi[a], walls["first"] - margin)
                g_lo[a] = max(inner_lo[a], walls["last"] + margin)
                if s_hi[a] < s_lo[a] or g_hi[a] < g_lo[a]:
                    return None
                start, goal = rng.uniform(s_lo, s_hi), rng.uniform(g_lo, g_hi)
            else:
                start, goal = rng.uniform(inner_lo, inner_hi), rng.uniform(inner_lo, inner_hi)
            if np.linalg.norm(goal - start) < float(sg.get("min_distance", 0.5)):
                return None
            if not all(_free(p, obstacles, margin) for p in (start, goal)):
                return None
            text["start"] = dict(text.get("start") or {}, position=_round(start))
            goal_entry = dict(text.get("goal") or {}, position=_round(goal))
            if sg.get("yaw", True):
                yaw = rng.uniform(-math.pi, math.pi)
                goal_entry["orientation"] = _round([0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)])
            text["goal"] = goal_entry
        start = np.array(text["start"]["position"], float)
        goal = np.array(text["goal"]["position"], float)
        robot = copy.deepcopy(text.get("robot") or {})
        truth = dict(robot.get("truth") or {})
        if "truth" in s:
            t = s["truth"]
            if "mass" in t:
                truth["mass"] = float(np.round(rng.uniform(*_range(t, "mass")), 4))
            if "inertia" in t:
                i_lo, i_hi = _range(t, "inertia", 3)
                inertia = rng.uniform(i_lo, i_hi)
                if any(inertia[j] > inertia[(j + 1) % 3] + inertia[(j + 2) % 3] for j in range(3)):
                    return None
                truth["inertia"] = _round(inertia, 5)
            if "com_offset" in t:
                c = float(t["com_offset"])
                com = rng.uniform(-c, c, 3)
                truth["com_offset"] = _round(com, 5)
                # The drawn robot's centre of mass is measured, as iss.config's is: FSW (and, through mob/inertia,
                # RATTLE's estimator) is configured with it, unless com_error asks for a wrong belief. Left at the
                # base's, an unmodelled torque bias F x (c_true - c_fsw) of up to 4 mN m (5 % of the torque limit)
                # made every draw's filter inconsistent (time-averaged NEES 10-26000, false model changes).
                err = float(t.get("com_error", 0.0))
                configured = com + rng.uniform(-err, err, 3) if err > 0.0 else com
                fsw = dict(text.get("fsw") or {})
                fsw["inertia"] = dict(fsw.get("inertia") or {}, com_offset=_round(configured, 5))
                text["fsw"] = fsw
            if "mass_known" in t:
                fsw = dict(text.get("fsw") or {})
                believed = truth["mass"] * (1.0 + float(t["mass_known"]) * rng.standard_normal())
                fsw["inertia"] = dict(fsw.get("inertia") or {}, mass=float(np.round(believed, 4)))
                text["fsw"] = fsw
        robot["truth"] = truth
        text["robot"] = robot
        # A base event whose obstacle lands on the drawn start or goal is dropped (an astronaut appearing on
        # the robot); the drawn astronaut below is placed where it may be.
        events = [
            e
            for e in base_events
            if e.get("type") != "add_obstacle" or all(_free(p, [e["obstacle"]], radius + 0.05) for p in (start, goal))
        ]
        if "payload" in s and rng.uniform() < float(s["payload"].get("probability", 1.0)):
            p = s["payload"]
            event = {
                "t": float(np.round(rng.uniform(*_range(p, "t")), 2)),
                "type": "attach_payload",
                "mass": float(np.round(rng.uniform(*_range(p, "mass")), 3)),
            }
            if "inertia" in p:
                event["inertia"] = _round(rng.uniform(*_range(p, "inertia", 3)), 5)
            if p.get("offset"):
                own = rng.uniform(-float(p["offset"]), float(p["offset"]), 3)
                com = np.array(truth.get("com_offset") or [0.0, 0.0, 0.0], float)
                m = float(truth["mass"])
                event["com_offset"] = _round((m * com + event["mass"] * own) / (m + event["mass"]), 5)
            events.append(event)
        if "astronaut" in s and rng.uniform() < float(s["astronaut"].get("probability", 1.0)):
            a = s["astronaut"]
            route = None
            if a.get("placement") == "beside_path":  # beside the route the robot will fly, not the line
                scene = dict(
                    text,
                    bounds={"min": list(lo), "max": list(hi)},
                    robot={"radius": radius},
                    start={"position": list(start)},
                    events=[],
                )
                grid = route_mod.Grid(scene, ROUTE_RESOLUTION)
                # At about the clearance the planners keep at the navigation defaults (local margin + Z +
                # slack, ~0.11 m): a route at 0.03 m hugs an opening's edge the robot keeps well away from.
                for c in (0.12, 0.08, 0.03):
                    route = route_mod.shortest_path(grid, start, goal, c)
                    if route is not None:
                        break
            centre = _place_astronaut(a, rng, lo, hi, start, goal, radius, route)
            if centre is None:
                return None
            axes = np.array(a.get("semi_axes", [0.12, 0.12, 0.4]), float)
            crew = {"name": "astronaut", "center": _round(centre), "semi_axes": _round(axes)}
            events.append(
                {"t": float(np.round(rng.uniform(*_range(a, "t")), 2)), "type": "add_obstacle", "obstacle": crew}
            )
        text["events"] = sorted(events, key=lambda e: e["t"])
        if "nav" in s:
            if s["nav"]:
                text["nav"] = copy.deepcopy(s["nav"])
            else:
                text.pop("nav", None)
        if "actuator" in s:
            text["actuator"] = s["actuator"]
        if "rattle" in s:
            text["rattle"] = dict(text.get("rattle") or {}, **s["rattle"])
        if "fsw" in s:
            fsw = dict(text.get("fsw") or {}, **{k: v for k, v in s["fsw"].items() if k != "robot_config"})
            configs = self._robot_configs()
            if configs:
                fsw["robot_config"] = os.path.abspath(self._relative(configs[int(rng.integers(len(configs)))]))
            text["fsw"] = fsw
        if "noise" in s:
            scale = rng.uniform(*_range(s["noise"], "scale"))
            noise = dict(text.get("noise") or {})
            for key in ("process", "measurement"):
                noise[key] = _round(np.array(base["noise"][key], float) * scale, 7)
            text["noise"] = noise
        if "route" in s:
            # A route at zero error, with every obstacle that appears on the way (not one beside the start:
            # the robot escapes it), or the draw is drawn again.
            need = float((s["route"] or {}).get("clearance", 0.03))
            grid = _route_grid(dict(text, bounds={"min": list(lo), "max": list(hi)}, robot={"radius": radius}))
            if route_mod.bottleneck(grid, start, goal, upper=need + 0.01) < need:
                self.no_route += 1
                return None
        return text

    def write(self, k, folder):
        """Draws k and writes it to folder/draw_K.yaml, and what its routes are to folder/draw_K.route.json
        (route_info); returns (path, attempts)."""
        no_route = self.no_route
        text, attempts = self.draw(k)
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, "draw_%d.yaml" % k)
        with open(path, "w") as f:
            f.write(
                "# draw %d of family %s (%s), seed %d, attempt %d\n"
                % (k, self.name, os.path.basename(self.path), self.seed, attempts)
            )
            yaml.safe_dump(text, f, sort_keys=False)
        info = dict(route_info(text), attempts=attempts, rejected_no_route=self.no_route - no_route)
        with open(os.path.join(folder, "draw_%d.route.json" % k), "w") as f:
            json.dump(info, f, indent=1)
        return path, attempts


def route_info(text, speed=0.05):
    """The draw's routes at zero error (rattle_tools.route, every obstacle that appears included but one
    appearing beside the start): the clearance beside the robot in the best route's narrowest passage, the
    shortest route keeping 0.03 m (about the planners' zero-error clearance: local margin 0.02 + slack 0.005
    m), and the time to fly it from rest to rest at the FAM's force (its per-axis box, the truth's mass) and `speed`."""
    scenario = load_scenario(text)
    start, goal = np.array(scenario["start"]["position"]), np.array(scenario["goal"]["position"])
    grid = _route_grid(scenario)
    length = route_mod.shortest(grid, start, goal, 0.03)
    force = float(np.min(scenario["robot"]["force_limit"]))
    mass = float(scenario["robot"]["truth"]["mass"])
    return {
        "bottleneck_m": _finite_or_none(route_mod.bottleneck(grid, start, goal)),
        "straight_m": float(np.linalg.norm(goal - start)),
        "shortest_m": length,
        "force_n": force,
        "lower_bound_s": None if length is None else route_mod.min_time(length, force / mass, speed),
    }


def _route_grid(scene):
    """The route grid of a scene ({bounds, robot.radius, start, obstacles, events}) with every obstacle that
    appears on the way, but one appearing within 5 cm of the start's sphere: the robot escapes that one."""
    start = np.array(scene["start"]["position"], float)
    radius = float(scene["robot"]["radius"])
    appearing = [
        e["obstacle"]
        for e in scene.get("events") or []
        if e.get("type") == "add_obstacle" and _free(start, [e["obstacle"]], radius + 0.05)
    ]
    return route_mod.Grid(scene, ROUTE_RESOLUTION).with_obstacles(appearing)


def load_scenario(text):
    """The scenario dict `text` validated (the C++ validator), defaults filled in; InputError if invalid."""
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(text, f, sort_keys=False)
    try:
        return scenario_mod.load(f.name)
    finally:
        os.remove(f.name)


def _finite_or_none(x):
    return float(x) if np.isfinite(x) else None


def grasp_times(events):
    """The times of a scenario's grasps (attach_payload events), ascending."""
    return sorted(float(e["t"]) for e in events or [] if e.get("type") == "attach_payload")


def describe(text, route=None):
    """What was drawn, in a few numbers (campaign.json's per-draw record); `route`: its route_info."""
    events = text.get("events") or []
    truth = (text.get("robot") or {}).get("truth") or {}
    return {
        "obstacles": len(text.get("obstacles") or []),
        "distance_m": float(np.linalg.norm(np.array(text["goal"]["position"]) - np.array(text["start"]["position"]))),
        "payload": any(e.get("type") == "attach_payload" for e in events),
        "grasps_s": grasp_times(events),
        "astronaut": any(e.get("type") == "add_obstacle" for e in events),
        "mass": truth.get("mass"),
        "noise_process": (text.get("noise") or {}).get("process"),
        "route": route,
    }


def _walls(spec, rng, lo, hi, radius):
    """Walls across the longest axis of the centre's box [lo, hi], each two ellipsoids leaving one opening
    of the drawn width (face to face at their tips). The module's own walls are a radius beyond the box."""
    extent = hi - lo
    a = int(np.argmax(extent))
    cross = [i for i in range(3) if i != a]
    cross.sort(key=lambda i: extent[i])
    narrow, wide = cross
    u, w = (wide, narrow) if spec.get("gap_axis", "wide") == "wide" else (narrow, wide)
    n = int(rng.integers(int(spec["count"][0]), int(spec["count"][1]) + 1))
    thick = float(spec.get("thickness", 0.1))
    room_lo, room_hi = lo[u] - radius, hi[u] + radius  # the module's inside along u
    depth = 0.5 * (hi[w] - lo[w]) + radius  # half the module's inside along w
    out, positions = [], []
    side = 1 if rng.uniform() < 0.5 else -1
    for i in range(n):
        pos = lo[a] + extent[a] * (i + 1) / (n + 1) + rng.uniform(-0.15, 0.15) * extent[a] / (n + 1)
        positions.append(pos)
        gap = rng.uniform(*[float(x) for x in spec["gap"]])
        if gap >= room_hi - room_lo:
            continue  # no wall: the opening is the whole module
        if spec.get("alternate", False):
            side = -side
            # The opening against one side or the other, a little drawn away from it.
            g0 = room_lo + rng.uniform(0.0, 0.15) if side < 0 else room_hi - gap - rng.uniform(0.0, 0.15)
            g0 = min(max(g0, room_lo), room_hi - gap)
        else:
            g0 = rng.uniform(room_lo, room_hi - gap)
        for name, (p0, p1) in (("a", (room_lo - 0.3, g0)), ("b", (g0 + gap, room_hi + 0.3))):
            if p1 - p0 <= 0.31:
                continue  # the opening is against the module's side: no part on this side
            c = np.zeros(3)
            axes = np.zeros(3)
            c[a], axes[a] = pos, 0.5 * thick
            c[u], axes[u] = 0.5 * (p0 + p1), 0.5 * (p1 - p0)
            c[w], axes[w] = 0.5 * (lo[w] + hi[w]), 3.0 * depth  # tall: its taper stays outside the module
            out.append({"name": "wall_%d%s" % (i + 1, name), "center": _round(c), "semi_axes": _round(axes)})
    return {"axis": a, "obstacles": out, "first": min(positions) - 0.5 * thick, "last": max(positions) + 0.5 * thick}


def _place_astronaut(a, rng, lo, hi, start, goal, radius, route=None):
    """The astronaut's centre for its placement, or None (the draw is drawn again). `route`: the zero-error
    shortest route (a polyline) for beside_path; the straight line without it."""
    axes = np.array(a.get("semi_axes", [0.12, 0.12, 0.4]), float)
    placement = a.get("placement", "anywhere")
    line = goal - start
    length = float(np.linalg.norm(line))
    direction = line / length if length > 0 else np.array([1.0, 0.0, 0.0])
    for _ in range(100):
        if placement == "beside_start":
            # Inside the planners' margin of the start (5-8 cm of clearance; a perceived obstacle's margin is
            # ~8 cm at the navigation defaults), not touching the robot: it appears while FSW's controller still
            # holds the start, which follows gnc/ekf's wandering bias (2 cm default); with 1 cm a held-out draw's
            # robot touched it (-1 mm) at a 5 mm bias, with 2.8 cm at the 2 cm default (cluttered_node 24, -1 cm).
            normal = rng.normal(size=3)
            normal[2] = 0.0
            normal /= max(np.linalg.norm(normal), 1e-9)
            gap = rng.uniform(0.05, 0.08)
            centre = start + normal * (radius + gap + float(np.max(axes[:2])))
            if _free(goal, [{"center": centre, "semi_axes": axes}], radius + 0.1):
                return centre
            continue
        if placement in ("on_path", "beside_path"):
            fraction = rng.uniform(0.35, 0.75)
            centre, along = start + line * fraction, direction
            if placement == "beside_path":
                # 0.1-0.25 m beside a robot on the zero-error shortest route: inside or near the planners'
                # margin, never on the robot, whose path strays from the route (with 0-0.15 m beside the
                # straight line, fresh passage draw 505's crew member appeared 1.4 cm into a robot 5.5 cm off
                # the line; with 0.1-0.25 m, draw 533's 0.13 m into a robot flying the passage 0.27 m off it).
                if route is not None:
                    centre, along = route_mod.point_along(route, fraction)
                side = np.cross(along, [0.0, 0.0, 1.0])
                if np.linalg.norm(side) < 1e-6:  # a vertical stretch of the route
                    side = np.cross(along, [1.0, 0.0, 0.0])
                side = side / max(np.linalg.norm(side), 1e-9) * (1 if rng.uniform() < 0.5 else -1)
                offset = float(np.max(axes[:2])) + radius + rng.uniform(0.1, 0.25)
                centre = np.clip(centre + side * offset, lo, hi)
                # Clipped into the module it may have come back onto the route: drawn again then.
                if (
                    _polyline_distance_xy(centre, route if route is not None else [start, goal])
                    < float(np.max(axes[:2])) + radius + 0.1
                ):
                    continue
            centre = np.clip(centre, lo, hi)
        else:
            centre = rng.uniform(lo, hi)
        away = float(a.get("distance_from_start", 0.6))
        # Where it appears is drawn again until it is `away` from the start (robot centre to the astronaut's
        # farthest semi-axis) and leaves the goal free: not the whole draw, which would make draws with an
        # astronaut rarer than `probability`.
        if np.linalg.norm(centre - start) >= away + float(np.max(axes)) and _free(
            goal, [{"center": centre, "semi_axes": axes}], radius + 0.1
        ):
            return centre
    return None


def _polyline_distance_xy(point, path):
    """The horizontal distance from `point` to a polyline (the astronaut stands: its long axis is z)."""
    p = np.asarray(point, float)[:2]
    best = math.inf
    for a, b in zip(path[:-1], path[1:]):
        a, b = np.asarray(a, float)[:2], np.asarray(b, float)[:2]
        ab = b - a
        t = float(np.clip(np.dot(p - a, ab) / max(float(np.dot(ab, ab)), 1e-12), 0.0, 1.0))
        best = min(best, float(np.linalg.norm(p - (a + t * ab))))
    return best


def _free(point, obstacles, margin):
    """Whether `point` is outside every ellipsoid grown by `margin` on each semi-axis (a quick screen for room
    around the start and goal; the scenario validator's exact distance then decides collisions)."""
    for o in obstacles:
        c, a = np.array(o["center"], float), np.array(o["semi_axes"], float)
        if np.sum(((point - c) / (a + margin)) ** 2) <= 1.0:
            return False
    return True


def _round(v, digits=4):
    return [float(x) for x in np.round(np.asarray(v, dtype=float), digits)]
