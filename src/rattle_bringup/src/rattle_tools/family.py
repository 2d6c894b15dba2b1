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
    payload: {probability: 0.3, t: [30, 80], mass: [1.0, 5.0], inertia: {min: [0.02, 0.02, 0.02], max: [0.06, 0.06, 0.06]}}
    astronaut: {probability: 0.3, t: [5, 15], semi_axes: [0.12, 0.12, 0.4], distance_from_start: 0.6}
    noise: {scale: [0.5, 2.0]}    # process and measurement noise of the base, times a factor drawn uniformly

Every section is optional (absent: the base's value). A draw is a complete scenario file, validated by the
same C++ validator as every scenario (start and goal free and in bounds ...); an invalid draw is drawn again
(a new attempt of the same stream), so draw k is the same file on any machine."""
import copy
import math
import os

import numpy as np
import yaml

from rattle_tools import scenario as scenario_mod
from rattle_tools.workspace import InputError

MAX_ATTEMPTS = 200
_SECTIONS = {"family", "base", "seed", "draws", "obstacles", "start_goal", "truth", "payload", "astronaut", "noise"}


def is_family(path):
    """Whether the YAML file at `path` is a family file (a top-level `family:` key)."""
    try:
        with open(path) as f:
            text = yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return False
    return isinstance(text, dict) and "family" in text


def _range(spec, key, n=None, section=""):
    """[lo, hi] from the family's spec, checked (n-vectors: {min: [...], max: [...]})."""
    name = section + "." + key if section else key
    if key not in spec:
        raise InputError("family: %s is missing" % name)
    if n is None:
        v = spec[key]
        if not (isinstance(v, (list, tuple)) and len(v) == 2 and all(isinstance(x, (int, float)) for x in v)
                and v[0] <= v[1]):
            raise InputError("family: %s must be [min, max] with min <= max, not %r" % (name, v))
        return float(v[0]), float(v[1])
    v = spec[key]
    try:
        lo, hi = np.array(v["min"], dtype=float), np.array(v["max"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise InputError("family: %s must be {min: [%d numbers], max: [%d numbers]}, not %r" % (name, n, n, v))
    if lo.shape != (n,) or hi.shape != (n,) or np.any(lo > hi) or not np.all(np.isfinite(lo)) or not np.all(np.isfinite(hi)):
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
            raise InputError("family %s: unknown keys %s (known: %s)" % (path, ", ".join(sorted(unknown)),
                                                                           ", ".join(sorted(_SECTIONS))))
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
        for event in ("payload", "astronaut"):
            if event in s:
                p = s[event].get("probability", 1.0)
                if not 0.0 <= p <= 1.0:
                    raise InputError("family: %s.probability must be in [0, 1], not %r" % (event, p))
                _range(s[event], "t", section=event)
        if "payload" in s:
            _range(s["payload"], "mass", section="payload")
        if "noise" in s:
            _range(s["noise"], "scale", section="noise")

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
        import tempfile
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            yaml.safe_dump(text, f, sort_keys=False)
        try:
            scenario_mod.load(f.name)
            return True, None
        except InputError as e:
            return False, str(e)
        finally:
            os.remove(f.name)

    def _draw_once(self, rng, k):
        s, base = self.spec, self.base
        text = copy.deepcopy(self.base_text)
        text["name"] = "%s_draw_%d" % (self.name, k)
        text["seed"] = k
        lo, hi = np.array(base["bounds"]["min"], float), np.array(base["bounds"]["max"], float)
        radius = float(base["robot"]["radius"])
        obstacles = list(copy.deepcopy(text.get("obstacles") or []))
        if "obstacles" in s:
            o = s["obstacles"]
            if not o.get("keep_base", True):
                obstacles = []
            n_lo, n_hi = _range(o, "count")
            a_lo, a_hi = _range(o, "semi_axes", 3)
            for i in range(int(rng.integers(int(n_lo), int(n_hi) + 1))):
                obstacles.append({"name": "drawn_%d" % i, "center": _round(rng.uniform(lo, hi)),
                                  "semi_axes": _round(rng.uniform(a_lo, a_hi))})
        text["obstacles"] = obstacles
        if "start_goal" in s:
            sg = s["start_goal"]
            margin = radius + float(sg.get("clearance", 0.1))
            inner_lo, inner_hi = lo + radius, hi - radius
            if np.any(inner_lo > inner_hi):
                raise InputError("family %s: the bounds are smaller than the robot" % self.name)
            start = rng.uniform(inner_lo, inner_hi)
            goal = rng.uniform(inner_lo, inner_hi)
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
        robot["truth"] = truth
        text["robot"] = robot
        events = [e for e in (text.get("events") or [])]
        if "payload" in s and rng.uniform() < float(s["payload"].get("probability", 1.0)):
            p = s["payload"]
            event = {"t": float(np.round(rng.uniform(*_range(p, "t")), 2)), "type": "attach_payload",
                     "mass": float(np.round(rng.uniform(*_range(p, "mass")), 3))}
            if "inertia" in p:
                event["inertia"] = _round(rng.uniform(*_range(p, "inertia", 3)), 5)
            events.append(event)
        if "astronaut" in s and rng.uniform() < float(s["astronaut"].get("probability", 1.0)):
            a = s["astronaut"]
            axes = np.array(a.get("semi_axes", [0.12, 0.12, 0.4]), float)
            away = float(a.get("distance_from_start", 0.6))
            goal = np.array(text["goal"]["position"], float)
            # Where it appears is drawn again until it is `away` from the start (robot centre to the astronaut's
            # farthest semi-axis) and leaves the goal free: not the whole draw, which would make draws with an
            # astronaut rarer than `probability`.
            for _ in range(100):
                centre = rng.uniform(lo, hi)
                if np.linalg.norm(centre - start) >= away + float(np.max(axes)) and \
                        _free(goal, [{"center": centre, "semi_axes": axes}], radius + 0.1):
                    break
            else:
                return None
            events.append({"t": float(np.round(rng.uniform(*_range(a, "t")), 2)), "type": "add_obstacle",
                           "obstacle": {"name": "astronaut", "center": _round(centre), "semi_axes": _round(axes)}})
        text["events"] = sorted(events, key=lambda e: e["t"])
        if "noise" in s:
            scale = rng.uniform(*_range(s["noise"], "scale"))
            noise = dict(text.get("noise") or {})
            for key in ("process", "measurement"):
                noise[key] = _round(np.array(base["noise"][key], float) * scale, 7)
            text["noise"] = noise
        return text

    def write(self, k, folder):
        """Draws k and writes it to folder/draw_K.yaml; returns (path, attempts)."""
        text, attempts = self.draw(k)
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, "draw_%d.yaml" % k)
        with open(path, "w") as f:
            f.write("# draw %d of family %s (%s), seed %d, attempt %d\n" % (k, self.name, os.path.basename(self.path),
                                                                        self.seed, attempts))
            yaml.safe_dump(text, f, sort_keys=False)
        return path, attempts


def describe(text):
    """What was drawn, in a few numbers (campaign.json's per-draw record)."""
    events = text.get("events") or []
    truth = (text.get("robot") or {}).get("truth") or {}
    return {"obstacles": len(text.get("obstacles") or []),
            "distance_m": float(np.linalg.norm(np.array(text["goal"]["position"]) - np.array(text["start"]["position"]))),
            "payload": any(e.get("type") == "attach_payload" for e in events),
            "astronaut": any(e.get("type") == "add_obstacle" for e in events),
            "mass": truth.get("mass"), "noise_process": (text.get("noise") or {}).get("process")}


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
