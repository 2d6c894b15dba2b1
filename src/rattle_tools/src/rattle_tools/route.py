"""Routes through a scene at zero error, on a grid (numpy; independent of the planners' code).

The robot's centre moves in the scenario's bounds; a grid point is free at clearance c when the robot's
sphere there keeps c from every obstacle (rattle_tools.geometry's exact distance). Used by the scenario
families and the mission benchmark:
  * bottleneck(): the largest c for which the start and the goal are connected: the clearance beside the
    robot in the narrowest passage of the best route (a grid estimate, within `resolution` of the truth);
  * shortest(): the shortest route keeping c, shortened by line of sight: a lower bound on any plan's
    length with that clearance (up to the grid);
  * min_time(): the time to fly a length from rest to rest at an acceleration and a speed limit.
"""
import math

import numpy as np
from scipy import ndimage, sparse
from scipy.sparse import csgraph

from rattle_tools import geometry

MAX_CELLS = 600000
CAP = 0.6  # [m]: clearances above this are not needed exactly


class Grid:
    def __init__(self, scenario, resolution=0.02, shrink=0.0, keep=()):
        """`shrink`: the bounds shrunk by this on every side (the planners shrink them by Z's position bound),
        but never past a point of `keep` (as the planners: the robot's start and goal stay inside)."""
        lo = np.array(scenario["bounds"]["min"], float) + shrink
        hi = np.array(scenario["bounds"]["max"], float) - shrink
        for p in keep:
            lo, hi = np.minimum(lo, np.asarray(p, float)), np.maximum(hi, np.asarray(p, float))
        if np.any(lo > hi):
            lo = hi = 0.5 * (lo + hi)
        h = float(resolution)
        while np.prod(np.floor((hi - lo) / h) + 1) > MAX_CELLS:
            h *= 1.25
        self.resolution = h
        self.lo = lo
        self.shape = tuple(int(n) for n in np.floor((hi - lo) / h) + 1)
        axes = [lo[i] + h * np.arange(self.shape[i]) for i in range(3)]
        points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        self.points = points
        self.radius = float(scenario["robot"]["radius"])
        self.obstacles = list(scenario.get("obstacles") or [])
        self.clearance = self._clearance(points, self.obstacles).reshape(self.shape)

    def _clearance(self, points, obstacles):
        """The sphere's clearance at each point, exact below CAP (above it, a lower bound that is >= CAP:
        the bounding-box distance)."""
        best = np.full(len(points), np.inf)
        for o in obstacles:
            c, a = np.asarray(o["center"], float), np.asarray(o["semi_axes"], float)
            bound = np.linalg.norm(np.maximum(np.abs(points - c) - a, 0.0), axis=1) - self.radius
            near = bound < np.minimum(best, CAP)
            value = bound
            if np.any(near):
                value = bound.copy()
                value[near] = geometry.signed_distance(points[near], c, a) - self.radius
            best = np.minimum(best, value)
        return best

    def with_obstacles(self, extra):
        """A copy with more obstacles (an astronaut that appears)."""
        g = object.__new__(Grid)
        g.__dict__.update(self.__dict__)
        g.obstacles = self.obstacles + list(extra)
        if extra:
            g.clearance = np.minimum(self.clearance, self._clearance(self.points, extra).reshape(self.shape))
        return g

    def index(self, p):
        i = np.rint((np.asarray(p, float) - self.lo) / self.resolution).astype(int)
        return tuple(int(x) for x in np.clip(i, 0, np.array(self.shape) - 1))

    def point(self, index):
        return self.lo + self.resolution * np.asarray(index, float)

    def free(self, p, c):
        return (
            float(geometry.sphere_clearance(np.atleast_2d(p), self.radius, self.obstacles)[0]) >= c
            if self.obstacles
            else True
        )


_STRUCTURE = np.ones((3, 3, 3), bool)  # 26-neighbours


def _connected(grid, start, goal, c):
    """Whether start and goal (indices) are joined through grid points of clearance >= c (26-neighbours)."""
    ok = grid.clearance >= c
    if not (ok[start] and ok[goal]):
        return False
    labels, _ = ndimage.label(ok, structure=_STRUCTURE)
    return labels[start] == labels[goal]


def bottleneck(grid, start, goal, upper=0.5, tolerance=0.002):
    """The largest clearance c (<= upper) at which a route joins start and goal; -inf when none at c = 0."""
    s, g = grid.index(start), grid.index(goal)
    if not _connected(grid, s, g, 0.0):
        return -math.inf
    lo, hi = 0.0, min(grid.clearance[s], grid.clearance[g], upper)
    if _connected(grid, s, g, hi):
        return float(hi)
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        if _connected(grid, s, g, mid):
            lo = mid
        else:
            hi = mid
    return float(lo)


def shortest(grid, start, goal, c):
    """Length [m] of the shortest route from start to goal keeping clearance c (shortest_path); None when
    there is none."""
    path = shortest_path(grid, start, goal, c)
    return None if path is None else _length(path)


def shortest_path(grid, start, goal, c):
    """The shortest route from start to goal keeping clearance c, as a polyline (Dijkstra on the grid's
    26-neighbour graph, then shortened by line of sight); None when there is none."""
    s, g = grid.index(start), grid.index(goal)
    ok = grid.clearance >= c
    if not (ok[s] and ok[g]):
        return None
    ids = -np.ones(grid.shape, dtype=np.int64)
    free = np.argwhere(ok)
    ids[tuple(free.T)] = np.arange(len(free))
    rows, cols, weights = [], [], []
    for step in [
        (i, j, k) for i in (0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1) if (i, j, k) > (0, 0, 0)
    ]:  # 13 directions; the graph is undirected
        n = free + np.array(step)
        inside = np.all((n >= 0) & (n < np.array(grid.shape)), axis=1)
        a = ids[tuple(free[inside].T)]
        b = ids[tuple(n[inside].T)]
        keep = b >= 0
        rows.append(a[keep])
        cols.append(b[keep])
        weights.append(np.full(int(np.sum(keep)), grid.resolution * math.sqrt(sum(x * x for x in step))))
    graph = sparse.coo_matrix(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(len(free), len(free))
    ).tocsr()
    dist, pred = csgraph.dijkstra(graph, directed=False, indices=int(ids[s]), return_predecessors=True)
    if not np.isfinite(dist[ids[g]]):
        return None
    path = []
    u = int(ids[g])
    while u >= 0:
        path.append(grid.lo + grid.resolution * free[u])
        u = int(pred[u])
    path = [np.asarray(start, float)] + path[::-1] + [np.asarray(goal, float)]
    return _shortcut(grid, path, c)


def point_along(path, fraction):
    """The point `fraction` of the way along a polyline, and the unit direction of its segment there."""
    segments = [(np.asarray(a, float), np.asarray(b, float)) for a, b in zip(path[:-1], path[1:])]
    target = fraction * sum(float(np.linalg.norm(b - a)) for a, b in segments)
    for i, (a, b) in enumerate(segments):
        n = float(np.linalg.norm(b - a))
        if target <= n or i == len(segments) - 1:
            d = (b - a) / n if n > 0 else np.array([1.0, 0.0, 0.0])
            return a + d * min(target, n), d
        target -= n
    return np.asarray(path[-1], float), np.array([1.0, 0.0, 0.0])


def _visible(grid, a, b, c):
    n = max(2, int(math.ceil(np.linalg.norm(b - a) / (0.5 * grid.resolution))) + 1)
    pts = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
    if not grid.obstacles:
        return True
    return bool(np.all(geometry.sphere_clearance(pts, grid.radius, grid.obstacles) >= c - 1e-9))


def _shortcut(grid, path, c):
    out = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while j > i + 1 and not _visible(grid, path[i], path[j], c):
            j -= 1
        out.append(path[j])
        i = j
    return out


def _length(path):
    return float(sum(np.linalg.norm(b - a) for a, b in zip(path[:-1], path[1:])))


def min_time(length, accel, speed):
    """Rest to rest over `length` [m] at most `accel` [m/s^2] and `speed` [m/s]: the bang-coast-bang time."""
    if length <= 0.0:
        return 0.0
    if length >= speed * speed / accel:
        return length / speed + speed / accel
    return 2.0 * math.sqrt(length / accel)
